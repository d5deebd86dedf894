/* t06-program: ppcz-prep end to end.  Same seed, byte-identical deck; another
 * seed, another deck; the deck has the element definition of the contract,
 * counts that agree with its header, only keywords of the driver's subset;
 * the 10-dof form writes CPE4; bad scenes exit non-zero naming the line and
 * leave no deck behind. */
#include "prep_test_util.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <sys/stat.h>
#include <unistd.h>

#define BIN PPCZ_PREP_BIN
#define DIR PPCZ_TEST_DIR

static const char *scene =
    "[domain]\nwidth_m = 0.1\nheight_m = 0.1\n"
    "[wellbore]\ndiameter_m = 0.01\n"
    "[mesh]\nmethod = structured\nsize_m = 0.002\n"
    "[packing]\nclasses_mm = 10-20, 5-10\nfraction = 0.4\nseed = 3\nmin_gap_mm = 1\n"
    "[stress]\nsigma_H_mpa = 15\nsigma_h_mpa = 5\npore_pressure_mpa = 1\n";

static int run(const char *args)
{
    char command[1024];
    snprintf(command, sizeof command, BIN " %s > " DIR "t06.out 2> " DIR "t06.err", args);
    return system(command);
}

static int stderr_has(const char *needle)
{
    char *err = read_text(DIR "t06.err", NULL);
    int ok = err && strstr(err, needle);
    if (!ok)
        printf("  stderr was: %s  expected: %s\n", err ? err : "(none)", needle);
    free(err);
    return ok;
}

/* The number after label in the header, e.g. "** quads: 123". */
static long header_number(const char *deck, const char *label)
{
    const char *at = strstr(deck, label);
    return at ? strtol(at + strlen(label), NULL, 10) : -1;
}

/* Count data lines of each *ELEMENT block of the given TYPE. */
static long element_lines(const char *deck, const char *type)
{
    long n = 0;
    char key[64];
    snprintf(key, sizeof key, "*ELEMENT, TYPE=%s,", type);
    for (const char *at = strstr(deck, key); at; at = strstr(at + 1, key)) {
        const char *line = strchr(at, '\n') + 1;
        while (*line && *line != '*') {
            n++;
            line = strchr(line, '\n') + 1;
        }
    }
    return n;
}

static int only_known_keywords(const char *deck)
{
    static const char *known[] = {"NODE", "ELEMENT", "NSET", "ELSET", "USER ELEMENT", "UEL PROPERTY",
                                  "SOLID SECTION", "MATERIAL", "ELASTIC", "PERMEABILITY",
                                  "POROUS BULK MODULI", "INITIAL CONDITIONS", "AMPLITUDE", "STEP",
                                  "STATIC", "GEOSTATIC", "SOILS", "BOUNDARY", "CFLOW", "DLOAD",
                                  "OUTPUT", "NODE OUTPUT", "ELEMENT OUTPUT", "INCLUDE", "END STEP",
                                  "PARAMETER"};
    int ok = 1;
    for (const char *line = deck; *line; line = strchr(line, '\n') + 1) {
        if (line[0] == '*' && line[1] != '*') {
            size_t len = strcspn(line + 1, ",\n");
            int found = 0;
            for (size_t k = 0; k < sizeof known / sizeof *known; k++)
                found |= strlen(known[k]) == len && strncmp(known[k], line + 1, len) == 0;
            if (!found) {
                printf("  unexpected keyword: %.*s\n", (int)len + 1, line);
                ok = 0;
            }
        }
        if (!strchr(line, '\n'))
            break;
    }
    return ok;
}

/* Long on purpose: the checks in the order a reader meets the feature, each
 * a few lines; named apart they would say no more. */
