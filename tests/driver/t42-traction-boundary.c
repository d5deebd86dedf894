/* t42-traction-boundary: `boundary.mechanical = traction` loads the four faces
 * with the in-situ total stress instead of holding them on rollers.  On a
 * homogeneous poroelastic block (pore pressure 3 MPa, so total and effective
 * stress differ) the initial state must be in equilibrium: after the
 * GEOSTATIC step nothing moves, with either boundary, while the same deck
 * with its face loads taken out moves by about sigma / E times the block.
 * Every outer face carries sigma_H (x faces) or sigma_h (y faces); the cut-down
 * demo with cohesive elements runs to the end with traction; a sigma_H at an
 * angle to the faces is refused naming the key. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "results_compare.h"
#include "test_decks.h"
#include "test_report.h"

#ifndef PPCZ_PREP_PATH
#define PPCZ_PREP_PATH "build/bin/ppcz-prep"
#endif

/* 40 mm block, 4 mm cells: 10 faces a side */
static const char *block = "--set domain.width_m=0.04 --set domain.height_m=0.04 "
                           "--set mesh.size_m=0.004 --set injection.duration_s=0.02 "
                           "--set stress.pore_pressure_mpa=3 --set stress.sigma_H_mpa=13 "
                           "--set stress.sigma_h_mpa=8";

static int prep(const char *deck, const char *extra, char *message, size_t size)
{
    char arguments[2048];
    snprintf(arguments, sizeof arguments, "decks/demo.ini -o %s --quiet %s %s", deck, block, extra);
    return test_run_tool(PPCZ_PREP_PATH, arguments, message, size);
}

static int solve(const char *deck, const char *h5, char *message, size_t size)
{
    char arguments[2048];
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet", deck, h5);
    return test_run_program(arguments, message, size);
}

/* The largest in-plane displacement after the GEOSTATIC step (frame 1). */
static double moved_after_geostatic(const char *h5)
{
    return results_largest(h5, "/frames/000001/U", 2);
}

/* The face loads of the deck's "outer faces" block: count, and how many carry
 * sigma_H and sigma_h (Pa); with `strip`, a copy without that block. */
static int outer_loads(const char *deck, const char *strip, int *sigma_H, int *sigma_h)
{
    FILE *f = fopen(deck, "r"), *out = strip ? fopen(strip, "w") : NULL;
    if (!f || (strip && !out)) {
        if (f)
            fclose(f);
        return -1;
    }
    char line[512];
    int inside = 0, count = 0;
    *sigma_H = *sigma_h = 0;
    while (fgets(line, sizeof line, f)) {
        if (strstr(line, "** outer faces"))
            inside = 1;
        else if (inside && line[0] == '*' && line[1] != '*' && strncmp(line, "*DLOAD", 6) != 0)
            inside = 0;
        if (inside && line[0] != '*') {
            int element, face;
            double p;
            if (sscanf(line, "%d, P%d, %lf", &element, &face, &p) == 3) {
                count++;
                *sigma_H += fabs(p - 13e6) < 1e-3;
                *sigma_h += fabs(p - 8e6) < 1e-3;
            }
        }
        if (out && !inside)
            fputs(line, out);
    }
    fclose(f);
    if (out)
        fclose(out);
    return count;
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    char message[8192];
    const char *homogeneous = "--set packing.fraction=0 --set cohesive.insertion=none "
                              "--set injection.location=point";
    static const char *const mode[2] = {"rollers", "traction"};
    double moved[2] = {NAN, NAN};
    for (int k = 0; k < 2; k++) {
        char deck[512], h5[512], extra[512];
        snprintf(deck, sizeof deck, "%s", test_path(k ? "traction.inp" : "rollers.inp"));
        snprintf(h5, sizeof h5, "%s", test_path(k ? "traction.h5" : "rollers.h5"));
        snprintf(extra, sizeof extra, "%s --set boundary.mechanical=%s", homogeneous, mode[k]);
        CHECK_MSG(prep(deck, extra, message, sizeof message) == 0, message);
        CHECK_MSG(solve(deck, h5, message, sizeof message) == 0, message);
        moved[k] = moved_after_geostatic(h5);
        printf("homogeneous block, %s: largest displacement after GEOSTATIC %.3e m\n", mode[k], moved[k]);
    }
    test_error_bound("rollers: displacement from the balanced initial state (m)", moved[0], 1e-13);
    test_error_bound("traction: displacement from the balanced initial state (m)", moved[1], 1e-13);

    /* every outer face loaded, by the normal stress of its side */
    int sigma_H = 0, sigma_h = 0;
    const char *stripped = test_path("traction-unloaded.inp");
    int count = outer_loads(test_path("traction.inp"), stripped, &sigma_H, &sigma_h);
    printf("outer face loads: %d (sigma_H %d, sigma_h %d)\n", count, sigma_H, sigma_h);
    CHECK(count == 40 && sigma_H == 20 && sigma_h == 20);
    CHECK(outer_loads(test_path("rollers.inp"), NULL, &sigma_H, &sigma_h) == 0);
    /* the check can fail: without the face loads the block expands */
    const char *unloaded = test_path("traction-unloaded.h5");
    CHECK_MSG(solve(stripped, unloaded, message, sizeof message) == 0, message);
    double free_expansion = moved_after_geostatic(unloaded);
    printf("the same deck without its face loads: largest displacement %.3e m\n", free_expansion);
    CHECK(free_expansion > 1e-7);

    /* the cut-down demo, gravel and cohesive elements, runs to the end */
    const char *demo = test_path("demo-traction.inp");
    CHECK_MSG(prep(demo, "--set boundary.mechanical=traction", message, sizeof message) == 0, message);
    char command[2048], log[512];
    snprintf(log, sizeof log, "%s", test_path("demo-traction.log"));
    snprintf(command, sizeof command, "%s %s -o %s > %s 2>&1", PPCZ_RUN_PATH, demo,
             test_path("demo-traction.h5"), log);
    int code = system(command);
    code = code != -1 && WIFEXITED(code) ? WEXITSTATUS(code) : -1;
    CHECK(code == 0);
    double relative = NAN;
    FILE *f = fopen(log, "r");
    while (f && fgets(message, sizeof message, f)) {
        const char *balance = strstr(message, "relative error");
        if (strncmp(message, "mass balance", 12) == 0 && balance)
            relative = fabs(atof(balance + strlen("relative error")));
    }
    if (f)
        fclose(f);
    printf("demo with traction: exit %d, mass balance relative error %.3e\n", code, relative);
    test_error_bound("demo with traction: mass balance relative error", relative, 1e-9);

    /* shear on the faces is not what a pressure load carries */
    code = prep(test_path("refused.inp"), "--set boundary.mechanical=traction "
                "--set stress.sigma_H_azimuth_deg=30", message, sizeof message);
    printf("sigma_H at 30 degrees: exit %d: %s", code, message);
    CHECK(code == 1 && strstr(message, "boundary.mechanical") != NULL);
    return test_summary();
}
