/* t04-fracture-flow: the fluid rows at fixed opening.  Tangential flux
 * against Poiseuille w^3/(12 mu) dp/ds and the power-law slot formula; leak-off
 * through both faces against ct, cb; storage of a closed element filling at a
 * given injection; and the volume balance of the element to round-off. */
#include <math.h>
#include <stdio.h>

#include "test_report.h"
#include "uel_harness.h"

static const double length = 0.02, thickness = 2.0;

static void setup(struct uel_host *h, int ndofel, int scheme, int procedure)
{
    host_init(h, ndofel);
    h->props[PPCZ_PROP_THICK] = thickness;
    h->props[PPCZ_PROP_CT] = h->props[PPCZ_PROP_CB] = 0.0;
    h->jprops[0] = scheme;
    h->lflags[0] = procedure;
    host_place(h, 1.0, 2.0, length, 0.4);
}

static void open_uniformly(const struct uel_host *h, double *u, double opening)
{
    const double normal[2] = {opening, opening}, shear[2] = {0, 0};
    host_set_separation(h, u, normal, shear);
}

/* Volume rate into node 6 and out of node 5 from a pressure drop pf5 > pf6. */
static double tangential_flux(struct uel_host *h, double opening, double *into_6, double *into_5)
{
    double u[14] = {0}, du[14] = {0}, rhs[14], amatrx[196];
    open_uniformly(h, u, opening);
    u[host_pf_dof(h, 0)] = 1.0e6;
    u[host_pf_dof(h, 1)] = 0.2e6;
    host_call(h, u, du, rhs, amatrx);
    *into_6 = rhs[host_pf_dof(h, 1)];
    *into_5 = rhs[host_pf_dof(h, 0)];
    return 0.8e6 / length; /* |dp/ds| */
}

/* Long on purpose: the checks in the order a reader meets the feature, each
 * a few lines; named apart they would say no more. */
