/* bench_kgd: the run-time-against-error table of the project: the KGD
 * viscosity-dominated case at several cell sizes, with cells per half-length,
 * wall seconds, Newton iterations and the errors of half-length, wellbore
 * opening, net pressure and mass balance.  `make bench`; not part of check.
 * Arguments: cell sizes in metres (default 2 1 0.5 0.25); "K" first for the
 * toughness-dominated case. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kgd_case.h"
#include "test_decks.h"

int main(int argc, char **argv)
{
    int first = 1, toughness = 0;
    if (argc > 1 && strcmp(argv[1], "K") == 0) {
        toughness = 1;
        first = 2;
    }
    double cells[16] = {2.0, 1.0, 0.5, 0.25};
    int count = 4;
    if (argc > first) {
        count = 0;
        for (int i = first; i < argc && count < 16; i++)
            cells[count++] = atof(argv[i]);
    }
    printf("KGD %s-dominated (docs/verification), OpenBLAS 1 thread, METIS + UMFPACK\n",
           toughness ? "toughness" : "viscosity");
    printf("%8s %10s %9s %8s %9s %8s %8s %8s %10s %9s\n", "cell_m", "cells/l", "seconds",
           "newton", "cutbacks", "err_l", "err_w0", "err_p0", "mass_bal", "status");
    for (int i = 0; i < count; i++) {
        kgd_case c = toughness ? kgd_toughness_case(cells[i]) : kgd_viscosity_case(cells[i]);
        kgd_result r;
        char name[64];
        snprintf(name, sizeof name, "bench-kgd-%g.inp", cells[i]);
        kgd_run(&c, test_path(name), &r);
        printf("%8.3g %10.1f %9.1f %8d %9d %+8.2f%% %+7.2f%% %+7.2f%% %10.2e %9s\n", cells[i],
               r.length_ref / cells[i], r.seconds, r.iterations, r.cutbacks,
               100 * (r.length / r.length_ref - 1), 100 * (r.opening / r.opening_ref - 1),
               100 * (r.pressure / r.pressure_ref - 1), r.balance_error,
               r.status == 0 ? "done" : "failed");
        fflush(stdout);
    }
    return 0;
}
