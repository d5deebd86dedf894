/* t09-deck-parameters: a scene with a wellbore gets, right after the deck's
 * comment header and before *NODE, the *PARAMETER block that carries the
 * wellbore's centre and radius (common/ppcz_deck_names.h) with the scene's
 * values; a scene without a wellbore gets none.  The program is run, so the
 * block is checked in the deck as ppcz-run reads it. */
#include "prep_test_util.h"
#include "ppcz_deck_names.h"

#define DIR PPCZ_TEST_DIR

static const char *scene =
    "[domain]\nwidth_m = 0.1\nheight_m = 0.08\n"
    "[wellbore]\ndiameter_m = 0.0125\nx_m = 0.0123456789012\ny_m = -0.015\n"
    "[mesh]\nsize_m = 0.004\n"
    "[stress]\nsigma_H_mpa = 10\nsigma_h_mpa = 5\n";

static char *run_deck(const char *name, const char *extra)
{
    char command[1024], deck[256];
    snprintf(deck, sizeof deck, DIR "%s.inp", name);
    remove(deck);
    snprintf(command, sizeof command, PPCZ_PREP_BIN " " DIR "t09.ini -o %s --quiet %s", deck, extra);
    if (system(command) != 0)
        return NULL;
    return read_text(deck, NULL);
}

int main(void)
{
    CHECK(write_text(DIR "t09.ini", scene) == 0);
    char *deck = run_deck("t09-well", "");
    CHECK(deck != NULL);
    if (!deck)
        return test_summary();
    char expected[256];
    snprintf(expected, sizeof expected, "\n*PARAMETER\n%s = %.10g\n%s = %.10g\n%s = %.10g\n*NODE\n",
             PPCZ_PARAM_WELLBORE_X, 0.0123456789012, PPCZ_PARAM_WELLBORE_Y, -0.015,
             PPCZ_PARAM_WELLBORE_RADIUS, 0.00625);
    printf("     expected block:%.*s\n", (int)strlen(expected) - 7, expected);
    const char *block = strstr(deck, expected);
    CHECK_MSG(block, "the block with the scene's centre and radius, then *NODE");
    /* nothing but the ** header before it */
    int header_only = block != NULL;
    for (const char *line = deck; block && line <= block; line = strchr(line, '\n') + 1)
        header_only &= strncmp(line, "**", 2) == 0;
    CHECK_MSG(header_only, "the block follows the ** header directly");
    CHECK(strstr(deck, "\nwellbore_x = 0.0123456789\n")); /* %.10g: 10 digits */
    const char *again = block ? strstr(block + 2, "*PARAMETER") : NULL;
    CHECK_MSG(!again, "one *PARAMETER block");
    free(deck);

    /* The values follow --set like any other key. */
    deck = run_deck("t09-set", "--set wellbore.x_m=0 --set wellbore.diameter_m=0.02");
    CHECK(deck && strstr(deck, "*PARAMETER\nwellbore_x = 0\nwellbore_y = -0.015\n"
                               "wellbore_radius = 0.01\n*NODE\n"));
    free(deck);

    /* No wellbore, no block. */
    deck = run_deck("t09-none", "--set wellbore.diameter_m=0 --set injection.location=point");
    CHECK(deck && !strstr(deck, "*PARAMETER") && strstr(deck, "*NODE\n"));
    free(deck);
    return test_summary();
}
