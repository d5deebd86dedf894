/* uel_bench: element evaluations per second of uel_ (residual + tangent),
 * intact and on the softening branch, both dof forms and both integration
 * schemes (each with the per-point conductance, so rows compare across
 * builds).  A benchmark: it prints figures and asserts nothing.  An optional
 * argument sets the calls per row (default 2,000,000; fewer under valgrind).  Each rate is given
 * per second of elapsed time and per second of this process's CPU time; on a shared machine the
 * second is the steadier one. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ppcz_uel.h"

static double seconds(clockid_t clock)
{
    struct timespec t;
    clock_gettime(clock, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct rates {
    double elapsed; /* evaluations per second of elapsed time */
    double cpu;     /* evaluations per second of process CPU time */
};

static struct rates evaluations_per_second(int ndofel, int scheme, double base_opening, int calls,
                                           double *checksum)
{
    double props[16] = {1e13, 1e13, 8.1e6, 81e6, 40, 1800, 2.284, 0.12, 1.0, 1e-14, 1e-14,
                        1e-6, 0.0, 1.0, 0.0, 1.0};
    double coords[12] = {0, 0, 0.01, 0, 0.01, 0, 0, 0, 0, 0, 0.01, 0};
    int nrhs = 1, nsvars = 8, nprops = 16, mcrd = 2, nnode = 6, jtype = 1, kstep = 1, kinc = 1;
    int jelem = 1, ndload = 0, npredf = 0, mdload = 1, jdltyp[1] = {0}, njprop = 2;
    int jprops[2] = {scheme, PPCZ_CONDUCTANCE_POINT}, lflags[5] = {PPCZ_PROC_TRANSIENT_AUTO, 0, 1, 0, 0};
    double v[14] = {0}, a[14] = {0}, time[2] = {0, 0}, params[3] = {0}, adlmag[1] = {0};
    double ddlmag[1] = {0}, predef[1] = {0}, period = 1, dtime = 1e-3;
    double rhs[14], amatrx[196], svars[8], energy[8], u[14] = {0}, du[14] = {0};
    const int top_y[2] = {ndofel == 14 ? 7 : 5, ndofel == 14 ? 10 : 7};
    const int fluid = ndofel == 14 ? 12 : 8;
    double start = seconds(CLOCK_MONOTONIC), cpu_start = seconds(CLOCK_PROCESS_CPUTIME_ID);
    for (int k = 0; k < calls; k++) {
        memset(svars, 0, sizeof svars);
        memset(energy, 0, sizeof energy);
        double opening = base_opening + 1e-12 * (k % 1000);
        u[top_y[0]] = u[top_y[1]] = opening;
        du[top_y[0]] = du[top_y[1]] = 0.1 * opening;
        u[fluid] = 5e6;
        u[fluid + 1] = 4e6;
        double pnewdt = 1e36;
        uel_(rhs, amatrx, svars, energy, &ndofel, &nrhs, &nsvars, props, &nprops, coords, &mcrd,
             &nnode, u, du, v, a, &jtype, time, &dtime, &kstep, &kinc, &jelem, params, &ndload,
             jdltyp, adlmag, predef, &npredf, lflags, &ndofel, ddlmag, &mdload, &pnewdt, jprops,
             &njprop, &period);
        *checksum += rhs[0] + svars[0];
    }
    double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_start;
    double elapsed = seconds(CLOCK_MONOTONIC) - start;
    return (struct rates){calls / elapsed, calls / cpu};
}

int main(int argc, char **argv)
{
    const int calls = argc > 1 ? atoi(argv[1]) : 2000000;
    if (calls <= 0) {
        fprintf(stderr, "uel-bench: the calls per row must be a positive integer\n");
        return 1;
    }
    double checksum = 0;
    printf("uel_ evaluations per second (residual + tangent, transient), %d calls a row:\n", calls);
    const int forms[] = {14, 10};
    /* Openings: intact (tn0/Kn = 8.1e-7 m) and on the softening branch. */
    const double openings[] = {2e-7, 2e-6};
    const char *state[] = {"intact", "softening"};
    for (int o = 0; o < 2; o++)
        for (int f = 0; f < 2; f++)
            for (int s = 1; s <= 2; s++) {
                struct rates r = evaluations_per_second(forms[f], s, openings[o], calls, &checksum);
                printf("  %-9s NDOFEL %2d, %-5s integration: %.3g /s elapsed, %.3g /s CPU\n",
                       state[o], forms[f], s == 1 ? "Gauss" : "nodal", r.elapsed, r.cpu);
            }
    printf("  (checksum %g)\n", checksum);
    return 0;
}
