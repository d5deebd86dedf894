/* t01-tangent: AMATRX against central finite differences of -RHS, for random
 * states in every regime of the cohesive law, with and without fluid flow,
 * both dof forms, both integration schemes and every supported procedure.
 *
 * U and DU are perturbed together (the host keeps U - DU, the start of the
 * increment, fixed), and SVARS always hold the same start state.  Error per
 * row: max_j |AMATRX_ij - FD_ij| s_j / max_j |AMATRX_ij| s_j, with column
 * scales s_j = delta_0 for displacements and tn0 for pressures.  The flow
 * properties of the "flow" cases are chosen so that storage, conductivity,
 * d(conductivity)/d(opening) and leak-off all weigh in the flow rows. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_report.h"
#include "uel_harness.h"

enum regime { INTACT, SOFTENING_I, SOFTENING_II, MIXED, FULLY_DAMAGED, UNLOADING,
              COMPRESSION, VISCOUS_MIXED, REGIME_COUNT };
static const char *regime_name[] = {"intact", "softening mode I", "softening mode II",
                                    "mixed mode", "fully damaged", "unloading (secant)",
                                    "compression", "viscous mixed"};
enum flow { NO_FLOW, NEWTONIAN, POWER_LAW, FLOW_COUNT };
static const char *flow_name[] = {"no flow", "newtonian", "power-law"};

static double uniform(double lo, double hi) { return lo + (hi - lo) * (rand() / (double)RAND_MAX); }

static void set_flow(struct uel_host *h, enum flow flow)
{
    if (flow == NO_FLOW) {
        h->props[PPCZ_PROP_CT] = h->props[PPCZ_PROP_CB] = 0.0;
        return;
    }
    h->props[PPCZ_PROP_MU] = flow == NEWTONIAN ? 1e-3 : 2e-2;
    h->props[PPCZ_PROP_N_POWER] = flow == NEWTONIAN ? 1.0 : 0.6;
    h->props[PPCZ_PROP_GAP0] = 1e-5;
    h->props[PPCZ_PROP_CT] = 1e-9;
    h->props[PPCZ_PROP_CB] = 2e-9;
    h->props[PPCZ_PROP_P_FAR] = 1e6;
    h->dtime = 1e-4;
}

/* A state of the given regime: separations at both ends, start damage. */
static void make_state(struct uel_host *h, enum regime regime, double normal[2], double shear[2])
{
    const double d0n = h->props[PPCZ_PROP_TN0] / h->props[PPCZ_PROP_KN];
    const double d0s = h->props[PPCZ_PROP_TS0] / h->props[PPCZ_PROP_KS];
    const double dfn = 2 * h->props[PPCZ_PROP_GIC] / h->props[PPCZ_PROP_TN0];
    const double dfs = 2 * h->props[PPCZ_PROP_GIIC] / h->props[PPCZ_PROP_TS0];
    double start_damage = 0.0;
    for (int e = 0; e < 2; e++) {
        switch (regime) {
        case INTACT:
            normal[e] = uniform(0.1, 0.6) * d0n;
            shear[e] = uniform(-0.4, 0.4) * d0s;
            break;
        case SOFTENING_I:
            normal[e] = uniform(1.5 * d0n, 0.7 * dfn);
            shear[e] = 0.0;
            break;
        case SOFTENING_II:
            normal[e] = -uniform(0.2, 0.5) * d0n;
            shear[e] = (e ? -1 : 1) * 0 + uniform(1.5 * d0s, 0.7 * dfs);
            break;
        case MIXED:
        case VISCOUS_MIXED:
            normal[e] = uniform(1.2, 2.0) * d0n;
            shear[e] = uniform(0.3, 0.8) * d0s;
            break;
        case FULLY_DAMAGED:
            normal[e] = uniform(1.5, 3.0) * dfn;
            shear[e] = uniform(-0.5, 0.5) * dfs;
            start_damage = 1.0;
            break;
        case UNLOADING:
            normal[e] = uniform(0.3, 0.9) * d0n;
            shear[e] = uniform(-0.3, 0.3) * d0s;
            start_damage = 0.6;
            break;
        case COMPRESSION:
            normal[e] = -uniform(1.0, 3.0) * d0n;
            shear[e] = uniform(-0.3, 0.3) * d0s;
            start_damage = 0.3;
            break;
        default:
            break;
        }
    }
    if (regime == VISCOUS_MIXED) {
        h->props[PPCZ_PROP_ZETA] = 1e-3;
        start_damage = 0.05; /* below the trial damage of this range */
    }
    for (int ip = 0; ip < 2; ip++) {
        h->svars[4 * ip + PPCZ_SVAR_DAMAGE] = start_damage;
        h->svars[4 * ip + PPCZ_SVAR_VISCOUS_DAMAGE] = 0.5 * start_damage;
        if (regime != VISCOUS_MIXED)
            h->svars[4 * ip + PPCZ_SVAR_VISCOUS_DAMAGE] = start_damage;
    }
}

