/* t09-penalty: how far the cohesive penalty reaches into the answer once it
 * is stiff.  The cut-down demo of t05 run at 50 and 5000 E/h: peak injection
 * pressure within 2 % with either scheme (measured +0.24 % default, +0.7 %
 * nodal; the whole demo's moves 6.3 % under Gauss points from 50 to 10^4
 * E/h, 1.6 % under nodal ones: docs/reliability.md).  The count of
 * fractured elements (share of strength lost >= 0.99) is the same at both
 * with the nodal scheme; with the default Gauss scheme it is not (17 against
 * 13 here, 16-17 and 13 under time-step perturbations: docs/reliability.md),
 * so it is printed, not asserted, there.  The old fixed cap Dmax = 0.9999 at
 * 5000 E/h must miss both (measured +48 %, no element broken): a broken
 * element then kept (1 - Dmax) Kn of stiffness, which grows with the penalty. */
#include "program_runs.h"
#include "test_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct outcome {
    double peak;   /* largest injection pressure, Pa */
    double broken; /* n_fractured of ppcz-post */
};

static int solve(const char *build, const char *data, const char *name, const char *sets,
                 struct outcome *o)
{
    char command[4096], out[8192];
    snprintf(command, sizeof command,
             "%sbin/ppcz-prep decks/demo.ini -o %s/%s.inp --quiet --set domain.width_m=0.04 "
             "--set domain.height_m=0.04 --set packing.classes_mm=4-8 --set packing.fraction=0.3 "
             "--set injection.duration_s=0.2 %s 2> /dev/null",
             build, data, name, sets);
    if (run_shell(command) != 0)
        return -1;
    snprintf(command, sizeof command, "%sbin/ppcz-run %s/%s.inp -o %s/%s.h5 --quiet", build, data,
             name, data, name);
    if (run_shell(command) != 0)
        return -1;
    snprintf(command, sizeof command, "%sbin/ppcz-post %s/%s.h5 --json -o %s/%s", build, data, name,
             data, name);
    int found = 0;
    if (run_capture(command, out, sizeof out) != 0)
        return -1;
    o->broken = json_number(out, "n_fractured", &found);
    snprintf(command, sizeof command,
             "HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 -c \"import h5py; "
             "import numpy; print(numpy.nanmax(h5py.File('%s/%s.h5', "
             "'r')['history/injection_pressure'][...]))\"",
             data, name);
    if (!found || run_capture(command, out, sizeof out) != 0)
        return -1;
    o->peak = strtod(out, NULL);
    printf("  %-24s peak %.3f MPa, %g fractured\n", name, o->peak / 1e6, o->broken);
    return 0;
}

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0);
    char build[512], data[600], command[1400];
    snprintf(build, sizeof build, "%s", argv[0]);
    char *tests = strstr(build, "tests/post/");
    if (!tests) {
        puts("run me as BUILD/tests/post/t09-penalty");
        return 1;
    }
    *tests = '\0';
    snprintf(data, sizeof data, "%stests/post/t09-data", build);
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s", data, data);
    CHECK(run_shell(command) == 0);

    struct outcome base, stiff, capped, nodal_base, nodal_stiff;
    const char *nodal = "--set cohesive.integration=nodal --set cohesive.conductance=point";
    char sets[256];
    CHECK(solve(build, data, "penalty-50", "", &base) == 0);
    CHECK(solve(build, data, "penalty-5000", "--set cohesive.penalty_factor=5000", &stiff) == 0);
    CHECK(solve(build, data, "penalty-5000-dmax-0.9999",
                "--set cohesive.penalty_factor=5000 --set cohesive.max_damage=0.9999",
                &capped) == 0);
    CHECK(solve(build, data, "nodal-penalty-50", nodal, &nodal_base) == 0);
    snprintf(sets, sizeof sets, "%s --set cohesive.penalty_factor=5000", nodal);
    CHECK(solve(build, data, "nodal-penalty-5000", sets, &nodal_stiff) == 0);
    double change = stiff.peak / base.peak - 1, capped_change = capped.peak / base.peak - 1;
    double nodal_change = nodal_stiff.peak / nodal_base.peak - 1;
    printf("peak pressure 50 -> 5000 E/h: %+.2f %% (nodal %+.2f %%; bound 2 %%); with Dmax 0.9999: "
           "%+.1f %%\n", 100 * change, 100 * nodal_change, 100 * capped_change);
    printf("fractured 50 -> 5000 E/h: %g -> %g (nodal %g -> %g)\n", base.broken, stiff.broken,
           nodal_base.broken, nodal_stiff.broken);
    CHECK(base.broken > 0 && nodal_base.broken > 0);
    CHECK(fabs(change) < 0.02);
    CHECK(fabs(nodal_change) < 0.02);
    CHECK(nodal_stiff.broken == nodal_base.broken);
    CHECK(capped_change > 0.2 && capped.broken != base.broken);
    return test_summary();
}
