/* renumber.c: where METIS is used in the preprocessor.  The nodes are renumbered
 * by METIS nested dissection (METIS_NodeND) of the nodal graph (two nodes are
 * adjacent when an element, bulk or cohesive, holds both), so the deck's node
 * numbers follow the geometry in nested blocks: neighbouring nodes have close
 * numbers, which keeps assembly and the solver's first ordering local.  Bulk
 * nodes stay first, middle (fluid) nodes after them, each block in METIS order.
 * Elements are then sorted by their smallest node (cohesive: by class first).
 * METIS_OK (= 1) is translated to the ppcz convention here and nowhere else. */
#include "ppcz_prep.h"
#include "ppcz_alloc.h"
#include "ppcz_error.h"

#include <metis.h>
#include <stdlib.h>
#include <string.h>

static int metis_status(int status, const char *what)
{
    if (status == METIS_OK)
        return 0;
    return PPCZ_FAIL(PPCZ_ERR_LIBRARY, "METIS %s failed (%s)", what,
                     status == METIS_ERROR_MEMORY ? "out of memory" :
                     status == METIS_ERROR_INPUT ? "bad input" : "error");
}

static int by_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Build the CSR nodal graph (no self loops) from the element cliques. */
static int nodal_graph(const struct ppcz_prep_model *m, idx_t **xadj_out, idx_t **adjncy_out)
{
    int status = 0;
    size_t pairs = (size_t)m->quad_count * 12 + (size_t)m->cohesive_count * 30;
    uint64_t *edge = ppcz_malloc((pairs ? pairs : 1) * sizeof *edge);
    idx_t *xadj = ppcz_calloc((size_t)m->node_count + 1, sizeof *xadj), *adjncy = NULL;
    PPCZ_CHECK_GOTO(edge && xadj, PPCZ_ERR_NOMEM, "renumbering: no memory for %zu graph edges",
                    pairs);
    size_t n = 0;
    for (int e = 0; e < m->quad_count; e++)
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (i != j)
                    edge[n++] = (uint64_t)m->quad[4 * e + i] << 32 | (uint32_t)m->quad[4 * e + j];
    for (int e = 0; e < m->cohesive_count; e++)
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                if (i != j && m->cohesive[6 * e + i] != m->cohesive[6 * e + j])
                    edge[n++] = (uint64_t)m->cohesive[6 * e + i] << 32 | (uint32_t)m->cohesive[6 * e + j];
    qsort(edge, n, sizeof *edge, by_u64);
    size_t unique = 0;
    for (size_t i = 0; i < n; i++)
        if (i == 0 || edge[i] != edge[i - 1])
            edge[unique++] = edge[i];
    adjncy = ppcz_malloc((unique ? unique : 1) * sizeof *adjncy);
    PPCZ_CHECK_GOTO(adjncy, PPCZ_ERR_NOMEM, "renumbering: no memory for %zu graph edges", unique);
    for (size_t i = 0; i < unique; i++) {
        xadj[(edge[i] >> 32) + 1]++;
        adjncy[i] = (idx_t)(edge[i] & 0xffffffffu);
    }
    for (int v = 0; v < m->node_count; v++)
        xadj[v + 1] += xadj[v];
    *xadj_out = xadj;
    *adjncy_out = adjncy;
done:
    free(edge);
    if (status < 0) {
        free(xadj);
        free(adjncy);
    }
    return status;
}

static const int *sort_nodes;
static int sort_width;
static int sort_key(const int *el)
{
    int lo = el[0];
    for (int i = 1; i < sort_width; i++)
        lo = el[i] < lo ? el[i] : lo;
    return lo;
}
static int by_smallest_node(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    int kx = sort_key(sort_nodes + sort_width * x), ky = sort_key(sort_nodes + sort_width * y);
    if (kx != ky)
        return kx < ky ? -1 : 1;
    return x - y;
}

/* Reorder an element array (width ints each) and a parallel int array by
 * the elements' smallest node; with class_first, class by class. */
static int reorder(int *nodes, int *attribute, int count, int width, const int *class_first)
{
    int status = 0;
    size_t n = (size_t)(count ? count : 1);
    int *order = ppcz_malloc(n * sizeof(int));
    int *copy = ppcz_malloc(n * (size_t)width * sizeof(int));
    int *attr = ppcz_malloc(n * sizeof(int));
    PPCZ_CHECK_GOTO(order && copy && attr, PPCZ_ERR_NOMEM, "renumbering: no memory for %d elements",
                    count);
    for (int i = 0; i < count; i++)
        order[i] = i;
    sort_nodes = nodes;
    sort_width = width;
    qsort(order, (size_t)count, sizeof(int), by_smallest_node);
    int k = 0;
    /* A stable pass by class keeps each class contiguous (one elset each). */
    for (int cls = 0; cls < (class_first ? PPCZ_COH_CLASSES : 1); cls++)
        for (int i = 0; i < count; i++)
            if (!class_first || class_first[order[i]] == cls) {
                memcpy(copy + (size_t)width * k, nodes + (size_t)width * order[i], (size_t)width * sizeof(int));
                attr[k++] = attribute[order[i]];
            }
    memcpy(nodes, copy, (size_t)count * (size_t)width * sizeof(int));
    memcpy(attribute, attr, (size_t)count * sizeof(int));
done:
    free(order);
    free(copy);
    free(attr);
    return status;
}

