/* t02-fracture-energy: one element opened along a proportional path to
 * complete failure dissipates the mixed-mode fracture energy per unit area:
 * GIc in mode I, GIIc in mode II, and the Benzeggagh-Kenane value
 * GIc + (GIIc - GIc) B^eta at three mode mixities B = Gs / (Gn + Gs).
 * The work is summed from the element's own face forces (-RHS) and
 * displacements, independent of the element's ENERGY output, which is
 * checked against the same figure. */
#include <math.h>
#include <stdio.h>

#include "test_report.h"
#include "uel_harness.h"

/* Separation path (normal, shear) = lambda (cos, sin) of `direction`. */
static void dissipate(int ndofel, int scheme, double direction, double *work_per_area,
                      double *energy_per_area, double *final_damage)
{
    struct uel_host h;
    host_init(&h, ndofel);
    h.props[PPCZ_PROP_KS] = 0.5 * h.props[PPCZ_PROP_KN]; /* Kn != Ks on purpose */
    h.jprops[0] = scheme;
    h.lflags[0] = PPCZ_PROC_STATIC_AUTO;
    const double length = 0.01;
    host_place(&h, 0.3, -0.2, length, 0.7);

    const double c = cos(direction), s = sin(direction);
    const double reach = 1.05 * 2 * h.props[PPCZ_PROP_GIIC] / h.props[PPCZ_PROP_TN0] *
                         (h.props[PPCZ_PROP_TN0] / h.props[PPCZ_PROP_TS0] + 1.0) * 4;
    const int steps = 20000;
    double u_prev[14] = {0}, force_prev[14] = {0};
    double work = 0.0;
    for (int k = 1; k <= steps; k++) {
        double lambda = reach * k / steps;
        double u[14] = {0}, du[14], rhs[14], amatrx[196];
        const double normal[2] = {lambda * c, lambda * c}, shear[2] = {lambda * s, lambda * s};
        host_set_separation(&h, u, normal, shear);
        for (int i = 0; i < ndofel; i++)
            du[i] = u[i] - u_prev[i];
        host_call(&h, u, du, rhs, amatrx);
        for (int i = 0; i < ndofel; i++) {
            work += 0.5 * (force_prev[i] - rhs[i]) * du[i];
            force_prev[i] = -rhs[i];
            u_prev[i] = u[i];
        }
    }
    const double area = length * h.props[PPCZ_PROP_THICK];
    *work_per_area = work / area;
    *energy_per_area = (h.energy[PPCZ_ENERGY_DISSIPATED] + h.energy[PPCZ_ENERGY_ELASTIC]) / area;
    *final_damage = fmin(h.svars[PPCZ_SVAR_DAMAGE], h.svars[4 + PPCZ_SVAR_DAMAGE]);
}

int main(void)
{
    struct uel_host h;
    host_init(&h, 14);
    const double gic = h.props[PPCZ_PROP_GIC], giic = h.props[PPCZ_PROP_GIIC];
    const double eta = h.props[PPCZ_PROP_BK_ETA];
    const double kn = h.props[PPCZ_PROP_KN], ks = 0.5 * kn;
    const double targets[] = {0.0, 1.0, 0.25, 0.5, 0.75}; /* mode mixity B */
    const char *names[] = {"mode I", "mode II", "B = 0.25", "B = 0.50", "B = 0.75"};
    const int schemes[] = {PPCZ_INTEGRATION_NODAL, PPCZ_INTEGRATION_GAUSS};

    for (int si = 0; si < 2; si++)
        for (int k = 0; k < 5; k++) {
            double b = targets[k];
            /* B = Ks s^2 / (Kn n^2 + Ks s^2) along (cos, sin) of the direction */
            double direction = b >= 1.0 ? M_PI / 2 : atan(sqrt(b * kn / ((1 - b) * ks)));
            if (b >= 1.0)
                direction = -M_PI / 2; /* pure shear; the sign of shear must not matter */
            double expected = gic + (giic - gic) * pow(b, eta);
            double work, energy, damage;
            dissipate(si ? 10 : 14, schemes[si], direction, &work, &energy, &damage);
            char name[96];
            snprintf(name, sizeof name, "%s energy, %s (%.1f J/m^2, got %.2f), %s",
                     si ? "10-dof" : "14-dof", names[k], expected, work,
                     si ? "Gauss" : "nodal");
            test_error_bound(name, (work - expected) / expected, 0.005);
            snprintf(name, sizeof name, "ENERGY(4)+ENERGY(2) against the work, %s", names[k]);
            test_error_bound(name, (energy - work) / work, 1e-6);
            CHECK_MSG(damage == 1.0, "element fully damaged at the end of the path");
        }
    return test_summary();
}
