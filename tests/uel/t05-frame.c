/* t05-frame: rigid motions of an intact element give zero traction, and an
 * element rotated by theta with the same local state gives the reference
 * result rotated by theta: forces R f, tangent T K T^T. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_report.h"
#include "uel_harness.h"

static double max_abs(const double *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(x[i]));
    return m;
}

/* Rotation of each node's (ux, uy) pair; pressures unchanged. */
static void rotation_operator(const struct uel_host *h, double theta, double *t)
{
    const int n = h->ndofel;
    memset(t, 0, sizeof(double) * n * n);
    for (int i = 0; i < n; i++)
        t[i + i * n] = 1.0;
    for (int c = 0; c < 4; c++) {
        int x = host_u_dof(h, c, 0), y = host_u_dof(h, c, 1);
        t[x + x * n] = cos(theta); t[x + y * n] = -sin(theta);
        t[y + x * n] = sin(theta); t[y + y * n] = cos(theta);
    }
}

int main(void)
{
    /* rigid translation and rotation of an intact element, several angles */
    double worst_rigid = 0.0, force_scale = 0.0;
    for (int form = 0; form < 2; form++)
        for (int k = 0; k < 8; k++) {
            struct uel_host h;
            host_init(&h, form ? 10 : 14);
            h.lflags[0] = PPCZ_PROC_STATIC_AUTO;
            host_place(&h, 0.3, -0.1, 0.01, 0.37 * k);
            double u[14] = {0}, du[14], rhs[14], amatrx[196];
            const double rot = 0.05 * (k + 1), c = cos(rot), s = sin(rot);
            for (int node = 0; node < 4; node++) {
                const double *x = h.coords + 2 * node;
                u[host_u_dof(&h, node, 0)] = (c - 1) * x[0] - s * x[1] + 1e-3;
                u[host_u_dof(&h, node, 1)] = s * x[0] + (c - 1) * x[1] - 2e-3;
            }
            memcpy(du, u, sizeof du);
            host_call(&h, u, du, rhs, amatrx);
            force_scale = h.props[PPCZ_PROP_TN0] * 0.01;
            worst_rigid = fmax(worst_rigid, max_abs(rhs, h.ndofel) / force_scale);
        }
    test_error_bound("rigid translation + rotation: residual / (tn0 L)", worst_rigid, 1e-12);

    /* rotated element, same local separations, flow and damage state */
    double worst_force = 0.0, worst_tangent = 0.0;
    for (int form = 0; form < 2; form++)
        for (int k = 1; k <= 6; k++) {
            const double theta = 0.9 * k;
            struct uel_host ref, rot;
            host_init(&ref, form ? 10 : 14);
            host_init(&rot, form ? 10 : 14);
            ref.props[PPCZ_PROP_CT] = rot.props[PPCZ_PROP_CT] = 1e-9;
            host_place(&ref, 0.0, 0.0, 0.01, 0.0);
            host_place(&rot, 0.0, 0.0, 0.01, theta);
            const double normal[2] = {1.2e-6, 2.0e-6}, shear[2] = {4e-6, -3e-6};
            double u_ref[14] = {0}, u_rot[14] = {0}, du[14] = {0};
            host_set_separation(&ref, u_ref, normal, shear);
            host_set_separation(&rot, u_rot, normal, shear);
            for (int f = 0; f < 2; f++)
                u_ref[host_pf_dof(&ref, f)] = u_rot[host_pf_dof(&rot, f)] = 3e6 + 1e6 * f;
            const int n = ref.ndofel;
            for (int i = 0; i < n; i++)
                du[i] = 0.5 * u_ref[i];
            double du_rot[14], t[196];
            rotation_operator(&ref, theta, t);
            for (int i = 0; i < n; i++) { /* du of the rotated element = T du */
                du_rot[i] = 0;
                for (int j = 0; j < n; j++)
                    du_rot[i] += t[i + j * n] * du[j];
            }
            double rhs_ref[14], k_ref[196], rhs_rot[14], k_rot[196];
            host_call(&ref, u_ref, du, rhs_ref, k_ref);
            host_call(&rot, u_rot, du_rot, rhs_rot, k_rot);
            const double fs = max_abs(rhs_ref, n), ks = max_abs(k_ref, n * n);
            for (int i = 0; i < n; i++) {
                double f = 0;
                for (int j = 0; j < n; j++)
                    f += t[i + j * n] * rhs_ref[j];
                worst_force = fmax(worst_force, fabs(f - rhs_rot[i]) / fs);
                for (int j = 0; j < n; j++) {
                    double kij = 0; /* (T K T^T)_ij */
                    for (int a = 0; a < n; a++)
                        for (int b = 0; b < n; b++)
                            kij += t[i + a * n] * k_ref[a + b * n] * t[j + b * n];
                    worst_tangent = fmax(worst_tangent, fabs(kij - k_rot[i + j * n]) / ks);
                }
            }
        }
    test_error_bound("rotated element: residual = R (reference residual)", worst_force, 1e-12);
    test_error_bound("rotated element: tangent = T K T^T", worst_tangent, 1e-12);
    return test_summary();
}
