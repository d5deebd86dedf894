/* lu_factors.c: a single-precision copy of UMFPACK's LU factors and the
 * triangular solves that apply it as GMRES's preconditioner.
 *
 * A reused factorization is applied 10-15 times per Newton iteration,
 * and every application reads all of L and U: with UMFPACK's own solve
 * (double precision, one thread) that was 61-63 % of the field run
 * (docs/solver-study.md).  The copy stores 4-byte values and indices, and
 * the subtrees of the factors' elimination tree below its top separator are
 * dealt into two sets that share no entry, solved on two threads; only the
 * separator is solved on one.  Both solves go by rows (dot products); U's
 * rows lie in memory in the order the backward solve takes them.  The
 * factors are UMFPACK's; a preconditioned vector differs from its solve by
 * single-precision rounding, far below what the stale factors already leave
 * for GMRES to correct.
 *
 * The partition does not depend on the thread count, and each thread keeps
 * its part's loop order, so a solve gives the same bits on 1 or 2 threads. */
#include "solver_private.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"

#define PARTS 2            /* independent subtrees solved side by side */
#define PART_IMBALANCE 0.03 /* split the tree until the parts differ by this share, */
#define SEPARATOR_MAX 0.25  /* but not past this share on one thread */

struct ppcz_lu_factors {
    int n;
    int *row_permutation, *column_permutation; /* P, Q of P R A Q = L U */
    double *row_scale; /* R's diagonal, to multiply by (UMFPACK's scaling; 1 if none) */
    int *l_start, *l_column;                   /* strictly lower L by rows (unit diagonal) */
    int *u_start, *u_row;                      /* strictly upper U by columns (partition) */
    int *ur_start, *ur_end, *ur_column;        /* the same by rows, laid out in the
                                                  backward solve's order */
    float *l_value, *u_value, *ur_value;
    double *u_diagonal;
    int *order;     /* pivots by part: part 0, part 1, then the separator, each ascending */
    int part_start[PARTS + 2];
    double parallel_share; /* share of the entries solved side by side */
    double *work;
};

void ppcz_lu_factors_destroy(ppcz_lu_factors *f)
{
    if (!f)
        return;
    free(f->row_permutation);
    free(f->column_permutation);
    free(f->row_scale);
    free(f->l_start);
    free(f->l_column);
    free(f->u_start);
    free(f->u_row);
    free(f->ur_start);
    free(f->ur_end);
    free(f->ur_column);
    free(f->l_value);
    free(f->u_value);
    free(f->ur_value);
    free(f->u_diagonal);
    free(f->order);
    free(f->work);
    free(f);
}

/* Values below single precision's normal range would be denormals, which
 * x86 computes with slowly; against entries of order 1 (the matrix is
 * equilibrated) they are nothing. */
static float to_single(double v)
{
    return fabs(v) < FLT_MIN ? 0.0f : (float)v;
}

typedef struct subtree_ref {
    double weight;
    int root;
} subtree_ref;

static int heavier_first(const void *a, const void *b)
{
    const subtree_ref *x = a, *y = b;
    return x->weight < y->weight ? 1 : x->weight > y->weight ? -1 : x->root - y->root;
}

/* Longest-processing-time dealing of subtrees to the parts (sorts them,
 * heaviest first); returns the imbalance as a share of the total. */
static double deal(subtree_ref *subtrees, int count, double total, int *part)
{
    qsort(subtrees, (size_t)count, sizeof *subtrees, heavier_first);
    double load[PARTS] = {0};
    for (int c = 0; c < count; c++) {
        int lightest = 0;
        for (int p = 1; p < PARTS; p++)
            if (load[p] < load[lightest]) lightest = p;
        load[lightest] += subtrees[c].weight;
        if (part)
            part[subtrees[c].root] = lightest;
    }
    double most = load[0], least = load[0];
    for (int p = 1; p < PARTS; p++) {
        most = fmax(most, load[p]);
        least = fmin(least, load[p]);
    }
    return total > 0 ? (most - least) / total : 0;
}

/* A pivot's parent: the first later pivot that its row of L or column of U
 * reaches.  With diagonal pivots on a symmetric pattern the other entries
 * of that row and column then lie on the path to the root; with
 * off-diagonal pivots they need not (the full 14-dof model at 4 cm). */
