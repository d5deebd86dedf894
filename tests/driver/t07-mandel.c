/* t07-mandel: Mandel's problem on a quarter model (x in [0, a], y in [0, b]):
 * a frictionless rigid plate on top (the top nodes' vertical displacement
 * tied by *EQUATION, the force by *CLOAD on one of them), drained at x = a.
 * The centre pressure p(0, t) / p0 must follow the series of
 * docs/verification section 6 within 2 % of p0 at T = c t / a^2 = 0.1, 0.5, 1,
 * and rise above p0 at early time (the Mandel-Cryer effect). */
#include <math.h>
#include <stdio.h>

#include "test_decks.h"
#include "test_report.h"

static const double young = 1e9, nu = 0.2, ratio = 0.25, fluid = 1.882e8;
static const double k = 1e-6, gamma_w = 1e4, a_half = 1.0, b_height = 0.5, sigma = 1e6;
static const int nx = 40, ny = 2;
static const double times_T[3] = {0.1, 0.5, 1.0};

typedef struct mandel {
    double bulk, shear, storage, undrained_bulk, nu_u, skempton, c, p0;
    double roots[200];
} mandel;

static mandel constants(void)
{
    mandel m;
    m.bulk = young / (3 * (1 - 2 * nu));
    m.shear = young / (2 * (1 + nu));
    m.storage = (ratio / (1 + ratio)) / fluid; /* alpha = 1 */
    m.undrained_bulk = m.bulk + 1 / m.storage;
    m.nu_u = (3 * m.undrained_bulk - 2 * m.shear) / (2 * (3 * m.undrained_bulk + m.shear));
    m.skempton = 1 / (m.storage * m.undrained_bulk);
    m.c = (k / gamma_w) / (m.storage + 1 / (m.bulk + 4 * m.shear / 3));
    /* undrained: uniform sigma_yy = -sigma, sigma_zz = nu_u sigma_yy, p = -B mean stress */
    m.p0 = m.skempton * (1 + m.nu_u) * sigma / 3;
    double slope = (1 - nu) / (m.nu_u - nu);
    for (int n = 0; n < 200; n++) { /* tan x = slope x: one root in (n pi, n pi + pi/2) */
        double lo = n * M_PI + 1e-12, hi = n * M_PI + M_PI / 2 - 1e-12;
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi);
            double f = sin(mid) - slope * mid * cos(mid);
            double flo = sin(lo) - slope * lo * cos(lo);
            if ((f > 0) == (flo > 0))
                lo = mid;
            else
                hi = mid;
        }
        m.roots[n] = 0.5 * (lo + hi);
    }
    return m;
}

static double centre_ratio(const mandel *m, double T)
{
    double sum = 0;
    for (int n = 0; n < 200; n++) {
        double x = m->roots[n];
        sum += sin(x) * (1 - cos(x)) / (x - sin(x) * cos(x)) * exp(-x * x * T);
    }
    return 2 * sum;
}

typedef struct measured {
    double ratio[3], series[3], initial_ratio;
    int seen;
} measured;

static void on_increment(const ppcz_analysis *a, void *user)
{
    measured *got = user;
    mandel m = constants();
    double p = ppcz_analysis_node_value(a, 0, 8); /* node 1 at x = 0, y = 0 */
    if (ppcz_analysis_step(a) == 1) {
        got->initial_ratio = p / m.p0;
        return;
    }
    int s = ppcz_analysis_step(a) - 2;
    double T = m.c * ppcz_analysis_time(a) / (a_half * a_half);
    if (fabs(T - times_T[s]) > 1e-6 * times_T[s])
        return;
    got->ratio[s] = p / m.p0;
    got->series[s] = centre_ratio(&m, T);
    got->seen++;
}

