/* kgd_case.c: the KGD deck, its closed forms and the measurements. */
#include "kgd_case.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ppcz_uel.h"
#include "test_decks.h"

kgd_case kgd_viscosity_case(double cell)
{
    /* docs/verification: E = 30 GPa, nu = 0.25, Q0 = 1e-4 m^2/s, mu = 1e-3 Pa s, t = 100 s.
     * G_c = 0.05 J/m^2 gives K_m = 0.05; the strength makes the cohesive zone
     * E' G_c / tn0^2 about two cells long.  The plate reaches 800 m (40 l): at
     * 200 m its clamped edges raised the K-vertex pressure by 1.5 points.
     * g0 = 1 um here; the accuracy runs (t10, kgd-bench) use KGD_M_GAP. */
    kgd_case c = {.regime = KGD_VISCOSITY, .young = 30e9, .poisson = 0.25, .injection = 1e-4,
                  .viscosity = 1e-3, .fracture_energy = 0.05, .penalty = 1e12, .gap = 1e-6,
                  .duration = 100, .cell = cell, .path_length = 24, .domain = 800,
                  .tolerance = 1e-9};
    /* The scheme that converges on this case (docs/driver.md) is the
     * element's default, Gauss points with the element's mean opening as its
     * flow width: the deck writes no JPROPS (c.integration = c.conductance =
     * 0) unless an experiment asks for another.  Increments of at most cell x
     * 1 s/m, about ten while the tip (0.1 m/s at 100 s) crosses a cell. */
    c.max_increment = cell * 1.0;
    double e_plane = c.young / (1 - c.poisson * c.poisson);
    c.strength = sqrt(e_plane * c.fracture_energy / (2 * cell));
    return c;
}

kgd_case kgd_toughness_case(double cell)
{
    /* same rock and rate, K_Ic = 1 MPa m^0.5 (G_c = K_Ic^2 / E'), mu = 1e-8 Pa s:
     * K_m = 22.7.  The closed form is the limit mu -> 0; at the verification
     * notes' mu = 1e-6 (K_m = 7.2) the fluid's own pressure drop keeps p0 about
     * 1.6 % above it whatever the mesh (docs/accuracy.md, "K-vertex"). */
    kgd_case c = kgd_viscosity_case(cell);
    c.regime = KGD_TOUGHNESS;
    c.viscosity = 1e-8;
    double e_plane = c.young / (1 - c.poisson * c.poisson);
    c.fracture_energy = 1e12 / e_plane;
    c.strength = sqrt(e_plane * c.fracture_energy / (4 * cell)); /* zone about 4 cells */
    c.path_length = 30;
    return c;
}

static void references(const kgd_case *c, kgd_result *r)
{
    double e = c->young / (1 - c->poisson * c->poisson), mu = 12 * c->viscosity;
    double q = c->injection, t = c->duration;
    double k_ic = sqrt(e * c->fracture_energy), k = 4 * sqrt(2 / M_PI) * k_ic;
    r->toughness_number = k * pow(e * e * e * mu * q, -0.25);
    if (c->regime == KGD_VISCOSITY) {
        r->length_ref = 0.6152 * pow(e * q * q * q * pow(t, 4) / mu, 1.0 / 6);
        r->opening_ref = 1.1265 * pow(mu * q * q * q * t * t / e, 1.0 / 6);
        r->pressure_ref = 0.544 * pow(mu * e * e / t, 1.0 / 3);
    } else {
        r->length_ref = 0.9324 * pow(e * q * t / k, 2.0 / 3);
        r->opening_ref = 0.6828 * pow(k * k * q * t / (e * e), 1.0 / 3);
        r->pressure_ref = 0.1831 * pow(pow(k, 4) / (e * q * t), 1.0 / 3);
    }
}

static int write_deck(const kgd_case *c, const char *path, test_crack *crack, double *xs,
                      double *ys)
{
    int path_cells = (int)lround(c->path_length / c->cell);
    crack->xs = xs;
    crack->nx = test_graded_lines(c->cell, path_cells, 1.25, c->domain, xs, 1024);
    crack->ys = ys;
    crack->ny = test_graded_lines(0.5 * c->cell, 0, 1.25, c->domain, ys, 1024);
    crack->path_cells = path_cells;
    int jprops = c->integration != 0 || c->conductance != 0; /* else the defaults */
    crack->integer_properties = jprops ? 2 : 0;
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "*HEADING\nKGD %s-dominated, cell %g m\n",
            c->regime == KGD_VISCOSITY ? "viscosity" : "toughness", c->cell);
    test_write_crack_mesh(f, crack);
    fprintf(f, "*SOLID SECTION, ELSET=BULK, MATERIAL=ROCK\n1.0\n*MATERIAL, NAME=ROCK\n"
               "*ELASTIC\n%.9g, %.9g\n", c->young, c->poisson);
    /* Kn, Ks, tn0, ts0, GIc, GIIc, eta, mu, n', ct, cb, g0, zeta, thick, p_far, Dmax */
    fprintf(f, "*UEL PROPERTY, ELSET=CRACK\n%.9g, %.9g, %.9g, %.9g, %.9g, %.9g, 2.0, %.9g,\n"
               "1.0, %.9g, %.9g, %.9g, %.9g, 1.0, 0.0, 1.0\n",
            c->penalty, c->penalty, c->strength, c->strength, c->fracture_energy,
            c->fracture_energy, c->viscosity, c->leakoff, c->leakoff, c->gap, c->regularization);
    if (jprops)
        fprintf(f, "%d, %d\n", c->integration, c->conductance);
    fprintf(f, "*BOUNDARY\nXSYMM, 1, 1\nFAR_X, 1, 2\nFAR_Y, 1, 2\n");
    fprintf(f, "*STEP, NAME=inject, INC=100000, AMPLITUDE=STEP\n*SOILS, CONSOLIDATION, UTOL=1e9\n"
               "%.9g, %.9g, %.9g, %.9g\n", 1e-3, c->duration, 1e-9, c->max_increment);
    fprintf(f, "*CONTROLS, PARAMETERS=FIELD, FIELD=PORE FLUID\n%.3g, 1e-3\n", c->tolerance);
    fprintf(f, "*CONTROLS, PARAMETERS=FIELD, FIELD=DISPLACEMENT\n%.3g, 1e-3\n",
            getenv("KGD_FORCE_TOL") ? atof(getenv("KGD_FORCE_TOL")) : 5e-3);
    fprintf(f, "*CFLOW\nINJECT, , %.9g\n*OUTPUT, FIELD, FREQUENCY=0\n*END STEP\n",
            0.5 * c->injection);
    return fclose(f);
}

