/* t05-driver-result: ppcz-post on a real ppcz-run result.  The demo scene
 * (decks/demo.ini) cut down to run in seconds: a 40 mm specimen, 4 mm mesh,
 * 4-8 mm gravel, 0.2 s of injection, the nodal element scheme (what is tested
 * here is the post-processing of a result, at a quarter of the default
 * scheme's cost).  ppcz-prep writes the deck, ppcz-run
 * solves it, and ppcz-post must give the nine JSON keys with finite values, a
 * fracture, the wellbore at the scene's (0, 0), a CSV row per frame, a
 * history.csv that agrees with /history and units in every CSV header
 * (check-tables.py); the picture scripts must draw it (plot-stress the S the
 * deck asks for); scripts/study must run a two-run study of it
 * (tests/post/smoke.study). */
#include "program_runs.h"
#include "test_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

/* Long on purpose: the checks in the order a reader meets the feature, each
 * a few lines; named apart they would say no more. */
int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0); /* keep our lines in order with the children's */
    char build[512], data[600], command[4096], out[8192], path[800];
    snprintf(build, sizeof build, "%s", argv[0]);
    char *tests = strstr(build, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t05-driver-result"); return 1; }
    *tests = '\0'; /* build/ or build/asan/ */
    snprintf(data, sizeof data, "%stests/post/t05-data", build);
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s", data, data);
    CHECK(run_shell(command) == 0);

    snprintf(command, sizeof command,
             "%sbin/ppcz-prep decks/demo.ini -o %s/demo.inp --quiet --set domain.width_m=0.04 "
             "--set domain.height_m=0.04 --set mesh.size_m=0.004 --set packing.classes_mm=4-8 "
             "--set packing.fraction=0.3 --set injection.duration_s=0.2 "
             "--set cohesive.integration=nodal --set cohesive.conductance=point", build, data);
    CHECK_MSG(run_shell(command) == 0, "ppcz-prep the cut-down demo");
    snprintf(command, sizeof command, "%sbin/ppcz-run %s/demo.inp -o %s/demo.h5 --quiet", build, data, data);
    int solved = run_shell(command);
    printf("ppcz-run exit %d\n", solved);
    CHECK_MSG(solved == 0 || solved == 2, "ppcz-run leaves a result (done or not converged)");

    snprintf(command, sizeof command, "%sbin/ppcz-post %s/demo.h5 --json -o %s", build, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("ppcz-post --json: %s", out);
    const char *keys[9] = {"L1", "L2", "H1", "H2", "L", "SRS", "D", "D_R2", "n_fractured"};
    double value[9];
    for (int k = 0; k < 9; k++) {
        int found;
        value[k] = json_number(out, keys[k], &found);
        CHECK_MSG(found && isfinite(value[k]), keys[k]);
    }
    CHECK(value[8] > 0);                             /* something fractured */
    CHECK(value[4] > 0 && value[4] <= 2 * 0.04 * sqrt(2)); /* L within the specimen's reach */
    CHECK(fabs(value[4] - value[0] - value[1]) < 1e-9 * value[4]);
    CHECK(fabs(value[5] - value[0] * value[2] - value[1] * value[3]) < 1e-9 * value[5] + 1e-15);
    CHECK(value[6] >= 0.5 && value[6] <= 2.0 && value[7] > 0 && value[7] <= 1);

    /* the wellbore at the scene's (0, 0): from the results file when the deck
     * carries the *PARAMETER block, else from the joined wall */
    snprintf(path, sizeof path, "%s/summary.txt", data);
    FILE *summary = fopen(path, "r");
    char text[2048] = "";
    if (summary) { text[fread(text, 1, sizeof text - 1, summary)] = '\0'; fclose(summary); }
    printf("%s", text);
    CHECK(strstr(text, "m, from the wall joined to the injection node") != NULL ||
          strstr(text, " m, from the results file") != NULL);
    const char *at = strstr(text, "wellbore (");
    double x = NAN, y = NAN;
    CHECK(at && sscanf(at, "wellbore (%lf, %lf)", &x, &y) == 2 && hypot(x, y) < 1e-9);

    /* one CSV row per frame of the result */
    snprintf(command, sizeof command, "%sbin/ppcz-post %s/demo.h5 --frame 0 --json > /dev/null", build, data);
    CHECK(run_shell(command) == 0);
    snprintf(path, sizeof path, "%s/metrics.csv", data);
    long rows = count_lines(path) - 1;
    snprintf(command, sizeof command, "HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 -c \"import h5py; "
             "print(len(h5py.File('%s/demo.h5', 'r')['frames']))\"", data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("metrics.csv: %ld rows, the result: %s", rows, out);
    CHECK(rows > 1 && rows == atol(out));

    /* history.csv beside the tables and from --history-csv alike; every CSV
     * header with its unit, the history against /history (check-tables.py) */
    snprintf(command, sizeof command, "%sbin/ppcz-post %s/demo.h5 --history-csv %s/alone.csv > /dev/null && "
             "cmp %s/alone.csv %s/history.csv", build, data, data, data, data);
    CHECK_MSG(run_shell(command) == 0, "--history-csv writes what -o DIR writes as history.csv");
    snprintf(command, sizeof command, "rm -f %s/alone.csv && HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 "
             "tests/post/check-tables.py %s/demo.h5 %s", data, data, data);
    CHECK_MSG(run_shell(command) == 0, "tests/post/check-tables.py: the CSV tables against the result");

    /* the pictures of a real result */
    const char *scripts[4] = {"plot-morphology", "plot-boxcount", "plot-history", "plot-stress"};
    for (int k = 0; k < 4; k++) {
        snprintf(command, sizeof command, "PPCZ_POST=%sbin/ppcz-post /usr/bin/python3 scripts/%s %s/demo.h5 -o %s",
                 build, scripts[k], data, data);
        CHECK_MSG(run_shell(command) == 0, scripts[k]);
    }
    const char *pictures[5] = {"morphology.png", "morphology-deformed.png", "boxcount.png",
                               "history.png", "stress-max-principal.png"};
    for (int k = 0; k < 5; k++) {
        snprintf(path, sizeof path, "%s/%s", data, pictures[k]);
        FILE *f = fopen(path, "rb");
        CHECK_MSG(f != NULL, pictures[k]);
        if (f) fclose(f);
    }
    /* scripts/study end to end: two runs side by side, their CSV and trends */
    snprintf(command, sizeof command,
             "rm -rf %s/study; PPCZ_BIN=%sbin PPCZ_POST=%sbin/ppcz-post /usr/bin/python3 "
             "scripts/study tests/post/smoke.study -o %s/study", data, build, build, data);
    CHECK(run_shell(command) == 0);
    snprintf(path, sizeof path, "%s/study/study.csv", data);
    CHECK(count_lines(path) == 3 + 1 + 2); /* name, parameter, paper; header; two runs */
    snprintf(command, sizeof command, "grep -c ',done,' %s/study/study.csv", data);
    CHECK(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2);
    /* the fractured elements by class add up to n_fractured in every row */
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import csv, sys; rows = [{k.split(' [')[0]: v for k, v in r.items()} "
             "for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]; "
             "print(sum(int(float(r['n_fractured'])) == sum(int(float(r['fractured_' + c])) for c in "
             "('matrix', 'gravel', 'interface')) > 0 for r in rows))\" %s/study/study.csv", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2,
              "fractured_matrix + fractured_gravel + fractured_interface = n_fractured > 0");
    snprintf(command, sizeof command,
             "grep -c ',breakdown_MPa \\[MPa\\],peak_pressure_MPa \\[MPa\\],' %s/study/study.csv", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 1,
              "the study table has the breakdown and peak pressure columns");
    /* each run injected, so its peak pressure is a positive number */
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import csv,sys; r=list(csv.DictReader(l for l in open(sys.argv[1]) "
             "if l[0] != '#')); print(sum(float(x['peak_pressure_MPa [MPa]']) > 0 for x in r))\" "
             "%s/study/study.csv", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2,
              "both runs' peak injection pressures are positive");
    /* each row's wall time is ppcz-run's own, over all pieces: the history's last */
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import csv, sys, h5py; r = list(csv.DictReader(l for l in "
             "open(sys.argv[1] + '/study.csv') if l[0] != '#')); print(sum(abs(float(x['wall_seconds "
             "[s]']) - round(float(h5py.File(sys.argv[1] + '/run-%%02d/run.h5' %% int(x['run [-]']), "
             "'r')['history/wall_seconds'][-1]), 1)) < 1e-9 and float(x['wall_seconds [s]']) > 0 "
             "for x in r))\" %s/study", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2,
              "each run's wall_seconds is the last of its /history/wall_seconds");
    snprintf(path, sizeof path, "%s/study/study.png", data);
    FILE *png = fopen(path, "rb");
    CHECK(png != NULL);
    if (png) fclose(png);
    /* again into the same folder: both finished runs are kept, the table is the same */
    snprintf(command, sizeof command, "cp %s/study/study.csv %s/study-first.csv", data, data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command,
             "PPCZ_BIN=%sbin /usr/bin/python3 scripts/study tests/post/smoke.study -o %s/study "
             "| grep -c 'kept from before'", build, data);
    CHECK(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2);
    snprintf(command, sizeof command, "cmp -s %s/study/study.csv %s/study-first.csv", data, data);
    CHECK_MSG(run_shell(command) == 0, "the resumed study's table is the first one");
    /* the folder as another checkout left it (its scene's path under another root):
     * still kept; a scene of another name is not the same scene */
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import json, sys; p = sys.argv[1]; r = json.load(open(p)); "
             "r['scene'] = sys.argv[2]; json.dump(r, open(p, 'w'))\" %s/study/run-00/row.json "
             "/another/checkout/decks/demo.ini", data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command,
             "PPCZ_BIN=%sbin /usr/bin/python3 scripts/study tests/post/smoke.study -o %s/study "
             "| grep -c 'kept from before'", build, data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2,
              "a run finished under another checkout's path of the same scene is kept");
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import json, sys; r = json.load(open(sys.argv[1])); "
             "print(r['scene'])\" %s/study/run-00/row.json", data);
    CHECK(run_capture(command, out, sizeof out) == 0 && strstr(out, "/another/checkout/") != NULL);
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import json, sys; p = sys.argv[1]; r = json.load(open(p)); "
             "r['scene'] = sys.argv[2]; json.dump(r, open(p, 'w'))\" %s/study/run-00/row.json "
             "/another/checkout/decks/other.ini; PPCZ_BIN=%sbin /usr/bin/python3 scripts/study "
             "tests/post/smoke.study -o %s/study | grep -c 'kept from before'", data, build, data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 1,
              "a run finished with a scene of another name is run again");
    /* a failed run (prep refuses nan) stops a one-job study; --keep-going runs the rest */
    snprintf(command, sizeof command,
             "rm -rf %s/failing; PPCZ_BIN=%sbin /usr/bin/python3 scripts/study "
             "tests/post/smoke-failing.study -j 1 -o %s/failing > %s/failing.log 2>&1",
             data, build, data, data);
    CHECK(run_shell(command) == 1);
    snprintf(command, sizeof command, "grep -q '1 runs not started' %s/failing.log", data);
    CHECK_MSG(run_shell(command) == 0, "the run after the failed one is not started");
    snprintf(command, sizeof command,
             "PPCZ_BIN=%sbin /usr/bin/python3 scripts/study tests/post/smoke-failing.study -j 1 "
             "--keep-going -o %s/failing > %s/failing.log 2>&1", build, data, data);
    CHECK(run_shell(command) == 1);
    snprintf(command, sizeof command,
             "grep -c 'kept from before' %s/failing.log; grep -q 'run 2 .*: done' %s/failing.log",
             data, data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 1,
              "--keep-going: the first run kept, the third one run");
    return test_summary();
}
