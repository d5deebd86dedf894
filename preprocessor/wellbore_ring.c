/* wellbore_ring.c: a round wellbore in the structured mesh.  The grid cells
 * in a box of grid lines around the hole are replaced by a ring of mapped
 * quads (an O-grid) from the box's own nodes to the circle, so the wall is a
 * polygon on the circle instead of a staircase whose corners start fractures.
 * Each node of the box maps to one wall node: per side of the box, arc length
 * along the side goes linearly to angle between the polar angles of its two
 * corners (a centred square gives uniform wall spacing).  Radially the layers
 * grow geometrically from the wall spacing to the grid cell, on circles near
 * the wall and turning into the box's square.  Ring quads take their phase by
 * centroid, as the grid's. */
#include "prep_internal.h"
#include "ppcz_alloc.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

struct ring {
    int i0, i1, j0, j1;     /* the box's grid lines */
    int n;                  /* nodes around (box = wall) */
    int layers;             /* quads across the ring */
    int *box;               /* n grid node indices, counter-clockwise */
    double *wall;           /* n wall points on the circle */
    double *frac;           /* layers + 1 fractions from the wall (0) to the box (1) */
};

static int grid_node(int nx, int i, int j) { return j * (nx + 1) + i; }

/* The smallest box of grid lines holding a square of half-width a about the
 * centre: PPCZ_ERR_INPUT if the domain has no such lines. */
static int choose_box(const struct ppcz_prep_scene *s, const double *gx, int nx, const double *gy,
                      int ny, double a, struct ring *r)
{
    double cx = s->wellbore_x, cy = s->wellbore_y;
    r->i0 = r->j0 = -1;
    r->i1 = r->j1 = -1;
    for (int i = 0; i <= nx; i++) {
        if (gx[i] <= cx - a)
            r->i0 = i;
        if (r->i1 < 0 && gx[i] >= cx + a)
            r->i1 = i;
    }
    for (int j = 0; j <= ny; j++) {
        if (gy[j] <= cy - a)
            r->j0 = j;
        if (r->j1 < 0 && gy[j] >= cy + a)
            r->j1 = j;
    }
    PPCZ_CHECK(r->i0 >= 0 && r->i1 >= 0 && r->j0 >= 0 && r->j1 >= 0, PPCZ_ERR_INPUT,
               "%s: a round wellbore needs a ring of %.4g m about it, which leaves the domain "
               "(mesh.wellbore = staircase, or a smaller mesh.size_m)",
               ppcz_prep_scene_origin(s, "mesh", "wellbore"), a - 0.5 * s->wellbore_diameter);
    r->n = 2 * (r->i1 - r->i0) + 2 * (r->j1 - r->j0);
    return 0;
}

/* The box's nodes counter-clockwise from its lower left corner, and their
 * wall points. */
static void map_wall(const struct ppcz_prep_scene *s, const double *gx, int nx, const double *gy,
                     struct ring *r)
{
    const int corner_i[5] = {r->i0, r->i1, r->i1, r->i0, r->i0};
    const int corner_j[5] = {r->j0, r->j0, r->j1, r->j1, r->j0};
    double cx = s->wellbore_x, cy = s->wellbore_y, radius = 0.5 * s->wellbore_diameter;
    double prev = atan2(gy[r->j0] - cy, gx[r->i0] - cx);
    int k = 0;
    for (int side = 0; side < 4; side++) {
        int ia = corner_i[side], ja = corner_j[side], ib = corner_i[side + 1], jb = corner_j[side + 1];
        double end = atan2(gy[jb] - cy, gx[ib] - cx);
        while (end <= prev)
            end += 2 * PPCZ_PI;
        int steps = abs(ib - ia) + abs(jb - ja), di = (ib > ia) - (ib < ia), dj = (jb > ja) - (jb < ja);
        double length = hypot(gx[ib] - gx[ia], gy[jb] - gy[ja]);
        for (int t = 0; t < steps; t++, k++) {
            int i = ia + t * di, j = ja + t * dj;
            double f = hypot(gx[i] - gx[ia], gy[j] - gy[ja]) / length, phi = prev + f * (end - prev);
            r->box[k] = grid_node(nx, i, j);
            r->wall[2 * k] = cx + radius * cos(phi);
            r->wall[2 * k + 1] = cy + radius * sin(phi);
        }
        prev = end;
    }
}

/* Layer fractions: cells growing geometrically from the wall spacing to the
 * box's cell (about so on a ray of mean length). */
static void grade_layers(double wall_cell, double box_cell, struct ring *r)
{
    r->frac[0] = 0;
    double q = r->layers > 1 ? pow(box_cell / wall_cell, 1.0 / (r->layers - 1)) : 1, sum = 0, t = 1;
    for (int l = 0; l < r->layers; l++, t *= q)
        sum += t;
    t = 1;
    for (int l = 1; l <= r->layers; l++, t *= q)
        r->frac[l] = r->frac[l - 1] + t / sum;
    r->frac[r->layers] = 1;
}

/* Phase by centroid, as the grid's (every gravel, a bounding-box test first). */
static void mark_ring(struct ppcz_prep_mesh *m, int first, const struct ppcz_prep_packing *packing)
{
    for (int q = first; q < m->quad_count; q++) {
        const int *v = &m->quad[4 * q];
        double cx = 0, cy = 0;
        for (int c = 0; c < 4; c++) {
            cx += 0.25 * m->xy[2 * v[c]];
            cy += 0.25 * m->xy[2 * v[c] + 1];
        }
        for (int k = 0; packing && k < packing->count; k++) {
            const struct ppcz_prep_gravel *g = &packing->gravels[k];
            if (fabs(cx - g->x) < g->radius && fabs(cy - g->y) < g->radius &&
                hypot(cx - g->x, cy - g->y) < g->radius) {
                m->phase[q] = PPCZ_PHASE_GRAVEL;
                m->grain[q] = k;
                break;
            }
        }
    }
}

