/* t02-packing: gravel packing.  Area fractions of 34 % (uniform diameters,
 * the validation grading) and 62 % and 65 % (Fuller-Walraven, the field
 * classes) are met within 1 percentage point for three seeds each, with no
 * overlap, inside the domain, outside the wellbore; the same seed gives the
 * same specimen; a fraction that cannot be packed is refused by name. */
#include "prep_test_util.h"

#include <math.h>

/* Smallest clearance (centre distance minus both radii minus the gap) over
 * all pairs, walls and wellbore: >= 0 when the packing is valid. */
static double worst_clearance(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *p)
{
    double worst = 1e300, rw = 0.5 * s->wellbore_diameter;
    /* bucket by x to keep the pair loop short */
    for (int i = 0; i < p->count; i++) {
        const struct ppcz_prep_gravel *a = &p->gravels[i];
        worst = fmin(worst, 0.5 * s->width - fabs(a->x) - a->radius);
        worst = fmin(worst, 0.5 * s->height - fabs(a->y) - a->radius);
        if (rw > 0)
            worst = fmin(worst, hypot(a->x - s->wellbore_x, a->y - s->wellbore_y) - rw - a->radius - s->min_gap);
        for (int j = i + 1; j < p->count; j++) {
            const struct ppcz_prep_gravel *b = &p->gravels[j];
            double reach = a->radius + b->radius + s->min_gap;
            if (fabs(a->x - b->x) > reach || fabs(a->y - b->y) > reach)
                continue;
            worst = fmin(worst, hypot(a->x - b->x, a->y - b->y) - reach);
        }
    }
    return worst;
}

static int same_gravels(const struct ppcz_prep_packing *a, const struct ppcz_prep_packing *b)
{
    if (a->count != b->count)
        return 0;
    for (int i = 0; i < a->count; i++)
        if (a->gravels[i].x != b->gravels[i].x || a->gravels[i].y != b->gravels[i].y ||
            a->gravels[i].radius != b->gravels[i].radius || a->gravels[i].size_class != b->gravels[i].size_class)
            return 0;
    return 1;
}

static void field_scene(struct ppcz_prep_scene *s, double fraction, uint64_t seed)
{
    ppcz_prep_scene_defaults(s);
    s->width = s->height = 2;
    s->wellbore_diameter = 0.166;
    s->class_count = 3;
    double lo[3] = {0.09, 0.04, 0.01}, hi[3] = {0.10, 0.05, 0.02};
    for (int c = 0; c < 3; c++) {
        s->class_min[c] = lo[c];
        s->class_max[c] = hi[c];
    }
    s->grading = PPCZ_GRADING_FULLER_WALRAVEN;
    s->fraction = fraction;
    s->min_gap = 0.001;
    s->seed = seed;
}

static void validation_scene(struct ppcz_prep_scene *s, double fraction, int count, uint64_t seed)
{
    ppcz_prep_scene_defaults(s);
    s->width = s->height = 0.3;
    s->class_count = 1;
    s->class_min[0] = 0.005;
    s->class_max[0] = 0.020;
    s->grading = PPCZ_GRADING_UNIFORM;
    s->fraction = fraction;
    s->count = count;
    s->min_gap = 0.001;
    s->seed = seed;
}

static void check_packing(const char *label, const struct ppcz_prep_scene *s, double target)
{
    struct ppcz_prep_packing *p = NULL;
    ppcz_error_clear();
    int rc = ppcz_prep_packing_create(s, &p);
    CHECK_MSG(rc == 0, label);
    if (rc != 0) {
        printf("  %s: %s\n", label, ppcz_error_message());
        return;
    }
    char name[160];
    snprintf(name, sizeof name, "%s seed %llu: area fraction - target", label, (unsigned long long)s->seed);
    test_error_bound(name, p->achieved_fraction - target, 0.01);
    CHECK_MSG(worst_clearance(s, p) >= -1e-12, "no overlap, inside the domain, outside the wellbore");
    int sum = 0;
    for (int c = 0; c < s->class_count; c++)
        sum += p->per_class[c];
    CHECK(sum == p->count);
    printf("     %d gravels (", p->count);
    for (int c = 0; c < s->class_count; c++)
        printf("%s%d", c ? ", " : "", p->per_class[c]);
    printf(" per class), largest deviation from the grading curve %.2f points, %.2f s\n",
           100 * p->max_grading_deviation, p->seconds);
    ppcz_prep_packing_destroy(p);
}

