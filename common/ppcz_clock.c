/* ppcz_clock.c: the one clock of the programs (see ppcz_clock.h). */
#include "ppcz_clock.h"

#include <time.h>

double ppcz_clock_seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}
