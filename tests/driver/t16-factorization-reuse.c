/* t16-factorization-reuse: GMRES on the LU factors of an earlier matrix.
 * ppcz_krylov_gmres meets its tolerance on a low-rank update of the identity in
 * rank + 1 iterations and leaves x alone when it cannot; the linear solver
 * solves a locally changed convection-diffusion matrix by GMRES without a
 * new factorization, to the forcing asked for, and falls back to a
 * factorization, exact to round-off, when the matrix has changed too much
 * (with the factors applied by UMFPACK and by their single-precision copy);
 * and a PPCZ injection run ends in the same state with reuse as without,
 * with fewer factorizations and its mass balance closed, and with reuse
 * gives the same bits on 2 threads as on 1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "solver/solver_private.h"
#include "ppcz_error.h"
#include "test_decks.h"
#include "test_report.h"

/* --- ppcz_krylov_gmres on A = I + U V^T (rank 3), identity preconditioner --- */
enum { SMALL = 60, RANK = 3 };
typedef struct low_rank { double u[RANK][SMALL], v[RANK][SMALL]; } low_rank;

static void low_rank_multiply(void *context, const double *in, double *out)
{
    const low_rank *m = context;
    memcpy(out, in, sizeof(double) * SMALL);
    for (int r = 0; r < RANK; r++) {
        double s = 0;
        for (int i = 0; i < SMALL; i++)
            s += m->v[r][i] * in[i];
        for (int i = 0; i < SMALL; i++)
            out[i] += m->u[r][i] * s;
    }
}

static void identity(void *context, const double *in, double *out)
{
    (void)context;
    memcpy(out, in, sizeof(double) * SMALL);
}

static void check_gmres(void)
{
    low_rank m;
    double x_true[SMALL], b[SMALL], x[SMALL];
    for (int i = 0; i < SMALL; i++) {
        for (int r = 0; r < RANK; r++) {
            m.u[r][i] = sin(1.0 + i * (r + 1.3));
            m.v[r][i] = 0.2 * cos(0.5 + i * (r + 0.7));
        }
        x_true[i] = 1.0 + 0.01 * i * i;
    }
    low_rank_multiply(&m, x_true, b);
    ppcz_krylov_workspace *w = NULL;
    CHECK(ppcz_krylov_workspace_create(SMALL, 10, &w) == 0);
    ppcz_krylov_operator op = {low_rank_multiply, identity, &m};
    double residual;
    int iterations = ppcz_krylov_gmres(w, &op, b, x, 10, 1e-12, &residual);
    double error = 0, size = 0;
    for (int i = 0; i < SMALL; i++) {
        error = fmax(error, fabs(x[i] - x_true[i]));
        size = fmax(size, fabs(x_true[i]));
    }
    printf("GMRES on I + rank %d: %d iterations, relative residual %.2e\n", RANK, iterations,
           residual);
    CHECK(iterations >= 1 && iterations <= RANK + 1);
    test_error_bound("GMRES solution error (max, relative)", error / size, 1e-10);
    for (int i = 0; i < SMALL; i++)
        x[i] = -7.0;
    iterations = ppcz_krylov_gmres(w, &op, b, x, RANK - 1, 1e-12, &residual);
    int untouched = 1;
    for (int i = 0; i < SMALL; i++)
        untouched &= x[i] == -7.0;
    printf("with %d iterations allowed: returns %d, residual %.2e, x %s\n", RANK - 1, iterations,
           residual, untouched ? "untouched" : "CHANGED");
    CHECK(iterations == -1 && untouched && residual > 1e-12);
    ppcz_krylov_workspace_destroy(w);
}

/* --- the linear solver on a 2D convection-diffusion matrix --- */
enum { GRID = 160 };
static int node(int i, int j) { return i * GRID + j; }

/* Five-point stencil, upwind convection (unsymmetric), in CSC; columns are
 * sorted.  scale[k] multiplies the off-diagonal couplings of node k. */
