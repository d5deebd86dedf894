/* program_runs.c: running programs and reading their output, for the tests. */
#include "program_runs.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

int run_shell(const char *command)
{
    int status = system(command);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_capture(const char *command, char *out, size_t size)
{
    FILE *pipe = popen(command, "r");
    if (!pipe)
        return -1;
    if (out) {
        size_t n = fread(out, 1, size - 1, pipe);
        out[n] = '\0';
    }
    while (fgetc(pipe) != EOF) {} /* the rest, so the program never blocks */
    int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_capture_end(const char *command, char *out, size_t size)
{
    FILE *pipe = popen(command, "r");
    if (!pipe)
        return -1;
    size_t n = 0, keep = size / 2;
    for (int c; (c = fgetc(pipe)) != EOF;) {
        if (n == size - 1) { /* full: drop the older half */
            memmove(out, out + (n - keep), keep);
            n = keep;
        }
        out[n++] = (char)c;
    }
    out[n] = '\0';
    int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double json_number(const char *json, const char *key, int *found)
{
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\": ", key);
    const char *p = strstr(json, pattern);
    if (found)
        *found = p != NULL;
    return p ? strtod(p + strlen(pattern), NULL) : NAN;
}

long count_lines(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    long lines = 0;
    for (int c; (c = fgetc(f)) != EOF;)
        lines += c == '\n';
    fclose(f);
    return lines;
}