int main(void)
{
    /* The Walraven formula and the class windows. */
    CHECK(fabs(ppcz_prep_walraven_passing(1) - 0.993) < 1e-12);
    CHECK(ppcz_prep_walraven_passing(0) == 0);
    int monotone = 1;
    for (int i = 1; i <= 100; i++)
        monotone &= ppcz_prep_walraven_passing(i / 100.0) > ppcz_prep_walraven_passing((i - 1) / 100.0);
    CHECK(monotone);
    struct ppcz_prep_scene s;
    field_scene(&s, 0.62, 1);
    double share[PPCZ_MAX_CLASSES];
    ppcz_prep_grading_class_shares(&s, share);
    CHECK(fabs(share[0] + share[1] + share[2] - 1) < 1e-12);
    CHECK(share[2] > share[1] && share[1] > share[0]); /* Fuller: fines hold most area */
    CHECK(fabs(ppcz_prep_grading_target_passing(&s, 0.1) - 1) < 1e-12);
    CHECK(ppcz_prep_grading_target_passing(&s, 0.01) == 0);
    CHECK(fabs(ppcz_prep_grading_target_passing(&s, 0.03) - share[2]) < 1e-12);

    for (uint64_t seed = 1; seed <= 3; seed++) {
        validation_scene(&s, 0.34, 0, seed);
        check_packing("uniform 5-20 mm at 34 %", &s, 0.34);
        field_scene(&s, 0.62, seed);
        check_packing("Fuller-Walraven at 62 %", &s, 0.62);
        field_scene(&s, 0.65, seed);
        check_packing("Fuller-Walraven at 65 %", &s, 0.65);
    }

    /* The paper's validation specimen by count: 223 gravels, about 34 %. */
    validation_scene(&s, 0, 223, 1);
    struct ppcz_prep_packing *a = NULL, *b = NULL;
    CHECK(ppcz_prep_packing_create(&s, &a) == 0);
    if (a) {
        CHECK(a->count == 223);
        printf("     223 gravels of 5-20 mm diameter: area fraction %.4f\n", a->achieved_fraction);
        CHECK(fabs(a->achieved_fraction - 0.34) < 0.04); /* expectation 0.3398, spread ~0.02 */
    }
    /* Same seed, same specimen; another seed, another one. */
    CHECK(ppcz_prep_packing_create(&s, &b) == 0);
    if (a && b)
        CHECK(same_gravels(a, b));
    ppcz_prep_packing_destroy(b);
    s.seed = 2;
    CHECK(ppcz_prep_packing_create(&s, &b) == 0);
    if (a && b)
        CHECK(!same_gravels(a, b));
    ppcz_prep_packing_destroy(a);
    ppcz_prep_packing_destroy(b);

    /* A fraction that cannot be packed: refused, naming the key. */
    field_scene(&s, 0.80, 1);
    s.min_gap = 0.005;
    ppcz_error_clear();
    a = NULL;
    CHECK(ppcz_prep_packing_create(&s, &a) == PPCZ_ERR_INPUT && a == NULL);
    CHECK(strstr(ppcz_error_message(), "packing.fraction") && strstr(ppcz_error_message(), "cannot be packed"));
    printf("     refused: %s\n", ppcz_error_message());
    /* Too many gravels for the count mode: refused too. */
    validation_scene(&s, 0, 2000, 1);
    ppcz_error_clear();
    CHECK(ppcz_prep_packing_create(&s, &a) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "packing.count") != NULL);
    return test_summary();
}
