/* t11-reference-decks: the decks ppcz-prep writes from the scenes of decks/
 * are byte for byte the reference ones (their SHA-256 in
 * tests/prep/reference-decks.sha256), so that a change meant to leave the
 * decks alone is checked to, and one meant to change them shows which.
 * After an intended change, regenerate the sums with
 *     build/bin/ppcz-prep decks/NAME.ini -o NAME.inp; sha256sum NAME.inp
 * and say in the commit what changed in the decks and why. */
#include "prep_test_util.h"

#define REFERENCE "tests/prep/reference-decks.sha256"

/* The reference sum of NAME.inp, or "" when the file lists none. */
static void reference_sum(const char *name, char sum[65])
{
    char wanted[128];
    snprintf(wanted, sizeof wanted, "%s.inp", name);
    sum[0] = '\0';
    FILE *f = fopen(REFERENCE, "r");
    if (!f)
        return;
    char line[256], listed[65], file[128];
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "%64s %127s", listed, file) == 2 && strcmp(file, wanted) == 0)
            strcpy(sum, listed);
    fclose(f);
}

static void check_deck(const char *name)
{
    char command[1024], deck[512], sum[65] = "", expected[65];
    snprintf(deck, sizeof deck, "%st11-%s.inp", PPCZ_TEST_DIR, name);
    snprintf(command, sizeof command, "%s decks/%s.ini -o %s > /dev/null", PPCZ_PREP_BIN, name,
             deck);
    int written = system(command) == 0;
    CHECK_MSG(written, name);
    snprintf(command, sizeof command, "sha256sum %s", deck);
    FILE *p = written ? popen(command, "r") : NULL;
    if (p) {
        if (fscanf(p, "%64s", sum) != 1)
            sum[0] = '\0';
        pclose(p);
    }
    reference_sum(name, expected);
    printf("%-11s %s (reference %s)\n", name, sum, expected[0] ? expected : "none");
    char what[128];
    snprintf(what, sizeof what, "decks/%s.ini: the deck is the reference one", name);
    CHECK_MSG(expected[0] && strcmp(sum, expected) == 0, what);
    remove(deck);
}

int main(void)
{
    const char *names[] = {"demo", "kgd", "sneddon", "field", "validation"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        check_deck(names[i]);
    return test_summary();
}