int main(void)
{
    mandel m = constants();
    printf("Mandel: nu = %.3f, nu_u = %.4f, B = %.4f, c = %.4e m^2/s, p0 = %.5e Pa\n", nu,
           m.nu_u, m.skempton, m.c, m.p0);
    /* the series itself: 1 at T = 0, the Mandel-Cryer peak above 1 */
    test_error_bound("series check: p(0, T=1e-7)/p0 - 1", centre_ratio(&m, 1e-7) - 1, 2e-3);
    double peak = 0;
    for (double T = 0.005; T < 0.3; T += 0.005)
        peak = fmax(peak, centre_ratio(&m, T));
    printf("series: Mandel-Cryer peak p/p0 = %.4f\n", peak);
    CHECK(peak > 1.03);
    const char *deck = test_path("mandel.inp");
    FILE *f = fopen(deck, "w");
    test_grid g = {.nx = nx, .ny = ny, .width = a_half, .height = b_height, .grade_x = 0.15,
                   .first_node = 1, .first_element = 1, .type = "CPE4P", .elset = "PLATE"};
    test_write_grid(f, &g);
    int master = test_grid_node(&g, 0, ny);
    fprintf(f, "*EQUATION\n");
    for (int i = 1; i <= nx; i++)
        fprintf(f, "2\n%d, 2, 1.0, %d, 2, -1.0\n", test_grid_node(&g, i, ny), master);
    fprintf(f, "*SOLID SECTION, ELSET=PLATE, MATERIAL=ROCK\n1.0\n*MATERIAL, NAME=ROCK\n"
               "*ELASTIC\n%g, %g\n*PERMEABILITY, SPECIFIC=%g\n%g\n*POROUS BULK MODULI\n, %g\n"
               "*INITIAL CONDITIONS, TYPE=RATIO\nALLNODES, %g\n"
               "*BOUNDARY\nLEFT, 1, 1\nBOTTOM, 2, 2\n",
            young, nu, gamma_w, k, fluid, ratio);
    double t_unit = a_half * a_half / m.c, tiny = 1e-7 * t_unit;
    fprintf(f, "*STEP, NAME=squeeze, AMPLITUDE=STEP\n*SOILS, CONSOLIDATION\n%.12g, %.12g\n"
               "*BOUNDARY\nRIGHT, 8, 8, 0.0\n*CLOAD\n%d, 2, %.12g\n*END STEP\n",
            tiny, tiny, master, -sigma * a_half);
    double previous = tiny;
    for (int s = 0; s < 3; s++) {
        double end = times_T[s] * t_unit;
        fprintf(f, "*STEP, NAME=to-T%g, INC=2000\n*SOILS, CONSOLIDATION, UTOL=%g\n"
                   "%.12g, %.12g, %.12g, %.12g\n*END STEP\n", times_T[s], 0.005 * m.p0,
                1e-5 * t_unit, end - previous, 1e-10 * t_unit, 0.005 * t_unit);
        previous = end;
    }
    fclose(f);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    measured got = {{0}, {0}, 0, 0};
    options.on_increment = on_increment;
    options.user = &got;
    ppcz_model *model;
    ppcz_analysis *analysis;
    CHECK(test_run(deck, &options, &model, &analysis) == 0);
    CHECK(got.seen == 3);
    test_error_bound("Mandel undrained start: p(0)/p0 - 1", got.initial_ratio - 1, 0.005);
    for (int s = 0; s < 3; s++) {
        char name[128];
        snprintf(name, sizeof name, "Mandel T=%g: centre p/p0 %.4f vs series %.4f", times_T[s],
                 got.ratio[s], got.series[s]);
        test_error_bound(name, got.ratio[s] - got.series[s], 0.02);
    }
    CHECK_MSG(got.ratio[0] > 1.0, "Mandel-Cryer rise: p(0, T=0.1) above p0");
    printf("Mandel: %d increments in the last step, %d Newton iterations in all\n",
           analysis ? ppcz_analysis_increment(analysis) : 0,
           analysis ? ppcz_analysis_newton_iterations(analysis) : 0);
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    return test_summary();
}
