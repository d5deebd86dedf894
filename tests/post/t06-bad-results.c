/* t06-bad-results: ppcz-post on malformed and odd result files
 * (tests/post/make-bad-results.py): each exits with the status listed for it,
 * 1 with a message naming the problem or 0 with a sane answer, never by a
 * signal, and never prints HDF5's error stack. */
#include "test_report.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0);
    char program[512], data[600], command[2048], line[1024], out[8192];
    snprintf(program, sizeof program, "%s", argv[0]);
    char *tests = strstr(program, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t06-bad-results"); return 1; }
    snprintf(data, sizeof data, "%.*stests/post/t06-data", (int)(tests - program), program);
    strcpy(tests, "bin/ppcz-post");
    snprintf(command, sizeof command, "rm -rf %s && /usr/bin/python3 tests/post/make-bad-results.py %s",
             data, data);
    CHECK(system(command) == 0);
    snprintf(command, sizeof command, "%s/cases.txt", data);
    FILE *cases = fopen(command, "r");
    CHECK(cases != NULL);
    int count = 0;
    while (cases && fgets(line, sizeof line, cases)) {
        line[strcspn(line, "\n")] = '\0';
        char *name = strtok(line, "|"), *expected = strtok(NULL, "|"), *text = strtok(NULL, "");
        if (!name || !expected || !text) continue;
        snprintf(command, sizeof command, "%s %s/%s.h5 --json 2>&1", program, data, name);
        FILE *pipe = popen(command, "r");
        size_t n = pipe ? fread(out, 1, sizeof out - 1, pipe) : 0;
        out[n] = '\0';
        int status = pipe ? pclose(pipe) : -1;
        int exited = WIFEXITED(status), code = exited ? WEXITSTATUS(status) : -1;
        printf("%-24s exit %d: %s", name, code, out);
        CHECK_MSG(exited && code == atoi(expected), name);
        CHECK_MSG(strstr(out, text) != NULL, text);
        CHECK_MSG(strstr(out, "HDF5-DIAG") == NULL, "no HDF5 error stack");
        count++;
    }
    if (cases) fclose(cases);
    CHECK(count >= 20);
    return test_summary();
}
