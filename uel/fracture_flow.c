/* fracture_flow.c: tangential flow of the fracturing fluid between the faces.
 *
 * A power-law fluid, tau = K gamma_dot^n, in a slot of width w under a pressure
 * gradient G carries (per unit out-of-plane length)
 *     q = -(2n/(2n+1)) K^(-1/n) (w/2)^((2n+1)/n) |G|^(1/n - 1) G,
 * from integrating the velocity profile across the slot.  For n = 1 this is
 * Poiseuille's q = -w^3 G / (12 mu) (the paper's equations 1-2).  Below
 * PPCZ_POWER_LAW_GRADIENT_FLOOR the power law is continued linearly: for
 * n < 1 its conductivity would otherwise vanish at G = 0 and leave a stagnant
 * fracture's pressure undetermined. */
#include <math.h>

#include "uel_private.h"

void uel_fracture_flow_flux(const struct uel_material *m, double width, double gradient,
                            struct uel_fracture_flux *out)
{
    const double n = m->power_index;
    if (n == 1.0) {
        const double k = width * width * width / (12 * m->viscosity);
        out->flux = -k * gradient;
        out->d_width = -3 * width * width / (12 * m->viscosity) * gradient;
        out->d_gradient = -k;
        return;
    }
    const double exponent = (2 * n + 1) / n;
    const double c = (2 * n / (2 * n + 1)) * pow(m->viscosity, -1 / n);
    const double half = 0.5 * width;
    const double width_term = c * pow(half, exponent);
    const double d_width_term = c * exponent * pow(half, exponent - 1) * 0.5;
    const double magnitude = fabs(gradient);
    if (magnitude < PPCZ_POWER_LAW_GRADIENT_FLOOR) {
        const double slope = pow(PPCZ_POWER_LAW_GRADIENT_FLOOR, 1 / n - 1);
        out->flux = -width_term * slope * gradient;
        out->d_width = -d_width_term * slope * gradient;
        out->d_gradient = -width_term * slope;
        return;
    }
    const double g_term = pow(magnitude, 1 / n - 1);
    out->flux = -width_term * g_term * gradient;
    out->d_width = -d_width_term * g_term * gradient;
    out->d_gradient = -width_term * g_term / n; /* d(|G|^(1/n-1) G)/dG = |G|^(1/n-1)/n */
}
