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

/* Snapping length: 1e-9 of the trace's extent. */
static double snap_length(const ppcz_post_fracture_set *set, double lo[2])
{
    double hi[2] = {-INFINITY, -INFINITY};
    lo[0] = lo[1] = INFINITY;
    for (long s = 0; s < set->count; s++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], fmin(set->segments[s].a[d], set->segments[s].b[d]));
            hi[d] = fmax(hi[d], fmax(set->segments[s].a[d], set->segments[s].b[d]));
        }
    return 1e-9 * fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), 1e-300);
}

static end_point snapped(const double point[2], const double lo[2], double snap, long segment)
{
    return (end_point){llround((point[0] - lo[0]) / snap), llround((point[1] - lo[1]) / snap),
                       segment};
}

/* Joins into one component (parent[]) the segments that share an end point;
 * ends[2 n] is the workspace. */
static void join_shared_ends(const ppcz_post_fracture_set *set, end_point *ends, long *parent)
{
    long n = set->count;
    double lo[2], snap = snap_length(set, lo);
    for (long s = 0; s < n; s++) {
        ends[2 * s] = snapped(set->segments[s].a, lo, snap, s);
        ends[2 * s + 1] = snapped(set->segments[s].b, lo, snap, s);
        parent[s] = s;
    }
    qsort(ends, (size_t)(2 * n), sizeof *ends, compare_ends);
    for (long k = 1; k < 2 * n; k++)
        if (ends[k].x == ends[k - 1].x && ends[k].y == ends[k - 1].y) {
            long a = find_root(parent, ends[k].segment), b = find_root(parent, ends[k - 1].segment);
            if (a != b) parent[a] = b;
        }
}

/* keep[s] = 1 for the segments of the components that come as close to the
 * wellbore as the closest segment does, within two mean segment lengths;
 * nearest[n] is the workspace. */
static void mark_wellbore_components(const ppcz_post_fracture_set *set, const double wellbore[2],
                                     long *parent, double *nearest, char *keep)
{
    long n = set->count;
    double closest = INFINITY, total_length = 0;
    for (long s = 0; s < n; s++) nearest[s] = INFINITY;
    for (long s = 0; s < n; s++) {
        const ppcz_post_segment *g = &set->segments[s];
        double near = distance_to_segment(g, wellbore);
        long root = find_root(parent, s);
        nearest[root] = fmin(nearest[root], near);
        closest = fmin(closest, near);
        total_length += hypot(g->b[0] - g->a[0], g->b[1] - g->a[1]);
    }
    double mean_length = total_length / n;
    for (long s = 0; s < n; s++)
        keep[s] = nearest[find_root(parent, s)] <= closest + 2 * mean_length;
}

int ppcz_post_fracture_keep_wellbore_network(ppcz_post_fracture_set *set, const double wellbore[2],
                                             long *dropped)
{
    int status = 0;
    long n = set->count;
    end_point *ends = NULL;
    long *parent = NULL;
    double *nearest = NULL;
    char *keep = NULL;
    *dropped = 0;
    if (n == 0) return 0;
    ends = malloc((size_t)(2 * n) * sizeof *ends);
    parent = malloc((size_t)n * sizeof *parent);
    nearest = malloc((size_t)n * sizeof *nearest);
    keep = calloc((size_t)n, 1);
    PPCZ_CHECK_GOTO(ends && parent && nearest && keep, PPCZ_ERR_NOMEM,
                    "fracture network: no memory for %ld segments", n);
    join_shared_ends(set, ends, parent);
    mark_wellbore_components(set, wellbore, parent, nearest, keep);
    set->count = compact(set, keep);
    *dropped = n - set->count;
done:
    free(ends);
    free(parent);
    free(nearest);
    free(keep);
    return status;
}
