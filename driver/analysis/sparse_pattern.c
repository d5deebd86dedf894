/* sparse_pattern.c: the compressed-sparse-column pattern of the global
 * Jacobian, built once from the element dof lists (every diagonal included),
 * and each element's scatter map: where entry (i, j) of its matrix goes. */
#include "analysis_private.h"

#include <stdlib.h>
#include <string.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"

static int compare_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

void ppcz_sparse_pattern_free(ppcz_sparse_pattern *p)
{
    if (!p)
        return;
    free(p->column_start);
    free(p->row);
    free(p->diagonal);
    memset(p, 0, sizeof *p);
}

static int find_position(const ppcz_sparse_pattern *p, int row, int column)
{
    int lo = p->column_start[column], hi = p->column_start[column + 1] - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        if (p->row[mid] == row)
            return mid;
        if (p->row[mid] < row)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* Each element's scatter map, in element order: where entry (i, j) of its
 * matrix goes in the pattern's values. */
static int scatter_maps_build(ppcz_analysis *a, long scatter_total)
{
    const ppcz_model *m = a->model;
    const ppcz_sparse_pattern *p = &a->pattern;
    a->element_scatter_start = ppcz_malloc(sizeof(long) * ((size_t)m->element_count + 1));
    a->element_scatter = ppcz_malloc(sizeof(int) * (size_t)(scatter_total + 1));
    PPCZ_CHECK(a->element_scatter_start && a->element_scatter, PPCZ_ERR_NOMEM,
               "out of memory building the scatter maps");
    long position = 0;
    for (int e = 0; e < m->element_count; e++) {
        a->element_scatter_start[e] = position;
        int start = a->element_dof_start[e], size = a->element_dof_start[e + 1] - start;
        const int *g = &a->element_dofs[start];
        for (int jj = 0; jj < size; jj++)
            for (int ii = 0; ii < size; ii++)
                a->element_scatter[position++] = find_position(p, g[ii], g[jj]);
    }
    a->element_scatter_start[m->element_count] = position;
    return 0;
}

int ppcz_sparse_pattern_build(ppcz_analysis *a)
{
    int status = 0;
    const ppcz_model *m = a->model;
    ppcz_sparse_pattern *p = &a->pattern;
    int n = a->dof_count;
    p->n = n;
    int *rows = NULL;
    long *fill = NULL;
    long *count = ppcz_calloc((size_t)n + 1, sizeof *count);
    PPCZ_CHECK_GOTO(count, PPCZ_ERR_NOMEM, "out of memory building the matrix pattern");
    for (int j = 0; j < n; j++)
        count[j] = 1; /* the diagonal */
    long scatter_total = 0;
    for (int e = 0; e < m->element_count; e++) {
        int start = a->element_dof_start[e], size = a->element_dof_start[e + 1] - start;
        for (int k = 0; k < size; k++)
            count[a->element_dofs[start + k]] += size;
        scatter_total += (long)size * size;
    }
    long total = 0;
    for (int j = 0; j < n; j++)
        total += count[j];
    rows = ppcz_malloc(sizeof *rows * (size_t)(total + 1));
    fill = ppcz_malloc(sizeof *fill * ((size_t)n + 1));
    p->column_start = ppcz_malloc(sizeof(int) * ((size_t)n + 1));
    p->diagonal = ppcz_malloc(sizeof(int) * ((size_t)n + 1));
    PPCZ_CHECK_GOTO(rows && fill && p->column_start && p->diagonal, PPCZ_ERR_NOMEM,
                    "out of memory building the matrix pattern");
    fill[0] = 0;
    for (int j = 0; j < n; j++)
        fill[j + 1] = fill[j] + count[j];
    for (int j = 0; j < n; j++) {
        rows[fill[j]] = j;
        count[j] = fill[j] + 1; /* next free slot */
    }
    for (int e = 0; e < m->element_count; e++) {
        int start = a->element_dof_start[e], size = a->element_dof_start[e + 1] - start;
        const int *g = &a->element_dofs[start];
        for (int jj = 0; jj < size; jj++)
            for (int ii = 0; ii < size; ii++)
                rows[count[g[jj]]++] = g[ii];
    }
    /* sort and compact each column */
    long out = 0;
    for (int j = 0; j < n; j++) {
        long begin = fill[j], end = count[j];
        qsort(rows + begin, (size_t)(end - begin), sizeof *rows, compare_int);
        p->column_start[j] = (int)out;
        for (long k = begin; k < end; k++)
            if (k == begin || rows[k] != rows[k - 1])
                rows[out++] = rows[k];
    }
    p->column_start[n] = (int)out;
    p->nnz = (int)out;
    int *shrunk = ppcz_realloc(rows, sizeof *rows * (size_t)(out + 1));
    p->row = shrunk ? shrunk : rows; /* not shrunk: the longer array serves */
    rows = NULL;
    for (int j = 0; j < n; j++)
        p->diagonal[j] = find_position(p, j, j);
    PPCZ_CALL_GOTO(scatter_maps_build(a, scatter_total));
done:
    free(rows);
    free(fill);
    free(count);
    return status;
}
