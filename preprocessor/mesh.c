/* mesh.c: the quad mesh container, and the checks every mesh passes before
 * cohesive insertion: counter-clockwise corners, no inverted, non-convex or
 * degenerate quad, and a quality report (scaled Jacobian, aspect ratio). */
#include "ppcz_prep.h"
#include "ppcz_alloc.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

int ppcz_prep_mesh_create(int node_count, int quad_count, struct ppcz_prep_mesh **result)
{
    int status = 0;
    size_t nodes = (size_t)(node_count > 0 ? node_count : 1);
    size_t quads = (size_t)(quad_count > 0 ? quad_count : 1);
    struct ppcz_prep_mesh *m = ppcz_calloc(1, sizeof *m);
    *result = NULL;
    PPCZ_CHECK_GOTO(m, PPCZ_ERR_NOMEM, "mesh: no memory for %d nodes, %d quads", node_count,
                    quad_count);
    m->node_count = node_count;
    m->quad_count = quad_count;
    m->xy = ppcz_malloc(nodes * 2 * sizeof(double));
    m->quad = ppcz_malloc(quads * 4 * sizeof(int));
    m->phase = ppcz_calloc(quads, sizeof(int));
    m->grain = ppcz_malloc(quads * sizeof(int));
    PPCZ_CHECK_GOTO(m->xy && m->quad && m->phase && m->grain, PPCZ_ERR_NOMEM,
                    "mesh: no memory for %d nodes, %d quads", node_count, quad_count);
    for (int q = 0; q < quad_count; q++)
        m->grain[q] = -1;
    *result = m;
done:
    if (status < 0)
        ppcz_prep_mesh_destroy(m);
    return status;
}

void ppcz_prep_mesh_destroy(struct ppcz_prep_mesh *m)
{
    if (!m)
        return;
    free(m->xy);
    free(m->quad);
    free(m->phase);
    free(m->grain);
    free(m);
}

/* Scaled Jacobian at each corner: sin of the corner angle, negative when the
 * corner turns the wrong way. */
static void corner_quality(const struct ppcz_prep_mesh *m, int q, double quality[4], double edge[4])
{
    const int *v = &m->quad[4 * q];
    for (int k = 0; k < 4; k++) {
        const double *p = &m->xy[2 * v[k]], *next = &m->xy[2 * v[(k + 1) % 4]],
                     *prev = &m->xy[2 * v[(k + 3) % 4]];
        double ax = next[0] - p[0], ay = next[1] - p[1];
        double bx = prev[0] - p[0], by = prev[1] - p[1];
        double la = hypot(ax, ay), lb = hypot(bx, by);
        edge[k] = la;
        quality[k] = (la > 0 && lb > 0) ? (ax * by - ay * bx) / (la * lb) : 0;
    }
}

int ppcz_prep_mesh_check(struct ppcz_prep_mesh *m, double min_quality)
{
    PPCZ_CHECK(m->quad_count > 0, PPCZ_ERR_INPUT, "mesh: no quadrilateral elements");
    double sum = 0;
    m->min_quality = 1e300;
    m->max_aspect = 0;
    m->min_edge = 1e300;
    m->max_edge = 0;
    for (int q = 0; q < m->quad_count; q++) {
        double quality[4], edge[4];
        corner_quality(m, q, quality, edge);
        int negative = 0;
        for (int k = 0; k < 4; k++)
            negative += quality[k] < 0;
        if (negative == 4) { /* clockwise: reverse, it is only an orientation */
            int *v = &m->quad[4 * q], t = v[1];
            v[1] = v[3];
            v[3] = t;
            corner_quality(m, q, quality, edge);
        }
        double worst = fmin(fmin(quality[0], quality[1]), fmin(quality[2], quality[3]));
        const int *v = &m->quad[4 * q];
        double cx = 0.25 * (m->xy[2 * v[0]] + m->xy[2 * v[1]] + m->xy[2 * v[2]] + m->xy[2 * v[3]]);
        double cy = 0.25 * (m->xy[2 * v[0] + 1] + m->xy[2 * v[1] + 1] + m->xy[2 * v[2] + 1] +
                            m->xy[2 * v[3] + 1]);
        PPCZ_CHECK(worst > 0, PPCZ_ERR_INPUT,
                   "mesh element %d at (%.6g, %.6g): inverted or non-convex quad (scaled Jacobian %.3g)",
                   q + 1, cx, cy, worst);
        PPCZ_CHECK(worst >= min_quality, PPCZ_ERR_INPUT,
                   "mesh element %d at (%.6g, %.6g): degenerate quad, scaled Jacobian %.3g below "
                   "mesh.min_quality %.3g", q + 1, cx, cy, worst, min_quality);
        double lo = fmin(fmin(edge[0], edge[1]), fmin(edge[2], edge[3]));
        double hi = fmax(fmax(edge[0], edge[1]), fmax(edge[2], edge[3]));
        m->min_quality = fmin(m->min_quality, worst);
        m->max_aspect = fmax(m->max_aspect, hi / lo);
        m->min_edge = fmin(m->min_edge, lo);
        m->max_edge = fmax(m->max_edge, hi);
        sum += worst;
    }
    m->mean_quality = sum / m->quad_count;
    return 0;
}

int ppcz_prep_mesh_compact(struct ppcz_prep_mesh *m)
{
    int status = 0;
    size_t n_alloc = (size_t)(m->node_count > 0 ? m->node_count : 1);
    int *map = ppcz_malloc(n_alloc * sizeof(int));
    double *xy = ppcz_malloc(n_alloc * 2 * sizeof(double));
    PPCZ_CHECK_GOTO(map && xy, PPCZ_ERR_NOMEM, "mesh: no memory to compact %d nodes",
                    m->node_count);
    for (int i = 0; i < m->node_count; i++)
        map[i] = -1;
    int n = 0;
    for (int i = 0; i < 4 * m->quad_count; i++) {
        int v = m->quad[i];
        PPCZ_CHECK_GOTO(v >= 0 && v < m->node_count, PPCZ_ERR_INPUT,
                        "mesh element %d: node index %d out of range", i / 4 + 1, v + 1);
        if (map[v] < 0) {
            map[v] = n;
            xy[2 * n] = m->xy[2 * v];
            xy[2 * n + 1] = m->xy[2 * v + 1];
            n++;
        }
        m->quad[i] = map[v];
    }
    free(m->xy);
    m->xy = xy;
    xy = NULL;
    m->node_count = n;
done:
    free(map);
    free(xy);
    return status;
}
