/* packing.c: random non-overlapping gravel disks reaching a requested area
 * fraction, largest class first, reproducible from a seed.
 *
 * Why not plain random sequential addition: it jams near 52 % (measured).  Each
 * drawn disk instead starts at a random point and, while it overlaps, is pushed
 * out of its deepest overlap (a few steps), which lands it in contact (at the
 * minimum gap) with the gravels around a pocket of free space.  Small disks so
 * fill the gaps the large ones leave.  A spatial hash grid keeps every overlap
 * query to a few cells.  Area a larger class could not place is handed to the
 * smallest class at the end (targeted filling); the grading deviation this
 * causes is measured and reported. */
#include "prep_internal.h"
#include "ppcz_alloc.h"
#include "ppcz_clock.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct hash_grid {
    double x0, y0, cell;
    int nx, ny;
    int *count, *capacity;
    int **items;
};

static void grid_destroy(struct hash_grid *g)
{
    for (int i = 0; g->items && i < g->nx * g->ny; i++)
        free(g->items[i]);
    free(g->items);
    free(g->count);
    free(g->capacity);
}

static int grid_create(struct hash_grid *g, const struct ppcz_prep_scene *s, double cell)
{
    /* Keep the table below ~4 million cells whatever the scene. */
    double area = s->width * s->height;
    if (area / (cell * cell) > 4e6)
        cell = sqrt(area / 4e6);
    g->cell = cell;
    g->x0 = -0.5 * s->width;
    g->y0 = -0.5 * s->height;
    g->nx = (int)ceil(s->width / cell) + 1;
    g->ny = (int)ceil(s->height / cell) + 1;
    size_t n = (size_t)g->nx * (size_t)g->ny;
    g->count = ppcz_calloc(n, sizeof(int));
    g->capacity = ppcz_calloc(n, sizeof(int));
    g->items = ppcz_calloc(n, sizeof(int *));
    PPCZ_CHECK(g->count && g->capacity && g->items, PPCZ_ERR_NOMEM,
               "packing: no memory for a %d x %d search grid", g->nx, g->ny);
    return 0;
}

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

static void cell_range(const struct hash_grid *g, double x, double y, double reach,
                       int *i0, int *i1, int *j0, int *j1)
{
    *i0 = clampi((int)floor((x - reach - g->x0) / g->cell), 0, g->nx - 1);
    *i1 = clampi((int)floor((x + reach - g->x0) / g->cell), 0, g->nx - 1);
    *j0 = clampi((int)floor((y - reach - g->y0) / g->cell), 0, g->ny - 1);
    *j1 = clampi((int)floor((y + reach - g->y0) / g->cell), 0, g->ny - 1);
}

/* Register disk k in every cell its gap-expanded bounding box touches. */
static int grid_insert(struct hash_grid *g, const struct ppcz_prep_gravel *d, int k, double gap)
{
    int i0, i1, j0, j1;
    cell_range(g, d->x, d->y, d->radius + gap, &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            int c = j * g->nx + i;
            if (g->count[c] == g->capacity[c]) {
                int cap = g->capacity[c] ? 2 * g->capacity[c] : 4;
                int *items = ppcz_realloc(g->items[c], (size_t)cap * sizeof(int));
                if (!items)
                    return PPCZ_FAIL(PPCZ_ERR_NOMEM, "packing: no memory for the search grid");
                g->items[c] = items;
                g->capacity[c] = cap;
            }
            g->items[c][g->count[c]++] = k;
        }
    return 0;
}

struct packer {
    const struct ppcz_prep_scene *scene;
    struct hash_grid grid;
    struct ppcz_prep_gravel *gravels;
    int count, capacity;
    struct ppcz_prep_random random;
    double wellbore_radius;
};

/* The deepest overlap of a disk (x, y, r) with the placed gravels and the
 * wellbore: returns the depth (<= 0 when free) and the centre to move away from. */