static void build_matrix(ppcz_sparse_pattern *p, double **values, const double *scale)
{
    int n = GRID * GRID;
    p->n = n;
    p->column_start = malloc(sizeof(int) * (size_t)(n + 1));
    p->row = malloc(sizeof(int) * (size_t)(5 * n));
    p->diagonal = malloc(sizeof(int) * (size_t)n);
    *values = malloc(sizeof(double) * (size_t)(5 * n));
    int q = 0;
    for (int col = 0; col < n; col++) {
        int i = col / GRID, j = col % GRID;
        int neighbours[5] = {i > 0 ? node(i - 1, j) : -1, j > 0 ? node(i, j - 1) : -1, col,
                             j < GRID - 1 ? node(i, j + 1) : -1,
                             i < GRID - 1 ? node(i + 1, j) : -1};
        p->column_start[col] = q;
        for (int k = 0; k < 5; k++) {
            int row = neighbours[k];
            if (row < 0)
                continue;
            p->row[q] = row;
            if (row == col) {
                p->diagonal[col] = q;
                (*values)[q] = 4.0 + 1.5;
            } else {
                /* entry (row, col): row's equation couples to col, upwind in +x */
                double upwind = row == node(i, j + 1) ? -1.5 : 0.0;
                (*values)[q] = (-1.0 + upwind) * scale[row];
            }
            q++;
        }
    }
    p->column_start[n] = q;
    p->nnz = q;
}

static void multiply(const ppcz_sparse_pattern *p, const double *values, const double *x, double *y)
{
    memset(y, 0, sizeof(double) * (size_t)p->n);
    for (int j = 0; j < p->n; j++)
        for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
            y[p->row[q]] += values[q] * x[j];
}

static double relative_residual(const ppcz_sparse_pattern *p, const double *values, const double *x,
                                const double *b)
{
    double *y = malloc(sizeof(double) * (size_t)p->n), r = 0, s = 0;
    multiply(p, values, x, y);
    for (int i = 0; i < p->n; i++) {
        r += (y[i] - b[i]) * (y[i] - b[i]);
        s += b[i] * b[i];
    }
    free(y);
    return sqrt(r / s);
}

/* The interface's steps one by one, as a second backend must take them:
 * a solve before any factorization is refused, analyse + factor + solve
 * gives the same bits as Newton's one call, a reuse declines without
 * factors or when not enabled, and an unknown backend is named. */
static void check_interface_steps(const ppcz_sparse_pattern *p0, const double *a0,
                                  const ppcz_sparse_pattern *p1, const double *a1,
                                  const double *b)
{
    int n = p0->n;
    double *x = calloc((size_t)n, sizeof(double)), *y = calloc((size_t)n, sizeof(double));
    ppcz_solver_options options = {.backend = "umfpack", .ordering = PPCZ_ORDERING_METIS,
                                   .reuse_factorization = 1, .threads = 1};
    ppcz_solver *steps = NULL, *system = NULL;
    CHECK(ppcz_solver_create(p0, &options, &steps) == 0);
    CHECK(ppcz_solver_create(p0, &options, &system) == 0);
    CHECK_MSG(ppcz_solver_solve(steps, b, x) == PPCZ_ERR_INTERNAL,
              "a solve without factors is refused");
    ppcz_error_clear();
    CHECK_MSG(ppcz_solver_reuse(steps, a0, b, 1e-10, x) == 0, "no factors: the reuse declines");
    CHECK(ppcz_solver_analyse(steps, a0) == 0);
    CHECK(ppcz_solver_factor(steps, a0) == 0);
    CHECK(ppcz_solver_solve(steps, b, x) == 0);
    CHECK(ppcz_solver_solve_system(system, a0, b, 1e-10, y) == 0);
    CHECK_MSG(memcmp(x, y, sizeof(double) * (size_t)n) == 0,
              "analyse + factor + solve: the same bits as one solve_system");
    CHECK_MSG(ppcz_solver_reuse(steps, a1, b, 1e-10, x) == 1,
              "with factors of a nearby matrix the reuse solves");
    test_error_bound("explicit reuse: relative residual", relative_residual(p1, a1, x, b), 1e-9);
    ppcz_solver_stats st;
    ppcz_solver_statistics(steps, &st);
    CHECK(st.factorizations == 1 && st.krylov_solves == 1 && strcmp(st.backend, "umfpack") == 0);
    ppcz_solver_destroy(steps);
    ppcz_solver_destroy(system);
    options.backend = "no-such-solver";
    ppcz_solver *bad = NULL;
    CHECK(ppcz_solver_create(p0, &options, &bad) == PPCZ_ERR_INPUT && bad == NULL);
    CHECK_MSG(strstr(ppcz_error_message(), "no-such-solver") != NULL,
              "an unknown backend is named in the message");
    ppcz_error_clear();
    ppcz_solver_destroy(NULL);
    free(x);
    free(y);
}

