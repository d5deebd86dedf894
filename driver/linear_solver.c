/* linear_solver.c: the unsymmetric sparse solve of each Newton iteration:
 * UMFPACK with a METIS nested-dissection (or AMD) column ordering.  The
 * pattern never changes, so the ordering and UMFPACK's symbolic analysis are
 * done once and kept; each call refactors numerically.  This is the one place
 * that translates UMFPACK and METIS status codes. */
#include "analysis.h"

#include <malloc.h>
#include <math.h>
#include <metis.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

#include "ppcz_error.h"

/* OpenBLAS (linked through DRIVER_LIBS).  Its worker threads spin in
 * sched_yield between the small dense updates of UMFPACK's fronts, which
 * costs more than they give on meshes of this size: one thread unless the
 * user sets OPENBLAS_NUM_THREADS. */
void openblas_set_num_threads(int threads);

struct linear_solver {
    const sparse_pattern *pattern;
    int ordering;
    int *column_order;  /* METIS permutation (new -> old), NULL for AMD */
    double *row_scale, *column_scale; /* equilibration of the current matrix */
    double *scaled, *scaled_rhs;      /* D_r A D_c and D_r b */
    void *symbolic, *numeric;
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    linear_solver_stats stats;
};

static int umfpack_failure(int status, const char *what)
{
    const char *why = status == UMFPACK_ERROR_out_of_memory ? "out of memory"
                      : status == UMFPACK_WARNING_singular_matrix ? "the matrix is singular"
                      : status == UMFPACK_ERROR_invalid_matrix ? "invalid matrix"
                      : status == UMFPACK_ERROR_different_pattern ? "the pattern changed"
                                                                    : "UMFPACK error";
    int code = status == UMFPACK_ERROR_out_of_memory ? PPCZ_ERR_NOMEM
               : status == UMFPACK_WARNING_singular_matrix ? PPCZ_ERR_NUMERIC
                                                            : PPCZ_ERR_LIBRARY;
    return PPCZ_FAIL(code, "UMFPACK %s: %s (status %d)", what, why, status);
}

/* Two-sided equilibration (Ruiz): scale rows and columns so every row and
 * column has largest entry about 1.  GPPCZ systems span some 28 orders of
 * magnitude on the diagonal (fluid rows of closed cohesive elements against
 * penalty rows); unscaled, UMFPACK leaves the pressure columns badly pivoted,
 * loses digits and, at field size, runs out of memory (docs/solver-study.md). */
static void equilibrate(linear_solver *s, const double *values, const double *b)
{
    const sparse_pattern *p = s->pattern;
    const int n = p->n;
    double *r = s->row_scale, *c = s->column_scale;
    for (int i = 0; i < n; i++)
        r[i] = c[i] = 1.0;
    memcpy(s->scaled, values, sizeof(double) * (size_t)p->nnz);
    for (int sweep = 0; sweep < 6; sweep++) {
        double *row_max = s->scaled_rhs; /* scratch until the last step */
        for (int i = 0; i < n; i++)
            row_max[i] = 0.0;
        for (int j = 0; j < n; j++) {
            double column_max = 0.0;
            for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++) {
                double a = fabs(s->scaled[q]);
                if (a > column_max) column_max = a;
                if (a > row_max[p->row[q]]) row_max[p->row[q]] = a;
            }
            double f = column_max > 0 ? 1.0 / sqrt(column_max) : 1.0;
            c[j] *= f;
            for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
                s->scaled[q] *= f;
        }
        for (int i = 0; i < n; i++)
            row_max[i] = row_max[i] > 0 ? 1.0 / sqrt(row_max[i]) : 1.0;
        for (int j = 0; j < n; j++)
            for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
                s->scaled[q] *= row_max[p->row[q]];
        for (int i = 0; i < n; i++)
            r[i] *= row_max[i];
    }
    for (int i = 0; i < n; i++)
        s->scaled_rhs[i] = r[i] * b[i];
}

/* METIS nested dissection on the graph of the (structurally symmetric)
 * pattern without its diagonal. */
static int metis_order(const sparse_pattern *p, int *order)
{
    idx_t n = p->n;
    idx_t *xadj = malloc(sizeof *xadj * ((size_t)n + 1));
    idx_t *adjncy = malloc(sizeof *adjncy * ((size_t)p->nnz + 1));
    idx_t *perm = malloc(sizeof *perm * ((size_t)n + 1));
    idx_t *iperm = malloc(sizeof *iperm * ((size_t)n + 1));
    int status = 0;
    if (!xadj || !adjncy || !perm || !iperm) {
        status = PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory ordering the matrix");
        goto done;
    }
    idx_t k = 0;
    for (idx_t j = 0; j < n; j++) {
        xadj[j] = k;
        for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
            if (p->row[q] != j)
                adjncy[k++] = p->row[q];
    }
    xadj[n] = k;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    int metis = METIS_NodeND(&n, xadj, adjncy, NULL, options, perm, iperm);
    if (metis != METIS_OK) { /* METIS_OK is 1 */
        status = PPCZ_FAIL(metis == METIS_ERROR_MEMORY ? PPCZ_ERR_NOMEM : PPCZ_ERR_LIBRARY,
                           "METIS_NodeND failed (status %d) on %d dofs", metis, (int)n);
        goto done;
    }
    for (idx_t j = 0; j < n; j++)
        order[j] = (int)perm[j];
done:
    free(xadj);
    free(adjncy);
    free(perm);
    free(iperm);
    return status;
}

