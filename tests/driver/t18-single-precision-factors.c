/* t18-single-precision-factors: the single-precision copy of UMFPACK's LU
 * factors that preconditions the reuse GMRES (lu_factors.c).  Against
 * UMFPACK's own solve of the same factors it differs by single-precision
 * rounding only; it gives the same bits on 1 and 2 threads; on a 2D grid
 * most of its entries fall in the two subtrees solved side by side; a chain
 * (tridiagonal, no independent subtrees) and a matrix that UMFPACK must
 * pivot off the diagonal are solved correctly on one thread; and
 * PPCZ_REUSE_SOLVE takes single or umfpack, nothing else. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "solver/solver_private.h"
#include "test_report.h"

typedef struct csc {
    int n, nnz, *start, *row;
    double *value;
} csc;

static void csc_free(csc *m)
{
    free(m->start);
    free(m->row);
    free(m->value);
}

/* Assemble a CSC matrix from triplets given column by column, rows sorted. */
static void csc_begin(csc *m, int n, int capacity)
{
    m->n = n;
    m->nnz = 0;
    m->start = calloc((size_t)n + 1, sizeof(int));
    m->row = malloc(sizeof(int) * (size_t)capacity);
    m->value = malloc(sizeof(double) * (size_t)capacity);
}

static void csc_add(csc *m, int row, double value)
{
    m->row[m->nnz] = row;
    m->value[m->nnz++] = value;
}

/* 2D grid, 5-point stencil with an unsymmetric upwind term */
static void grid_matrix(int side, csc *m)
{
    csc_begin(m, side * side, 5 * side * side);
    for (int col = 0; col < m->n; col++) {
        int i = col / side, j = col % side;
        m->start[col] = m->nnz;
        if (i > 0) csc_add(m, col - side, -1.0);
        if (j > 0) csc_add(m, col - 1, -1.0);
        csc_add(m, col, 5.5);
        if (j < side - 1) csc_add(m, col + 1, -2.5);
        if (i < side - 1) csc_add(m, col + side, -1.0 - 0.001 * (col % 7));
    }
    m->start[m->n] = m->nnz;
}

static void tridiagonal_matrix(int n, csc *m)
{
    csc_begin(m, n, 3 * n);
    for (int col = 0; col < n; col++) {
        m->start[col] = m->nnz;
        if (col > 0) csc_add(m, col - 1, -1.0);
        csc_add(m, col, 2.5 + 0.1 * sin(col));
        if (col < n - 1) csc_add(m, col + 1, -1.3);
    }
    m->start[n] = m->nnz;
}

/* Zero diagonal in every other 2x2 block: UMFPACK must take off-diagonal pivots. */
static void pivoting_matrix(int blocks, csc *m)
{
    int n = 2 * blocks;
    csc_begin(m, n, 4 * n);
    for (int col = 0; col < n; col++) {
        int b = col / 2, first = 2 * b, zero = b % 2;
        m->start[col] = m->nnz;
        if (b > 0 && col == first) csc_add(m, first - 1, 0.3);
        for (int r = first; r < first + 2; r++) {
            double v = r == col ? (zero ? 0.0 : 4.0) : 1.0 + 0.01 * b;
            if (v != 0.0) csc_add(m, r, v);
        }
        if (b < blocks - 1 && col == first + 1) csc_add(m, first + 2, -0.2);
    }
    m->start[n] = m->nnz;
}

static void *factor(const csc *m, int ordering)
{
    double control[UMFPACK_CONTROL];
    umfpack_di_defaults(control);
    control[UMFPACK_ORDERING] = ordering;
    void *symbolic = NULL, *numeric = NULL;
    if (umfpack_di_symbolic(m->n, m->n, m->start, m->row, m->value, &symbolic, control, NULL) !=
        UMFPACK_OK)
        return NULL;
    int status = umfpack_di_numeric(m->start, m->row, m->value, symbolic, &numeric, control, NULL);
    umfpack_di_free_symbolic(&symbolic);
    return status == UMFPACK_OK ? numeric : NULL;
}

/* Solve with UMFPACK and with the copy on 1 and 2 threads; returns the
 * copy's parallel share, or -1 when something failed. */
