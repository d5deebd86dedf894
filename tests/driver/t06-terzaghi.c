/* t06-terzaghi: one-dimensional consolidation of a CPE4P column (drained top
 * under a load q, impermeable base and sides, lateral rollers) against the
 * series of docs/verification section 5 with compressible fluid: pore pressure
 * along the column and settlement at U = 0.5 and U = 0.9. */
#include <math.h>
#include <stdio.h>

#include "test_decks.h"
#include "test_report.h"

static const double young = 1e7, nu = 0.25, fluid = 2e9, ratio = 0.5;
static const double k = 1e-5, gamma_w = 1e4, q = 1e5, h = 1.0;
static const int ny = 40;

typedef struct terzaghi {
    double m, alpha, storage, c, p0;
} terzaghi;

/* What the increment callback measured at the ends of steps 2 and 3. */
typedef struct measured {
    double time[2], p_error[2], s_error[2];
    int seen;
} measured;

static void check(const ppcz_analysis *a, void *user);

static terzaghi constants(void)
{
    terzaghi t;
    double bulk = young / (3 * (1 - 2 * nu)), g = young / (2 * (1 + nu));
    double phi = ratio / (1 + ratio);
    t.alpha = 1.0;
    t.m = 1 / (bulk + 4 * g / 3);
    t.storage = phi / fluid;
    t.c = (k / gamma_w) / (t.storage + t.alpha * t.alpha * t.m);
    t.p0 = t.alpha * t.m * q / (t.storage + t.alpha * t.alpha * t.m);
    return t;
}

static double series_pressure(const terzaghi *t, double z, double time)
{
    double sum = 0;
    for (int n = 1; n <= 2000; n++) {
        double j = 2 * n - 1;
        sum += (n % 2 ? 1.0 : -1.0) / j * cos(j * M_PI * z / (2 * h)) *
               exp(-j * j * M_PI * M_PI * t->c * time / (4 * h * h));
    }
    return 4 * t->p0 / M_PI * sum;
}

static double degree(const terzaghi *t, double time)
{
    double sum = 0;
    for (int n = 1; n <= 2000; n++) {
        double j = 2 * n - 1;
        sum += exp(-j * j * M_PI * M_PI * t->c * time / (4 * h * h)) / (j * j);
    }
    return 1 - 8 / (M_PI * M_PI) * sum;
}

int main(void)
{
    terzaghi t = constants();
    double t_half = 0.1967 * h * h / t.c, t_ninety = 0.8481 * h * h / t.c;
    test_error_bound("series check: U(0.1967 h^2/c) - 0.5", degree(&t, t_half) - 0.5, 2e-4);
    test_error_bound("series check: U(0.8481 h^2/c) - 0.9", degree(&t, t_ninety) - 0.9, 2e-4);
    const char *deck = test_path("terzaghi.inp");
    FILE *f = fopen(deck, "w");
    test_grid g = {.nx = 1, .ny = ny, .width = 0.05, .height = h, .grade_y = 0.2,
                   .first_node = 1, .first_element = 1, .type = "CPE4P", .elset = "SOIL"};
    test_write_grid(f, &g);
    fprintf(f, "*ELSET, ELSET=TOPFACE\n%d\n", ny);
    fprintf(f, "*SOLID SECTION, ELSET=SOIL, MATERIAL=CLAY\n1.0\n*MATERIAL, NAME=CLAY\n"
               "*ELASTIC\n%g, %g\n*PERMEABILITY, SPECIFIC=%g\n%g\n*POROUS BULK MODULI\n, %g\n"
               "*INITIAL CONDITIONS, TYPE=RATIO\nALLNODES, %g\n",
            young, nu, gamma_w, k, fluid, ratio);
    double tiny = 1e-6 * t_half;
    fprintf(f, "*BOUNDARY\nLEFT, 1, 1\nRIGHT, 1, 1\nBOTTOM, 2, 2\n");
    fprintf(f, "*STEP, NAME=load, AMPLITUDE=STEP\n*SOILS, CONSOLIDATION\n%.9g, %.9g\n"
               "*BOUNDARY\nTOP, 8, 8, 0.0\n*DLOAD\nTOPFACE, P3, %g\n*END STEP\n",
            tiny, tiny, q);
    fprintf(f, "*STEP, NAME=to-U50, INC=1000\n*SOILS, CONSOLIDATION, UTOL=%g\n%.9g, %.9g, %.9g, %.9g\n"
               "*END STEP\n", 0.01 * q, 1e-4 * t_half, t_half - tiny, 1e-9 * t_half, 0.01 * t_half);
    fprintf(f, "*STEP, NAME=to-U90, INC=1000\n*SOILS, CONSOLIDATION, UTOL=%g\n%.9g, %.9g, %.9g, %.9g\n"
               "*END STEP\n", 0.01 * q, 0.01 * t_half, t_ninety - t_half, 1e-9 * t_half, 0.01 * t_half);
    fclose(f);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    ppcz_model *model;
    ppcz_analysis *analysis;
    /* check at the end of steps 2 and 3 via the increment callback */
    measured got = {{0, 0}, {0, 0}, {0, 0}, 0};
    options.on_increment = check;
    options.user = &got;
    CHECK(test_run(deck, &options, &model, &analysis) == 0);
    for (int k2 = 0; k2 < 2; k2++) {
        char name[128];
        snprintf(name, sizeof name, "Terzaghi U=%s: pore pressure, max |p - series| / p0",
                 k2 ? "0.9" : "0.5");
        test_error_bound(name, got.p_error[k2], 0.01);
        snprintf(name, sizeof name, "Terzaghi U=%s: settlement, |s - series| / (s - s0)",
                 k2 ? "0.9" : "0.5");
        test_error_bound(name, got.s_error[k2], 0.01);
    }
    CHECK(got.seen == 2);
    printf("Terzaghi: c = %.4e m^2/s, p0 = %.4e Pa, %d increments, %d Newton iterations\n",
           t.c, t.p0, analysis ? ppcz_analysis_increment(analysis) : 0,
           analysis ? ppcz_analysis_newton_iterations(analysis) : 0);
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    return test_summary();
}

/* At the end of steps 2 and 3: compare along the left edge (nodes 1 + 2 j). */
static void check(const ppcz_analysis *a, void *user)
{
    measured *got = user;
    int step = ppcz_analysis_step(a);
    if (step < 2)
        return;
    terzaghi t = constants();
    double period = step == 2 ? 0.1967 * h * h / t.c : 0.8481 * h * h / t.c;
    if (fabs(ppcz_analysis_time(a) - period) > 1e-6 * period)
        return;
    test_grid g = {.nx = 1, .ny = ny, .width = 0.05, .height = h, .grade_y = 0.2,
                   .first_node = 1};
    double time = ppcz_analysis_time(a), worst = 0;
    for (int j = 0; j <= ny; j++) {
        int row = 2 * j; /* nodes were written in order, so row = id - 1 */
        double z = test_grid_y(&g, j);
        double p = ppcz_analysis_node_value(a, row, 8);
        worst = fmax(worst, fabs(p - series_pressure(&t, z, time)) / t.p0);
    }
    double s0 = t.m * (q - t.alpha * t.p0) * h;
    double s_series = s0 + t.alpha * t.m * t.p0 * h * degree(&t, time);
    double s = -ppcz_analysis_node_value(a, 2 * ny, 2);
    got->p_error[step - 2] = worst;
    got->s_error[step - 2] = fabs(s - s_series) / (s_series - s0);
    got->time[step - 2] = time;
    got->seen++;
}
