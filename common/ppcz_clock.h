/* ppcz_clock.h: wall-clock seconds for progress lines and time reports.
 * Monotonic: unaffected by changes of the system date. */
#ifndef PPCZ_CLOCK_H
#define PPCZ_CLOCK_H

double ppcz_clock_seconds(void);

#endif