static double check_copy(const char *name, const csc *m, int ordering)
{
    void *numeric = factor(m, ordering);
    CHECK_MSG(numeric != NULL, name);
    if (!numeric)
        return -1;
    ppcz_lu_factors *copy = NULL, *copy_two = NULL;
    CHECK(ppcz_lu_factors_copy(numeric, m->n, 1, &copy) == 0);
    CHECK(ppcz_lu_factors_copy(numeric, m->n, 2, &copy_two) == 0);
    if (!copy || !copy_two) {
        ppcz_lu_factors_destroy(copy);
        ppcz_lu_factors_destroy(copy_two);
        umfpack_di_free_numeric(&numeric);
        return -1;
    }
    size_t n = (size_t)m->n;
    double *b = malloc(sizeof(double) * n), *exact = malloc(sizeof(double) * n);
    double *one = malloc(sizeof(double) * n), *two = malloc(sizeof(double) * n);
    for (size_t i = 0; i < n; i++)
        b[i] = 1.0 + sin(0.37 * (double)i);
    double control[UMFPACK_CONTROL];
    umfpack_di_defaults(control);
    control[UMFPACK_IRSTEP] = 0;
    CHECK(umfpack_di_solve(UMFPACK_A, m->start, m->row, m->value, exact, b, numeric, control,
                           NULL) == UMFPACK_OK);
    ppcz_lu_factors_solve(copy, 1, b, one);
    ppcz_lu_factors_solve(copy_two, 2, b, two);
    double difference = 0, size = 0;
    for (size_t i = 0; i < n; i++) {
        difference = fmax(difference, fabs(one[i] - exact[i]));
        size = fmax(size, fabs(exact[i]));
    }
    double share = ppcz_lu_factors_parallel_share(copy);
    printf("%s: %d dofs, %.0f %% of the factors' entries on two threads\n", name, m->n,
           100 * share);
    char what[160];
    snprintf(what, sizeof what, "%s: copy against UMFPACK's solve (max, relative)", name);
    /* single precision's 6e-8, times a small growth: these matrices are
     * well conditioned (measured 5e-8 to 1.2e-7) */
    test_error_bound(what, difference / size, 1e-6);
    snprintf(what, sizeof what, "%s: the same bits copied and solved on 1 and on 2 threads", name);
    CHECK_MSG(memcmp(one, two, sizeof(double) * n) == 0, what);
    ppcz_lu_factors_destroy(copy);
    ppcz_lu_factors_destroy(copy_two);
    umfpack_di_free_numeric(&numeric);
    free(b), free(exact), free(one), free(two);
    return share;
}

int main(void)
{
    csc grid, chain, pivots;
    grid_matrix(120, &grid);
    double share = check_copy("120 x 120 grid, METIS", &grid, UMFPACK_ORDERING_METIS);
    CHECK_MSG(share > 0.7, "on a 2D grid most entries lie in the two independent subtrees");
    tridiagonal_matrix(3000, &chain);
    share = check_copy("tridiagonal, 3000", &chain, UMFPACK_ORDERING_NONE);
    CHECK_MSG(share == 0, "a chain has no independent subtrees: one thread solves it all");
    pivoting_matrix(500, &pivots);
    share = check_copy("2x2 blocks with zero diagonals", &pivots, UMFPACK_ORDERING_NONE);
    CHECK(share >= 0);
    /* the comparison switch: single or umfpack; anything else is marked (-1)
     * for ppcz_analysis_create to report as an input error */
    const char *values[] = {"umfpack", "single", "", "double", "UMFPACK", " single"};
    const int expected[] = {PPCZ_REUSE_SOLVE_UMFPACK, PPCZ_REUSE_SOLVE_SINGLE,
                            PPCZ_REUSE_SOLVE_SINGLE, -1, -1, -1};
    for (int k = 0; k < 6; k++) {
        setenv("PPCZ_REUSE_SOLVE", values[k], 1);
        ppcz_run_options options;
        ppcz_run_options_default(&options);
        printf("PPCZ_REUSE_SOLVE='%s': %d\n", values[k], options.reuse_solve);
        CHECK_MSG(options.reuse_solve == expected[k], "PPCZ_REUSE_SOLVE read");
    }
    unsetenv("PPCZ_REUSE_SOLVE");
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    CHECK_MSG(options.reuse_solve == PPCZ_REUSE_SOLVE_SINGLE, "the copy is the default");
    csc_free(&grid);
    csc_free(&chain);
    csc_free(&pivots);
    return test_summary();
}
