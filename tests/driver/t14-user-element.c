/* t14-user-element: the uel_ boundary.  The same deck run with the linked
 * element and with the element loaded from the shared library by --uel gives
 * the same result; a plugin that does not exist, or has no uel_, is bad input;
 * an element that rejects its properties (PNEWDT = PPCZ_UEL_FATAL) ends the run
 * with exit 1, the element's message naming it, and no result file. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "test_decks.h"
#include "test_report.h"

#ifndef PPCZ_UEL_SO
#define PPCZ_UEL_SO "build/lib/libppcz_uel.so"
#endif

static const char *write_deck(const char *name, double normal_stiffness)
{
    static double xs[64], ys[64];
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 4};
    c.nx = test_graded_lines(0.25, 4, 1.5, 4.0, xs, 64);
    c.ny = test_graded_lines(0.25, 0, 1.5, 4.0, ys, 64);
    const char *deck = test_path(name);
    FILE *f = fopen(deck, "w");
    test_write_crack_mesh(f, &c);
    fprintf(f, "*SOLID SECTION, ELSET=BULK, MATERIAL=ROCK\n1.0\n*MATERIAL, NAME=ROCK\n"
               "*ELASTIC\n1e10, 0.25\n*UEL PROPERTY, ELSET=CRACK\n%g, 1e13, 1e3, 1e3, 1e-3, "
               "1e-3, 2.0, 1e-3,\n1.0, 0.0, 0.0, 1e-6, 0.0, 1.0, 0.0, 1.0\n"
               "*STEP\n*STATIC\n0.5, 1.0\n*BOUNDARY\nXSYMM, 1, 1\nFAR_X, 1, 1\nFAR_Y, 2, 2\n"
               "FLUID, 8, 8, 1e6\n*END STEP\n", normal_stiffness);
    fclose(f);
    return deck;
}

static double opening_at_wellbore(const char *h5)
{
    hid_t file = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return NAN;
    double opening[4] = {NAN, NAN, NAN, NAN};
    hid_t set = H5Dopen2(file, "/frames/000002/OPENING", H5P_DEFAULT);
    if (set >= 0) {
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, opening);
        H5Dclose(set);
    }
    H5Fclose(file);
    return opening[0];
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    char message[8192], arguments[2048];
    const char *deck = write_deck("plugin.inp", 1e13);
    const char *linked = test_path("linked.h5"), *loaded = test_path("loaded.h5");
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet", deck, linked);
    CHECK(test_run_program(arguments, message, sizeof message) == 0);
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --uel %s", deck, loaded, PPCZ_UEL_SO);
    CHECK(test_run_program(arguments, message, sizeof message) == 0);
    double a = opening_at_wellbore(linked), b = opening_at_wellbore(loaded);
    printf("opening of the first element: linked %.9e m, --uel %.9e m\n", a, b);
    CHECK(a > 0 && a == b);
    /* a missing plugin and a library without uel_ */
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --uel /nonexistent/plugin.so", deck,
             loaded);
    CHECK(test_run_program(arguments, message, sizeof message) == 1);
    CHECK(strstr(message, "/nonexistent/plugin.so") != NULL);
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --uel libm.so.6", deck, loaded);
    CHECK(test_run_program(arguments, message, sizeof message) == 1);
    CHECK(strstr(message, "no symbol uel_") != NULL);
    /* an element that refuses its properties: a negative penalty stiffness */
    deck = write_deck("bad-property.inp", -1e13);
    const char *bad = test_path("bad-property.h5");
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet", deck, bad);
    CHECK(test_run_program(arguments, message, sizeof message) == 1);
    printf("fatal element error: %s", message);
    CHECK(strstr(message, "user element 3000000") != NULL);
    CHECK(strstr(message, "PROPS(1)") != NULL);
    CHECK_MSG(access(bad, F_OK) != 0, "no result file after a fatal element error");
    return test_summary();
}
