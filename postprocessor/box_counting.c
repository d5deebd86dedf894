/* box_counting.c: the box-counting (grid-covering) fractal dimension of a set of
 * segments, the paper's equations 21-22: cover the trace with square boxes of
 * side lambda, count the boxes N(lambda) the trace meets, and fit
 * ln N = ln A - D ln lambda by least squares over a range of box sizes.
 *
 * Counting is exact: each segment is walked cell by cell through the grid (a
 * 2D digital differential analyser), and the cells met go into a hash set, so
 * the cost is the number of cells crossed, not a sampling density. */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Open-addressing set of grid cells, keyed (i << 32 | j) + 1 so 0 means empty. */
typedef struct {
    uint64_t *slots;
    size_t capacity, count; /* capacity is a power of two */
} cell_set;

/* The slots are the set's: whoever holds the set frees set->slots. */
static int cell_set_init(cell_set *set, size_t expected)
{
    size_t capacity = 1024;
    while (capacity < 2 * expected) capacity *= 2;
    set->slots = calloc(capacity, sizeof *set->slots);
    set->capacity = capacity;
    set->count = 0;
    PPCZ_CHECK(set->slots, PPCZ_ERR_NOMEM, "box counting: no memory for %zu cells", capacity);
    return 0;
}

static size_t cell_hash(uint64_t key, size_t capacity)
{
    return (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);
}

/* Doubles the capacity, keeping the load under one half; on failure the set is unchanged. */
static int cell_set_grow(cell_set *set)
{
    cell_set bigger;
    PPCZ_CALL(cell_set_init(&bigger, set->capacity));
    for (size_t s = 0; s < set->capacity; s++)
        if (set->slots[s]) {
            size_t h = cell_hash(set->slots[s], bigger.capacity);
            while (bigger.slots[h]) h = (h + 1) & (bigger.capacity - 1);
            bigger.slots[h] = set->slots[s];
        }
    bigger.count = set->count;
    free(set->slots);
    *set = bigger;
    return 0;
}

static int cell_set_insert(cell_set *set, uint64_t key)
{
    key += 1;
    if (2 * (set->count + 1) > set->capacity) PPCZ_CALL(cell_set_grow(set));
    size_t h = cell_hash(key, set->capacity);
    while (set->slots[h]) {
        if (set->slots[h] == key) return 0;
        h = (h + 1) & (set->capacity - 1);
    }
    set->slots[h] = key;
    set->count++;
    return 0;
}

static void bounding_box(const ppcz_post_segment *segments, long count, double lo[2], double hi[2])
{
    lo[0] = lo[1] = INFINITY;
    hi[0] = hi[1] = -INFINITY;
    for (long s = 0; s < count; s++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], fmin(segments[s].a[d], segments[s].b[d]));
            hi[d] = fmax(hi[d], fmax(segments[s].a[d], segments[s].b[d]));
        }
}

/* The grid: ceil(extent / box) cells per axis from the lower-left corner, each
 * half-open [i, i+1) except the last, which also holds the upper edge, so that
 * a trace lying along the top or right side of its bounding box stays inside. */
typedef struct {
    long cells[2];
} box_grid;

static uint64_t cell_key(const box_grid *grid, long i, long j)
{
    if (i < 0) i = 0; /* rounding at the anchoring corner */
    if (j < 0) j = 0;
    if (i >= grid->cells[0]) i = grid->cells[0] - 1;
    if (j >= grid->cells[1]) j = grid->cells[1] - 1;
    return ((uint64_t)i << 32) | (uint64_t)j;
}

/* Insert every cell the segment u0-u1 (in cell units) passes through.  The end
 * points are moved inward by a tiny fraction so that a segment ending exactly
 * on a grid line does not claim the cell beyond it. */