/* The 16 PROPS of the *UEL PROPERTY of elset in deck. */
static int uel_props(const char *deck, const char *elset, double p[16])
{
    char key[96];
    snprintf(key, sizeof key, "*UEL PROPERTY, ELSET=%s\n", elset);
    const char *at = strstr(deck, key);
    if (!at)
        return -1;
    at += strlen(key);
    for (int i = 0; i < 16; i++) {
        char *end;
        p[i] = strtod(at, &end);
        if (end == at)
            return -1;
        at = end + strspn(end, ", \n");
    }
    return 0;
}

/* Dmax from cohesive.residual_traction: a broken element keeps that share of
 * its strength at delta_f, 1 - Dmax = residual tn0^2 / (2 Kn GIc), so its
 * residual stiffness (1 - Dmax) Kn is the same at any penalty; an explicit
 * max_damage is written as given. */
static void check_damage_cap(void)
{
    const char *cases[3] = {"", "--set cohesive.penalty_factor=5000",
                            "--set cohesive.residual_traction=1e-2"};
    double residual_stiffness[3] = {0};
    for (int c = 0; c < 3; c++) {
        char args[256];
        snprintf(args, sizeof args, DIR "t06.ini -o " DIR "t06-cap.inp %s", cases[c]);
        CHECK(run(args) == 0);
        char *deck = read_text(DIR "t06-cap.inp", NULL);
        double p[16];
        CHECK(deck && uel_props(deck, "COH_MATRIX", p) == 0);
        free(deck);
        double r1 = p[2] * p[2] / (2 * p[0] * p[4]), r2 = p[3] * p[3] / (2 * p[1] * p[5]);
        double want = (c == 2 ? 1e-2 : 1e-3) * fmin(r1, r2);
        residual_stiffness[c] = (1 - p[15]) * p[0];
        printf("  %-38s Kn %.4g Pa/m, 1 - Dmax %.6g (rule %.6g), (1 - Dmax) Kn %.6g Pa/m\n",
               c ? cases[c] : "defaults", p[0], 1 - p[15], want, residual_stiffness[c]);
        CHECK(fabs((1 - p[15]) - want) <= 1e-9 * want + 4 * DBL_EPSILON); /* Dmax in double */
    }
    CHECK(fabs(residual_stiffness[1] / residual_stiffness[0] - 1) < 1e-6);
    CHECK(fabs(residual_stiffness[2] / residual_stiffness[0] - 10) < 1e-5);
    CHECK(run(DIR "t06.ini -o " DIR "t06-cap.inp --set cohesive.max_damage=0.999") == 0);
    char *deck = read_text(DIR "t06-cap.inp", NULL);
    double p[16];
    CHECK(deck && uel_props(deck, "COH_GRAVEL", p) == 0 && p[15] == 0.999);
    free(deck);
}