/* preconditioner: "umfpack" (UMFPACK's solve of the old factors) or
 * "single" (their single-precision copy, the default) */
/* Long on purpose: one matrix sequence whose solves depend on the factors
 * the earlier ones left, checked step by step in that order. */
static void check_linear_solver(const char *preconditioner)
{
    int single = strcmp(preconditioner, "single") == 0;
    printf("-- reuse preconditioner: %s --\n", preconditioner);
    int n = GRID * GRID;
    double *scale = malloc(sizeof(double) * (size_t)n), *b = malloc(sizeof(double) * (size_t)n);
    double *x = malloc(sizeof(double) * (size_t)n), *x_direct = malloc(sizeof(double) * (size_t)n);
    for (int k = 0; k < n; k++) {
        scale[k] = 1.0;
        b[k] = 1.0 + sin(0.37 * k);
    }
    ppcz_sparse_pattern p0, p1, p2;
    double *a0, *a1, *a2;
    build_matrix(&p0, &a0, scale);
    /* a damaged patch: 4 nodes whose couplings weaken by 40 % (a change of
     * rank 4: GMRES needs at most 5 iterations) */
    for (int i = 80; i < 82; i++)
        for (int j = 80; j < 82; j++)
            scale[node(i, j)] = 0.6;
    build_matrix(&p1, &a1, scale);
    /* everywhere changed: couplings 0.1-0.9 of the first (still diagonally
     * dominant, so the direct solve is exact to round-off) */
    for (int k = 0; k < n; k++)
        scale[k] = 0.5 + 0.4 * sin(0.11 * k);
    build_matrix(&p2, &a2, scale);

    ppcz_solver *reuse = NULL, *direct = NULL;
    ppcz_solver_options options = {
        .backend = "umfpack", .ordering = PPCZ_ORDERING_METIS, .reuse_factorization = 1,
        .reuse_solve = single ? PPCZ_REUSE_SOLVE_SINGLE : PPCZ_REUSE_SOLVE_UMFPACK,
        .row_field = NULL, .threads = 1};
    CHECK(ppcz_solver_create(&p0, &options, &reuse) == 0);
    options.reuse_factorization = 0;
    CHECK(ppcz_solver_create(&p0, &options, &direct) == 0);
    ppcz_solver_stats st;
    CHECK(ppcz_solver_solve_system(reuse, a0, b, 1e-10, x) == 0);
    ppcz_solver_statistics(reuse, &st);
    CHECK(st.factorizations == 1 && st.krylov_solves == 0);
    test_error_bound("first solve (a factorization), relative residual",
                     relative_residual(&p0, a0, x, b), 1e-12);

    CHECK(ppcz_solver_solve_system(reuse, a1, b, 1e-2, x) == 0);
    ppcz_solver_statistics(reuse, &st);
    double loose = relative_residual(&p1, a1, x, b);
    printf("locally changed matrix, forcing 1e-2: %d factorizations, %d GMRES solves, %d "
           "iterations, relative residual %.2e\n", st.factorizations, st.krylov_solves,
           st.krylov_iterations, loose);
    CHECK_MSG(st.factorizations == 1 && st.krylov_solves == 1,
              "a local change is solved on the old factors, without factoring");
    test_error_bound("forcing 1e-2: relative residual", loose, 1e-2);
    int loose_iterations = st.krylov_iterations;

    CHECK(ppcz_solver_solve_system(reuse, a1, b, 1e-10, x) == 0);
    CHECK(ppcz_solver_solve_system(direct, a1, b, 1e-10, x_direct) == 0);
    ppcz_solver_statistics(reuse, &st);
    printf("the same, forcing 1e-10: %d factorizations, %d GMRES solves, %d iterations\n",
           st.factorizations, st.krylov_solves, st.krylov_iterations - loose_iterations);
    CHECK(st.factorizations == 1 && st.krylov_solves == 2);
    /* exact factors of A0 and a rank-4 change: rank + 1 iterations.  The
     * single-precision copy adds its rounding (about 1e-7 relative) to the
     * preconditioned operator, so beyond the rank an iteration gains about
     * 1e-7, and 1e-10 takes at most two more. */
    CHECK(st.krylov_iterations - loose_iterations <= (strcmp(preconditioner, "umfpack") ? 7 : 5));
    double difference = 0, size = 0;
    for (int k = 0; k < n; k++) {
        difference = fmax(difference, fabs(x[k] - x_direct[k]));
        size = fmax(size, fabs(x_direct[k]));
    }
    test_error_bound("GMRES on old factors, relative residual of the new system",
                     relative_residual(&p1, a1, x, b), 1e-9);
    test_error_bound("GMRES against a new factorization, max relative difference",
                     difference / size, 1e-9);

    /* With UMFPACK's solve those 5 iterations were more than half the budget,
     * so the next matrix is factored at once.  The copy's budget is larger
     * (its iterations are cheaper): GMRES tries that matrix, changed
     * everywhere, gives up and factors it. */
    int umfpack = strcmp(preconditioner, "umfpack") == 0;
    CHECK(ppcz_solver_solve_system(reuse, a2, b, 1e-10, x) == 0);
    ppcz_solver_statistics(reuse, &st);
    int given_up = st.krylov_failures;
    printf("matrix changed everywhere: %d factorizations, %d GMRES solves, %d given up\n",
           st.factorizations, st.krylov_solves, given_up);
    CHECK_MSG(st.factorizations == 2 && given_up == (umfpack ? 0 : 1),
              umfpack ? "after a GMRES solve past half its budget, the next matrix is factored"
                      : "GMRES gives up on a matrix changed everywhere, and it is factored");
    test_error_bound("that factorization: relative residual", relative_residual(&p2, a2, x, b),
                     1e-12);
    /* the first matrix on the factors of the last: changed everywhere */
    CHECK(ppcz_solver_solve_system(reuse, a0, b, 1e-10, x) == 0);
    ppcz_solver_statistics(reuse, &st);
    printf("and back: %d factorizations, %d GMRES solves, %d given up\n",
           st.factorizations, st.krylov_solves, st.krylov_failures);
    CHECK_MSG(st.factorizations == 3 && st.krylov_failures == given_up + 1,
              "GMRES gives up on a matrix changed everywhere, and a factorization solves it");
    test_error_bound("after giving up: relative residual", relative_residual(&p0, a0, x, b),
                     1e-12);
    if (single)
        check_interface_steps(&p0, a0, &p1, a1, b);
    ppcz_solver_destroy(reuse);
    ppcz_solver_destroy(direct);
    ppcz_sparse_pattern *patterns[3] = {&p0, &p1, &p2};
    double *values[3] = {a0, a1, a2};
    for (int k = 0; k < 3; k++) {
        free(patterns[k]->column_start);
        free(patterns[k]->row);
        free(patterns[k]->diagonal);
        free(values[k]);
    }
    free(scale);
    free(b);
    free(x);
    free(x_direct);
}

