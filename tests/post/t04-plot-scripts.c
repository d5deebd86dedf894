/* t04-plot-scripts: the picture scripts end to end on a synthetic result in the
 * driver's layout (tests/post/make-synthetic-result.py): ppcz-post's tables,
 * then plot-morphology (both pictures), plot-boxcount, plot-history and
 * plot-study each write a PNG; each fails cleanly on a missing file. */
#include "program_runs.h"
#include "test_report.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

static char program[512], data[512];

/* A PNG file of some size: the signature and more than a few kilobytes. */
static int is_picture(const char *name)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/%s", data, name);
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    unsigned char signature[8];
    int ok = fread(signature, 1, 8, f) == 8 && memcmp(signature, "\x89PNG\r\n\x1a\n", 8) == 0;
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fclose(f);
    printf("%s: %ld bytes\n", name, size);
    return ok && size > 10000;
}

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0); /* keep our lines in order with the children's */
    snprintf(program, sizeof program, "%s", argv[0]);
    char *tests = strstr(program, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t04-plot-scripts"); return 1; }
    snprintf(data, sizeof data, "%.*stests/post/t04-data", (int)(tests - program), program);
    strcpy(tests, "bin/ppcz-post");
    char command[4096];
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s", data, data);
    CHECK(run_shell(command) == 0);

    snprintf(command, sizeof command,
             "/usr/bin/python3 tests/post/make-synthetic-result.py %s/synthetic.h5 --frames 4", data);
    CHECK(run_shell(command) == 0);
    /* PPCZ_POST: the scripts use the ppcz-post of this build (plain or ASAN). */
    const char *scripts[3] = {"plot-morphology", "plot-boxcount", "plot-history"};
    snprintf(command, sizeof command, "PPCZ_POST=%s %s %s/synthetic.h5 -o %s > /dev/null", program,
             program, data, data);
    CHECK(run_shell(command) == 0);
    for (int k = 0; k < 3; k++) {
        snprintf(command, sizeof command, "PPCZ_POST=%s /usr/bin/python3 scripts/%s %s/synthetic.h5 -o %s",
                 program, scripts[k], data, data);
        CHECK_MSG(run_shell(command) == 0, scripts[k]);
    }
    CHECK(is_picture("morphology.png"));
    CHECK(is_picture("morphology-deformed.png"));
    CHECK(is_picture("boxcount.png"));
    CHECK(is_picture("history.png"));
    /* the synthetic pressure rises linearly to 90 MPa at t = 15/49 s, then decays */
    char out[1024];
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-history %s/synthetic.h5 -o %s",
             data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("%s", out);
    CHECK_MSG(strstr(out, "breakdown 90.00 MPa at 0.3061 s of injection") != NULL,
              "plot-history finds the breakdown");

    /* A study table as scripts/study writes it; one failed run is left out. */
    snprintf(command, sizeof command, "%s/study.csv", data);
    FILE *table = fopen(command, "w");
    CHECK(table != NULL);
    if (table) {
        fputs("# test: a made-up study\n# parameter: sigma_h (MPa)\n"
              "run,x,stress.sigma_h_mpa,L1,L2,H1,H2,L,SRS,D,D_R2,n_fractured,status,wall_seconds\n"
              "0,10,75,0.5,0.6,0.1,0.2,1.1,0.17,1.1,0.99,30,done,3\n"
              "1,20,85,0.4,0.5,0.1,0.1,0.9,0.09,1.05,0.99,25,done,3\n"
              "2,30,95,0.3,0.3,0.05,0.05,0.6,0.03,1.0,0.99,20,not converged,3\n"
              "3,40,105,nan,nan,nan,nan,nan,nan,nan,nan,,run failed (exit 1),3\n", table);
        fclose(table);
    }
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-study %s/study.csv -o %s", data, data);
    CHECK(run_shell(command) == 0);
    CHECK(is_picture("study.png"));
    /* the fit of L over the three finished runs: slope -0.025 per MPa */
    snprintf(command, sizeof command, "grep -q '^L,1.36667,-0.025,0.98684' %s/trends.csv", data);
    CHECK(run_shell(command) == 0);

    for (int k = 0; k < 3; k++) {
        snprintf(command, sizeof command, "/usr/bin/python3 scripts/%s %s/missing.h5 -o %s 2>/dev/null",
                 scripts[k], data, data);
        CHECK_MSG(run_shell(command) == 1, scripts[k]);
    }
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/study %s/missing.study 2>/dev/null", data);
    CHECK(run_shell(command) == 1);
    /* every shipped study file parses (the runs themselves need prep and run) */
    snprintf(command, sizeof command, "for f in studies/*.study; do /usr/bin/python3 scripts/study $f "
             "--dry-run -o %s/dry > /dev/null || exit 1; done", data);
    CHECK(run_shell(command) == 0);
    return test_summary();
}
