/* grading.c: the gravel size distribution.  Fuller's curve turned planar by
 * Walraven (the paper's eqs 17-18) gives the share of the specimen AREA held
 * by gravel finer than D; the classes of the scene cut windows out of it,
 * renormalized so the gravel total is the scene's fraction.  "uniform" means a
 * diameter uniform in number over the classes (the paper's validation
 * specimen: 223 gravels, diameters uniform in 5-20 mm). */
#include "prep_internal.h"

#include <math.h>

double ppcz_prep_walraven_passing(double a)
{
    if (a <= 0)
        return 0;
    if (a > 1)
        a = 1;
    double a2 = a * a, a4 = a2 * a2, a6 = a4 * a2, a8 = a4 * a4, a10 = a8 * a2;
    return 1.065 * sqrt(a) - 0.053 * a4 - 0.012 * a6 - 0.0045 * a8 - 0.0025 * a10;
}

static double largest_diameter(const struct ppcz_prep_scene *s)
{
    double d = 0;
    for (int c = 0; c < s->class_count; c++)
        d = fmax(d, s->class_max[c]);
    return d;
}

/* Cumulative area measure G(d) whose differences weight the classes. */
static double area_measure(const struct ppcz_prep_scene *s, double d)
{
    if (s->grading == PPCZ_GRADING_UNIFORM)
        return d * d * d / 3.0; /* number uniform in d: area density ~ d^2 */
    return ppcz_prep_walraven_passing(d / largest_diameter(s));
}

/* A class of a single diameter still needs a non-zero window. */
static void class_window(const struct ppcz_prep_scene *s, int c, double *lo, double *hi)
{
    *lo = s->class_min[c];
    *hi = s->class_max[c];
    if (*hi - *lo < 1e-6 * *hi) {
        *lo *= 0.999999;
        *hi *= 1.000001;
    }
}

void ppcz_prep_grading_class_shares(const struct ppcz_prep_scene *s, double *share)
{
    double total = 0;
    for (int c = 0; c < s->class_count; c++) {
        double lo, hi;
        class_window(s, c, &lo, &hi);
        share[c] = area_measure(s, hi) - area_measure(s, lo);
        total += share[c];
    }
    for (int c = 0; c < s->class_count; c++)
        share[c] = total > 0 ? share[c] / total : 0;
}

double ppcz_prep_grading_target_passing(const struct ppcz_prep_scene *s, double d)
{
    double share[PPCZ_MAX_CLASSES], passing = 0;
    ppcz_prep_grading_class_shares(s, share);
    for (int c = 0; c < s->class_count; c++) {
        double lo, hi;
        class_window(s, c, &lo, &hi);
        if (d <= lo)
            continue;
        double top = fmin(d, hi);
        passing += share[c] * (area_measure(s, top) - area_measure(s, lo)) /
                   (area_measure(s, hi) - area_measure(s, lo));
    }
    return passing;
}

/* Number density ~ (area density) / d^2: tabulate its integral and invert. */
void ppcz_prep_sampler_init(struct ppcz_prep_diameter_sampler *p, const struct ppcz_prep_scene *s, int c)
{
    double lo, hi;
    class_window(s, c, &lo, &hi);
    const int n = PPCZ_PREP_SAMPLER_POINTS;
    p->cumulative[0] = 0;
    for (int i = 0; i < n; i++)
        p->diameter[i] = lo + (hi - lo) * i / (n - 1);
    for (int i = 1; i < n; i++) {
        double d0 = p->diameter[i - 1], d1 = p->diameter[i], dm = 0.5 * (d0 + d1);
        double area = area_measure(s, d1) - area_measure(s, d0);
        p->cumulative[i] = p->cumulative[i - 1] + area / (dm * dm);
    }
    for (int i = 1; i < n; i++)
        p->cumulative[i] /= p->cumulative[n - 1];
}

double ppcz_prep_sampler_draw(const struct ppcz_prep_diameter_sampler *p, struct ppcz_prep_random *r)
{
    double u = ppcz_prep_random_uniform(r);
    int lo = 0, hi = PPCZ_PREP_SAMPLER_POINTS - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (p->cumulative[mid] <= u)
            lo = mid;
        else
            hi = mid;
    }
    double span = p->cumulative[hi] - p->cumulative[lo];
    double t = span > 0 ? (u - p->cumulative[lo]) / span : 0;
    return p->diameter[lo] + t * (p->diameter[hi] - p->diameter[lo]);
}