/* Apply new_of_old to the nodes and everything that refers to them. */
static int apply_node_order(struct ppcz_prep_model *m, const int *new_of_old)
{
    int status = 0;
    size_t n = (size_t)m->node_count;
    double *xy = ppcz_malloc(n * 2 * sizeof(double));
    int *flags = ppcz_malloc(n * sizeof(int));
    PPCZ_CHECK_GOTO(xy && flags, PPCZ_ERR_NOMEM, "renumbering: no memory for %d nodes",
                    m->node_count);
    for (int v = 0; v < m->node_count; v++) {
        xy[2 * new_of_old[v]] = m->xy[2 * v];
        xy[2 * new_of_old[v] + 1] = m->xy[2 * v + 1];
        flags[new_of_old[v]] = m->boundary_flags[v];
    }
    memcpy(m->xy, xy, n * 2 * sizeof(double));
    memcpy(m->boundary_flags, flags, n * sizeof(int));
    for (int i = 0; i < 4 * m->quad_count; i++)
        m->quad[i] = new_of_old[m->quad[i]];
    for (int i = 0; i < 6 * m->cohesive_count; i++)
        m->cohesive[i] = new_of_old[m->cohesive[i]];
    if (m->injection_node >= 0)
        m->injection_node = new_of_old[m->injection_node];
done:
    free(xy);
    free(flags);
    return status;
}

/* The METIS nested-dissection order, bulk nodes first, then applied. */
static int renumber_nodes(struct ppcz_prep_model *m)
{
    int status = 0;
    idx_t *xadj = NULL, *adjncy = NULL, nvtxs = m->node_count, options[METIS_NOPTIONS];
    idx_t *perm = ppcz_malloc((size_t)nvtxs * sizeof *perm);
    idx_t *iperm = ppcz_malloc((size_t)nvtxs * sizeof *iperm);
    int *new_of_old = ppcz_malloc((size_t)nvtxs * sizeof(int));
    PPCZ_CHECK_GOTO(perm && iperm && new_of_old, PPCZ_ERR_NOMEM,
                    "renumbering: no memory for %d nodes", m->node_count);
    PPCZ_CALL_GOTO(nodal_graph(m, &xadj, &adjncy));
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    PPCZ_CALL_GOTO(metis_status(METIS_NodeND(&nvtxs, xadj, adjncy, NULL, options, perm, iperm),
                                "NodeND"));
    /* perm[i] is the old node at METIS position i: bulk block, then middle block. */
    int next = 0;
    for (int pass = 0; pass < 2; pass++)
        for (idx_t i = 0; i < nvtxs; i++) {
            int old = (int)perm[i];
            if ((old < m->bulk_node_count) == (pass == 0))
                new_of_old[old] = next++;
        }
    PPCZ_CALL_GOTO(apply_node_order(m, new_of_old));
done:
    free(xadj);
    free(adjncy);
    free(perm);
    free(iperm);
    free(new_of_old);
    return status;
}

/* Quads: reorder, and remap the wall faces that point at them. */
static int reorder_quads(struct ppcz_prep_model *m)
{
    int status = 0;
    size_t n = (size_t)(m->quad_count ? m->quad_count : 1);
    int *old_index = ppcz_malloc(n * sizeof(int));
    int *new_of_old = ppcz_malloc(n * sizeof(int));
    int *phase = ppcz_malloc(n * sizeof(int));
    PPCZ_CHECK_GOTO(old_index && new_of_old && phase, PPCZ_ERR_NOMEM,
                    "renumbering: no memory for %d quads", m->quad_count);
    for (int q = 0; q < m->quad_count; q++)
        old_index[q] = q;
    PPCZ_CALL_GOTO(reorder(m->quad, old_index, m->quad_count, 4, NULL));
    for (int q = 0; q < m->quad_count; q++) {
        phase[q] = m->phase[old_index[q]];
        new_of_old[old_index[q]] = q;
    }
    memcpy(m->phase, phase, (size_t)m->quad_count * sizeof(int));
    for (int i = 0; i < m->wall_face_count; i++)
        m->wall_face[2 * i] = new_of_old[m->wall_face[2 * i]];
done:
    free(old_index);
    free(new_of_old);
    free(phase);
    return status;
}

static int reorder_cohesive(struct ppcz_prep_model *m)
{
    int status = 0;
    int *cls = ppcz_malloc((size_t)(m->cohesive_count ? m->cohesive_count : 1) * sizeof(int));
    PPCZ_CHECK_GOTO(cls, PPCZ_ERR_NOMEM, "renumbering: no memory for %d cohesive elements",
                    m->cohesive_count);
    memcpy(cls, m->cohesive_class, (size_t)m->cohesive_count * sizeof(int));
    PPCZ_CALL_GOTO(reorder(m->cohesive, m->cohesive_class, m->cohesive_count, 6, cls));
done:
    free(cls);
    return status;
}

int ppcz_prep_renumber(struct ppcz_prep_model *m)
{
    PPCZ_CALL(renumber_nodes(m));
    PPCZ_CALL(reorder_quads(m));
    return reorder_cohesive(m);
}