static void first_reach_tree(const ppcz_lu_factors *f, int *parent)
{
    for (int k = 0; k < f->n; k++)
        parent[k] = -1;
    for (int i = 0; i < f->n; i++)
        for (int q = f->l_start[i]; q < f->l_start[i + 1]; q++) {
            int j = f->l_column[q];
            if (parent[j] < 0 || parent[j] > i) parent[j] = i;
        }
    for (int k = 0; k < f->n; k++)
        for (int q = f->u_start[k]; q < f->u_start[k + 1]; q++) {
            int i = f->u_row[q];
            if (parent[i] < 0 || parent[i] > k) parent[i] = k;
        }
}

/* The elimination tree of the symmetrized pattern L + L^T + U + U^T (Liu's
 * algorithm, with path compression in ancestor): its Cholesky factor holds
 * every entry of L and U, and each of those joins a pivot to an ancestor,
 * so subtrees share no entry whatever the pivoting. */
static void symmetrized_tree(const ppcz_lu_factors *f, int *parent, int *ancestor)
{
    for (int k = 0; k < f->n; k++) {
        parent[k] = ancestor[k] = -1;
        for (int side = 0; side < 2; side++) {
            const int *start = side ? f->u_start : f->l_start;
            const int *index = side ? f->u_row : f->l_column;
            for (int q = start[k]; q < start[k + 1]; q++) {
                int r = index[q]; /* < k: L's row k, U's column k */
                while (ancestor[r] >= 0 && ancestor[r] != k) {
                    int next = ancestor[r];
                    ancestor[r] = k;
                    r = next;
                }
                if (ancestor[r] < 0) {
                    ancestor[r] = k;
                    parent[r] = k;
                }
            }
        }
    }
}

/* Workspace of a cut, [n] each. */
typedef struct cut_workspace {
    int *child, *sibling;
    subtree_ref *roots;
    double *weight, *subtree; /* a pivot's entries (plus 1); of its subtree */
    double total;
} cut_workspace;

/* Give each pivot a part (0..PARTS-1) or the separator (PARTS): the tree's
 * heaviest subtree is split at its root until the subtrees left can be
 * dealt to the parts evenly.  Returns whether every entry of a part stays
 * in it. */
static int cut_tree(const ppcz_lu_factors *f, const int *parent, cut_workspace *w, int *part)
{
    const int n = f->n;
    memcpy(w->subtree, w->weight, sizeof(double) * (size_t)n);
    int count = 0;
    for (int k = 0; k < n; k++) { /* a parent comes after its children */
        w->child[k] = -1;
        part[k] = -1;
        if (parent[k] >= 0)
            w->subtree[parent[k]] += w->subtree[k];
        else
            w->roots[count++] = (subtree_ref){0, k};
    }
    for (int c = 0; c < count; c++)
        w->roots[c].weight = w->subtree[w->roots[c].root];
    for (int k = n - 1; k >= 0; k--)
        if (parent[k] >= 0) {
            w->sibling[k] = w->child[parent[k]];
            w->child[parent[k]] = k;
        }
    double separator = 0;
    while (count > 0 && deal(w->roots, count, w->total, NULL) > PART_IMBALANCE &&
           separator < SEPARATOR_MAX * w->total) {
        int heaviest = w->roots[0].root; /* deal sorted them */
        if (w->child[heaviest] < 0)
            break; /* a leaf: nothing left to split */
        part[heaviest] = PARTS;
        separator += w->weight[heaviest];
        w->roots[0] = w->roots[--count];
        for (int c = w->child[heaviest]; c >= 0; c = w->sibling[c])
            w->roots[count++] = (subtree_ref){w->subtree[c], c};
    }
    deal(w->roots, count, w->total, part);
    for (int k = n - 1; k >= 0; k--) /* the rest of a subtree follows its root */
        if (part[k] < 0)
            part[k] = parent[k] >= 0 ? part[parent[k]] : PARTS;
    for (int i = 0; i < n; i++)
        for (int q = f->l_start[i]; q < f->l_start[i + 1] && part[i] < PARTS; q++)
            if (part[f->l_column[q]] != part[i]) return 0;
    for (int k = 0; k < n; k++)
        for (int q = f->u_start[k]; q < f->u_start[k + 1] && part[k] < PARTS; q++)
            if (part[f->u_row[q]] != part[k]) return 0;
    return 1;
}

