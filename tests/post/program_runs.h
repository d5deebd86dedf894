/* program_runs.h: what the command-line tests of the post-processor share:
 * running a program, capturing its output, reading its JSON and CSV. */
#ifndef PROGRAM_RUNS_H
#define PROGRAM_RUNS_H

#include <stddef.h>

/* Exit status of a shell command, -1 if it did not exit normally. */
int run_shell(const char *command);
/* The same, with its standard output in out[size] (out may be NULL: discarded). */
int run_capture(const char *command, char *out, size_t size);
/* The same, keeping the end of a longer output (a run's closing summary):
 * at least the last size / 2 bytes. */
int run_capture_end(const char *command, char *out, size_t size);
/* The number after "key": in a flat JSON object; NaN (and *found = 0) if absent. */
double json_number(const char *json, const char *key, int *found);
/* Lines of a text file, -1 if it cannot be read. */
long count_lines(const char *path);

#endif
