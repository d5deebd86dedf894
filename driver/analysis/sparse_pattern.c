/* sparse_pattern.c: the compressed-sparse-column pattern of the global
 * Jacobian, built once from the element dof lists (every diagonal included),
 * and each element's scatter map: where entry (i, j) of its matrix goes. */
#include "analysis_private.h"

#include <stdlib.h>
#include <string.h>

#include "ppcz_error.h"

static int compare_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

void ppcz_sparse_pattern_free(ppcz_sparse_pattern *p)
{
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

int ppcz_sparse_pattern_build(ppcz_analysis *a)
{
    const ppcz_model *m = a->model;
    ppcz_sparse_pattern *p = &a->pattern;
    int n = a->dof_count;
    p->n = n;
    long *count = calloc((size_t)n + 1, sizeof *count);
    PPCZ_CHECK(count, PPCZ_ERR_NOMEM, "out of memory building the matrix pattern");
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
    int *rows = malloc(sizeof *rows * (size_t)(total + 1));
    long *fill = malloc(sizeof *fill * ((size_t)n + 1));
    p->column_start = malloc(sizeof(int) * ((size_t)n + 1));
    p->diagonal = malloc(sizeof(int) * ((size_t)n + 1));
    if (!rows || !fill || !p->column_start || !p->diagonal) {
        free(count);
        free(rows);
        free(fill);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory building the matrix pattern");
    }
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
    p->row = realloc(rows, sizeof *rows * (size_t)(out + 1));
    if (!p->row)
        p->row = rows;
    free(fill);
    free(count);
    for (int j = 0; j < n; j++)
        p->diagonal[j] = find_position(p, j, j);
    /* element scatter maps */
    a->element_scatter_start = malloc(sizeof(long) * ((size_t)m->element_count + 1));
    a->element_scatter = malloc(sizeof(int) * (size_t)(scatter_total + 1));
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
