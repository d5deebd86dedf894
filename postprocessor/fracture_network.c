/* fracture_network.c: keeping only the part of the fractured trace that is
 * connected to the wellbore (--network wellbore).  Segments are connected when
 * they share an end point (positions equal within 1e-9 of the trace's extent:
 * the cohesive elements of a global insertion meet at duplicated nodes of one
 * position).  The kept components are those that come as close to the
 * wellbore as the closest fractured segment does, within two mean element lengths:
 * the fractures that start at the wellbore wall.  Isolated failures (an
 * interface that broke under the stress concentration alone) are dropped. */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
    long long x, y;   /* snapped position */
    long segment;
} end_point;

static int compare_ends(const void *a, const void *b)
{
    const end_point *p = a, *q = b;
    if (p->x != q->x) return (p->x > q->x) - (p->x < q->x);
    return (p->y > q->y) - (p->y < q->y);
}

static long find_root(long *parent, long k)
{
    while (parent[k] != k) {
        parent[k] = parent[parent[k]]; /* path halving */
        k = parent[k];
    }
    return k;
}

static double distance_to_segment(const ppcz_post_segment *g, const double p[2])
{
    double d[2] = {g->b[0] - g->a[0], g->b[1] - g->a[1]};
    double length2 = d[0] * d[0] + d[1] * d[1];
    double t = length2 > 0 ? ((p[0] - g->a[0]) * d[0] + (p[1] - g->a[1]) * d[1]) / length2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(g->a[0] + t * d[0] - p[0], g->a[1] + t * d[1] - p[1]);
}

/* Moves the kept segments to the front, in their order; returns the new count. */
static long compact(ppcz_post_fracture_set *set, const char *keep)
{
    long kept = 0;
    for (long s = 0; s < set->count; s++) {
        if (!keep[s]) continue;
        set->segments[kept] = set->segments[s];
        set->element[kept] = set->element[s];
        set->opening[kept] = set->opening[s];
        set->wing[kept] = set->wing[s];
        kept++;
    }
    return kept;
}

int ppcz_post_fracture_keep_wellbore_network(ppcz_post_fracture_set *set, const double wellbore[2],
                                        long *dropped)
{
    *dropped = 0;
    long n = set->count;
    if (n == 0) return 0;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY}, total_length = 0;
    for (long s = 0; s < n; s++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], fmin(set->segments[s].a[d], set->segments[s].b[d]));
            hi[d] = fmax(hi[d], fmax(set->segments[s].a[d], set->segments[s].b[d]));
        }
    double snap = 1e-9 * fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), 1e-300);
    end_point *ends = malloc((size_t)(2 * n) * sizeof *ends);
    long *parent = malloc((size_t)n * sizeof *parent);
    double *near = malloc((size_t)n * sizeof *near);
    double *component_near = malloc((size_t)n * sizeof *component_near);
    char *keep = calloc((size_t)n, 1);
    int status = ends && parent && near && component_near && keep ? 0
               : PPCZ_FAIL(PPCZ_ERR_NOMEM, "fracture network: no memory for %ld segments", n);
    for (long s = 0; s < n && status == 0; s++) {
        const ppcz_post_segment *g = &set->segments[s];
        ends[2 * s] = (end_point){llround((g->a[0] - lo[0]) / snap), llround((g->a[1] - lo[1]) / snap), s};
        ends[2 * s + 1] = (end_point){llround((g->b[0] - lo[0]) / snap), llround((g->b[1] - lo[1]) / snap), s};
        parent[s] = s;
        near[s] = distance_to_segment(g, wellbore);
        total_length += hypot(g->b[0] - g->a[0], g->b[1] - g->a[1]);
    }
    if (status == 0) {
        qsort(ends, (size_t)(2 * n), sizeof *ends, compare_ends);
        for (long k = 1; k < 2 * n; k++)
            if (ends[k].x == ends[k - 1].x && ends[k].y == ends[k - 1].y) {
                long a = find_root(parent, ends[k].segment), b = find_root(parent, ends[k - 1].segment);
                if (a != b) parent[a] = b;
            }
        /* the closest approach of each component to the wellbore */
        double closest = INFINITY, mean_length = total_length / n;
        for (long s = 0; s < n; s++) component_near[s] = INFINITY;
        for (long s = 0; s < n; s++) {
            long r = find_root(parent, s);
            component_near[r] = fmin(component_near[r], near[s]);
            closest = fmin(closest, near[s]);
        }
        for (long s = 0; s < n; s++)
            keep[s] = component_near[find_root(parent, s)] <= closest + 2 * mean_length;
        long kept = compact(set, keep);
        *dropped = n - kept;
        set->count = kept;
    }
    free(ends);
    free(parent);
    free(near);
    free(component_near);
    free(keep);
    return status;
}