/* Cut the first tree (that of the runs in docs/solver-study.md), else the
 * symmetrized one; if neither cut were independent every pivot would go to
 * the separator (correct, one thread). */
static int partition(ppcz_lu_factors *f, int *part)
{
    const int n = f->n;
    int status = 0;
    int *parent = ppcz_malloc(sizeof(int) * (size_t)n);
    cut_workspace w = {
        ppcz_malloc(sizeof(int) * (size_t)n),         ppcz_malloc(sizeof(int) * (size_t)n),
        ppcz_malloc(sizeof(subtree_ref) * (size_t)n), ppcz_malloc(sizeof(double) * (size_t)n),
        ppcz_malloc(sizeof(double) * (size_t)n),      0};
    PPCZ_CHECK_GOTO(parent && w.child && w.sibling && w.roots && w.weight && w.subtree,
                    PPCZ_ERR_NOMEM, "out of memory partitioning the LU factors");
    for (int k = 0; k < n; k++) {
        w.weight[k] = 1 + (f->l_start[k + 1] - f->l_start[k]) + (f->u_start[k + 1] - f->u_start[k]);
        w.total += w.weight[k];
    }
    first_reach_tree(f, parent);
    int independent = cut_tree(f, parent, &w, part);
    if (!independent) {
        symmetrized_tree(f, parent, w.child); /* child: scratch, cut_tree resets it */
        independent = cut_tree(f, parent, &w, part);
    }
    double load[PARTS + 1] = {0};
    for (int k = 0; k < n; k++) {
        if (!independent)
            part[k] = PARTS;
        load[part[k]] += w.weight[k];
    }
    double least = load[0];
    for (int p = 1; p < PARTS; p++)
        least = fmin(least, load[p]);
    f->parallel_share = PARTS * least / w.total; /* what runs side by side */
done:
    free(parent), free(w.child), free(w.sibling), free(w.roots), free(w.weight), free(w.subtree);
    return status;
}

static int order_by_part(ppcz_lu_factors *f)
{
    int status = 0;
    int *part = ppcz_malloc(sizeof(int) * (size_t)f->n);
    f->order = ppcz_malloc(sizeof(int) * (size_t)f->n);
    PPCZ_CHECK_GOTO(part && f->order, PPCZ_ERR_NOMEM, "out of memory partitioning the LU factors");
    PPCZ_CALL_GOTO(partition(f, part));
    int next[PARTS + 1] = {0};
    for (int k = 0; k < f->n; k++)
        next[part[k]]++;
    f->part_start[0] = 0;
    for (int p = 0; p <= PARTS; p++) {
        f->part_start[p + 1] = f->part_start[p] + next[p];
        next[p] = f->part_start[p];
    }
    for (int k = 0; k < f->n; k++)
        f->order[next[part[k]]++] = k;
done:
    free(part);
    return status;
}

/* Drop the diagonal of a triangle by rows (L: its 1) or by columns (U: kept
 * apart), compacting in place, and round its values to single precision. */
static void drop_diagonal(int n, int *start, int *index, const double *value, float *single)
{
    int kept = 0;
    for (int k = 0; k < n; k++) {
        int first = start[k], last = start[k + 1];
        start[k] = kept;
        for (int q = first; q < last; q++)
            if (index[q] != k) {
                index[kept] = index[q];
                single[kept++] = to_single(value[q]);
            }
    }
    start[n] = kept;
}

/* U by rows from U by columns, each part's rows in memory in the order the
 * backward solve takes them (descending): it then gathers from solved
 * unknowns, a dot product a row, and reads its arrays front to back. */