/* Position where the opening profile falls to `level`, interpolated linearly
 * between the last node above it and the next. */
static double front_at(const double *x, const double *w, int n, double level)
{
    int last = -1;
    for (int i = 0; i < n; i++)
        if (w[i] > level)
            last = i;
    if (last < 0)
        return 0.0;
    if (last + 1 >= n)
        return x[n - 1];
    return x[last] + (w[last] - level) / (w[last] - w[last + 1]) * (x[last + 1] - x[last]);
}

/* The half-length of the elastic crack whose opening the body of the fracture
 * has: a least-squares fit of w^2 = w0^2 (1 - x^2/l^2), the K-vertex profile,
 * over the nodes up to 0.8 of the traction-free tip.  A cohesive crack is
 * compared with LEFM through this equivalent crack: its traction-free tip
 * lies behind the LEFM tip and its process-zone front ahead of it. */
static double equivalent_elastic_length(const double *x, const double *w, int n, double tip)
{
    double s1 = 0, sx = 0, sxx = 0, sy = 0, sxy = 0;
    for (int i = 0; i < n; i++) {
        if (x[i] > 0.8 * tip || w[i] <= 0)
            continue;
        double x2 = x[i] * x[i], y = w[i] * w[i];
        s1 += 1; sx += x2; sxx += x2 * x2; sy += y; sxy += x2 * y;
    }
    double det = s1 * sxx - sx * sx;
    if (s1 < 3 || det <= 0)
        return 0.0;
    double a = (sxx * sy - sx * sxy) / det, slope = (s1 * sxy - sx * sy) / det;
    return a > 0 && slope < 0 ? sqrt(-a / slope) : 0.0;
}

/* The fracture tip: the traction-free tip, where the opening reaches the
 * fully-broken separation 2 G_c / tn0 of the linear softening law (behind it
 * the faces carry no cohesive traction).  The process zone extends about
 * E' G_c / tn0^2 further. */
static double tip_of(const kgd_case *c, const double *x, const double *w, int n)
{
    return front_at(x, w, n, 2 * c->fracture_energy / c->strength);
}

int kgd_run(const kgd_case *c, const char *deck_path, kgd_result *r)
{
    static double xs[1025], ys[1025];
    test_crack crack = {0}; /* bulk_type and coupled unset: their defaults */
    *r = (kgd_result){0};
    references(c, r);
    if (write_deck(c, deck_path, &crack, xs, ys) != 0)
        return -1;
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    options.max_cutbacks = 8;
    options.uel_plugin = getenv("PPCZ_TEST_UEL"); /* diagnosis: another element build */
    ppcz_model *model;
    ppcz_analysis *analysis;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    r->status = test_run(deck_path, &options, &model, &analysis);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    r->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    if (analysis) {
        double w[1025] = {0}, x[1025] = {0};
        int n = crack.path_cells + 1;
        for (int i = 0; i < n; i++) {
            int top = ppcz_model_node_row(model, test_crack_upper(&crack, i, 0));
            int bottom = ppcz_model_node_row(model, test_crack_lower(&crack, i, 0));
            w[i] = ppcz_analysis_node_value(analysis, top, 2) -
                   ppcz_analysis_node_value(analysis, bottom, 2);
            x[i] = xs[i];
        }
        if (getenv("KGD_PROFILE")) /* diagnosis: x, opening, fluid pressure */
            for (int i = 0; i < n; i++)
                printf("profile %8.3f %.5e %.5e\n", x[i], w[i],
                       ppcz_analysis_node_value(
                           analysis, ppcz_model_node_row(model, TEST_FLUID_BASE + i), 8));
        r->opening = w[0];
        r->pressure = ppcz_analysis_node_value(
            analysis, ppcz_model_node_row(model, TEST_FLUID_BASE), 8);
        r->traction_free_tip = tip_of(c, x, w, n);
        r->length = c->regime == KGD_TOUGHNESS
                        ? equivalent_elastic_length(x, w, n, r->traction_free_tip)
                        : r->traction_free_tip;
        r->process_zone_front = front_at(x, w, n, c->strength / c->penalty);
        ppcz_volumes v;
        ppcz_analysis_volumes(analysis, &v);
        r->balance_error = ppcz_volumes_balance_error(&v);
        r->iterations = ppcz_analysis_newton_iterations(analysis);
        r->cutbacks = ppcz_analysis_cutbacks(analysis);
        r->increments = ppcz_analysis_increment(analysis);
        r->dofs = ppcz_analysis_dof_count(analysis);
    }
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    return r->status;
}
