/* t12-coupled-leakoff: injection into a line of 14-dof PPCZ elements in a
 * CPE4P bulk, leaking off into the formation, drained far boundaries: the
 * fluid balance injected = fracture + bulk storage + drained closes to 1e-6,
 * with every part present; and ppcz-run prints the same balance.  With the
 * fracture fluid held at p0 at the node next to the injection (an outlet, as
 * boundary.fracture_outlet writes at a specimen's faces) the fluid leaving
 * there is vented, not drained: injected = fracture + leaked off + vented
 * on the fracture's side. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ppcz_uel.h"
#include "test_decks.h"
#include "test_report.h"

/* The coupled crack deck; with an outlet at the fluid node next to the injection when asked:
 * most of the injection then leaves there.  The element runs nodal points with a width per
 * point (JPROPS 2, 1): on these 8 coarse cells the default Gauss scheme turns the leak-off
 * negative (docs/uel.md), which the balance below refuses.  For measurements, not for make
 * check: T12_REFINE=r divides the cells by r, T12_SCHEME=verified gives the element its
 * defaults (Gauss points, the element-opening conductance). */
static const char *write_deck(const char *name, int outlet)
{
    static double xs[512], ys[512];
    const char *refine = getenv("T12_REFINE"), *scheme = getenv("T12_SCHEME");
    int r = refine && atoi(refine) > 0 && atoi(refine) <= 32 ? atoi(refine) : 1;
    static const int nodal[2] = {PPCZ_INTEGRATION_NODAL, PPCZ_CONDUCTANCE_POINT};
    int gauss = scheme && strcmp(scheme, "verified") == 0;
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 8 * r, .bulk_type = "CPE4P", .coupled = 1,
                    .integer_properties = gauss ? 0 : 2};
    c.nx = test_graded_lines(0.5 / r, 8 * r, 1.4, 20.0, xs, 512);
    c.ny = test_graded_lines(0.25 / r, 0, 1.4, 20.0, ys, 512);
    const char *deck = test_path(name);
    FILE *f = fopen(deck, "w");
    test_write_crack_mesh(f, &c);
    if (outlet)
        fprintf(f, "*NSET, NSET=OUTLET\n%d\n*BOUNDARY\nOUTLET, 8, 8, 0.0\n",
                TEST_FLUID_BASE + 1);
    test_write_coupled_injection(f, 1e12, 5.0, 0.5, 10, gauss ? NULL : nodal);
    fclose(f);
    return deck;
}

/* Run the deck in process and through ppcz-run; check both balances and
 * what each says of the vented volume. */
static void check_case(const char *name, int outlet)
{
    char inp[64], h5[64];
    snprintf(inp, sizeof inp, "%s.inp", name);
    snprintf(h5, sizeof h5, "%s.h5", name);
    const char *deck = write_deck(inp, outlet);
    ppcz_model *model;
    ppcz_analysis *analysis;
    CHECK(test_run_quiet(deck, &model, &analysis) == 0);
    if (analysis) {
        ppcz_volumes v;
        ppcz_analysis_volumes(analysis, &v);
        printf("%s: injected %.6e = fracture %.6e + bulk storage %.6e + drained %.6e + vented "
               "%.6e (leak-off %.6e)\n", name, v.injected, v.fracture, v.bulk_storage,
               v.drained, v.vented, v.leakoff);
        CHECK(fabs(v.injected - 2.5e-4) < 1e-12);
        CHECK(v.fracture > 0 && v.bulk_storage != 0 && v.leakoff > 0);
        if (outlet) {
            CHECK_MSG(v.vented > 0.01 * v.injected, "a part of the injection vents at the outlet");
            test_error_bound("outlet: injected = fracture + leaked off + vented (relative)",
                             (v.injected - v.fracture - v.leakoff - v.vented) / v.injected, 1e-6);
        } else {
            CHECK_MSG(v.vented == 0, "nothing vents without an outlet");
        }
        char what[96];
        snprintf(what, sizeof what, "%s: mass balance (relative)", name);
        test_error_bound(what, ppcz_volumes_balance_error(&v), 1e-6);
    }
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    char arguments[1024], message[16384];
    snprintf(arguments, sizeof arguments, "%s -o %s", deck, test_path(h5));
    CHECK(test_run_program(arguments, message, sizeof message) == 0);
    const char *balance = strstr(message, "relative error ");
    CHECK(balance != NULL);
    if (balance)
        test_error_bound("ppcz-run's printed mass balance",
                         atof(balance + strlen("relative error ")), 1e-6);
    CHECK_MSG((strstr(message, " + vented at the outlet ") != NULL) == outlet,
              "ppcz-run names the vented volume when there is an outlet, only then");
}

int main(void)
{
    check_case("coupled-leakoff", 0);
    check_case("coupled-outlet", 1);
    return test_summary();
}