static void u_by_rows(ppcz_lu_factors *f)
{
    const int n = f->n;
    int *count = f->ur_end; /* entries of each row, then the fill pointer */
    memset(count, 0, sizeof(int) * (size_t)n);
    for (int q = 0; q < f->u_start[n]; q++)
        count[f->u_row[q]]++;
    int next = 0;
    for (int p = 0; p <= PARTS; p++)
        for (int a = f->part_start[p + 1] - 1; a >= f->part_start[p]; a--) {
            int i = f->order[a];
            f->ur_start[i] = next;
            next += count[i];
            count[i] = f->ur_start[i];
        }
    for (int k = 0; k < n; k++) /* columns ascending: each row's columns sorted */
        for (int q = f->u_start[k]; q < f->u_start[k + 1]; q++) {
            int slot = count[f->u_row[q]]++;
            f->ur_column[slot] = k;
            f->ur_value[slot] = f->u_value[q];
        }
}

/* The arrays of a copy of n pivots and these counts of L and U entries. */
static int factors_allocate(ppcz_lu_factors *f, int n, int l_count, int u_count)
{
    f->n = n;
    f->row_permutation = ppcz_malloc(sizeof(int) * (size_t)n);
    f->column_permutation = ppcz_malloc(sizeof(int) * (size_t)n);
    f->l_start = ppcz_malloc(sizeof(int) * ((size_t)n + 1));
    f->u_start = ppcz_malloc(sizeof(int) * ((size_t)n + 1));
    f->l_column = ppcz_malloc(sizeof(int) * ((size_t)l_count + 1));
    f->u_row = ppcz_malloc(sizeof(int) * ((size_t)u_count + 1));
    f->l_value = ppcz_malloc(sizeof(float) * ((size_t)l_count + 1));
    f->u_value = ppcz_malloc(sizeof(float) * ((size_t)u_count + 1));
    f->ur_start = ppcz_malloc(sizeof(int) * (size_t)n);
    f->ur_end = ppcz_malloc(sizeof(int) * (size_t)n);
    f->ur_column = ppcz_malloc(sizeof(int) * ((size_t)u_count + 1));
    f->ur_value = ppcz_malloc(sizeof(float) * ((size_t)u_count + 1));
    f->u_diagonal = ppcz_malloc(sizeof(double) * (size_t)n);
    f->row_scale = ppcz_malloc(sizeof(double) * (size_t)n);
    f->work = ppcz_malloc(sizeof(double) * (size_t)n);
    PPCZ_CHECK(
        f->row_permutation && f->column_permutation && f->l_start && f->u_start && f->l_column &&
            f->u_row && f->l_value && f->u_value && f->ur_start && f->ur_end && f->ur_column &&
            f->ur_value && f->u_diagonal && f->row_scale && f->work,
        PPCZ_ERR_NOMEM, "out of memory copying the LU factors (%d + %d entries)", l_count, u_count);
    return 0;
}

int ppcz_lu_factors_copy(void *numeric, int n, int threads, ppcz_lu_factors **out)
{
    *out = NULL;
    int l_count, u_count, rows, columns, diagonal_count;
    int status = umfpack_di_get_lunz(&l_count, &u_count, &rows, &columns, &diagonal_count, numeric);
    PPCZ_CHECK(status == UMFPACK_OK && rows == n && columns == n, PPCZ_ERR_LIBRARY,
               "UMFPACK get_lunz: status %d", status);
    status = 0;
    ppcz_lu_factors *f = ppcz_calloc(1, sizeof *f);
    double *l_double = ppcz_malloc(sizeof(double) * ((size_t)l_count + 1));
    double *u_double = ppcz_malloc(sizeof(double) * ((size_t)u_count + 1));
    PPCZ_CHECK_GOTO(f && l_double && u_double, PPCZ_ERR_NOMEM,
                    "out of memory copying the LU factors (%d + %d entries)", l_count, u_count);
    PPCZ_CALL_GOTO(factors_allocate(f, n, l_count, u_count));
    /* L and U come out of two calls that only read the numeric object, each
     * on its own thread (the conversion to rows and columns is most of the
     * copy's time) */
    int l_status = UMFPACK_OK, u_status = UMFPACK_OK, reciprocal = 1;
#pragma omp parallel sections num_threads(threads > 1 ? 2 : 1)
    {
#pragma omp section
        {
            l_status = umfpack_di_get_numeric(f->l_start, f->l_column, l_double, NULL, NULL, NULL,
                                              f->row_permutation, NULL, NULL, NULL, NULL,
                                              numeric);
            if (l_status == UMFPACK_OK)
                drop_diagonal(n, f->l_start, f->l_column, l_double, f->l_value);
        }
#pragma omp section
        {
            u_status = umfpack_di_get_numeric(NULL, NULL, NULL, f->u_start, f->u_row, u_double,
                                              NULL, f->column_permutation, f->u_diagonal,
                                              &reciprocal, f->row_scale, numeric);
            if (u_status == UMFPACK_OK)
                drop_diagonal(n, f->u_start, f->u_row, u_double, f->u_value);
        }
    }
    free(l_double); /* before the partition: at field size they are a GB */
    free(u_double);
    l_double = u_double = NULL;
    PPCZ_CHECK_GOTO(l_status == UMFPACK_OK && u_status == UMFPACK_OK, PPCZ_ERR_LIBRARY,
                    "UMFPACK get_numeric: status %d", l_status != UMFPACK_OK ? l_status : u_status);
    if (!reciprocal) /* UMFPACK divides by its scale factors: keep what multiplies */
        for (int i = 0; i < n; i++)
            f->row_scale[i] = 1.0 / f->row_scale[i];
    PPCZ_CALL_GOTO(order_by_part(f));
    u_by_rows(f);
    free(f->u_start), free(f->u_row), free(f->u_value); /* the partition's; rows serve now */
    f->u_start = f->u_row = NULL;
    f->u_value = NULL;
done:
    free(l_double);
    free(u_double);
    if (status < 0)
        ppcz_lu_factors_destroy(f);
    else
        *out = f;
    return status;
}

