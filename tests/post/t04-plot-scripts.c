/* t04-plot-scripts: the picture scripts end to end on a synthetic result in the
 * driver's layout (tests/post/make-synthetic-result.py): ppcz-post's tables,
 * then plot-morphology (both pictures), plot-boxcount, plot-history and
 * plot-study each write a PNG; each fails cleanly on a missing file;
 * plot-sensitivity's z against a spread (and its --name). */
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

    /* A seeded study: the sweep with seed 2023, seeds 1 and 2 at the end points.
     * End slopes per seed: L -0.020 -0.024 -0.016 (mean -0.02, standard error
     * 0.004 / sqrt 3), SRS +0.001 -0.001 0, D -0.005 -0.005 -0.006, D_paper_grid
     * -0.005 -0.006 -0.004; against the paper's L -, SRS -, D 0, D_paper_grid +. */
    snprintf(command, sizeof command, "%s/seeded/study.csv", data);
    snprintf(out, sizeof out, "mkdir -p %s/seeded", data);
    CHECK(run_shell(out) == 0);
    table = fopen(command, "w");
    CHECK(table != NULL);
    if (table) {
        fputs("# seeded: a made-up study with seeds\n# parameter: x (-)\n# paper: made up\n"
              "# paper trend: L -, SRS -, D 0, D_paper_grid +\n"
              "run,x,seed,L,SRS,D,D_paper_grid,status\n"
              "0,10,2023,1.0,0.10,1.10,0.90,done\n"
              "1,20,2023,0.9,0.20,1.05,0.85,done\n"
              "2,30,2023,0.6,0.12,1.00,0.80,done\n"
              "3,10,1,1.1,0.10,1.10,0.92,done\n"
              "4,30,1,0.62,0.08,1.00,0.80,done\n"
              "5,10,2,0.95,0.10,1.12,0.90,not converged\n"
              "6,30,2,0.63,0.10,1.00,0.82,done\n", table);
        fclose(table);
    }
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-study %s/seeded/study.csv", data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "cat %s/seeded/trends.csv", data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("%s", out);
    CHECK_MSG(strstr(out, "\nL,1.23333,-0.02,0.923077,3,3,-0.02,0.0023094,-,reproduced\n") != NULL,
              "L: the sweep's line, three seeds' end slope and its standard error, reproduced");
    CHECK_MSG(strstr(out, "\nSRS,0.12,0.001,") && strstr(out, ",0.00057735,-,not resolved (within 2 standard "
                                                   "errors of 0)\n"),
              "SRS: a mean slope inside two standard errors is not resolved");
    CHECK_MSG(strstr(out, ",0,not reproduced (a clear effect)\n") != NULL,
              "D: a clear slope against the paper's no effect");
    CHECK_MSG(strstr(out, ",+,opposite\n") != NULL, "D_paper_grid: a clear slope the other way");
    /* every run alike (the 2 m S_m/S_g study): a zero slope with a zero
     * standard error is the paper's no effect, not a clear one */
    snprintf(command, sizeof command, "mkdir -p %s/flat && printf '# flat\n# parameter: x (-)\n"
             "# paper trend: L 0\nrun,x,seed,L,SRS,D,D_paper_grid,status\n"
             "0,1,2023,2,0.1,1,0.9,done\n1,2,2023,2,0.1,1,0.9,done\n2,1,1,2,0.2,1,0.9,done\n"
             "3,2,1,2,0.2,1,0.9,done\n' > %s/flat/study.csv && /usr/bin/python3 scripts/plot-study "
             "%s/flat/study.csv && grep '^L,' %s/flat/trends.csv", data, data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("flat: %s", out);
    CHECK_MSG(strstr(out, ",0,reproduced (no clear effect)\n") != NULL,
              "L: every run alike is no effect");
    /* scripts/study expands the seeds after the sweep and passes the options on */
    snprintf(command, sizeof command, "%s/seeded.study", data);
    table = fopen(command, "w");
    CHECK(table != NULL);
    if (table) {
        fputs("name = seeded\nscene = decks/demo.ini\nkeys = stress.sigma_H_mpa\n"
              "options = --reuse-factorization on\nseeds = 2023, 1, 2\ntrend = L -, SRS 0\n"
              "run = 3: 8\nrun = 5: 10\nrun = 7: 12\n", table);
        fclose(table);
    }
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/study %s/seeded.study --dry-run -o %s/sd "
             "| grep ppcz-run | grep -c -- '--reuse-factorization on$'", data, data);
    CHECK(run_capture(command, out, sizeof out) == 0 && atoi(out) == 7);
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/study %s/seeded.study --dry-run -o %s/sd "
             "| grep ppcz-prep | grep -o 'packing.seed=[0-9]*' | tr '\\n' ' '", data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("seeds of the runs: %s\n", out);
    CHECK_MSG(strcmp(out, "packing.seed=2023 packing.seed=2023 packing.seed=2023 packing.seed=1 "
                          "packing.seed=1 packing.seed=2 packing.seed=2 ") == 0,
              "the sweep with the first seed, then each further seed at both ends");
    snprintf(command, sizeof command, "printf 'scene = decks/demo.ini\\nkeys = a.b\\ntrend = L up\\n"
             "run = 1: 2\\n' > %s/bad.study && /usr/bin/python3 scripts/study %s/bad.study --dry-run "
             "2>&1 >/dev/null", data, data);
    CHECK(run_capture(command, out, sizeof out) == 1 && strstr(out, "bad.study:3: trend") != NULL);
    printf("%s", out);

    /* plot-sensitivity: a spread of L 1, 2, 3 (mean 2, std 1) and peaks 9, 10, 11;
     * a sensitivity run at L 5 and peak 7 is z = +3 and -3 */
    snprintf(command, sizeof command,
             "cd %s && printf '# spread\\nrun,x,time.k [scene],L,SRS,D_paper_grid,peak_pressure_MPa,status\\n"
             "0,1,1,1,0.1,0.8,9,done\\n1,2,2,2,0.2,0.9,10,done\\n2,3,3,3,0.3,1.0,11,done\\n"
             "3,4,4,99,9,9,99,run failed (exit 1)\\n' > spread.csv && "
             "printf 'run,x,a.b [scene],L,SRS,D_paper_grid,peak_pressure_MPa,status\\n"
             "0,0,rollers,5,0.2,0.9,7,done\\n' > sens.csv && "
             "printf 'run,x,a.b [scene],c.d [scene],L,SRS,D_paper_grid,peak_pressure_MPa,status\\n' > two.csv",
             data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-sensitivity %s/spread.csv %s/sens.csv "
             "-o %s/sens > /dev/null && tail -n 1 %s/sens/sensitivity.csv", data, data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("plot-sensitivity: %s", out);
    CHECK_MSG(strcmp(out, "a.b,rollers,3,0,0,-3\n") == 0, "z of L, SRS, D and the peak against the spread");
    CHECK(is_picture("sens/sensitivity.png"));
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-sensitivity %s/spread.csv %s/sens.csv "
             "-o %s/sens --name named > /dev/null && tail -n 1 %s/sens/named.csv", data, data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    CHECK_MSG(strcmp(out, "a.b,rollers,3,0,0,-3\n") == 0, "--name: the same table under its name");
    CHECK(is_picture("sens/named.png"));
    /* a metric alike in every spread run has no spread, so no z: ten equal
     * values sum with round-off (0.4253673296 gave a std of 1.2e-16) */
    snprintf(command, sizeof command,
             "printf 'run,x,time.k [scene],L,SRS,D_paper_grid,peak_pressure_MPa,status\\n"
             "0,1,1,0.4253673296,0.1,0.8,9,done\\n1,2,2,0.4253673296,0.2,0.9,10,done\\n"
             "2,3,3,0.4253673296,0.3,1.0,11,done\\n3,4,4,0.4253673296,0.1,0.8,9,done\\n"
             "4,5,5,0.4253673296,0.2,0.9,10,done\\n5,6,6,0.4253673296,0.3,1.0,11,done\\n"
             "6,7,7,0.4253673296,0.1,0.8,9,done\\n7,8,8,0.4253673296,0.2,0.9,10,done\\n"
             "8,9,9,0.4253673296,0.3,1.0,11,done\\n9,10,10,0.4253673296,0.2,0.9,10,done\\n' > %s/alike.csv && "
             "/usr/bin/python3 scripts/plot-sensitivity %s/alike.csv %s/sens.csv -o %s/sens --name alike "
             "> /dev/null && tail -n 1 %s/sens/alike.csv", data, data, data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("alike spread: %s", out);
    CHECK_MSG(strncmp(out, "a.b,rollers,nan,", 16) == 0, "L alike in the spread: no z");
    snprintf(command, sizeof command, "/usr/bin/python3 scripts/plot-sensitivity %s/spread.csv %s/two.csv "
             "-o %s/sens 2>&1", data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 1 && strstr(out, "two.csv: 2 scene keys") != NULL);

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
