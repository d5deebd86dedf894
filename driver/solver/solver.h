/* solver.h: the interface of driver/solver/: the sparse linear solve of each
 * Newton iteration, A x = b, for a matrix whose pattern is fixed for the run.
 *
 * A solver is created for a pattern, analyses it once (ordering, symbolic
 * factorization), factors each new matrix and solves with the factors; where
 * its backend can, it solves a new matrix by reusing the factors of an
 * earlier one (a preconditioned Krylov solve) while that is cheaper than a
 * new factorization.  Newton calls only ppcz_solver_solve_system, which
 * takes that decision; the steps are public for tests and for backends that
 * a caller drives by hand.
 *
 * Backends (solver_private.h lists their table):
 *   "umfpack"  umfpack_solver.c: UMFPACK on a Ruiz-equilibrated matrix with a
 *              METIS (or AMD) ordering; reuse by GMRES (krylov.c) on the
 *              earlier LU, applied by its single-precision copy
 *              (lu_factors.c) or by UMFPACK's own solve.
 *   "petsc"    petsc_solver.c, in a build with PETSc: a PETSc KSP on an AIJ
 *              matrix, one rank or many; by default MUMPS LU; no reuse. */
#ifndef PPCZ_SOLVER_H
#define PPCZ_SOLVER_H

/* A matrix pattern in compressed sparse columns, built once per run. */
typedef struct ppcz_sparse_pattern {
    int n, nnz;
    int *column_start; /* [n + 1] */
    int *row;          /* [nnz], sorted within a column */
    int *diagonal;     /* [n] position of (i, i) */
} ppcz_sparse_pattern;

enum ppcz_ordering { PPCZ_ORDERING_METIS = 0, PPCZ_ORDERING_AMD = 1 };
/* How reused factors are applied; -1 marks a bad PPCZ_REUSE_SOLVE for
 * ppcz_analysis_create to report. */
enum ppcz_reuse_solve { PPCZ_REUSE_SOLVE_SINGLE = 0, PPCZ_REUSE_SOLVE_UMFPACK = 1 };

typedef struct ppcz_solver_options {
    const char *backend;       /* "umfpack" or "petsc" (NULL: the default, "umfpack") */
    int ordering;              /* enum ppcz_ordering */
    /* Solve by reusing earlier factors where cheaper.  Its tolerance (the
     * forcing of ppcz_solver_solve_system) then holds for each field of
     * row_field (0 or 1 a row; NULL: one field) relative to that field's
     * part of the right-hand side. */
    int reuse_factorization;
    int reuse_solve;           /* enum ppcz_reuse_solve: how the old factors are applied */
    const char *row_field;     /* [n] or NULL; borrowed, must outlive the solver */
    int threads;               /* for the reuse's products and triangular solves */
    /* The nodes behind the rows (borrowed; NULL: unknown), for the petsc
     * backend's displacement block: its rows kept in (x, y) pairs on one
     * rank and the rigid-body near-null space of its multigrid. */
    int node_count;
    const int *node_dof;           /* [3 node_count]: the row of (ux, uy, p) or -1 */
    const double *node_coordinates; /* [2 node_count] */
} ppcz_solver_options;

typedef struct ppcz_solver ppcz_solver;

/* The pattern is borrowed: it must outlive the solver. */
int ppcz_solver_create(const ppcz_sparse_pattern *pattern, const ppcz_solver_options *options,
                       ppcz_solver **solver);
void ppcz_solver_destroy(ppcz_solver *solver); /* NULL is fine */
/* Ordering and symbolic factorization of the pattern (values: a matrix of
 * it, which some backends look at); done by ppcz_solver_factor if not yet. */
int ppcz_solver_analyse(ppcz_solver *solver, const double *values);
/* Numeric factorization of a matrix of the pattern; the old factors go. */
int ppcz_solver_factor(ppcz_solver *solver, const double *values);
/* x = A^-1 b with the factors at hand (exact to round-off). */
int ppcz_solver_solve(ppcz_solver *solver, const double *b, double *x);
/* Solve a matrix other than the factored one to relative residual forcing
 * with the factors at hand: 1 solved, 0 not tried or not converged (x then
 * untouched; factor instead), negative on error. */
int ppcz_solver_reuse(ppcz_solver *solver, const double *values, const double *b,
                      double forcing, double *x);
/* Newton's solve: by reuse when enabled and cheaper, else by a new
 * factorization (analysis the first time) and a solve.  A singular matrix
 * fails with PPCZ_ERR_NUMERIC, memory with PPCZ_ERR_NOMEM. */
int ppcz_solver_solve_system(ppcz_solver *solver, const double *values, const double *b,
                             double forcing, double *x);

/* Statistics for progress lines and benchmarks. */
typedef struct ppcz_solver_stats {
    const char *backend;
    int factorizations;
    int krylov_solves, krylov_iterations, krylov_failures; /* reuse: solved, its work, gave up */
    double symbolic_seconds, numeric_seconds, solve_seconds;
    double krylov_seconds; /* reuse solves, failed attempts included */
    int copies;            /* single-precision copies of the factors */
    double copy_seconds, copy_parallel_share; /* their time; the last one's two-thread share */
    double lu_nonzeros;    /* nnz(L) + nnz(U) of the last factorization */
    double reciprocal_condition; /* the backend's pivot-ratio estimate of the last one */
    const char *ordering;  /* "METIS" or "AMD" */
    const char *preconditioner; /* of the reuse: "single-precision copy" or "UMFPACK solve" */
    int ranks;                  /* processes the solve runs on */
    /* petsc with --reuse-factorization on: GMRES on the last factorization
     * (its krylov_* count the KSP solves after each factorization) */
    int reuse_solves, reuse_iterations, reuse_failures;
    double reuse_seconds;
} ppcz_solver_stats;
void ppcz_solver_statistics(const ppcz_solver *solver, ppcz_solver_stats *stats);

#endif
