/* cohesive_law.c: the traction-separation law at one integration point.
 *
 * With a = <delta_n> (Macaulay) and s = delta_s, two quadratic forms
 *     Q = (Kn a / tn0)^2 + (Ks s / ts0)^2      (initiation when Q = 1)
 *     P = Kn a^2 + Ks s^2                      (twice the elastic energy)
 * describe the state.  Along a proportional path, initiation sits at the
 * effective separation delta_0 = delta_m / sqrt(Q), the mode mixity is
 * B = Gs / (Gn + Gs) = Ks s^2 / P, and Benzeggagh-Kenane gives
 *     Gc = GIc + (GIIc - GIc) B^eta.
 * Linear softening to delta_f = 2 Gc / (effective traction at initiation)
 * turns the paper's equation 8 into the closed form
 *     D = 2 Gc Q / (2 Gc Q - P) * (1 - Q^(-1/2)),
 * which is differentiated exactly below, so the tangent is consistent.
 * In pure mode I it reduces to D = delta_f (delta - delta_0) / (delta (delta_f - delta_0)). */
#include <math.h>

#include "uel_private.h"

struct damage_trial {
    double damage;   /* from the current separation alone, in [0, 1] */
    double d_normal; /* d damage / d delta_n */
    double d_shear;  /* d damage / d delta_s */
};

static int damage_from_separation(const struct uel_material *m, const double separation[2],
                                  struct damage_trial *trial)
{
    const double kn = m->normal_stiffness, ks = m->shear_stiffness;
    const double a = separation[0] > 0 ? separation[0] : 0.0;
    const double s = separation[1];
    const double rn = kn / m->normal_strength, rs = ks / m->shear_strength;
    const double q = rn * rn * a * a + rs * rs * s * s;

    trial->damage = trial->d_normal = trial->d_shear = 0.0;
    if (q <= 1.0)
        return UEL_OK; /* below initiation (includes pure compression) */

    const double p = kn * a * a + ks * s * s;
    const double mixity = ks * s * s / p;
    const double g_delta = m->mode2_energy - m->mode1_energy;
    const double mixity_pow = pow(mixity, m->bk_exponent);
    const double gc = m->mode1_energy + g_delta * mixity_pow;
    const double h = 2 * gc * q - p;
    if (!(h > 0))
        return UEL_FATAL; /* snap-back at this mixity */

    const double f = 2 * gc * q / h;
    const double inv_sqrt_q = 1.0 / sqrt(q);
    const double g = 1.0 - inv_sqrt_q;
    double damage = f * g;
    if (damage >= 1.0) {
        trial->damage = 1.0; /* past delta_f: fully failed, no further change */
        return UEL_OK;
    }

    /* Partial derivatives with respect to (a, s). */
    const double dq[2] = {2 * rn * rn * a, 2 * rs * rs * s};
    const double dp[2] = {2 * kn * a, 2 * ks * s};
    const double dmix[2] = {-ks * s * s * dp[0] / (p * p),
                            (2 * ks * s * p - ks * s * s * dp[1]) / (p * p)};
    const double dgc_dmix = mixity > 0 ? g_delta * m->bk_exponent * mixity_pow / mixity : 0.0;
    double dd[2];
    for (int i = 0; i < 2; i++) {
        double dgc = dgc_dmix * dmix[i];
        double df = (-2 * p * (dgc * q + gc * dq[i]) + 2 * gc * q * dp[i]) / (h * h);
        double dg = 0.5 * inv_sqrt_q * inv_sqrt_q * inv_sqrt_q * dq[i];
        dd[i] = df * g + f * dg;
    }
    trial->damage = damage;
    trial->d_normal = separation[0] > 0 ? dd[0] : 0.0;
    trial->d_shear = dd[1];
    return UEL_OK;
}

void uel_cohesive_law_traction(const struct uel_material *m, const double separation[2],
                               double damage, double traction[2], double *elastic_energy)
{
    const double kn = m->normal_stiffness, ks = m->shear_stiffness;
    const double dn = separation[0], ds = separation[1];
    const double open = dn > 0 ? dn : 0.0, closed = dn < 0 ? dn : 0.0;
    traction[0] = (1 - damage) * kn * open + kn * closed; /* full penalty in contact */
    traction[1] = (1 - damage) * ks * ds;
    *elastic_energy = 0.5 * (1 - damage) * (kn * open * open + ks * ds * ds)
                    + 0.5 * kn * closed * closed;
}

int uel_cohesive_law_evaluate(const struct uel_material *m, const double separation[2],
                              const struct uel_cohesive_state *start, double dtime,
                              struct uel_cohesive_response *r)
{
    struct damage_trial trial;
    if (damage_from_separation(m, separation, &trial) != UEL_OK)
        return UEL_FATAL;

    /* Irreversible damage, capped at Dmax; it grows only while loading. */
    const double cap = m->max_damage;
    double damage = start->damage, dd_n = 0.0, dd_s = 0.0;
    if (trial.damage > start->damage) {
        if (trial.damage < cap) {
            damage = trial.damage;
            dd_n = trial.d_normal;
            dd_s = trial.d_shear;
        } else {
            damage = cap;
        }
    }

    /* Viscous regularization, backward Euler on zeta dDv/dt = D - Dv. */
    double acting = damage, d_acting = 1.0;
    if (m->viscous_time > 0) {
        const double zeta = m->viscous_time;
        acting = (zeta * start->viscous_damage + dtime * damage) / (zeta + dtime);
        d_acting = dtime / (zeta + dtime);
    }
    dd_n *= d_acting;
    dd_s *= d_acting;

    const double kn = m->normal_stiffness, ks = m->shear_stiffness;
    const double dn = separation[0], ds = separation[1];
    uel_cohesive_law_traction(m, separation, acting, r->traction, &r->elastic_energy);
    if (dn >= 0) {
        r->tangent[0][0] = (1 - acting) * kn - kn * dn * dd_n;
        r->tangent[0][1] = -kn * dn * dd_s;
    } else {
        r->tangent[0][0] = kn;
        r->tangent[0][1] = 0.0;
    }
    r->tangent[1][0] = -ks * ds * dd_n;
    r->tangent[1][1] = (1 - acting) * ks - ks * ds * dd_s;

    const double open = dn > 0 ? dn : 0.0;
    const double effective = sqrt(open * open + ds * ds);
    r->state.damage = damage;
    r->state.viscous_damage = acting;
    r->state.max_separation = effective > start->max_separation ? effective
                                                                 : start->max_separation;
    return UEL_OK;
}
