/* t31-prep-native: `ppcz-prep --deck-format native` writes the demo specimen
 * (cut down: 5 mm cells, 20 ms of injection) with COH2D4P elements and
 * Abaqus's cohesive keywords, no *USER ELEMENT and no *UEL PROPERTY; ppcz-run
 * gives it the result of the default user-element deck, every field of every
 * frame compared.  A scene with no native form (the 10-dof element form, a
 * chosen integration scheme) is refused naming the key, and an unknown
 * format is a usage error. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "results_compare.h"
#include "test_decks.h"
#include "test_report.h"

#ifndef PPCZ_PREP_PATH
#define PPCZ_PREP_PATH "build/bin/ppcz-prep"
#endif

static const char *cut_down = "--set mesh.size_m=0.005 --set injection.duration_s=0.02 "
                              "--set time.output_frequency=5";

/* ppcz-prep on the demo with extra arguments; its exit code, stderr in message. */
static int prep(const char *deck, const char *extra, char *message, size_t size)
{
    char arguments[2048];
    snprintf(arguments, sizeof arguments, "decks/demo.ini -o %s --quiet %s %s", deck, cut_down,
             extra);
    return test_run_tool(PPCZ_PREP_PATH, arguments, message, size);
}

/* Whether the file holds text. */
static int contains(const char *path, const char *text)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[4096];
    int found = 0;
    while (!found && fgets(line, sizeof line, f))
        found = strstr(line, text) != NULL;
    fclose(f);
    return found;
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    char message[8192], arguments[2048], decks[2][512], results[2][512];
    static const char *const format[2] = {"", "--deck-format native"};
    for (int k = 0; k < 2; k++) {
        snprintf(decks[k], sizeof decks[k], "%s", test_path(k ? "native.inp" : "user.inp"));
        snprintf(results[k], sizeof results[k], "%s", test_path(k ? "native.h5" : "user.h5"));
        int code = prep(decks[k], format[k], message, sizeof message);
        CHECK_MSG(code == 0, message);
        snprintf(arguments, sizeof arguments, "%s -o %s --quiet", decks[k], results[k]);
        code = test_run_program(arguments, message, sizeof message);
        CHECK_MSG(code == 0, message);
    }
    CHECK(contains(decks[1], "*ELEMENT, TYPE=COH2D4P, ELSET=COH_MATRIX"));
    CHECK(contains(decks[1], "*COHESIVE SECTION, ELSET=COH_MATRIX"));
    CHECK(contains(decks[1], "*GAP FLOW"));
    CHECK(!contains(decks[1], "*USER ELEMENT") && !contains(decks[1], "*UEL PROPERTY"));
    CHECK(contains(decks[0], "*USER ELEMENT") && !contains(decks[0], "COH2D4P"));
    results_difference d;
    CHECK(results_compare(results[0], results[1], &d) == 0);
    CHECK_MSG(d.mismatch[0] == '\0', d.mismatch);
    printf("demo (5 mm, 20 ms): %d frames, native deck against user-element deck: largest "
           "relative difference %.3e (%s)\n",
           d.frames, d.worst, d.where);
    CHECK(d.frames >= 3);
    char sdeg[64];
    snprintf(sdeg, sizeof sdeg, "/frames/%06d/SDEG", d.frames - 1);
    double damage = results_largest(results[1], sdeg, 0);
    printf("largest damage at the end: %.6g (the fracture softens)\n", damage);
    CHECK(damage > 0.5);
    test_error_bound("ppcz-prep native deck against its user-element deck", d.worst, 1e-12);

    /* no native form: refused by ppcz-prep, naming the key */
    const char *refused = test_path("refused.inp");
    int code = prep(refused, "--deck-format native --set cohesive.element_form=10", message,
                    sizeof message);
    printf("10-dof form: exit %d: %s", code, message);
    CHECK(code == 1 && strstr(message, "cohesive.element_form") != NULL);
    code = prep(refused, "--deck-format native --set cohesive.integration=nodal", message,
                sizeof message);
    printf("nodal integration: exit %d: %s", code, message);
    CHECK(code == 1 && strstr(message, "cohesive.integration") != NULL);
    code = prep(refused, "--deck-format abaqus", message, sizeof message);
    printf("unknown format: exit %d: %s", code, message);
    CHECK(code == 1 && strstr(message, "--deck-format") != NULL);
    return test_summary();
}