static int walk_segment(cell_set *set, const box_grid *grid, const double u0_in[2],
                        const double u1_in[2])
{
    const double shrink = 1e-7;
    double d[2] = {u1_in[0] - u0_in[0], u1_in[1] - u0_in[1]};
    double u0[2] = {u0_in[0] + shrink * d[0], u0_in[1] + shrink * d[1]};
    double u1[2] = {u1_in[0] - shrink * d[0], u1_in[1] - shrink * d[1]};
    long cell[2] = {(long)floor(u0[0]), (long)floor(u0[1])};
    long last[2] = {(long)floor(u1[0]), (long)floor(u1[1])};
    long remaining[2], step[2];
    double next_t[2], delta_t[2];
    for (int k = 0; k < 2; k++) {
        remaining[k] = labs(last[k] - cell[k]);
        step[k] = last[k] >= cell[k] ? 1 : -1;
        double span = fabs(u1[k] - u0[k]);
        delta_t[k] = span > 0 ? 1.0 / span : INFINITY;
        double to_edge = step[k] > 0 ? (double)(cell[k] + 1) - u0[k] : u0[k] - (double)cell[k];
        next_t[k] = span > 0 ? to_edge / span : INFINITY;
    }
    PPCZ_CALL(cell_set_insert(set, cell_key(grid, cell[0], cell[1])));
    /* Exactly |di| + |dj| steps: the walk always ends in the last cell. */
    while (remaining[0] + remaining[1] > 0) {
        int k = remaining[1] == 0 || (remaining[0] > 0 && next_t[0] < next_t[1]) ? 0 : 1;
        cell[k] += step[k];
        next_t[k] += delta_t[k];
        remaining[k]--;
        PPCZ_CALL(cell_set_insert(set, cell_key(grid, cell[0], cell[1])));
    }
    return 0;
}

int ppcz_post_box_count(const ppcz_post_segment *segments, long count, double box_size, long *boxes)
{
    return ppcz_post_box_count_anchored(segments, count, box_size, NULL, boxes);
}

/* The grid from lo with ceil(extent / box_size) cells per axis, at least one. */
static void grid_over(const double lo[2], const double hi[2], double box_size, box_grid *grid)
{
    for (int d = 0; d < 2; d++) {
        grid->cells[d] = (long)ceil((hi[d] - lo[d]) / box_size - 1e-9);
        if (grid->cells[d] < 1) grid->cells[d] = 1;
    }
}