static double deepest_overlap(const struct packer *p, double x, double y, double r,
                              double *away_x, double *away_y)
{
    const double gap = p->scene->min_gap;
    double depth = -1e300;
    if (p->wellbore_radius > 0) {
        double dx = x - p->scene->wellbore_x, dy = y - p->scene->wellbore_y;
        depth = p->wellbore_radius + r + gap - hypot(dx, dy);
        *away_x = p->scene->wellbore_x;
        *away_y = p->scene->wellbore_y;
    }
    int i0, i1, j0, j1;
    cell_range(&p->grid, x, y, r, &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++) {
            int c = j * p->grid.nx + i;
            for (int m = 0; m < p->grid.count[c]; m++) {
                const struct ppcz_prep_gravel *o = &p->gravels[p->grid.items[c][m]];
                double dx = x - o->x, dy = y - o->y;
                double reach = o->radius + r + gap;
                if (fabs(dx) >= reach || fabs(dy) >= reach)
                    continue;
                double overlap = reach - hypot(dx, dy);
                if (overlap > depth) {
                    depth = overlap;
                    *away_x = o->x;
                    *away_y = o->y;
                }
            }
        }
    return depth;
}

static int add_gravel(struct packer *p, double x, double y, double r, int size_class)
{
    if (p->count == p->capacity) {
        int cap = p->capacity ? 2 * p->capacity : 1024;
        struct ppcz_prep_gravel *g = ppcz_realloc(p->gravels, (size_t)cap * sizeof *g);
        if (!g)
            return PPCZ_FAIL(PPCZ_ERR_NOMEM, "packing: no memory for %d gravels", cap);
        p->gravels = g;
        p->capacity = cap;
    }
    p->gravels[p->count] = (struct ppcz_prep_gravel){x, y, r, size_class};
    PPCZ_CALL(grid_insert(&p->grid, &p->gravels[p->count], p->count, p->scene->min_gap));
    p->count++;
    return 0;
}

/* Try to place one disk of radius r: random start, push out of overlaps. */
static int try_place(struct packer *p, double r, double *px, double *py)
{
    const struct ppcz_prep_scene *s = p->scene;
    const double margin = r + s->min_gap;
    const double xmin = -0.5 * s->width + margin, xmax = 0.5 * s->width - margin;
    const double ymin = -0.5 * s->height + margin, ymax = 0.5 * s->height - margin;
    if (xmin > xmax || ymin > ymax)
        return 0;
    enum { STARTS = 60, PUSHES = 12 };
    for (int start = 0; start < STARTS; start++) {
        double x = xmin + (xmax - xmin) * ppcz_prep_random_uniform(&p->random);
        double y = ymin + (ymax - ymin) * ppcz_prep_random_uniform(&p->random);
        for (int push = 0; push <= PUSHES; push++) {
            double ax = 0, ay = 0;
            double depth = deepest_overlap(p, x, y, r, &ax, &ay);
            if (depth <= 0) {
                *px = x;
                *py = y;
                return 1;
            }
            if (push == PUSHES)
                break;
            double dx = x - ax, dy = y - ay, dist = hypot(dx, dy);
            if (dist < 1e-12 * r) {
                double angle = 2 * PPCZ_PI * ppcz_prep_random_uniform(&p->random);
                dx = cos(angle);
                dy = sin(angle);
                dist = 1;
            }
            double step = depth * (1 + 1e-9) + 1e-12 * r;
            x = fmin(fmax(x + dx / dist * step, xmin), xmax);
            y = fmin(fmax(y + dy / dist * step, ymin), ymax);
        }
    }
    return 0;
}

struct drawn { double diameter; int size_class; };

static int by_diameter_descending(const void *a, const void *b)
{
    const struct drawn *x = a, *y = b;
    if (x->diameter != y->diameter)
        return x->diameter < y->diameter ? 1 : -1;
    return x->size_class - y->size_class;
}

/* Expected disk area of each class, and the number of disks it gets for
 * its area share (relative). */
static void class_numbers(const struct ppcz_prep_scene *s, const double *share,
                          struct ppcz_prep_diameter_sampler *sampler, double *mean_area,
                          double *number, double *number_total)
{
    *number_total = 0;
    for (int c = 0; c < s->class_count; c++) {
        ppcz_prep_sampler_init(&sampler[c], s, c);
        double sum = 0;
        for (int i = 1; i < PPCZ_PREP_SAMPLER_POINTS; i++) {
            double dm = 0.5 * (sampler[c].diameter[i] + sampler[c].diameter[i - 1]);
            sum += (sampler[c].cumulative[i] - sampler[c].cumulative[i - 1]) * 0.25 * PPCZ_PI * dm * dm;
        }
        mean_area[c] = sum;
        number[c] = share[c] / sum;
        *number_total += number[c];
    }
}

