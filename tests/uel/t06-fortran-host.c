/* t06-fortran-host: a Fortran program that declares and calls UEL as Abaqus
 * does (fortran_host.f) gets the same RHS, AMATRX and SVARS as the same
 * mode-I history driven from C, to 1e-12.  This checks the Fortran ABI of
 * uel_: argument order, by-reference passing, column-major arrays, int sizes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_report.h"
#include "uel_harness.h"

#define INCREMENTS 30
#define VALUES (14 + 196 + 8)

int main(int argc, char **argv)
{
    (void)argc;
    char command[4096];
    const char *slash = strrchr(argv[0], '/');
    int dir_length = slash ? (int)(slash - argv[0]) : 1;
    snprintf(command, sizeof command, "%.*s/fortran-host", dir_length, slash ? argv[0] : ".");
    FILE *pipe = popen(command, "r");
    CHECK_MSG(pipe != NULL, "the Fortran host runs");
    if (!pipe)
        return test_summary();
    static double fortran[INCREMENTS][VALUES];
    int read = 0;
    for (int k = 0; k < INCREMENTS; k++)
        for (int i = 0; i < VALUES; i++)
            read += fscanf(pipe, "%lf", &fortran[k][i]) == 1;
    int status = pclose(pipe);
    CHECK_MSG(status == 0, "the Fortran host exits 0");
    CHECK_MSG(read == INCREMENTS * VALUES, "the Fortran host printed every value");

    struct uel_host h;
    host_init(&h, 14);
    const double props[16] = {1.0e13, 1.0e13, 8.1e6, 81.0e6, 40.0, 1800.0, 2.284, 0.12, 1.0,
                              1.0e-9, 2.0e-9, 1.0e-5, 0.0, 1.0, 0.0, 1.0};
    const double coords[12] = {0.1, 0.2, 0.11, 0.2, 0.11, 0.2, 0.1, 0.2, 0.1, 0.2, 0.11, 0.2};
    memcpy(h.props, props, sizeof props);
    memcpy(h.coords, coords, sizeof coords);
    h.lflags[0] = PPCZ_PROC_TRANSIENT_AUTO;
    h.dtime = 1.0e-3;
    h.jelem = 7;
    double u_old[14] = {0}, worst = 0.0, max_damage = 0.0;
    for (int k = 1; k <= INCREMENTS; k++) {
        double u[14] = {0}, du[14], rhs[14], amatrx[196];
        double opening = k * 1.0e-6;
        u[7] = u[10] = opening;
        u[2] = u[5] = u[8] = u[11] = 1.0e6;
        u[12] = 2.0e6 + k * 1.0e5;
        u[13] = 1.5e6 + k * 1.0e5;
        for (int i = 0; i < 14; i++)
            du[i] = u[i] - u_old[i];
        host_call(&h, u, du, rhs, amatrx);
        const double *f = fortran[k - 1];
        for (int i = 0; i < 14; i++)
            worst = fmax(worst, fabs(rhs[i] - f[i]) / fmax(fabs(rhs[i]), 1e-300));
        for (int i = 0; i < 196; i++)
            if (amatrx[i] != 0 || f[14 + i] != 0)
                worst = fmax(worst, fabs(amatrx[i] - f[14 + i]) / fabs(amatrx[i]));
        for (int i = 0; i < 8; i++)
            if (h.svars[i] != 0 || f[210 + i] != 0)
                worst = fmax(worst, fabs(h.svars[i] - f[210 + i]) / fabs(h.svars[i]));
        memcpy(u_old, u, sizeof u_old);
        max_damage = fmax(max_damage, h.svars[PPCZ_SVAR_DAMAGE]);
    }
    test_error_bound("Fortran-hosted UEL against the C call: RHS, AMATRX, SVARS", worst, 1e-12);
    CHECK_MSG(max_damage > 0.5, "the history reaches the softening branch");
    return test_summary();
}