double ppcz_lu_factors_parallel_share(const ppcz_lu_factors *f)
{
    return f->parallel_share;
}

/* A row of a factor times y, in four partial sums: with one sum each
 * addition waits for the one before, and that latency, not the memory
 * traffic, bounded the solve (18.7 -> 12.4 ms a solve at the field model;
 * two sums were slower, eight no faster).  The order is fixed, so the bits
 * do not depend on the thread count. */
static double row_times(const float *value, const int *column, int first, int last,
                        const double *y)
{
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int q = first;
    for (; q + 3 < last; q += 4) {
        s0 += value[q] * y[column[q]];
        s1 += value[q + 1] * y[column[q + 1]];
        s2 += value[q + 2] * y[column[q + 2]];
        s3 += value[q + 3] * y[column[q + 3]];
    }
    for (; q < last; q++)
        s0 += value[q] * y[column[q]];
    return (s0 + s1) + (s2 + s3);
}

static void forward(const ppcz_lu_factors *f, int first, int last, double *y)
{
    for (int a = first; a < last; a++) {
        int i = f->order[a];
        y[i] -= row_times(f->l_value, f->l_column, f->l_start[i], f->l_start[i + 1], y);
    }
}

/* A row of a part reaches only its part and the separator, solved before it
 * (the cut checked every entry). */
static void backward(const ppcz_lu_factors *f, int first, int last, double *y)
{
    for (int a = last - 1; a >= first; a--) {
        int i = f->order[a];
        y[i] = (y[i] - row_times(f->ur_value, f->ur_column, f->ur_start[i], f->ur_end[i], y)) /
               f->u_diagonal[i];
    }
}

void ppcz_lu_factors_solve(const ppcz_lu_factors *f, int threads, const double *b, double *x)
{
    const int n = f->n;
    double *y = f->work;
    const int *start = f->part_start;
    if (threads > PARTS)
        threads = PARTS;
#pragma omp parallel num_threads(threads > 1 ? threads : 1)
    {
#pragma omp for schedule(static)
        for (int k = 0; k < n; k++) {
            int i = f->row_permutation[k];
            y[k] = f->row_scale[i] * b[i];
        }
#pragma omp for schedule(static, 1)
        for (int p = 0; p < PARTS; p++)
            forward(f, start[p], start[p + 1], y);
#pragma omp single
        {
            forward(f, start[PARTS], start[PARTS + 1], y);
            backward(f, start[PARTS], start[PARTS + 1], y);
        }
#pragma omp for schedule(static, 1)
        for (int p = 0; p < PARTS; p++)
            backward(f, start[p], start[p + 1], y);
#pragma omp for schedule(static)
        for (int k = 0; k < n; k++)
            x[f->column_permutation[k]] = y[k];
    }
}