int main(void)
{
    CHECK(write_text(DIR "t06.ini", scene) == 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-a.inp") == 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-b.inp") == 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-c.inp --set packing.seed=4") == 0);
    size_t na = 0, nb = 0, nc = 0;
    char *a = read_text(DIR "t06-a.inp", &na), *b = read_text(DIR "t06-b.inp", &nb),
         *c = read_text(DIR "t06-c.inp", &nc);
    CHECK(a && b && c);
    if (!a || !b || !c)
        return test_summary();
    CHECK_MSG(na == nb && memcmp(a, b, na) == 0, "same seed: byte-identical decks");
    CHECK_MSG(na != nc || memcmp(a, c, na) != 0, "another seed: another deck");
    CHECK(strstr(a, "** scene: " DIR "t06.ini") && strstr(a, "seed 3"));
    CHECK(strstr(c, "seed 4"));
    CHECK(strstr(a, "*USER ELEMENT, NODES=6, TYPE=U1, PROPERTIES=16, COORDINATES=2, VARIABLES=8, UNSYMM\n"
                    "1, 2, 8\n5, 8\n*"));
    /* The *USER ELEMENT precedes the *ELEMENT that uses it. */
    CHECK(strstr(a, "*USER ELEMENT") < strstr(a, "*ELEMENT, TYPE=U1"));
    for (int k = 0; k < 3; k++) {
        const char *set[3] = {"COH_MATRIX", "COH_GRAVEL", "COH_INTERFACE"};
        char key[64];
        snprintf(key, sizeof key, "*UEL PROPERTY, ELSET=%s\n", set[k]);
        CHECK_MSG(strstr(a, key), key);
    }
    long quads = header_number(a, "** quads: "), cohesive = header_number(a, "** cohesive elements: ");
    long edges = header_number(a, "interior edges ");
    printf("     deck: %ld quads, %ld cohesive elements, %ld interior edges\n", quads, cohesive, edges);
    CHECK(quads > 1000 && quads == element_lines(a, "CPE4P"));
    /* plus one wellbore fluid element per wall face (the well, elset COH_WELLBORE) */
    long well = header_number(a, "** wellbore fluid elements (the well, not fractures): ");
    CHECK(well > 0 && cohesive + well == element_lines(a, "U1") && cohesive == edges);
    CHECK(strstr(a, "*UEL PROPERTY, ELSET=COH_WELLBORE\n") && strstr(a, "WELL_GHOSTS, 1, 2\n"));
    CHECK(only_known_keywords(a));
    CHECK(strstr(a, "*STEP, NAME=GEOSTATIC\n*GEOSTATIC\n") && strstr(a, "*SOILS, CONSOLIDATION"));
    CHECK(strstr(a, "*CFLOW\n") && strstr(a, "*INITIAL CONDITIONS, TYPE=STRESS\n"));
    CHECK(strstr(a, "*PERMEABILITY, SPECIFIC=9800\n"));
    /* Matrix 0.57e-3 um^2 (default, Table 1) = 5.586e-9 m/s with water. */
    CHECK(strstr(a, "*PERMEABILITY, SPECIFIC=9800\n5.586e-09\n"));
    /* Void ratio of porosity 0.1: 0.1111111111 */
    CHECK(strstr(a, "MATRIX_NODES, 0.1111111111\n"));
    free(a);
    free(b);
    free(c);

    /* The 10-dof form: CPE4 bulk, corners 1, 2. */
    CHECK(run(DIR "t06.ini -o " DIR "t06-d.inp --set cohesive.element_form=10") == 0);
    char *d = read_text(DIR "t06-d.inp", NULL);
    CHECK(d && strstr(d, "*ELEMENT, TYPE=CPE4, ELSET=MATRIX") && strstr(d, "UNSYMM\n1, 2\n5, 8\n"));
    CHECK(d && !strstr(d, "CPE4P") && !strstr(d, "*PERMEABILITY"));
    free(d);

    /* The element scheme: the nodal one is JPROPS(1) 2 (nodal), JPROPS(2) 1
     * (per point), after the 16 PROPS of every PPCZ property; the defaults
     * (Gauss, element opening), asked for or not, write no JPROPS. */
    CHECK(run(DIR "t06.ini -o " DIR "t06-s.inp --set cohesive.integration=nodal "
              "--set cohesive.conductance=point") == 0);
    char *sch = read_text(DIR "t06-s.inp", NULL);
    CHECK(sch && strstr(sch, "UNSYMM, I PROPERTIES=2\n"));
    const char *props = sch ? strstr(sch, "*UEL PROPERTY, ELSET=COH_MATRIX\n") : NULL;
    for (int line = 0; props && line < 3; line++) /* the keyword, 8 + 8 PROPS */
        props = strchr(props, '\n') ? strchr(props, '\n') + 1 : NULL;
    CHECK(props && !strncmp(props, "2, 1\n", 5));
    free(sch);
    CHECK(run(DIR "t06.ini -o " DIR "t06-g.inp --set cohesive.integration=gauss "
              "--set cohesive.conductance=element") == 0);
    char *asked = read_text(DIR "t06-g.inp", NULL);
    CHECK(asked && !strstr(asked, "I PROPERTIES"));
    free(asked);
    char *plain = read_text(DIR "t06-d.inp", NULL);
    CHECK(plain && !strstr(plain, "I PROPERTIES"));
    CHECK(plain && !strstr(plain, "FRACTURE_OUTLET"));
    free(plain);

    /* A fracture outlet: the fracture-fluid nodes on the outer boundary, as
     * many as the header says, held at p0 from the geostatic step on. */
    CHECK(run(DIR "t06.ini -o " DIR "t06-o.inp --set boundary.fracture_outlet=1") == 0);
    char *o = read_text(DIR "t06-o.inp", NULL);
    long outlet = o ? header_number(o, "** fracture outlet: ") : -1;
    const char *set = o ? strstr(o, "*NSET, NSET=FRACTURE_OUTLET\n") : NULL;
    long listed = 0, first = 0;
    for (const char *line = set ? strchr(set, '\n') + 1 : ""; *line && *line != '*';
         line = strchr(line, '\n') + 1)
        for (const char *c = line; *c && *c != '\n'; c++)
            if (isdigit((unsigned char)*c) && (c == line || !isdigit((unsigned char)c[-1]))) {
                listed++;
                first = first ? first : strtol(c, NULL, 10);
            }
    long bulk = o ? header_number(o, "(bulk ") : -1;
    printf("fracture outlet: %ld nodes in the header, %ld listed, first %ld (bulk nodes %ld)\n",
           outlet, listed, first, bulk);
    /* 0.1 m at 2 mm: 49 interior grid lines end on each of the 4 sides */
    CHECK(outlet == 4 * 49 && listed == outlet && first > bulk);
    const char *geostatic = o ? strstr(o, "*STEP, NAME=GEOSTATIC") : NULL;
    const char *held = o ? strstr(o, "FRACTURE_OUTLET, 8, 8, 1000000\n") : NULL;
    CHECK(geostatic && held && held > geostatic && held < strstr(geostatic, "*END STEP"));
    free(o);

    /* Bad scenes: non-zero exit, the line named, no deck left behind. */
    CHECK(write_text(DIR "t06-bad.ini", "[domain]\nwidth_m = 0.1\nhieght_m = 0.1\n") == 0);
    unlink(DIR "t06-bad.inp");
    CHECK(run(DIR "t06-bad.ini -o " DIR "t06-bad.inp") != 0);
    CHECK(stderr_has("t06-bad.ini:3: unknown key 'domain.hieght_m'"));
    CHECK(access(DIR "t06-bad.inp", F_OK) != 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-bad.inp --set packing.fraction=0.9") != 0);
    CHECK(stderr_has("packing.fraction = 0.9 cannot be packed"));
    CHECK(access(DIR "t06-bad.inp", F_OK) != 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-bad.inp --set packing.fractoin=0.3") != 0);
    CHECK(stderr_has("unknown key 'packing.fractoin'"));
    CHECK(run(DIR "t06.ini -o " DIR "t06-bad.inp --geometry " DIR "no-such.geo") != 0);
    CHECK(stderr_has("no-such.geo: cannot open"));
    CHECK(run(DIR "t06.ini") != 0); /* nothing to write */
    /* A deck path that cannot be written: refused, nothing half-written. */
    CHECK(run(DIR "t06.ini -o " DIR "no-such-dir/x.inp") != 0);
    CHECK(stderr_has("cannot create the deck"));
    /* A pipe named as the deck is not renamed over: refused, left as it was. */
    unlink(DIR "t06-pipe.inp");
    CHECK(mkfifo(DIR "t06-pipe.inp", 0644) == 0);
    CHECK(run(DIR "t06.ini -o " DIR "t06-pipe.inp") != 0);
    CHECK(stderr_has("t06-pipe.inp exists and is not a regular file"));
    struct stat pipe_state;
    CHECK(stat(DIR "t06-pipe.inp", &pipe_state) == 0 && S_ISFIFO(pipe_state.st_mode));
    unlink(DIR "t06-pipe.inp");
    check_damage_cap();
    return test_summary();
}