int linear_solver_create(const sparse_pattern *pattern, int ordering, linear_solver **out)
{
    linear_solver *s = calloc(1, sizeof *s);
    if (!s)
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory creating the solver");
    s->pattern = pattern;
    s->ordering = ordering;
    if (!getenv("OPENBLAS_NUM_THREADS"))
        openblas_set_num_threads(1);
    /* UMFPACK allocates and frees its large numeric workspace on every
     * factorization; glibc would map and unmap it each time, and the page
     * faults of the fresh pages cost more than the factorization itself.
     * Keep such blocks in the heap instead (glibc; a no-op elsewhere). */
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    umfpack_di_defaults(s->control);
    /* The pattern is structurally symmetric (element blocks): the symmetric
     * strategy keeps the fill-reducing ordering for rows and columns alike. */
    s->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    /* No iterative refinement: Newton's own residual check corrects what a
     * refinement step would, and each step costs a solve plus a product. */
    s->control[UMFPACK_IRSTEP] = 0;
    /* The system is equilibrated, so a diagonal pivot is acceptable far below
     * the column maximum; off-diagonal pivots destroy the ordering's fill. */
    s->control[UMFPACK_SYM_PIVOT_TOLERANCE] = 1e-8;
    s->control[UMFPACK_SCALE] = UMFPACK_SCALE_NONE;
    size_t n = (size_t)pattern->n;
    s->row_scale = malloc(sizeof(double) * (n + 1));
    s->column_scale = malloc(sizeof(double) * (n + 1));
    s->scaled = malloc(sizeof(double) * ((size_t)pattern->nnz + 1));
    s->scaled_rhs = malloc(sizeof(double) * (n + 1));
    if (!s->row_scale || !s->column_scale || !s->scaled || !s->scaled_rhs) {
        linear_solver_destroy(s);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory creating the solver");
    }
    s->stats.ordering = ordering == PPCZ_ORDERING_METIS ? "METIS" : "AMD";
    if (ordering == PPCZ_ORDERING_METIS) {
        s->column_order = malloc(sizeof(int) * ((size_t)pattern->n + 1));
        int status = s->column_order ? metis_order(pattern, s->column_order)
                                     : PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory");
        if (status < 0) {
            linear_solver_destroy(s);
            return status;
        }
    } else {
        s->control[UMFPACK_ORDERING] = UMFPACK_ORDERING_AMD;
    }
    *out = s;
    return 0;
}

void linear_solver_destroy(linear_solver *s)
{
    if (!s)
        return;
    if (s->numeric)
        umfpack_di_free_numeric(&s->numeric);
    if (s->symbolic)
        umfpack_di_free_symbolic(&s->symbolic);
    free(s->column_order);
    free(s->row_scale);
    free(s->column_scale);
    free(s->scaled);
    free(s->scaled_rhs);
    free(s);
}

int linear_solver_solve(linear_solver *s, const double *values, const double *b, double *x)
{
    const sparse_pattern *p = s->pattern;
    double t0 = analysis_wall_seconds();
    equilibrate(s, values, b);
    values = s->scaled;
    if (!s->symbolic) {
        int status = umfpack_di_qsymbolic(p->n, p->n, p->column_start, p->row, values,
                                          s->column_order, &s->symbolic, s->control, s->info);
        if (status != UMFPACK_OK)
            return umfpack_failure(status, "symbolic analysis");
        s->stats.symbolic_seconds += analysis_wall_seconds() - t0;
        t0 = analysis_wall_seconds();
    }
    if (s->numeric)
        umfpack_di_free_numeric(&s->numeric);
    int status = umfpack_di_numeric(p->column_start, p->row, values, s->symbolic, &s->numeric,
                                    s->control, s->info);
    s->stats.factorizations++;
    s->stats.numeric_seconds += analysis_wall_seconds() - t0;
    if (status != UMFPACK_OK)
        return umfpack_failure(status, "numeric factorization");
    s->stats.lu_nonzeros = s->info[UMFPACK_LNZ] + s->info[UMFPACK_UNZ];
    /* UMFPACK's estimate min |U_ii| / max |U_ii|, kept for reports only: with
     * penalty stiffnesses and fracture conductivities in one matrix it reaches
     * 1e-16 on matrices that solve well, so it cannot tell singular ones. */
    s->stats.reciprocal_condition = s->info[UMFPACK_RCOND];
    t0 = analysis_wall_seconds();
    status = umfpack_di_solve(UMFPACK_A, p->column_start, p->row, values, x, s->scaled_rhs,
                              s->numeric, s->control, s->info);
    if (status != UMFPACK_OK)
        return umfpack_failure(status, "solve");
    for (int j = 0; j < p->n; j++)
        x[j] *= s->column_scale[j]; /* back from the scaled unknowns */
    s->stats.solve_seconds += analysis_wall_seconds() - t0;
    return 0;
}

void linear_solver_statistics(const linear_solver *s, linear_solver_stats *stats)
{
    *stats = s->stats;
}
