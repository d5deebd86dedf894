/* t07-paper-decks: the shipped paper scenes build, with counts of the paper's
 * order, and the time each takes is printed (a benchmark, not a timed test).
 * Paper: field 49,985 quads / 99,548 PPCZ; validation 48,269 / 98,188. */
#include "prep_test_util.h"

#include "ppcz_clock.h"

static long header_number(const char *deck, const char *label)
{
    const char *at = deck ? strstr(deck, label) : NULL;
    return at ? strtol(at + strlen(label), NULL, 10) : -1;
}

static void paper_deck(const char *name, long paper_quads, long paper_cohesive)
{
    char command[512], deck_path[256];
    snprintf(deck_path, sizeof deck_path, PPCZ_TEST_DIR "%s.inp", name);
    snprintf(command, sizeof command, PPCZ_PREP_BIN " decks/%s.ini -o %s > " PPCZ_TEST_DIR "%s.out",
             name, deck_path, name);
    double t0 = ppcz_clock_seconds();
    int rc = system(command);
    double seconds = ppcz_clock_seconds() - t0;
    CHECK_MSG(rc == 0, name);
    char *deck = read_text(deck_path, NULL);
    long quads = header_number(deck, "** quads: "), cohesive = header_number(deck, "** cohesive elements: ");
    printf("     %s: %ld quads (paper %ld), %ld cohesive (paper %ld), built in %.1f s\n", name, quads,
           paper_quads, cohesive, paper_cohesive, seconds);
    char what[128];
    snprintf(what, sizeof what, "%s quads / paper - 1", name);
    test_error_bound(what, (double)quads / paper_quads - 1, 0.05);
    snprintf(what, sizeof what, "%s cohesive / paper - 1", name);
    test_error_bound(what, (double)cohesive / paper_cohesive - 1, 0.05);
    free(deck);
    remove(deck_path);
}

int main(void)
{
    paper_deck("field", 49985, 99548);
    paper_deck("validation", 48269, 98188);
    return test_summary();
}
