/* t07-bad-input: what no cutback can mend (bad PROPS, NDOFEL, procedure,
 * request, geometry) comes back as PNEWDT = PPCZ_UEL_FATAL with a message
 * naming the element and the value; non-finite displacements ask for a
 * cutback (PNEWDT = 0.25).  Either way RHS and AMATRX come back zero and SVARS
 * untouched: never a crash, never half a result. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_report.h"
#include "uel_harness.h"

static int outputs_clean(const struct uel_host *h, const double *rhs, const double *amatrx,
                         const double *svars_before)
{
    int n = h->ndofel > 0 && h->ndofel <= 14 ? h->ndofel : 14;
    for (int i = 0; i < n; i++)
        if (rhs[i] != 0) return 0;
    for (int i = 0; i < n * n; i++)
        if (amatrx[i] != 0) return 0;
    return memcmp(h->svars, svars_before, sizeof h->svars) == 0;
}

/* Call with a mode-I softening state; expect a fatal error mentioning `needle`. */
static void expect_fatal(struct uel_host *h, const char *what, const char *needle)
{
    double u[14] = {0}, du[14] = {0}, rhs[14], amatrx[196];
    memset(rhs, 0x7f, sizeof rhs);       /* garbage the element must clear */
    memset(amatrx, 0x7f, sizeof amatrx);
    const double length = hypot(h->coords[2] - h->coords[0], h->coords[3] - h->coords[1]);
    if ((h->ndofel == 14 || h->ndofel == 10) && length > 0 && isfinite(length)) {
        const double normal[2] = {3e-6, 3e-6}, shear[2] = {0, 0};
        host_set_separation(h, u, normal, shear);
    }
    double before[8];
    for (int i = 0; i < 8; i++)
        h->svars[i] = before[i] = 0.125 * i;
    ppcz_uel_clear_error();
    host_call(h, u, du, rhs, amatrx);
    const char *message = NULL;
    int status = ppcz_uel_last_error(&message);
    char name[160];
    snprintf(name, sizeof name, "%s: PNEWDT = %g, \"%s\"", what, h->pnewdt, message);
    CHECK_MSG(h->pnewdt == PPCZ_UEL_FATAL && status != 0 && strstr(message, needle) &&
              strstr(message, "element 42"), name);
    CHECK_MSG(outputs_clean(h, rhs, amatrx, before), "outputs zero, state untouched");
}

int main(void)
{
    struct uel_host h;
#define FRESH(n) (host_init(&h, (n)), h.jelem = 42)
    FRESH(14); h.props[PPCZ_PROP_GIC] = -40;      expect_fatal(&h, "negative GIc", "PROPS(5)");
    FRESH(14); h.props[PPCZ_PROP_TN0] = 0;        expect_fatal(&h, "zero tensile strength", "PROPS(3)");
    FRESH(14); h.props[PPCZ_PROP_TS0] = -1;       expect_fatal(&h, "negative shear strength", "PROPS(4)");
    FRESH(14); h.props[PPCZ_PROP_MU] = 0;         expect_fatal(&h, "zero viscosity", "PROPS(8)");
    FRESH(14); h.props[PPCZ_PROP_CT] = -1e-14;    expect_fatal(&h, "negative leak-off", "PROPS(10)");
    FRESH(14); h.props[PPCZ_PROP_KN] = NAN;       expect_fatal(&h, "NaN property", "PROPS(1)");
    FRESH(14); h.props[PPCZ_PROP_DMAX] = 1.5;     expect_fatal(&h, "Dmax above 1", "PROPS(16)");
    FRESH(14); h.props[PPCZ_PROP_KN] = 1e6;       expect_fatal(&h, "snap-back penalty", "snaps back");
    FRESH(14); h.nprops = 13;                     expect_fatal(&h, "13 properties", "NPROPS = 13");
    FRESH(14); h.nprops = 17;                     expect_fatal(&h, "17 properties", "NPROPS = 17");
    FRESH(14); h.jprops[0] = 7;                   expect_fatal(&h, "bad integration scheme", "JPROPS(1)");
    FRESH(14); h.jprops[1] = 3;                   expect_fatal(&h, "bad conductance rule", "JPROPS(2)");
    FRESH(12);                                    expect_fatal(&h, "NDOFEL 12", "NDOFEL = 12");
    FRESH(14); h.lflags[0] = 11;                  expect_fatal(&h, "dynamic procedure", "LFLAGS(1) = 11");
    FRESH(14); h.lflags[1] = 1;                   expect_fatal(&h, "NLGEOM", "NLGEOM");
    FRESH(14); h.lflags[2] = 3;                   expect_fatal(&h, "damping request", "LFLAGS(3) = 3");
    FRESH(14); h.dtime = -1;                      expect_fatal(&h, "negative DTIME", "DTIME");
    FRESH(14); host_place(&h, 0.5, 0.5, 0.0, 0);  expect_fatal(&h, "zero-length element", "degenerate");
    FRESH(10);
    h.coords[2 * 2 + 1] = -0.01; h.coords[2 * 3 + 1] = -0.01; /* top face below bottom */
    expect_fatal(&h, "inverted element", "inverted");
    FRESH(14); h.coords[3] = INFINITY;            expect_fatal(&h, "infinite coordinate", "coordinates");

    /* NaN displacement: a cutback, not an abort */
    FRESH(14);
    double u[14] = {0}, du[14] = {0}, rhs[14], amatrx[196], before[8];
    memcpy(before, h.svars, sizeof before);
    u[host_u_dof(&h, 2, 1)] = NAN;
    ppcz_uel_clear_error();
    host_call(&h, u, du, rhs, amatrx);
    CHECK_MSG(h.pnewdt == PPCZ_UEL_CUTBACK, "NaN displacement asks for a cutback (PNEWDT = 0.25)");
    CHECK_MSG(ppcz_uel_last_error(NULL) == 0, "NaN displacement is not a fatal error");
    CHECK_MSG(outputs_clean(&h, rhs, amatrx, before), "outputs zero, state untouched after NaN");

    /* a good call after all that works and reports no error */
    FRESH(14);
    ppcz_uel_clear_error();
    double good_u[14] = {0};
    host_call(&h, good_u, du, rhs, amatrx);
    CHECK_MSG(h.pnewdt == 1e36 && ppcz_uel_last_error(NULL) == 0, "a good call leaves PNEWDT alone");
    return test_summary();
}
