/* uel_harness.c: the test host for uel_. */
#include "uel_harness.h"

#include <math.h>
#include <string.h>

void host_init(struct uel_host *h, int ndofel)
{
    memset(h, 0, sizeof *h);
    h->ndofel = ndofel;
    h->nprops = 16;
    const double props[16] = {
        1e13, 1e13,    /* Kn, Ks (Pa/m) */
        8.1e6, 81e6,   /* tn0, ts0 (Pa): Table 1 matrix */
        40, 1800,      /* GIc, GIIc (J/m^2) */
        2.284,         /* BK eta */
        0.12, 1.0,     /* mu (Pa s), n' */
        1e-14, 1e-14,  /* ct, cb (m/(Pa s)) */
        1e-6,          /* g0 (m) */
        0.0,           /* zeta (s) */
        1.0,           /* thickness (m) */
        0.0,           /* p_far (Pa) */
        1.0            /* Dmax */
    };
    memcpy(h->props, props, sizeof props);
    h->njprop = 2;
    h->jprops[0] = PPCZ_INTEGRATION_DEFAULT;
    h->jprops[1] = PPCZ_CONDUCTANCE_DEFAULT;
    h->lflags[0] = PPCZ_PROC_TRANSIENT_AUTO;
    h->lflags[2] = PPCZ_REQUEST_RESIDUAL_AND_JACOBIAN;
    h->dtime = 1e-3;
    h->jelem = 1;
    host_place(h, 0.0, 0.0, 0.01, 0.0);
}

void host_place(struct uel_host *h, double x0, double y0, double length, double angle)
{
    const double ex = cos(angle) * length, ey = sin(angle) * length;
    const double x[6][2] = {{x0, y0}, {x0 + ex, y0 + ey}, {x0 + ex, y0 + ey},
                            {x0, y0}, {x0, y0}, {x0 + ex, y0 + ey}};
    for (int i = 0; i < 6; i++) {
        h->coords[2 * i] = x[i][0];
        h->coords[2 * i + 1] = x[i][1];
    }
}

static void call(const struct uel_host *h, double *svars, double *energy, double *pnewdt,
                 const double *u, const double *du, double *rhs, double *amatrx)
{
    const int nrhs = 1, nsvars = 8, mcrd = 2, nnode = 6, jtype = 1, kstep = 1, kinc = 1;
    const int ndload = 0, npredf = 0, mdload = 1, jdltyp[1] = {0};
    const double v[14] = {0}, a[14] = {0}, time[2] = {0, 0}, params[3] = {0};
    const double adlmag[1] = {0}, ddlmag[1] = {0}, predef[1] = {0}, period = 1.0;
    uel_(rhs, amatrx, svars, energy, &h->ndofel, &nrhs, &nsvars, h->props, &h->nprops,
         h->coords, &mcrd, &nnode, u, du, v, a, &jtype, time, &h->dtime, &kstep, &kinc,
         &h->jelem, params, &ndload, jdltyp, adlmag, predef, &npredf, h->lflags,
         &h->ndofel, ddlmag, &mdload, pnewdt, h->jprops, &h->njprop, &period);
}

void host_call(struct uel_host *h, const double *u, const double *du, double *rhs,
               double *amatrx)
{
    h->pnewdt = 1e36;
    call(h, h->svars, h->energy, &h->pnewdt, u, du, rhs, amatrx);
}

void host_call_pure(const struct uel_host *h, const double *u, const double *du,
                    double *rhs, double *amatrx)
{
    double svars[8], energy[8], pnewdt = 1e36;
    memcpy(svars, h->svars, sizeof svars);
    memcpy(energy, h->energy, sizeof energy);
    call(h, svars, energy, &pnewdt, u, du, rhs, amatrx);
}

int host_u_dof(const struct uel_host *h, int c, int d)
{
    return (h->ndofel == 14 ? 3 : 2) * c + d;
}

int host_pf_dof(const struct uel_host *h, int f)
{
    return (h->ndofel == 14 ? 12 : 8) + f;
}

int host_p_dof(const struct uel_host *h, int c)
{
    return h->ndofel == 14 ? 3 * c + 2 : -1;
}

void host_set_separation(const struct uel_host *h, double *u, const double normal[2],
                         const double shear[2])
{
    const double *x1 = h->coords, *x2 = h->coords + 2;
    double t[2] = {x2[0] - x1[0], x2[1] - x1[1]};
    double len = hypot(t[0], t[1]);
    t[0] /= len;
    t[1] /= len;
    const double n[2] = {-t[1], t[0]};
    /* top corner = bottom corner + jump; corner 3 (index 2) pairs with 2 (index 1),
     * corner 4 (index 3) with 1 (index 0) */
    const int bottom_of_top[4] = {-1, -1, 1, 0};
    for (int c = 2; c < 4; c++) {
        int b = bottom_of_top[c], end = c == 2 ? 1 : 0;
        for (int d = 0; d < 2; d++)
            u[host_u_dof(h, c, d)] = u[host_u_dof(h, b, d)] + normal[end] * n[d] +
                                     shear[end] * t[d];
    }
}