/* --- a whole PPCZ run with and without reuse --- */
static const char *write_deck(const char *name)
{
    static double xs[96], ys[96];
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 40, .bulk_type = "CPE4P", .coupled = 1};
    c.nx = test_graded_lines(0.1, 40, 1.15, 12.0, xs, 96);
    c.ny = test_graded_lines(0.1, 0, 1.12, 12.0, ys, 96);
    const char *deck = test_path(name);
    FILE *f = fopen(deck, "w");
    test_write_crack_mesh(f, &c);
    test_write_coupled_injection(f, 1e12, 1.0, 0.25, 0, NULL);
    fclose(f);
    return deck;
}

static int run(const char *deck, int reuse, ppcz_model **model, ppcz_analysis **analysis)
{
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    options.reuse_factorization = reuse;
    *analysis = NULL;
    ppcz_error_clear();
    int status = ppcz_deck_read(deck, model);
    if (status == 0)
        status = ppcz_analysis_create(*model, &options, analysis);
    if (status == 0)
        status = ppcz_analysis_run(*analysis);
    if (status < 0)
        printf("run with reuse %s: %s\n", reuse ? "on" : "off", ppcz_error_message());
    return status;
}

static void check_run(void)
{
    setenv("PPCZ_THREADS", "1", 1);
    const char *deck = write_deck("reuse.inp");
    ppcz_model *model[2];
    ppcz_analysis *analysis[2];
    CHECK(run(deck, 0, &model[0], &analysis[0]) == 0);
    CHECK(run(deck, 1, &model[1], &analysis[1]) == 0);
    if (!analysis[0] || !analysis[1])
        return;
    ppcz_solver_stats st[2];
    for (int k = 0; k < 2; k++)
        ppcz_solver_statistics(analysis[k]->solver, &st[k]);
    const ppcz_analysis *a = analysis[0], *b = analysis[1];
    printf("%d dofs; without reuse: %d increments, %d Newton iterations, %d factorizations; "
           "with: %d increments, %d iterations, %d factorizations, %d GMRES solves (%d "
           "iterations, %d given up)\n", a->dof_count, a->total_increments, a->newton_iterations,
           st[0].factorizations, b->total_increments, b->newton_iterations,
           st[1].factorizations, st[1].krylov_solves, st[1].krylov_iterations,
           st[1].krylov_failures);
    CHECK_MSG(st[1].krylov_solves > 0 && st[1].factorizations < st[0].factorizations,
              "reuse replaces factorizations by GMRES solves on this model");
    /* the same end state to within Newton's tolerances: compare each field
     * against its own range */
    double range[2] = {0, 0}, difference[2] = {0, 0};
    for (int g = 0; g < a->dof_count; g++) {
        int k = a->dof_field[g];
        range[k] = fmax(range[k], fabs(a->x_start[g]));
        difference[k] = fmax(difference[k], fabs(a->x_start[g] - b->x_start[g]));
    }
    test_error_bound("end displacements with reuse against without (max, relative)",
                     difference[0] / range[0], 1e-6);
    test_error_bound("end pressures with reuse against without (max, relative)",
                     difference[1] / range[1], 1e-6);
    CHECK(a->total_increments == b->total_increments);
    /* the balance closes to round-off with exact solves, and to Newton's
     * tolerance with inexact ones (docs/solver-study.md: 1e-8 to 4e-7) */
    ppcz_volumes v[2];
    for (int k = 0; k < 2; k++)
        ppcz_analysis_volumes(analysis[k], &v[k]);
    test_error_bound("mass balance without reuse (relative)", ppcz_volumes_balance_error(&v[0]),
                     1e-12);
    test_error_bound("mass balance with reuse (relative)", ppcz_volumes_balance_error(&v[1]),
                     1e-6);
    /* the copy's solve and the assembly on two threads: the same bits */
    setenv("PPCZ_THREADS", "2", 1);
    ppcz_model *model_two;
    ppcz_analysis *two;
    CHECK(run(deck, 1, &model_two, &two) == 0);
    if (two) {
        int same = two->dof_count == b->dof_count &&
                   two->total_increments == b->total_increments &&
                   memcmp(two->x_start, b->x_start, sizeof(double) * (size_t)b->dof_count) == 0;
        printf("with reuse on 2 threads: %d increments, %d iterations; end state %s\n",
               two->total_increments, two->newton_iterations,
               same ? "bitwise the same as on 1" : "DIFFERENT from 1 thread");
        CHECK_MSG(same, "a run with reuse gives the same bits on 1 and 2 threads");
        ppcz_analysis_destroy(two);
        ppcz_model_destroy(model_two);
    }
    for (int k = 0; k < 2; k++) {
        ppcz_analysis_destroy(analysis[k]);
        ppcz_model_destroy(model[k]);
    }
    unsetenv("PPCZ_THREADS");
}

int main(void)
{
    check_gmres();
    check_linear_solver("umfpack");
    check_linear_solver("single");
    check_run();
    return test_summary();
}