/* Largest scaled row error of AMATRX against central differences. */
static double tangent_error(struct uel_host *h, const double *u, const double *du)
{
    const int n = h->ndofel;
    double rhs[14], amatrx[196], rp[14], rm[14], scratch[196];
    double up[14], dup[14], scale[14];
    host_call_pure(h, u, du, rhs, amatrx);
    const double d0 = h->props[PPCZ_PROP_TN0] / h->props[PPCZ_PROP_KN];
    for (int j = 0; j < n; j++)
        scale[j] = d0;
    for (int f = 0; f < 2; f++)
        scale[host_pf_dof(h, f)] = h->props[PPCZ_PROP_TN0];
    for (int c = 0; c < 4; c++)
        if (host_p_dof(h, c) >= 0)
            scale[host_p_dof(h, c)] = h->props[PPCZ_PROP_TN0];

    double fd[196];
    for (int j = 0; j < n; j++) {
        const double step = 1e-6 * scale[j];
        memcpy(up, u, sizeof(double) * n);
        memcpy(dup, du, sizeof(double) * n);
        up[j] += step; dup[j] += step;
        host_call_pure(h, up, dup, rp, scratch);
        up[j] -= 2 * step; dup[j] -= 2 * step;
        host_call_pure(h, up, dup, rm, scratch);
        for (int i = 0; i < n; i++)
            fd[i + j * n] = -(rp[i] - rm[i]) / (2 * step);
    }
    /* A flow row's natural size in a transient step is at least its storage
     * term, L/2 t s_u / DTIME: round-off in U - DU, amplified by 1/DTIME, is
     * measured against it even where conductivity and leak-off are zero. */
    const double *x = h->coords;
    const double length = hypot(x[2] - x[0], x[3] - x[1]);
    const int transient = h->lflags[0] == 64 || h->lflags[0] == 65;
    const double storage_scale =
        transient ? 0.5 * length * h->props[PPCZ_PROP_THICK] / h->dtime * d0 : 0.0;
    double worst = 0.0;
    for (int i = 0; i < n; i++) {
        double row_max = 0.0, row_err = 0.0;
        if (i == host_pf_dof(h, 0) || i == host_pf_dof(h, 1))
            row_max = storage_scale;
        for (int j = 0; j < n; j++) {
            row_max = fmax(row_max, fabs(amatrx[i + j * n]) * scale[j]);
            row_err = fmax(row_err, fabs(amatrx[i + j * n] - fd[i + j * n]) * scale[j]);
        }
        if (getenv("T01_DEBUG") && row_max > 0 && row_err / row_max > 1e-6)
            for (int j = 0; j < n; j++)
                printf("    row %d col %d: K %.6e FD %.6e\n", i, j, amatrx[i + j * n], fd[i + j * n]);
        if (row_max > 0)
            worst = fmax(worst, row_err / row_max);
        else if (row_err > 0)
            worst = INFINITY; /* a row the tangent misses entirely */
    }
    return worst;
}

