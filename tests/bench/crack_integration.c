/* crack_integration: Gauss against nodal (Newton-Cotes) integration of the
 * PPCZ element on a pressurized crack.  Sneddon's crack (half-length a,
 * pressure p, elastic CPE4 plate of 20 a) has cohesive elements on the crack
 * AND on the bonded ligament ahead of it; the ligament's elements stay intact
 * with a stiff penalty Kn, which is where Gauss points are known to make the
 * interface tractions oscillate.  For each scheme and penalty it prints the
 * opening error on the crack (relative L2 against Sneddon), the ligament
 * traction Kn w against Sneddon's sigma_yy = p (x / sqrt(x^2 - a^2) - 1) on
 * a + 2h < x < 2a, and the number of sign changes of the ligament traction's
 * slope there (0 for a smooth, monotone profile).  A study, not a test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "driver/test_decks.h"

static const double young = 10e9, nu = 0.25, p = 1e6, a = 1.0;

struct outcome { double crack_error, traction_error; int wiggles; double seconds; };

static int run(int cells, int scheme, double penalty, struct outcome *out)
{
    double xs[512], ys[512], h = a / cells;
    int nx = test_graded_lines(h, 3 * cells, 1.2, 20 * a, xs, 512);
    int ny = test_graded_lines(h, 0, 1.2, 20 * a, ys, 512);
    test_crack c = {.xs = xs, .nx = nx, .ys = ys, .ny = ny, .path_cells = 3 * cells,
                    .integer_properties = 1};
    const char *deck = test_path("crack-integration.inp");
    FILE *f = fopen(deck, "w");
    if (!f)
        return -1;
    fprintf(f, "*HEADING\npressurized crack with a bonded cohesive ligament\n");
    test_write_crack_mesh(f, &c);
    fprintf(f, "*SOLID SECTION, ELSET=BULK, MATERIAL=ROCK\n1.0\n*MATERIAL, NAME=ROCK\n"
               "*ELASTIC\n%g, %g\n", young, nu);
    fprintf(f, "*ELSET, ELSET=OPEN, GENERATE\n%d, %d, 1\n", TEST_CRACK_BASE,
            TEST_CRACK_BASE + cells - 1);
    fprintf(f, "*ELSET, ELSET=LIGAMENT, GENERATE\n%d, %d, 1\n", TEST_CRACK_BASE + cells,
            TEST_CRACK_BASE + 3 * cells - 1);
    fprintf(f, "*NSET, NSET=PRESSED, GENERATE\n%d, %d, 1\n", TEST_FLUID_BASE,
            TEST_FLUID_BASE + cells);
    fprintf(f, "*NSET, NSET=DRY, GENERATE\n%d, %d, 1\n", TEST_FLUID_BASE + cells + 1,
            TEST_FLUID_BASE + 3 * cells);
    /* Kn, Ks, tn0, ts0, GIc, GIIc, eta, mu, n', ct, cb, g0, zeta, thick, p_far, Dmax; scheme */
    fprintf(f, "*UEL PROPERTY, ELSET=OPEN\n%g, %g, 1e3, 1e3, 1e-3, 1e-3, 2.0, 1e-3,\n"
               "1.0, 0.0, 0.0, 1e-6, 0.0, 1.0, 0.0, 1.0\n%d\n", penalty, penalty, scheme);
    fprintf(f, "*UEL PROPERTY, ELSET=LIGAMENT\n%g, %g, 1e12, 1e12, 1e12, 1e12, 2.0, 1e-3,\n"
               "1.0, 0.0, 0.0, 1e-6, 0.0, 1.0, 0.0, 1.0\n%d\n", penalty, penalty, scheme);
    fprintf(f, "*STEP, NAME=pressurize\n*STATIC\n0.25, 1.0\n*BOUNDARY\nXSYMM, 1, 1\n"
               "FAR_X, 1, 1\nFAR_Y, 2, 2\nPRESSED, 8, 8, %g\nDRY, 8, 8, 0.0\n*END STEP\n", p);
    fclose(f);

    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    ppcz_model *model = NULL;
    ppcz_analysis *analysis = NULL;
    double start = (double)clock() / CLOCKS_PER_SEC;
    int status = test_run(deck, &options, &model, &analysis);
    out->seconds = (double)clock() / CLOCKS_PER_SEC - start;
    if (status == 0) {
        const double e_plane = young / (1 - nu * nu);
        double sum = 0, sum_exact = 0, tsum = 0, tsum_exact = 0, previous_slope = 0;
        double previous_traction = NAN;
        out->wiggles = 0;
        for (int i = 0; i <= 3 * cells; i++) {
            int top = ppcz_model_node_row(model, test_crack_upper(&c, i, 0));
            int bottom = ppcz_model_node_row(model, test_crack_lower(&c, i, 0));
            double w = ppcz_analysis_node_value(analysis, top, 2) -
                       ppcz_analysis_node_value(analysis, bottom, 2);
            double x = xs[i];
            if (i <= cells) {
                double exact = 4 * p / e_plane * sqrt(fmax(a * a - x * x, 0));
                double weight = (i == 0 || i == cells) ? 0.5 : 1.0;
                sum += weight * (w - exact) * (w - exact);
                sum_exact += weight * exact * exact;
            } else if (x > a + 2 * h && x < 2 * a) {
                double traction = penalty * w, exact = p * (x / sqrt(x * x - a * a) - 1);
                tsum += (traction - exact) * (traction - exact);
                tsum_exact += exact * exact;
                if (!isnan(previous_traction)) {
                    double slope = traction - previous_traction;
                    if (previous_slope != 0 && slope * previous_slope < 0)
                        out->wiggles++;
                    previous_slope = slope;
                }
                previous_traction = traction;
            }
        }
        out->crack_error = sqrt(sum / sum_exact);
        out->traction_error = sqrt(tsum / tsum_exact);
    }
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    return status;
}

int main(void)
{
    const int cells = 32;
    const double stiffness_scale = young / (a / cells); /* E / h */
    printf("pressurized crack, %d cells per half-length, E/h = %.3g Pa/m\n", cells,
           stiffness_scale);
    printf("%-6s %9s %14s %16s %8s %8s\n", "scheme", "Kn h/E", "crack L2 err",
           "ligament t err", "wiggles", "cpu s");
    const double factors[] = {10, 100, 1000, 10000};
    for (int k = 0; k < 4; k++)
        for (int scheme = 1; scheme <= 2; scheme++) {
            struct outcome o = {NAN, NAN, -1, 0};
            int status = run(cells, scheme, factors[k] * stiffness_scale, &o);
            printf("%-6s %9.0f %14.4e %16.4e %8d %8.2f%s\n", scheme == 1 ? "Gauss" : "nodal",
                   factors[k], o.crack_error, o.traction_error, o.wiggles, o.seconds,
                   status ? "  (run failed)" : "");
        }
    return 0;
}