int ppcz_prep_wellbore_ring(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *packing,
                            const double *gx, int nx, const double *gy, int ny,
                            struct ppcz_prep_mesh **mesh)
{
    int status = 0;
    struct ppcz_prep_mesh *grid = *mesh, *m = NULL;
    struct ring r = {0};
    double radius = 0.5 * s->wellbore_diameter;
    double h = s->mesh_size, hw = s->wellbore_mesh_size > 0 ? s->wellbore_mesh_size : h;
    /* A box of n = 8a/h nodes spaces the wall 2 pi R / n = hw apart; at
     * least three cells and half a radius between wall and box. */
    double a = fmax(fmax(1.5 * radius, radius + 3 * h), PPCZ_PI * radius * h / (4 * hw));
    PPCZ_CALL_GOTO(choose_box(s, gx, nx, gy, ny, a, &r));
    r.box = ppcz_malloc((size_t)r.n * sizeof(int));
    r.wall = ppcz_malloc((size_t)r.n * 2 * sizeof(double));
    PPCZ_CHECK_GOTO(r.box && r.wall, PPCZ_ERR_NOMEM, "wellbore ring: no memory for %d nodes", r.n);
    map_wall(s, gx, nx, gy, &r);
    double thinnest = fmin(fmin(s->wellbore_x - gx[r.i0], gx[r.i1] - s->wellbore_x),
                           fmin(s->wellbore_y - gy[r.j0], gy[r.j1] - s->wellbore_y)) - radius;
    double box_cell = 0.5 * ((gx[r.i1] - gx[r.i0]) / (r.i1 - r.i0) + (gy[r.j1] - gy[r.j0]) / (r.j1 - r.j0));
    double wall_cell = 2 * PPCZ_PI * radius / r.n, mean_ray = 0;
    for (int k = 0; k < r.n; k++)
        mean_ray += hypot(grid->xy[2 * r.box[k]] - r.wall[2 * k],
                          grid->xy[2 * r.box[k] + 1] - r.wall[2 * k + 1]) / r.n;
    /* Layers for the mean ray: the diagonal ones stretch less, the thinnest
     * ones flatten. */
    r.layers = (int)fmax(2, lround(mean_ray / (0.5 * (wall_cell + box_cell))));
    r.frac = ppcz_malloc((size_t)(r.layers + 1) * sizeof(double));
    PPCZ_CHECK_GOTO(r.frac, PPCZ_ERR_NOMEM, "wellbore ring: no memory for %d layers", r.layers);
    grade_layers(wall_cell, box_cell, &r);

    int ring_nodes = r.layers * r.n, kept = 0;
    PPCZ_CALL_GOTO(ppcz_prep_mesh_create(grid->node_count + ring_nodes, grid->quad_count + ring_nodes, &m));
    for (int i = 0; i < 2 * grid->node_count; i++)
        m->xy[i] = grid->xy[i];
    for (int q = 0; q < grid->quad_count; q++) {
        int i = q % nx, j = q / nx;
        if (i >= r.i0 && i < r.i1 && j >= r.j0 && j < r.j1)
            continue; /* inside the box: the ring replaces it */
        for (int c = 0; c < 4; c++)
            m->quad[4 * kept + c] = grid->quad[4 * q + c];
        m->phase[kept] = grid->phase[q];
        m->grain[kept] = grid->grain[q];
        kept++;
    }
    /* Ring node (l, k), l = 0 the wall, l = layers the box's grid node: near
     * the wall on circles (the same radial cell on every ray, so no direction
     * is weaker than another where the hoop stress peaks), blended with weight
     * frac^2 into the straight line to the box node. */
    int base = grid->node_count, first = kept;
    for (int l = 0; l < r.layers; l++)
        for (int k = 0; k < r.n; k++) {
            const double *b = &grid->xy[2 * r.box[k]], *w = &r.wall[2 * k];
            double f = r.frac[l], blend = f * f, grow = 1 + f * thinnest / radius;
            double circle[2] = {s->wellbore_x + grow * (w[0] - s->wellbore_x),
                                s->wellbore_y + grow * (w[1] - s->wellbore_y)};
            for (int c = 0; c < 2; c++)
                m->xy[2 * (base + l * r.n + k) + c] =
                    (1 - blend) * circle[c] + blend * (w[c] + f * (b[c] - w[c]));
        }
    for (int l = 0; l < r.layers; l++)
        for (int k = 0; k < r.n; k++) {
            int k1 = (k + 1) % r.n;
            int *v = &m->quad[4 * kept];
            v[0] = l + 1 < r.layers ? base + (l + 1) * r.n + k : r.box[k];
            v[1] = l + 1 < r.layers ? base + (l + 1) * r.n + k1 : r.box[k1];
            v[2] = base + l * r.n + k1;
            v[3] = base + l * r.n + k;
            m->phase[kept] = PPCZ_PHASE_MATRIX;
            m->grain[kept] = -1;
            kept++;
        }
    m->quad_count = kept;
    m->ring_wall_nodes = r.n;
    m->ring_layers = r.layers;
    m->ring_box_cells[0] = r.i1 - r.i0;
    m->ring_box_cells[1] = r.j1 - r.j0;
    mark_ring(m, first, packing);
    ppcz_prep_mesh_destroy(grid);
    *mesh = m;
    m = NULL;
done:
    free(r.box);
    free(r.wall);
    free(r.frac);
    ppcz_prep_mesh_destroy(m);
    return status;
}