/* Draw the diameters: per class up to its area target, or count in total. */
static int draw_diameters(const struct ppcz_prep_scene *s, struct ppcz_prep_random *r, double target_area,
                          struct drawn **out, int *out_count)
{
    struct ppcz_prep_diameter_sampler sampler[PPCZ_MAX_CLASSES];
    double share[PPCZ_MAX_CLASSES], mean_area[PPCZ_MAX_CLASSES], number[PPCZ_MAX_CLASSES];
    double number_total = 0;
    ppcz_prep_grading_class_shares(s, share);
    class_numbers(s, share, sampler, mean_area, number, &number_total);
    int status = 0, capacity = 1024, n = 0;
    struct drawn *list = ppcz_malloc((size_t)capacity * sizeof *list);
    PPCZ_CHECK_GOTO(list, PPCZ_ERR_NOMEM, "packing: no memory for %d gravels", capacity);
    for (int c = 0; c < s->class_count; c++) {
        double class_target = share[c] * target_area, area = 0;
        long class_count = s->count > 0 ? lround(s->count * number[c] / number_total) : -1;
        if (s->count > 0 && c == s->class_count - 1) /* exact total count */
            class_count = s->count - n;
        for (long k = 0;; k++) {
            if (class_count >= 0 ? k >= class_count
                                 : area + 0.5 * mean_area[c] >= class_target)
                break;
            if (n == capacity) {
                struct drawn *grown = ppcz_realloc(list, (size_t)(2 * capacity) * sizeof *list);
                PPCZ_CHECK_GOTO(grown, PPCZ_ERR_NOMEM, "packing: no memory for %d gravels",
                                2 * capacity);
                list = grown;
                capacity *= 2;
            }
            double d = ppcz_prep_sampler_draw(&sampler[c], r);
            list[n++] = (struct drawn){d, c};
            area += 0.25 * PPCZ_PI * d * d;
        }
    }
    qsort(list, (size_t)n, sizeof *list, by_diameter_descending);
    *out = list;
    *out_count = n;
    list = NULL;
done:
    free(list);
    return status;
}

static int smallest_class(const struct ppcz_prep_scene *s)
{
    int best = 0;
    for (int c = 1; c < s->class_count; c++)
        if (s->class_max[c] < s->class_max[best])
            best = c;
    return best;
}

/* Draw the diameters and place them, largest first; *placed_area adds up. */
static int place_drawn(struct packer *p, struct ppcz_prep_packing *out, double target_area,
                       double *placed_area)
{
    int status = 0, n = 0;
    struct drawn *list = NULL;
    PPCZ_CALL_GOTO(draw_diameters(p->scene, &p->random, target_area, &list, &n));
    for (int k = 0; k < n; k++) {
        double x, y, r = 0.5 * list[k].diameter;
        if (try_place(p, r, &x, &y)) {
            PPCZ_CALL_GOTO(add_gravel(p, x, y, r, list[k].size_class));
            *placed_area += PPCZ_PI * r * r;
        } else {
            out->rejected++;
        }
    }
done:
    free(list);
    return status;
}

static int pack(struct packer *p, struct ppcz_prep_packing *out)
{
    const struct ppcz_prep_scene *s = p->scene;
    for (int i = 0; i < s->inclusion_count; i++)
        PPCZ_CALL(add_gravel(p, s->inclusion[i][0], s->inclusion[i][1], 0.5 * s->inclusion[i][2], -1));
    if (s->class_count == 0 || (s->fraction <= 0 && s->count <= 0))
        return 0;
    double inclusion_area = 0;
    for (int i = 0; i < s->inclusion_count; i++)
        inclusion_area += 0.25 * PPCZ_PI * s->inclusion[i][2] * s->inclusion[i][2];
    double target_area = fmax(0, s->fraction * out->specimen_area - inclusion_area);

    double placed_area = 0;
    PPCZ_CALL(place_drawn(p, out, target_area, &placed_area));
    if (s->count > 0)
        return 0;
    /* Targeted filling: what the larger classes could not place goes to the
     * smallest class, until the target is met or no pocket is left. */
    int c = smallest_class(s), failures = 0;
    struct ppcz_prep_diameter_sampler sampler;
    ppcz_prep_sampler_init(&sampler, s, c);
    while (placed_area < target_area && failures < 200) {
        double d = ppcz_prep_sampler_draw(&sampler, &p->random), x, y, r = 0.5 * d;
        if (placed_area + 0.5 * PPCZ_PI * r * r > target_area)
            break;
        if (try_place(p, r, &x, &y)) {
            PPCZ_CALL(add_gravel(p, x, y, r, c));
            placed_area += PPCZ_PI * r * r;
            failures = 0;
        } else {
            failures++;
        }
    }
    return 0;
}

