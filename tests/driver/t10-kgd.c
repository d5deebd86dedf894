/* t10-kgd: KGD hydraulic fracture, viscosity dominated (K_m < 0.1) and
 * toughness dominated (K_m > 5), against the vertex solutions: half-length,
 * wellbore opening and net pressure within 3 %, mass balance within 1e-6. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "kgd_case.h"
#include "test_decks.h"
#include "test_report.h"

/* Experiment overrides (not used by make check): KGD_GAUSS, KGD_CONDUCTANCE,
 * KGD_ZETA, KGD_DTMAX, KGD_STRENGTH, KGD_GAP, KGD_PENALTY, KGD_VISCOSITY, KGD_LEAKOFF, KGD_CELL,
 * KGD_DOMAIN, KGD_DURATION, KGD_PATH, KGD_ONLY=M|K. */
static void overrides(kgd_case *c)
{
    if (getenv("KGD_GAUSS"))
        c->integration = atoi(getenv("KGD_GAUSS"));
    if (getenv("KGD_CONDUCTANCE"))
        c->conductance = atoi(getenv("KGD_CONDUCTANCE"));
    if (getenv("KGD_ZETA"))
        c->regularization = atof(getenv("KGD_ZETA"));
    if (getenv("KGD_DTMAX"))
        c->max_increment = atof(getenv("KGD_DTMAX"));
    if (getenv("KGD_STRENGTH"))
        c->strength = atof(getenv("KGD_STRENGTH"));
    if (getenv("KGD_GAP"))
        c->gap = atof(getenv("KGD_GAP"));
    if (getenv("KGD_LEAKOFF"))
        c->leakoff = atof(getenv("KGD_LEAKOFF"));
    if (getenv("KGD_VISCOSITY"))
        c->viscosity = atof(getenv("KGD_VISCOSITY"));
    if (getenv("KGD_DURATION"))
        c->duration = atof(getenv("KGD_DURATION"));
    if (getenv("KGD_PATH"))
        c->path_length = atof(getenv("KGD_PATH"));
    if (getenv("KGD_DOMAIN"))
        c->domain = atof(getenv("KGD_DOMAIN"));
    if (getenv("KGD_PENALTY"))
        c->penalty = atof(getenv("KGD_PENALTY"));
}

/* bound: the largest relative error of l, w0 and p0 accepted */
static void check(const char *label, kgd_case *c, const char *deck, double bound)
{
    overrides(c);
    kgd_result r;
    CHECK(kgd_run(c, deck, &r) == 0);
    printf("%s: K_m = %.3g, cell %.3g m, %d increments, %d iterations, %d cutbacks, %.1f s\n",
           label, r.toughness_number, c->cell, r.increments, r.iterations, r.cutbacks, r.seconds);
    printf("  traction-free tip at %.3f m, process zone front at %.3f m%s\n",
           r.traction_free_tip, r.process_zone_front,
           c->regime == KGD_TOUGHNESS ? " (half-length: the equivalent elastic crack)" : "");
    printf("  half-length %.4f m (ref %.4f), wellbore opening %.4e m (ref %.4e), net "
           "pressure %.4e Pa (ref %.4e)\n", r.length, r.length_ref, r.opening, r.opening_ref,
           r.pressure, r.pressure_ref);
    char name[128];
    CHECK_MSG(c->regime == KGD_VISCOSITY ? r.toughness_number < 0.1 : r.toughness_number > 5,
              "regime: K_m");
    snprintf(name, sizeof name, "%s: half-length (relative)", label);
    test_error_bound(name, r.length / r.length_ref - 1, bound);
    snprintf(name, sizeof name, "%s: wellbore opening (relative)", label);
    test_error_bound(name, r.opening / r.opening_ref - 1, bound);
    snprintf(name, sizeof name, "%s: net pressure (relative)", label);
    test_error_bound(name, r.pressure / r.pressure_ref - 1, bound);
    snprintf(name, sizeof name, "%s: mass balance (relative)", label);
    test_error_bound(name, r.balance_error, 1e-6);
}

int main(void)
{
    /* 31 and 20 cells per half-length (about 40 s and 20 s here on a shared
     * machine); make bench has the other meshes.  The M-vertex is within
     * 1.6 % there (1 % from 62 cells on), the K-vertex within 0.6 %: the
     * bounds are 3 % and the run-time target's 1 %. */
    double cell_m = getenv("KGD_CELL") ? atof(getenv("KGD_CELL")) : 0.5;
    double cell_k = getenv("KGD_CELL") ? atof(getenv("KGD_CELL")) : 1.0;
    const char *only = getenv("KGD_ONLY");
    if (!only || only[0] == 'M') {
        kgd_case m = kgd_viscosity_case(cell_m);
        m.gap = KGD_M_GAP;
        check("KGD M-vertex", &m, test_path("kgd-viscosity.inp"), 0.03);
    }
    if (!only || only[0] == 'K') {
        kgd_case k = kgd_toughness_case(cell_k);
        check("KGD K-vertex", &k, test_path("kgd-toughness.inp"), 0.01);
    }
    return test_summary();
}
