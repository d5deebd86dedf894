/* t03-unloading: at partial damage, unloading follows the secant line to the
 * origin with no new damage; reloading rejoins the softening branch of the
 * monotonic curve; compression after damage gets the full penalty stiffness
 * while the shear stiffness stays degraded. */
#include <math.h>
#include <stdio.h>

#include "test_report.h"
#include "uel_harness.h"

/* Normal face traction of the top face at uniform opening `opening`. */
static double normal_traction(struct uel_host *h, double opening, double shear, double *k_nn)
{
    double u[14] = {0}, du[14] = {0}, rhs[14], amatrx[196];
    const double normal[2] = {opening, opening}, tangential[2] = {shear, shear};
    host_set_separation(h, u, normal, tangential);
    host_call(h, u, du, rhs, amatrx);
    /* element along x: the top face (corners 3, 4) is pulled by +y forces */
    const int top_y[2] = {host_u_dof(h, 2, 1), host_u_dof(h, 3, 1)};
    double force = -(rhs[top_y[0]] + rhs[top_y[1]]);
    if (k_nn) { /* stiffness of the whole top face moving up together */
        *k_nn = 0.0;
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++)
                *k_nn += amatrx[top_y[i] + top_y[j] * h->ndofel];
    }
    return force / (0.01 * h->props[PPCZ_PROP_THICK]);
}

static double monotonic(const struct uel_host *ref, double opening)
{
    const double kn = ref->props[PPCZ_PROP_KN], t0 = ref->props[PPCZ_PROP_TN0];
    const double d0 = t0 / kn, df = 2 * ref->props[PPCZ_PROP_GIC] / t0;
    if (opening <= d0) return kn * opening;
    if (opening >= df) return 0.0;
    return t0 * (df - opening) / (df - d0);
}

int main(void)
{
    struct uel_host h;
    host_init(&h, 14);
    h.lflags[0] = PPCZ_PROC_STATIC_AUTO;
    const double kn = h.props[PPCZ_PROP_KN], t0 = h.props[PPCZ_PROP_TN0];
    const double d0 = t0 / kn, df = 2 * h.props[PPCZ_PROP_GIC] / t0;
    const double peak = d0 + 0.5 * (df - d0);
    const double scale = t0;

    /* load to half-way down the softening branch */
    for (int k = 1; k <= 50; k++)
        normal_traction(&h, peak * k / 50, 0.0, NULL);
    const double damage = h.svars[PPCZ_SVAR_DAMAGE];
    const double expected_damage = df * (peak - d0) / (peak * (df - d0));
    test_error_bound("damage at the turning point (eq. 8)", damage - expected_damage, 1e-12);

    /* unload: secant stiffness (1 - D) Kn, damage frozen */
    double worst_secant = 0.0, k_nn = 0.0;
    for (int k = 49; k >= 1; k--) {
        double opening = peak * k / 50;
        double t = normal_traction(&h, opening, 0.0, &k_nn);
        worst_secant = fmax(worst_secant, fabs(t - (1 - damage) * kn * opening) / scale);
    }
    test_error_bound("unloading follows the secant line", worst_secant, 1e-12);
    test_error_bound("no new damage while unloading", h.svars[PPCZ_SVAR_DAMAGE] - damage, 0.0);
    test_error_bound("unloading tangent is the secant stiffness",
                     (k_nn / (0.01 * h.props[PPCZ_PROP_THICK]) - (1 - damage) * kn) / kn, 1e-12);

    /* reload past the turning point: back on the monotonic softening curve */
    double worst_reload = 0.0;
    for (int k = 1; k <= 100; k++) {
        double opening = 1.4 * peak * k / 100;
        double t = normal_traction(&h, opening, 0.0, NULL);
        double expect = opening <= peak ? (1 - damage) * kn * opening : monotonic(&h, opening);
        worst_reload = fmax(worst_reload, fabs(t - expect) / scale);
    }
    test_error_bound("reloading rejoins the softening curve", worst_reload, 1e-12);

    /* compression after damage: full normal penalty, degraded shear */
    const double damage_now = h.svars[PPCZ_SVAR_DAMAGE];
    double t = normal_traction(&h, -0.5 * d0, 0.0, &k_nn);
    test_error_bound("compression traction is Kn delta", (t - kn * -0.5 * d0) / scale, 1e-12);
    test_error_bound("compression tangent is Kn",
                     (k_nn / (0.01 * h.props[PPCZ_PROP_THICK]) - kn) / kn, 1e-12);
    test_error_bound("no damage growth in pure compression",
                     h.svars[PPCZ_SVAR_DAMAGE] - damage_now, 0.0);

    /* an intact element under any compression never damages */
    struct uel_host fresh;
    host_init(&fresh, 10);
    fresh.lflags[0] = PPCZ_PROC_STATIC_AUTO;
    normal_traction(&fresh, -1000 * d0, 0.0, NULL);
    test_error_bound("intact element under 1000 x delta_0 compression stays undamaged",
                     fresh.svars[PPCZ_SVAR_DAMAGE], 0.0);
    return test_summary();
}
