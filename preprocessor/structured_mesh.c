/* structured_mesh.c: the fallback mesh that never fails.  A uniform quad grid
 * over the domain; each quad takes the phase of the gravel its centroid lies
 * in (staircase interfaces); quads whose centroid is in the wellbore are
 * removed (a staircase hole).  Any packing fraction meshes. */
#include "prep_internal.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

int ppcz_structured_mesh(const struct ppcz_scene *s, const struct ppcz_packing *packing,
                         struct ppcz_mesh **result)
{
    double t0 = prep_seconds();
    *result = NULL;
    /* Even counts put grid lines through the centre (KGD and Sneddon lines). */
    int nx = 2 * (int)fmax(1, lround(0.5 * s->width / s->mesh_size));
    int ny = 2 * (int)fmax(1, lround(0.5 * s->height / s->mesh_size));
    double hx = s->width / nx, hy = s->height / ny;
    double x0 = -0.5 * s->width, y0 = -0.5 * s->height;
    PPCZ_CHECK((double)nx * ny < 2e8, PPCZ_ERR_INPUT, "%s: %d x %d quads is too many",
               ppcz_scene_origin(s, "mesh", "size_m"), nx, ny);
    struct ppcz_mesh *m = ppcz_mesh_alloc((nx + 1) * (ny + 1), nx * ny);
    PPCZ_CHECK(m, PPCZ_ERR_NOMEM, "structured mesh: no memory for %d x %d quads", nx, ny);
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            m->xy[2 * (j * (nx + 1) + i)] = x0 + i * hx;
            m->xy[2 * (j * (nx + 1) + i) + 1] = y0 + j * hy;
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int *v = &m->quad[4 * (j * nx + i)], n0 = j * (nx + 1) + i;
            v[0] = n0;
            v[1] = n0 + 1;
            v[2] = n0 + nx + 2;
            v[3] = n0 + nx + 1;
        }
    /* Phase by centroid: visit only the cells under each gravel. */
    for (int k = 0; packing && k < packing->count; k++) {
        const struct ppcz_gravel *g = &packing->gravels[k];
        int i0 = (int)fmax(0, floor((g->x - g->radius - x0) / hx));
        int i1 = (int)fmin(nx - 1, ceil((g->x + g->radius - x0) / hx));
        int j0 = (int)fmax(0, floor((g->y - g->radius - y0) / hy));
        int j1 = (int)fmin(ny - 1, ceil((g->y + g->radius - y0) / hy));
        for (int j = j0; j <= j1; j++)
            for (int i = i0; i <= i1; i++) {
                double cx = x0 + (i + 0.5) * hx, cy = y0 + (j + 0.5) * hy;
                if (hypot(cx - g->x, cy - g->y) < g->radius) {
                    m->phase[j * nx + i] = PPCZ_PHASE_GRAVEL;
                    m->grain[j * nx + i] = k;
                }
            }
    }
    if (s->wellbore_diameter > 0) {
        int kept = 0;
        for (int q = 0; q < m->quad_count; q++) {
            int i = q % nx, j = q / nx;
            double cx = x0 + (i + 0.5) * hx, cy = y0 + (j + 0.5) * hy;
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
    int rc = ppcz_mesh_compact(m);
    if (rc == 0)
        rc = ppcz_mesh_check(m, s->min_quality);
    if (rc < 0) {
        ppcz_mesh_destroy(m);
        return rc;
    }
    m->seconds = prep_seconds() - t0;
    *result = m;
    return 0;
}