int main(void)
{
    const int schemes[] = {PPCZ_INTEGRATION_NODAL, PPCZ_INTEGRATION_GAUSS};
    for (int si = 0; si < 2; si++) {
        const char *scheme = si ? "Gauss" : "nodal";
        char name[128];
        struct uel_host h;

        /* Newtonian Poiseuille flow */
        setup(&h, 14, schemes[si], PPCZ_PROC_STEADY_AUTO);
        const double opening = 2e-4, mu = h.props[PPCZ_PROP_MU];
        double into_6, into_5;
        double gradient = tangential_flux(&h, opening, &into_6, &into_5);
        double w = opening + h.props[PPCZ_PROP_GAP0];
        double expect = w * w * w / (12 * mu) * gradient * thickness;
        snprintf(name, sizeof name, "Poiseuille flux w^3/(12 mu) dp/ds, %s", scheme);
        test_error_bound(name, (into_6 - expect) / expect, 1e-12);
        test_error_bound("flux leaves node 5 as it enters node 6", (into_5 + into_6) / expect, 1e-12);

        /* power-law fluid, n' = 0.5, consistency K = 0.1 Pa s^n */
        setup(&h, 10, schemes[si], PPCZ_PROC_TRANSIENT_AUTO);
        const double n = 0.5, consistency = 0.1;
        h.props[PPCZ_PROP_N_POWER] = n;
        h.props[PPCZ_PROP_MU] = consistency;
        gradient = tangential_flux(&h, opening, &into_6, &into_5);
        w = opening + h.props[PPCZ_PROP_GAP0];
        expect = (2 * n / (2 * n + 1)) * pow(consistency, -1 / n) * pow(w / 2, (2 * n + 1) / n) *
                 pow(gradient, 1 / n) * thickness;
        snprintf(name, sizeof name, "power-law flux (n' = 0.5), %s", scheme);
        test_error_bound(name, (into_6 - expect) / expect, 1e-12);
        /* n' -> 1 must recover Poiseuille: the two branches agree */
        h.props[PPCZ_PROP_N_POWER] = 1.0 - 1e-9;
        h.props[PPCZ_PROP_MU] = mu;
        gradient = tangential_flux(&h, opening, &into_6, &into_5);
        expect = w * w * w / (12 * mu) * gradient * thickness;
        test_error_bound("power law at n' = 1 - 1e-9 equals Poiseuille", (into_6 - expect) / expect,
                         1e-6);

        /* leak-off through top and bottom faces, 14-dof form */
        setup(&h, 14, schemes[si], PPCZ_PROC_TRANSIENT_AUTO);
        const double ct = 1e-9, cb = 3e-9, pf = 5e6, p_top = 2e6, p_bottom = 1e6;
        h.props[PPCZ_PROP_CT] = ct;
        h.props[PPCZ_PROP_CB] = cb;
        double u[14] = {0}, du[14] = {0}, rhs[14], amatrx[196];
        open_uniformly(&h, u, opening);
        u[host_pf_dof(&h, 0)] = u[host_pf_dof(&h, 1)] = pf;
        u[host_p_dof(&h, 0)] = u[host_p_dof(&h, 1)] = p_bottom;
        u[host_p_dof(&h, 2)] = u[host_p_dof(&h, 3)] = p_top;
        host_call(&h, u, du, rhs, amatrx);
        double top = ct * (pf - p_top) * length * thickness;
        double bottom = cb * (pf - p_bottom) * length * thickness;
        double out = -(rhs[host_pf_dof(&h, 0)] + rhs[host_pf_dof(&h, 1)]);
        snprintf(name, sizeof name, "leak-off ct (pf - pt) + cb (pf - pb), %s", scheme);
        test_error_bound(name, (out - top - bottom) / (top + bottom), 1e-12);
        double into_top = rhs[host_p_dof(&h, 2)] + rhs[host_p_dof(&h, 3)];
        double into_bottom = rhs[host_p_dof(&h, 0)] + rhs[host_p_dof(&h, 1)];
        test_error_bound("leaked volume arrives at the top face's pore pressure", (into_top - top) / top,
                         1e-12);
        test_error_bound("leaked volume arrives at the bottom face's pore pressure",
                         (into_bottom - bottom) / bottom, 1e-12);

        /* leak-off to the fixed formation pressure, 10-dof form */
        setup(&h, 10, schemes[si], PPCZ_PROC_TRANSIENT_AUTO);
        h.props[PPCZ_PROP_CT] = ct;
        h.props[PPCZ_PROP_CB] = cb;
        h.props[PPCZ_PROP_P_FAR] = 1.5e6;
        double u10[14] = {0}, rhs10[14];
        open_uniformly(&h, u10, opening);
        u10[host_pf_dof(&h, 0)] = u10[host_pf_dof(&h, 1)] = pf;
        host_call(&h, u10, du, rhs10, amatrx);
        expect = (ct + cb) * (pf - 1.5e6) * length * thickness;
        out = -(rhs10[host_pf_dof(&h, 0)] + rhs10[host_pf_dof(&h, 1)]);
        test_error_bound("10-dof leak-off to p_far", (out - expect) / expect, 1e-12);

        /* a closed element filling at injection Q: storage = rate of opening */
        setup(&h, 14, schemes[si], PPCZ_PROC_TRANSIENT_FIXED);
        const double injection = 1e-6, dt = 0.01;
        h.dtime = dt;
        double u_new[14] = {0}, du_new[14];
        open_uniformly(&h, u_new, injection * dt / (length * thickness));
        u_new[host_pf_dof(&h, 0)] = u_new[host_pf_dof(&h, 1)] = 3e6;
        for (int i = 0; i < 14; i++)
            du_new[i] = u_new[i]; /* from a closed, unloaded start */
        du_new[host_pf_dof(&h, 0)] = du_new[host_pf_dof(&h, 1)] = 0;
        host_call(&h, u_new, du_new, rhs, amatrx);
        double stored = -(rhs[host_pf_dof(&h, 0)] + rhs[host_pf_dof(&h, 1)]);
        snprintf(name, sizeof name, "storage equals the injection filling a closed element, %s",
                 scheme);
        test_error_bound(name, (stored - injection) / injection, 1e-12);

        /* volume balance with everything active: all flow rows add to -storage */
        setup(&h, 14, schemes[si], PPCZ_PROC_TRANSIENT_AUTO);
        h.props[PPCZ_PROP_CT] = ct;
        h.props[PPCZ_PROP_CB] = cb;
        h.props[PPCZ_PROP_MU] = 1e-3;
        double ub[14] = {0}, dub[14] = {0};
        const double normal[2] = {1.3e-4, 0.6e-4}, shear[2] = {2e-5, -1e-5};
        host_set_separation(&h, ub, normal, shear);
        const double normal_old[2] = {0.4e-4, 0.2e-4};
        double uo[14] = {0};
        host_set_separation(&h, uo, normal_old, shear);
        for (int i = 0; i < 14; i++)
            dub[i] = ub[i] - uo[i];
        ub[host_pf_dof(&h, 0)] = 6e6;
        ub[host_pf_dof(&h, 1)] = 2e6;
        for (int c = 0; c < 4; c++)
            ub[host_p_dof(&h, c)] = 1e6 * (c + 1);
        host_call(&h, ub, dub, rhs, amatrx);
        double flow_sum = rhs[host_pf_dof(&h, 0)] + rhs[host_pf_dof(&h, 1)];
        for (int c = 0; c < 4; c++)
            flow_sum += rhs[host_p_dof(&h, c)];
        double storage = 0.5 * ((1.3e-4 - 0.4e-4) + (0.6e-4 - 0.2e-4)) * length * thickness / h.dtime;
        snprintf(name, sizeof name, "element volume balance: flow rows sum to -storage, %s", scheme);
        test_error_bound(name, (flow_sum + storage) / storage, 1e-12);
    }

    /* A deck that sets no JPROPS gets the scheme KGD verifies: the rows of a
     * tapered, pressurized element without JPROPS equal those of Gauss
     * points with the element-opening conductance, and differ from nodal
     * points with a width per point. */
    {
        const int asked[3][2] = {{PPCZ_INTEGRATION_GAUSS, PPCZ_CONDUCTANCE_ELEMENT},
                                 {PPCZ_INTEGRATION_NODAL, PPCZ_CONDUCTANCE_POINT},
                                 {0, 0}};
        double rows[4][14 + 196];
        for (int k = 0; k < 4; k++) {
            struct uel_host h;
            setup(&h, 14, 0, PPCZ_PROC_TRANSIENT_AUTO);
            if (k < 3) {
                h.jprops[0] = asked[k][0];
                h.jprops[1] = asked[k][1];
            } else {
                h.njprop = 0; /* no I PROPERTIES at all */
            }
            double u[14] = {0}, du[14] = {0};
            const double normal[2] = {1.5e-4, 0.2e-4}, shear[2] = {0, 0};
            host_set_separation(&h, u, normal, shear);
            for (int i = 0; i < 14; i++)
                du[i] = 0.5 * u[i];
            u[host_pf_dof(&h, 0)] = 5e6;
            u[host_pf_dof(&h, 1)] = 1e6;
            host_call(&h, u, du, rows[k], rows[k] + 14);
        }
        double to_verified[2] = {0, 0}, to_nodal = 0, scale = 0;
        for (int i = 0; i < 14 + 196; i++) {
            scale = fmax(scale, fabs(rows[0][i]));
            to_verified[0] = fmax(to_verified[0], fabs(rows[2][i] - rows[0][i]));
            to_verified[1] = fmax(to_verified[1], fabs(rows[3][i] - rows[0][i]));
            to_nodal = fmax(to_nodal, fabs(rows[2][i] - rows[1][i]));
        }
        test_error_bound("JPROPS 0, 0: the rows of Gauss + element opening", to_verified[0] / scale, 0);
        test_error_bound("no JPROPS: the rows of Gauss + element opening", to_verified[1] / scale, 0);
        printf("  JPROPS 0, 0 against nodal + per point: largest row difference %.3e of %.3e\n",
               to_nodal, scale);
        CHECK_MSG(to_nodal > 1e-6 * scale, "nodal + per point differs from the default");
    }
    return test_summary();
}
