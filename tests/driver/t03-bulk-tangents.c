/* t03-bulk-tangents: the CPE4 and CPE4P Jacobians are the derivatives of their
 * internal vectors (central finite differences on a distorted quad), and a
 * rigid-body motion produces no force. */
#include <math.h>
#include <stdio.h>

#include "elements/elements.h"
#include "test_report.h"

static const double xy[8] = {0.0, 0.0, 1.2, 0.1, 1.0, 0.9, -0.1, 1.1};

static ppcz_bulk_material material(void)
{
    ppcz_bulk_material m = {.lambda = 4e9, .shear = 3e9, .biot = 0.8, .inverse_fluid_bulk = 1 / 2e9,
                       .inverse_grain_bulk = 1 / 40e9, .mobility = 1e-12};
    return m;
}

static double fd_error_cpe4p(int flow)
{
    ppcz_bulk_material m = material();
    double stress0[4] = {-1e6, -2e6, -1.5e6, 3e5}, porosity[4] = {0.1, 0.2, 0.15, 0.12};
    double u[12], u0[12], f[12], k[144], fp[12], fm[12], kk[144];
    for (int i = 0; i < 12; i++) {
        u[i] = (i % 3 == 2) ? 1e6 * sin(1.0 + i) : 1e-4 * cos(2.0 + i);
        u0[i] = 0.3 * u[i];
    }
    double dt = 0.7;
    ppcz_cpe4p_evaluate(xy, 2.0, &m, stress0, porosity, u, u0, dt, flow, f, k);
    double worst = 0, scale = 0;
    for (int i = 0; i < 144; i++)
        scale = fmax(scale, fabs(k[i]));
    for (int j = 0; j < 12; j++) {
        double h = (j % 3 == 2) ? 1.0 : 1e-9;
        double saved = u[j];
        u[j] = saved + h;
        ppcz_cpe4p_evaluate(xy, 2.0, &m, stress0, porosity, u, u0, dt, flow, fp, kk);
        u[j] = saved - h;
        ppcz_cpe4p_evaluate(xy, 2.0, &m, stress0, porosity, u, u0, dt, flow, fm, kk);
        u[j] = saved;
        for (int i = 0; i < 12; i++) {
            /* compare in units of the column (pressure and displacement columns differ by 1e15) */
            double column = 0;
            for (int r = 0; r < 12; r++)
                column = fmax(column, fabs(k[r + 12 * j]));
            double fd = (fp[i] - fm[i]) / (2 * h);
            worst = fmax(worst, fabs(fd - k[i + 12 * j]) / (column > 0 ? column : 1));
        }
    }
    (void)scale;
    return worst;
}

int main(void)
{
    ppcz_bulk_material m = material();
    double stress0[4] = {0, 0, 0, 0};
    double u[8], f[8], k[64], fp[8], fm[8], kk[64];
    for (int i = 0; i < 8; i++)
        u[i] = 1e-4 * sin(3.0 + i);
    CHECK(ppcz_cpe4_evaluate(xy, 1.0, &m, stress0, u, f, k) == 0);
    double worst = 0, kmax = 0;
    for (int i = 0; i < 64; i++)
        kmax = fmax(kmax, fabs(k[i]));
    for (int j = 0; j < 8; j++) {
        double saved = u[j];
        u[j] = saved + 1e-7;
        ppcz_cpe4_evaluate(xy, 1.0, &m, stress0, u, fp, kk);
        u[j] = saved - 1e-7;
        ppcz_cpe4_evaluate(xy, 1.0, &m, stress0, u, fm, kk);
        u[j] = saved;
        for (int i = 0; i < 8; i++)
            worst = fmax(worst, fabs((fp[i] - fm[i]) / 2e-7 - k[i + 8 * j]) / kmax);
    }
    test_error_bound("CPE4 stiffness vs finite differences (relative)", worst, 1e-7);
    /* symmetric stiffness */
    double asym = 0;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++)
            asym = fmax(asym, fabs(k[i + 8 * j] - k[j + 8 * i]) / kmax);
    test_error_bound("CPE4 stiffness symmetry", asym, 1e-14);
    /* rigid motion (translation plus small rotation) makes no force */
    double rigid[8], fr[8];
    for (int a = 0; a < 4; a++) {
        rigid[2 * a] = 1e-3 - 1e-4 * xy[2 * a + 1];
        rigid[2 * a + 1] = -2e-3 + 1e-4 * xy[2 * a];
    }
    ppcz_cpe4_evaluate(xy, 1.0, &m, stress0, rigid, fr, kk);
    double fmax_ = 0;
    for (int i = 0; i < 8; i++)
        fmax_ = fmax(fmax_, fabs(fr[i]));
    test_error_bound("CPE4 rigid-body force / (k u)", fmax_ / (kmax * 1e-4), 1e-10);
    test_error_bound("CPE4P transient Jacobian vs finite differences", fd_error_cpe4p(PPCZ_CPE4P_TRANSIENT), 1e-6);
    test_error_bound("CPE4P steady Jacobian vs finite differences", fd_error_cpe4p(PPCZ_CPE4P_STEADY), 1e-6);
    /* an inverted quad is refused */
    double inverted[8] = {0, 0, 0, 1, 1, 1, 1, 0};
    CHECK(ppcz_cpe4_evaluate(inverted, 1.0, &m, stress0, u, f, k) < 0);
    return test_summary();
}
