/* t10-bench-record: the frontier's inputs and its table.  A real run of the
 * cut-down demo (as t05, the nodal scheme) in the layout scripts/bench-field leaves (run.log
 * with ppcz-run's summary and /usr/bin/time -v, the result, ppcz-post's
 * tables); scripts/bench-record must make its record: the history's increment
 * count, ppcz-post's metrics, a positive dof count, wall time and peak memory,
 * and refuse a run that did not finish.  scripts/frontier must give the
 * deviations from a reference it is handed (known by construction: a spread
 * at 1.5 times the record with a standard deviation of 0.1 times it), the
 * KGD errors of a table, and fail naming the file on bad input. */
#include "program_runs.h"
#include "test_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char build[512], data[600];

/* One value of a record or CSV row, read by Python (the record is JSON). */
static double py_value(const char *expression)
{
    char command[8192], out[256];
    snprintf(command, sizeof command, "/usr/bin/python3 -c \"import json, csv, sys; %s\"", expression);
    if (run_capture(command, out, sizeof out) != 0)
        return NAN;
    return strtod(out, NULL);
}

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0);
    snprintf(build, sizeof build, "%s", argv[0]);
    char *tests = strstr(build, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t10-bench-record"); return 1; }
    *tests = '\0';
    snprintf(data, sizeof data, "%stests/post/t10-data", build);
    char command[8192], out[8192], expr[4096];
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s/run %s/unfinished", data, data, data);
    CHECK(run_shell(command) == 0);

    snprintf(command, sizeof command,
             "%sbin/ppcz-prep decks/demo.ini -o %s/run/demo.inp --quiet --set domain.width_m=0.04 "
             "--set domain.height_m=0.04 --set mesh.size_m=0.004 --set packing.classes_mm=4-8 "
             "--set packing.fraction=0.3 --set injection.duration_s=0.2 "
             "--set cohesive.integration=nodal --set cohesive.conductance=point", build, data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "/usr/bin/time -v %sbin/ppcz-run %s/run/demo.inp -o %s/run/demo.h5 "
             "> %s/run/run.log 2>&1; %sbin/ppcz-post %s/run/demo.h5 --last --json -o %s/run > %s/post.json",
             build, data, data, data, build, data, data, data);
    CHECK_MSG(run_shell(command) == 0, "the cut-down demo runs and ppcz-post measures it");
    /* bench-field's header names this machine's folder; the record must not */
    snprintf(command, sizeof command, "printf 'field specimen: mesh 0.004 m, shortcuts none, scheme default, "
             "reuse off, threads default, into %s/run\ndeck: %s/run/demo.inp, 0.1 s in all\n' > %s/run/header.txt",
             data, data, data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "scripts/bench-record %s/run --command 'the demo'", data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("bench-record:\n%s", out);
    CHECK_MSG(strstr(out, "increments ") != NULL, "the increments line bench-field shows");

    const char *rec = "r = json.load(open(sys.argv[1]))";
    snprintf(expr, sizeof expr, "%s; print(r['increments'])\" %s/run/record.json \"", rec, data);
    double increments = py_value(expr);
    snprintf(expr, sizeof expr, "import h5py; print(len(h5py.File(sys.argv[1], 'r')['history/time']))\" "
             "%s/run/demo.h5 \"", data);
    double history = py_value(expr);
    printf("increments: record %g, the result's history %g\n", increments, history);
    CHECK(increments > 0 && increments == history);
    snprintf(expr, sizeof expr, "%s; print(int(r['dofs'] > 0 and r['wall_s'] > 0 and r['peak_MB'] > 1 and "
             "r['newton'] >= r['increments'] and abs(r['mass_balance']) < 1e-6 and "
             "r['command'] == 'the demo' and len(r['commit']) >= 7))\" %s/run/record.json \"", rec, data);
    CHECK_MSG(py_value(expr) == 1.0, "dofs, wall, memory, Newton, mass balance, command and commit");
    snprintf(command, sizeof command, "grep -c 't10-data' %s/run/record.json", data);
    CHECK(run_capture(command, out, sizeof out) == 1 && atoi(out) == 0);
    snprintf(command, sizeof command, "grep -c '\"deck: DIR/demo.inp, 0.1 s in all\"\\|, into DIR\"' "
             "%s/run/record.json", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2, "the folder written DIR");
    snprintf(command, sizeof command, "/usr/bin/python3 -c \"import json, sys; r = json.load(open(sys.argv[1])); "
             "print(r['dofs'], r['wall_s'], r['peak_MB'], r['newton'], r['mass_balance'])\" %s/run/record.json",
             data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("record: dofs, wall s, peak MB, newton, mass balance: %s", out);
    snprintf(expr, sizeof expr, "r = json.load(open(sys.argv[1]))['metrics']; m = json.load(open(sys.argv[2])); "
             "print(max(abs(r[k] - m[k]) for k in m))\" %s/run/record.json %s/post.json \"", data, data);
    double metrics = py_value(expr);
    printf("record metrics against ppcz-post --json: %g\n", metrics);
    CHECK(metrics == 0);

    /* --commit: a run another checkout made keeps that checkout's commit */
    snprintf(command, sizeof command, "scripts/bench-record %s/run --commit deadbee -o %s/other.json > /dev/null",
             data, data);
    CHECK(run_shell(command) == 0);
    snprintf(expr, sizeof expr, "print(int(json.load(open(sys.argv[1]))['commit'] == 'deadbee'))\" "
             "%s/other.json \"", data);
    CHECK_MSG(py_value(expr) == 1.0, "--commit REV is the record's commit");

    /* a run in two pieces: the first piece's summary, then the run that went on
     * from its checkpoint; the record is the last piece's, its wall time the sum */
    snprintf(command, sizeof command,
             "rm -rf %s/pieces && cp -r %s/run %s/pieces && cd %s/pieces && "
             "{ printf 'newton iterations 1 (1 with the attempts cut back or repeated for UTOL), "
             "cutbacks 0\nwall time: 111.00 s = assembly 1.00 s (1 %%%%)\n"
             "ppcz-run: going on from demo.restart.h5: step 3, time 2, increment 5\n'; "
             "sed 's/^\\(wall time: .*\\)$/\\1; this run only, 100.00 s before the restart/' run.log; } "
             "> both.log && mv both.log run.log && cd - > /dev/null && "
             "scripts/bench-record %s/pieces > /dev/null", data, data, data, data, data);
    CHECK(run_shell(command) == 0);
    snprintf(expr, sizeof expr, "p = json.load(open(sys.argv[1])); r = json.load(open(sys.argv[2])); "
             "print(int(abs(p['wall_s'] - r['wall_s'] - 100) < 0.011 and p['wall_before_restart_s'] == 100 "
             "and p['newton'] == r['newton']))\" %s/pieces/record.json %s/run/record.json \"", data, data);
    CHECK_MSG(py_value(expr) == 1.0, "two pieces: the last one's summary, the wall time of both");

    /* an unfinished run: a log without the summary and no result */
    snprintf(command, sizeof command, "echo 'step 3/3 INJECTION' > %s/unfinished/run.log; "
             "scripts/bench-record %s/unfinished 2>&1", data, data);
    CHECK(run_capture(command, out, sizeof out) == 1);
    printf("unfinished: %s", out);
    CHECK(strstr(out, "unfinished/run.log: the run did not finish") != NULL);
    snprintf(command, sizeof command, "scripts/bench-record %s/none 2>&1", data);
    CHECK(run_capture(command, out, sizeof out) == 1 && strstr(out, "no run.log") != NULL);

    /* a spread at 1.5 times the record, std 0.1 times it: deviation -1/3, z = 5 */
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import json, sys; r = json.load(open(sys.argv[1])); m = r['metrics']; "
             "v = dict(L=m['L'], SRS=m['SRS'], D_paper_grid=m['D_paper_grid'], breakdown_MPa=r['breakdown_MPa'] "
             "or 10.0); k = list(v); print(','.join(k)); "
             "[print(','.join(repr(v[c] * f) for c in k)) for f in (1.5, 1.6, 1.4)]\" %s/run/record.json "
             "> %s/spread.csv", data, data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "scripts/frontier --case demo %s/spread.csv %s/run/record.json "
             "--csv %s/frontier.csv -o %s/frontier.png", data, data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("%s", out);
    snprintf(expr, sizeof expr, "r = list(csv.DictReader(open(sys.argv[1])))[0]; "
             "print(max(abs(float(r['dev_L_pct']) + 100 / 3), abs(float(r['dev_SRS_pct']) + 100 / 3), "
             "abs(float(r['z_max']) - 5)))\" %s/frontier.csv \"", data);
    double dev = py_value(expr);
    printf("deviation error (L, SRS -33.3 %%, z 5): %.3g\n", dev);
    CHECK(dev < 1e-4);
    snprintf(command, sizeof command, "grep -c ',no,' %s/frontier.csv", data);
    CHECK_MSG(run_capture(command, out, sizeof out) == 0 && atoi(out) == 1, "outside the spread");
    snprintf(command, sizeof command, "head -c 8 %s/frontier.png | od -c | grep -q 'P   N   G'", data);
    CHECK_MSG(run_shell(command) == 0, "the picture is a PNG");

    /* against one run, itself: no deviation, no spread */
    snprintf(command, sizeof command, "scripts/frontier --case self %s/run/record.json %s/run/record.json "
             "--csv %s/self.csv > /dev/null", data, data, data);
    CHECK(run_shell(command) == 0);
    snprintf(expr, sizeof expr, "r = list(csv.DictReader(open(sys.argv[1])))[0]; print(abs(float(r['dev_L_pct'])) "
             "+ abs(float(r['dev_SRS_pct'])) + abs(float(r['dev_D_paper_grid'])) + (r['z_max'] != ''))\" "
             "%s/self.csv \"", data);
    CHECK(py_value(expr) == 0);

    /* KGD: the largest error of a done row; a failed row left out */
    snprintf(command, sizeof command,
             "printf 'vertex,cell_m,cells_per_l,seconds,dofs,peak_MB,newton,cutbacks,err_l_pct,err_w0_pct,"
             "err_p0_pct,mass_balance,status\\nM,1,15.6,41.3,900,20.5,682,3,-3.99,+4.28,+7.72,3.47e-16,done\\n"
             "M,2,7.8,9.0,400,10.0,10,8,+0.00,+0.00,+0.00,0,failed\\n' > %s/kgd.csv && "
             "scripts/frontier --kgd %s/kgd.csv --csv %s/kgd-frontier.csv > /dev/null", data, data, data);
    CHECK(run_shell(command) == 0);
    snprintf(command, sizeof command, "wc -l < %s/kgd-frontier.csv", data);
    CHECK(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2);
    snprintf(expr, sizeof expr, "r = list(csv.DictReader(open(sys.argv[1])))[0]; print(float(r['err_max_pct']))\" "
             "%s/kgd-frontier.csv \"", data);
    CHECK(fabs(py_value(expr) - 7.72) < 1e-9);

    /* bad input names the file */
    snprintf(command, sizeof command, "printf 'L,SRS\\n1,2\\n3,4\\n' > %s/short.csv; scripts/frontier --case x "
             "%s/short.csv %s/run/record.json 2>&1", data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 1);
    printf("a reference without D_paper_grid: %s", out);
    CHECK(strstr(out, "short.csv: no numeric column D_paper_grid") != NULL);
    snprintf(command, sizeof command, "scripts/frontier --case x %s/missing.csv %s/run/record.json 2>&1", data, data);
    CHECK(run_capture(command, out, sizeof out) == 1 && strstr(out, "missing.csv: no such file") != NULL);
    snprintf(command, sizeof command, "echo '{' > %s/broken.json; scripts/frontier --case x %s/broken.json "
             "%s/broken.json 2>&1", data, data, data);
    CHECK(run_capture(command, out, sizeof out) == 1 && strstr(out, "broken.json: ") != NULL);
    return test_summary();
}