int ppcz_post_box_count_anchored(const ppcz_post_segment *segments, long count, double box_size,
                                 const double *anchor, long *boxes)
{
    int status = 0;
    double lo[2], hi[2];
    box_grid grid;
    cell_set set = {0};
    *boxes = 0;
    PPCZ_CHECK(box_size > 0 && isfinite(box_size), PPCZ_ERR_INPUT,
               "box counting: box size %g is not positive", box_size);
    if (count <= 0) return 0;
    bounding_box(segments, count, lo, hi);
    PPCZ_CHECK(isfinite(lo[0]) && isfinite(lo[1]) && isfinite(hi[0]) && isfinite(hi[1]),
               PPCZ_ERR_INPUT, "box counting: a segment end point is not finite");
    if (anchor) {
        PPCZ_CHECK(anchor[0] <= lo[0] && anchor[1] <= lo[1], PPCZ_ERR_INPUT,
                   "box counting: grid corner (%g, %g) is not below and left of the trace",
                   anchor[0], anchor[1]);
        lo[0] = anchor[0];
        lo[1] = anchor[1];
    }
    double cells = fmax(hi[0] - lo[0], hi[1] - lo[1]) / box_size;
    PPCZ_CHECK(cells < 2.0e9, PPCZ_ERR_INPUT,
               "box counting: box size %g is too small for an extent of %g m", box_size,
               cells * box_size);
    grid_over(lo, hi, box_size, &grid);
    PPCZ_CALL_GOTO(cell_set_init(&set, (size_t)count));
    for (long s = 0; s < count; s++) {
        const ppcz_post_segment *g = &segments[s];
        double u0[2] = {(g->a[0] - lo[0]) / box_size, (g->a[1] - lo[1]) / box_size};
        double u1[2] = {(g->b[0] - lo[0]) / box_size, (g->b[1] - lo[1]) / box_size};
        PPCZ_CALL_GOTO(walk_segment(&set, &grid, u0, u1));
    }
    *boxes = (long)set.count;
done:
    free(set.slots);
    return status;
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int median_length(const ppcz_post_segment *segments, long count, double *median)
{
    int status = 0;
    double *lengths = malloc((size_t)count * sizeof *lengths);
    PPCZ_CHECK_GOTO(lengths, PPCZ_ERR_NOMEM, "box counting: no memory for %ld segment lengths",
                    count);
    for (long s = 0; s < count; s++)
        lengths[s] = hypot(segments[s].b[0] - segments[s].a[0], segments[s].b[1] - segments[s].a[1]);
    qsort(lengths, (size_t)count, sizeof *lengths, compare_double);
    *median = lengths[count / 2];
done:
    free(lengths);
    return status;
}

int ppcz_post_box_range_default(const ppcz_post_segment *segments, long count,
                                ppcz_post_box_range *range)
{
    range->min_box = range->max_box = NAN;
    range->box_sizes = 0;
    range->anchored = 0;
    if (count <= 0) return 0;
    double lo[2], hi[2];
    bounding_box(segments, count, lo, hi);
    double extent = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    if (!(extent > 0) || !isfinite(extent)) return 0;
    double median = 0;
    PPCZ_CALL(median_length(segments, count, &median));
    range->max_box = extent / 4;
    /* Below about two element sizes a trace of straight elements is straight: D -> 1. */
    range->min_box = fmin(2 * median, range->max_box / 4);
    range->box_sizes = 1 + (int)floor(2 * log2(range->max_box / range->min_box) + 1e-9);
    if (range->box_sizes > PPCZ_POST_MAX_BOX_SIZES) range->box_sizes = PPCZ_POST_MAX_BOX_SIZES;
    return 0;
}

void ppcz_post_line_fit(const double *x, const double *y, int n, double *intercept, double *slope,
                        double *r_squared)
{
    double mx = 0, my = 0;
    for (int i = 0; i < n; i++) { mx += x[i]; my += y[i]; }
    mx /= n; my /= n;
    double sxx = 0, sxy = 0, syy = 0;
    for (int i = 0; i < n; i++) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
    }
    *slope = sxx > 0 ? sxy / sxx : NAN;
    *intercept = my - *slope * mx;
    double residual = syy - *slope * sxy;
    /* A constant count (D = 0) is fitted exactly. */
    *r_squared = syy > 0 ? 1 - fmax(residual, 0) / syy : (sxx > 0 ? 1.0 : NAN);
}

int ppcz_post_box_counting_dimension(const ppcz_post_segment *segments, long count,
                                     const ppcz_post_box_range *range,
                                     ppcz_post_box_counting *result)
{
    memset(result, 0, sizeof *result);
    result->dimension = result->intercept = result->r_squared = NAN;
    result->anchored = range->anchored;
    result->anchor[0] = range->anchor[0];
    result->anchor[1] = range->anchor[1];
    if (count <= 0 || range->box_sizes < 2) return 0;
    PPCZ_CHECK(range->min_box > 0 && range->max_box > range->min_box, PPCZ_ERR_INPUT,
               "box counting: box range %g..%g m is not an interval", range->min_box, range->max_box);
    int n = range->box_sizes < PPCZ_POST_MAX_BOX_SIZES ? range->box_sizes : PPCZ_POST_MAX_BOX_SIZES;
    double ratio = range->min_box / range->max_box, x[PPCZ_POST_MAX_BOX_SIZES], y[PPCZ_POST_MAX_BOX_SIZES];
    for (int k = 0; k < n; k++) {
        double size = range->max_box * pow(ratio, (double)k / (n - 1));
        PPCZ_CALL(ppcz_post_box_count_anchored(segments, count, size,
                                          range->anchored ? range->anchor : NULL,
                                          &result->box_count[k]));
        result->box_size[k] = size;
        x[k] = log(size);
        y[k] = log((double)result->box_count[k]);
    }
    result->count = n;
    double slope;
    ppcz_post_line_fit(x, y, n, &result->intercept, &slope, &result->r_squared);
    result->dimension = -slope;
    return 0;
}
