/* structured_mesh.c: the fallback mesh, which meshes any packing.  A quad
 * grid over the domain, uniform, or uniform in a core band around the centre
 * lines and growing geometrically outside it (verification scenes: fine along
 * the crack, coarse far away); each quad takes the phase of the gravel its
 * centroid lies in (staircase interfaces); quads whose centroid is in the
 * wellbore are removed (a staircase hole), or a ring of quads replaces the
 * cells around it (a round hole, wellbore_ring.c). */
#include "prep_internal.h"
#include "ppcz_alloc.h"
#include "ppcz_clock.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

/* Grid line positions on [-half, half], symmetric about 0: cells of size h
 * while inside the core half-width, then each ratio times the previous; the
 * outer cells are scaled so the last line lands on the boundary.  *cells gets
 * the cell count (even), *lines its cells + 1 values. */
static int grid_lines(double half, double h, double core_half, double ratio, double **lines,
                      int *cells)
{
    if (core_half <= 0 || core_half >= half || ratio <= 1) {
        core_half = half;
        ratio = 1;
    }
    int uniform = (int)fmax(1, lround(core_half / h));
    double hu = core_half / uniform;
    /* Cells past the core: grow from hu until the remaining length is used. */
    int outer = 0;
    double length = 0, size = hu;
    while (core_half + length < half - 1e-12 * half) {
        size *= ratio;
        length += size;
        outer++;
    }
    double scale = outer ? (half - core_half) / length : 1;
    int n = uniform + outer;
    double *x = ppcz_malloc((size_t)(2 * n + 1) * sizeof(double));
    PPCZ_CHECK(x, PPCZ_ERR_NOMEM, "structured mesh: no memory for %d grid lines", 2 * n + 1);
    x[n] = 0;
    size = hu;
    for (int i = 1; i <= n; i++) {
        double step = i <= uniform ? hu : (size *= ratio) * scale;
        x[n + i] = x[n + i - 1] + step;
    }
    x[2 * n] = half;
    for (int i = 0; i < n; i++)
        x[i] = -x[2 * n - i];
    *lines = x;
    *cells = 2 * n;
    return 0;
}

/* The cell [lines[i], lines[i+1]] holding x, clamped to [0, n-1]. */
static int cell_below(const double *lines, int n, double x)
{
    int lo = 0, hi = n;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (lines[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The nodes at the grid line crossings, the quads between them. */
static void fill_grid(struct ppcz_prep_mesh *m, const double *gx, int nx, const double *gy, int ny)
{
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            m->xy[2 * (j * (nx + 1) + i)] = gx[i];
            m->xy[2 * (j * (nx + 1) + i) + 1] = gy[j];
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int *v = &m->quad[4 * (j * nx + i)], n0 = j * (nx + 1) + i;
            v[0] = n0;
            v[1] = n0 + 1;
            v[2] = n0 + nx + 2;
            v[3] = n0 + nx + 1;
        }
}

/* Phase by centroid: visit only the cells under each gravel. */
static void mark_gravel(struct ppcz_prep_mesh *m, const struct ppcz_prep_packing *packing,
                        const double *gx, int nx, const double *gy, int ny)
{
    for (int k = 0; packing && k < packing->count; k++) {
        const struct ppcz_prep_gravel *g = &packing->gravels[k];
        int i0 = cell_below(gx, nx, g->x - g->radius), i1 = cell_below(gx, nx, g->x + g->radius);
        int j0 = cell_below(gy, ny, g->y - g->radius), j1 = cell_below(gy, ny, g->y + g->radius);
        for (int j = j0; j <= j1; j++)
            for (int i = i0; i <= i1; i++) {
                double cx = 0.5 * (gx[i] + gx[i + 1]), cy = 0.5 * (gy[j] + gy[j + 1]);
                if (hypot(cx - g->x, cy - g->y) < g->radius) {
                    m->phase[j * nx + i] = PPCZ_PHASE_GRAVEL;
                    m->grain[j * nx + i] = k;
                }
            }
    }
}

/* Remove the quads whose centroid is in the wellbore (a staircase hole). */
static void drill_wellbore(struct ppcz_prep_mesh *m, const struct ppcz_prep_scene *s,
                           const double *gx, int nx, const double *gy)
{
    int kept = 0;
    for (int q = 0; q < m->quad_count; q++) {
        int i = q % nx, j = q / nx;
        double cx = 0.5 * (gx[i] + gx[i + 1]), cy = 0.5 * (gy[j] + gy[j + 1]);
        if (hypot(cx - s->wellbore_x, cy - s->wellbore_y) < 0.5 * s->wellbore_diameter)
            continue;
        for (int c = 0; c < 4; c++)
            m->quad[4 * kept + c] = m->quad[4 * q + c];
        m->phase[kept] = m->phase[q];
        m->grain[kept] = m->grain[q];
        kept++;
    }
    m->quad_count = kept;
}

int ppcz_prep_structured_mesh(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *packing,
                              struct ppcz_prep_mesh **result)
{
    double t0 = ppcz_clock_seconds();
    int status = 0, nx = 0, ny = 0;
    double *gx = NULL, *gy = NULL;
    struct ppcz_prep_mesh *m = NULL;
    *result = NULL;
    /* Symmetric lines put grid lines through the centre (KGD and Sneddon lines). */
    PPCZ_CALL_GOTO(grid_lines(0.5 * s->width, s->mesh_size, 0.5 * s->core_width, s->growth_ratio,
                              &gx, &nx));
    PPCZ_CALL_GOTO(grid_lines(0.5 * s->height, s->mesh_size, 0.5 * s->core_height,
                              s->growth_ratio, &gy, &ny));
    PPCZ_CHECK_GOTO((double)nx * ny < 2e8, PPCZ_ERR_INPUT, "%s: %d x %d quads is too many",
                    ppcz_prep_scene_origin(s, "mesh", "size_m"), nx, ny);
    PPCZ_CALL_GOTO(ppcz_prep_mesh_create((nx + 1) * (ny + 1), nx * ny, &m));
    fill_grid(m, gx, nx, gy, ny);
    mark_gravel(m, packing, gx, nx, gy, ny);
    if (s->wellbore_diameter > 0 && s->wellbore_mesh == PPCZ_WELLBORE_ROUND)
        PPCZ_CALL_GOTO(ppcz_prep_wellbore_ring(s, packing, gx, nx, gy, ny, &m));
    else if (s->wellbore_diameter > 0)
        drill_wellbore(m, s, gx, nx, gy);
    PPCZ_CALL_GOTO(ppcz_prep_mesh_compact(m));
    PPCZ_CALL_GOTO(ppcz_prep_mesh_check(m, s->min_quality));
    m->seconds = ppcz_clock_seconds() - t0;
    *result = m;
done:
    free(gx);
    free(gy);
    if (status < 0)
        ppcz_prep_mesh_destroy(m);
    return status;
}