/* The other requests must give the same pieces as LFLAGS(3) = 1. */
static int requests_agree(struct uel_host *h, const double *u, const double *du)
{
    const int n = h->ndofel, saved = h->lflags[2];
    double rhs1[14], k1[196], rhs[14], k[196];
    h->lflags[2] = PPCZ_REQUEST_RESIDUAL_AND_JACOBIAN;
    host_call_pure(h, u, du, rhs1, k1);
    int ok = 1;
    h->lflags[2] = PPCZ_REQUEST_JACOBIAN;
    host_call_pure(h, u, du, rhs, k);
    ok &= memcmp(k, k1, sizeof(double) * n * n) == 0;
    h->lflags[2] = PPCZ_REQUEST_RESIDUAL;
    host_call_pure(h, u, du, rhs, k);
    ok &= memcmp(rhs, rhs1, sizeof(double) * n) == 0;
    h->lflags[2] = PPCZ_REQUEST_MASS;
    host_call_pure(h, u, du, rhs, k);
    for (int i = 0; i < n * n; i++)
        ok &= k[i] == 0.0;
    h->lflags[2] = saved;
    return ok;
}

int main(void)
{
    srand(20261214);
    const int procedures[] = {1, 2, 61, 62, 63, 64, 65};
    const int forms[] = {14, 10};
    const int schemes[] = {PPCZ_INTEGRATION_GAUSS, PPCZ_INTEGRATION_NODAL};
    const int channels[] = {PPCZ_CONDUCTANCE_POINT, PPCZ_CONDUCTANCE_ELEMENT};
    double worst_regime[REGIME_COUNT] = {0};
    int requests_ok = 1, evaluations = 0;

    for (int fi = 0; fi < 2; fi++)
        for (int r = 0; r < REGIME_COUNT; r++)
            for (int fl = 0; fl < FLOW_COUNT; fl++)
                for (int pi = 0; pi < 7; pi++)
                    for (int si = 0; si < 2; si++)
                        for (int sample = 0; sample < 4; sample++) {
                            struct uel_host h;
                            host_init(&h, forms[fi]);
                            host_place(&h, uniform(-1, 1), uniform(-1, 1), uniform(0.005, 0.02),
                                       uniform(0, 6.283));
                            h.jprops[0] = schemes[si];
                            h.jprops[1] = channels[sample % 2];
                            h.lflags[0] = procedures[pi];
                            set_flow(&h, (enum flow)fl);
                            double normal[2], shear[2];
                            make_state(&h, (enum regime)r, normal, shear);

                            double u[14] = {0}, du[14] = {0};
                            for (int c = 0; c < 2; c++)
                                for (int d = 0; d < 2; d++)
                                    u[host_u_dof(&h, c, d)] = uniform(-1e-4, 1e-4);
                            host_set_separation(&h, u, normal, shear);
                            const double tn0 = h.props[PPCZ_PROP_TN0];
                            const double base = uniform(0.5, 1.5) * tn0;
                            for (int f = 0; f < 2; f++)
                                u[host_pf_dof(&h, f)] = fl == NO_FLOW ? base
                                                                      : base * uniform(0.3, 1.7);
                            for (int c = 0; c < 4; c++)
                                if (host_p_dof(&h, c) >= 0)
                                    u[host_p_dof(&h, c)] = uniform(0.1, 0.9) * tn0;
                            for (int i = 0; i < h.ndofel; i++)
                                du[i] = uniform(0.05, 0.5) * u[i];

                            double e = tangent_error(&h, u, du);
                            evaluations++;
                            if (e > worst_regime[r])
                                worst_regime[r] = e;
                            if (!(e <= 1e-6))
                                printf("  %s, %s, NDOFEL %d, LFLAGS(1) %d, %s, %s conductance: "
                                       "error %.2e\n", regime_name[r], flow_name[fl], forms[fi],
                                       procedures[pi], si ? "nodal" : "Gauss",
                                       sample % 2 ? "element" : "point", e);
                            requests_ok &= requests_agree(&h, u, du);
                        }
    printf("%d states checked\n", evaluations);
    for (int r = 0; r < REGIME_COUNT; r++) {
        char name[96];
        snprintf(name, sizeof name, "tangent, %s (worst over forms, flows, procedures)",
                 regime_name[r]);
        test_error_bound(name, worst_regime[r], 1e-6);
    }
    CHECK_MSG(requests_ok, "LFLAGS(3) = 2, 5, 4 agree with 1 (Jacobian, residual, zero mass)");
    return test_summary();
}