double ppcz_prep_packing_grading_deviation(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *p)
{
    double total = 0, worst = 0;
    for (int k = 0; k < p->count; k++)
        if (p->gravels[k].size_class >= 0)
            total += p->gravels[k].radius * p->gravels[k].radius;
    if (total <= 0 || s->class_count == 0)
        return 0;
    for (int c = 0; c < s->class_count; c++)
        for (int i = 0; i <= 16; i++) {
            double sieve = s->class_min[c] + (s->class_max[c] - s->class_min[c]) * i / 16.0;
            double below = 0;
            for (int k = 0; k < p->count; k++)
                if (p->gravels[k].size_class >= 0 && 2 * p->gravels[k].radius < sieve)
                    below += p->gravels[k].radius * p->gravels[k].radius;
            worst = fmax(worst, fabs(below / total - ppcz_prep_grading_target_passing(s, sieve)));
        }
    return worst;
}

/* The packing's totals: fraction, gravels and area per class, deviation. */
static void summarize(const struct ppcz_prep_scene *s, struct ppcz_prep_packing *out)
{
    double area = 0;
    for (int k = 0; k < out->count; k++) {
        const struct ppcz_prep_gravel *g = &out->gravels[k];
        area += PPCZ_PI * g->radius * g->radius;
        if (g->size_class >= 0) {
            out->per_class[g->size_class]++;
            out->class_area[g->size_class] += PPCZ_PI * g->radius * g->radius;
        }
    }
    out->achieved_fraction = area / out->specimen_area;
    out->max_grading_deviation = ppcz_prep_packing_grading_deviation(s, out);
}

/* A count that did not fit, or a fraction missed by more than 1 point. */
static int check_target(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *out)
{
    PPCZ_CHECK(!(s->count > 0 && out->rejected > 0), PPCZ_ERR_INPUT,
               "%s = %d: only %d gravels fit (min gap %g m); lower the count or the gap",
               ppcz_prep_scene_origin(s, "packing", "count"), s->count, s->count - out->rejected,
               s->min_gap);
    PPCZ_CHECK(!(s->count == 0 && s->fraction > 0 && fabs(out->achieved_fraction - s->fraction) > 0.01),
               PPCZ_ERR_INPUT, "%s = %.4g cannot be packed: reached %.2f %% with a min gap of %g m "
               "(lower the fraction or the gap, or add a smaller class)",
               ppcz_prep_scene_origin(s, "packing", "fraction"), s->fraction,
               100 * out->achieved_fraction, s->min_gap);
    return 0;
}

int ppcz_prep_packing_create(const struct ppcz_prep_scene *s, struct ppcz_prep_packing **result)
{
    double t0 = ppcz_clock_seconds();
    int status = 0;
    struct packer p = {.scene = s, .wellbore_radius = 0.5 * s->wellbore_diameter};
    struct ppcz_prep_packing *out = ppcz_calloc(1, sizeof *out);
    *result = NULL;
    PPCZ_CHECK_GOTO(out, PPCZ_ERR_NOMEM, "packing: no memory");
    out->specimen_area = s->width * s->height - PPCZ_PI * p.wellbore_radius * p.wellbore_radius;
    out->target_fraction = s->count > 0 ? 0 : s->fraction;
    ppcz_prep_random_seed(&p.random, s->seed);
    double smallest = 1e300;
    for (int c = 0; c < s->class_count; c++)
        smallest = fmin(smallest, s->class_max[c]);
    for (int i = 0; i < s->inclusion_count; i++)
        smallest = fmin(smallest, s->inclusion[i][2]);
    if (smallest > 1e299)
        smallest = fmin(s->width, s->height) / 4;
    PPCZ_CALL_GOTO(grid_create(&p.grid, s, smallest + s->min_gap));
    PPCZ_CALL_GOTO(pack(&p, out));
    out->gravels = p.gravels;
    out->count = p.count;
    p.gravels = NULL;
    summarize(s, out);
    out->seconds = ppcz_clock_seconds() - t0;
    PPCZ_CALL_GOTO(check_target(s, out));
    *result = out;
done:
    grid_destroy(&p.grid);
    free(p.gravels);
    if (status < 0)
        ppcz_prep_packing_destroy(out);
    return status;
}

void ppcz_prep_packing_destroy(struct ppcz_prep_packing *packing)
{
    if (!packing)
        return;
    free(packing->gravels);
    free(packing);
}
