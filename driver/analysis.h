/* analysis.h: private state of a running analysis, shared by the files that
 * number dofs, assemble, solve, step and write results. */
#ifndef PPCZ_ANALYSIS_H
#define PPCZ_ANALYSIS_H

#include "bulk_elements.h"
#include "ppcz_driver.h"

/* The Abaqus UEL entry point, linked or loaded. */
typedef void (*uel_function)(double *, double *, double *, double *, const int *, const int *,
                             const int *, const double *, const int *, const double *,
                             const int *, const int *, const double *, const double *,
                             const double *, const double *, const int *, const double *,
                             const double *, const int *, const int *, const int *,
                             const double *, const int *, const int *, const double *,
                             const double *, const int *, const int *, const int *,
                             const double *, const int *, double *, const int *, const int *,
                             const double *);
typedef int (*uel_error_function)(const char **message);

typedef struct user_element_library {
    uel_function uel;
    uel_error_function last_error; /* may be NULL for a foreign plugin */
    void *handle;                  /* dlopen handle, NULL when linked */
} user_element_library;

int user_element_library_open(const char *plugin, user_element_library *library);
void user_element_library_close(user_element_library *library);

/* Sparse matrix pattern (compressed sparse columns) built once. */
typedef struct sparse_pattern {
    int n, nnz;
    int *column_start; /* [n + 1] */
    int *row;          /* [nnz], sorted within a column */
    int *diagonal;     /* [n] position of (i, i) */
} sparse_pattern;

/* GMRES with a fixed right preconditioner (krylov.c): op->multiply(v) = A v,
 * op->precondition(v) ~ A^-1 v.  Returns the iterations taken, or -1 when
 * max_iterations were not enough (x then untouched). */
typedef struct krylov_operator {
    void (*multiply)(void *context, const double *in, double *out);
    void (*precondition)(void *context, const double *in, double *out);
    void *context;
} krylov_operator;
typedef struct krylov_workspace krylov_workspace;
int krylov_workspace_create(int n, int capacity, krylov_workspace **workspace);
void krylov_workspace_destroy(krylov_workspace *workspace);
int krylov_gmres(krylov_workspace *workspace, const krylov_operator *op, const double *b,
                 double *x, int max_iterations, double tolerance, double *relative_residual);

/* A single-precision copy of UMFPACK's LU factors (lu_factors.c), applied
 * as the reuse preconditioner: x = A0^-1 b to single-precision rounding, on
 * up to two threads, the same bits for any count (the copy too takes up to
 * two). */
typedef struct lu_factors lu_factors;
int lu_factors_copy(void *umfpack_numeric, int n, int threads, lu_factors **factors);
void lu_factors_destroy(lu_factors *factors);
void lu_factors_solve(const lu_factors *factors, int threads, const double *b, double *x);
double lu_factors_parallel_share(const lu_factors *factors); /* of the entries, 0..1 */

typedef struct linear_solver linear_solver;
/* reuse_factorization: solve by GMRES preconditioned with the LU of an
 * earlier matrix while that is cheaper than a new factorization; its
 * tolerance then holds for each field of row_field (0 or 1 a row; NULL: one
 * field) relative to that field's part of the right-hand side; the old
 * factors are applied by their single-precision copy on up to `threads`
 * threads, or (0) by UMFPACK's solve. */
int linear_solver_create(const sparse_pattern *pattern, int ordering, int reuse_factorization,
                         int single_precision_copy, const char *row_field, int threads,
                         linear_solver **solver);
void linear_solver_destroy(linear_solver *solver);
/* Solve A x = b for a matrix with these values: by a new factorization
 * (symbolic analysis only the first time), or, with reuse, by GMRES on the
 * factors of an earlier one to the relative residual forcing (Newton's
 * forcing term; a direct solve is exact to round-off). */
int linear_solver_solve(linear_solver *solver, const double *values, const double *b,
                        double forcing, double *x);
/* Statistics for progress and benchmarks. */
typedef struct linear_solver_stats {
    int factorizations;
    int krylov_solves, krylov_iterations, krylov_failures; /* reuse: solved, its work, gave up */
    double symbolic_seconds, numeric_seconds, solve_seconds;
    double krylov_seconds; /* GMRES, failed attempts included */
    int copies;            /* single-precision copies of the factors */
    double copy_seconds, copy_parallel_share; /* their time; the last one's two-thread share */
    double lu_nonzeros;   /* nnz(L) + nnz(U) of the last factorization */
    double reciprocal_condition; /* UMFPACK's pivot-ratio estimate of the last one */
    const char *ordering; /* "METIS" or "AMD" */
    const char *preconditioner; /* of the reuse: "single-precision copy" or "UMFPACK solve" */
} linear_solver_stats;
void linear_solver_statistics(const linear_solver *solver, linear_solver_stats *stats);

/* Active load values of the current step, per global dof or per face. */
typedef struct load_state {
    /* prescribed values */
    char *prescribed;          /* [dofs] 1 when a *BOUNDARY holds the dof */
    double *bc_start, *bc_end; /* [dofs] */
    int *bc_amplitude;         /* [dofs] amplitude row or -1 */
    /* concentrated forces (dofs 1, 2) and flows (dof 8) */
    double *load_start, *load_end; /* [dofs] */
    int *load_amplitude;
    /* face pressures of bulk elements, [elements * 4] */
    double *pressure_start, *pressure_end;
    int *pressure_amplitude;
    int injection_dof;         /* the first *CFLOW dof, or -1 */
} load_state;

struct ppcz_analysis {
    ppcz_model *model;
    ppcz_run_options options;
    user_element_library library;

    /* dofs */
    int dof_count;
    int *node_dof;      /* [3 * nodes]: global dof of (ux, uy, p) or -1 */
    char *dof_field;    /* [dofs]: 0 displacement, 1 pressure */
    int *dof_node;      /* [dofs]: a node row that carries the dof (for messages) */
    char *fracture_node; /* [nodes]: 1 at middle (fracture fluid) nodes of user elements */
    int *element_dof_start; /* [elements + 1] */
    int *element_dofs;
    long *element_scatter_start; /* [elements + 1] */
    int *element_scatter;        /* positions in the CSC values */
    int colour_count;            /* element colours of the threaded assembly */
    int shared_colours;          /* the leading ones shared among threads; one
                                  * thread takes the rest, in order */
    int *colour_start;           /* [colours + 1] into colour_elements */
    int *colour_elements;        /* [elements] by colour, in element order within one */
    int threads;                 /* assembly threads (PPCZ_THREADS) */
    double assembly_seconds;     /* wall time spent assembling */
    bulk_material *materials;    /* per model material */
    double *porosity;            /* [nodes] from the void ratio */

    /* state: x at the end of the trial increment, x_start at its start */
    double *x, *x_start, *x_initial;
    double *last_change;         /* x_start - x_start of the previous increment */
    double *repeat_change;       /* x - x_start of an attempt repeated for UTOL */
    double repeat_dt;            /* its dt; 0: none to start from */
    double last_dt;              /* its time increment; 0 at the start of a step */
    int *svars_start_index;      /* [elements + 1] */
    double *svars, *svars_start;
    double *energy, *energy_start; /* [8 * elements] */
    double step_time, time, increment_size;
    int step, increment, total_increments;
    int newton_iterations, cutbacks;
    int attempt_iterations, utol_repeats; /* iterations of every attempt; UTOL redos */
    int slow_attempts; /* attempts given up by the convergence-rate check */

    /* linear system */
    sparse_pattern pattern;
    double *values, *internal, *external, *residual, *correction;
    double *newton_step;         /* the correction last applied (line search) */
    char *held;                  /* [dofs] dofs nothing stiffens, held fixed (reported) */
    linear_solver *solver;
    load_state loads;

    /* volumes accumulated over increments */
    double injected_volume, drained_volume, far_field_volume, leakoff_volume;
    double vented_volume; /* out through held fracture-fluid pressures (an outlet) */
    double fracture_volume_initial, bulk_storage_initial;

    /* output */
    struct results_file *results;
    int frame_count;
    int frame_increment;         /* total_increments when the last frame was written */
    double wall_start;
    double step_wall_start; /* for the remaining-time estimate */
    double wall_earlier;    /* wall seconds of the runs before a restart */
    double checkpoint_wall; /* when the last checkpoint was written */
    /* fracture and bulk storage at the start of the current step (a steady or
     * geostatic step's change is taken out of the balance at its end) */
    double step_fracture_before, step_bulk_before;
    /* where a restart resumes: inside step `step`, next dt and easy count */
    int resumed, resume_easy;
    double resume_dt;
    double force_scale_sum, flow_scale_sum; int scale_count; /* time-averaged fluxes */
    double pending_force_flux, pending_flow_flux; /* of the increment being accepted */
};

/* dof_map.c */
int dof_map_build(ppcz_analysis *a);
/* element_colouring.c: colours such that no two elements of one colour share
 * a dof; the same whatever the thread count. */
int element_colouring_build(ppcz_analysis *a);
void element_colouring_free(ppcz_analysis *a);
/* sparse_pattern.c */
int sparse_pattern_build(ppcz_analysis *a);
void sparse_pattern_free(sparse_pattern *pattern);
/* assembly.c: internal forces/flows and the Jacobian at a->x.  *pnewdt gets
 * the smallest PNEWDT of the user elements (large when none asked). */
typedef struct assembly_context {
    int procedure, lflag_procedure; /* enum ppcz_procedure; LFLAGS(1) */
    double dt;
    int want_matrix;
} assembly_context;
int assembly_evaluate(ppcz_analysis *a, const assembly_context *context, double *pnewdt);
/* loads.c */
int loads_allocate(ppcz_analysis *a); /* no load in force */
int loads_begin_step(ppcz_analysis *a, int step_row);
/* Fill a->external and the prescribed values into a->x at step time t. */
int loads_apply(ppcz_analysis *a, double step_time, double period, int amplitude_step);
void loads_free(load_state *loads);
double amplitude_value(const ppcz_amplitude *amplitude, double time);
/* volumes.c */
double volumes_fracture(const ppcz_analysis *a, const double *x);
double volumes_bulk_storage(const ppcz_analysis *a, const double *x);
/* Leak-off rates at state x: into the formation and to the far field. */
void volumes_leakoff_rates(const ppcz_analysis *a, const double *x, double *leakoff,
                           double *far_field);
/* results_hdf5.c */
int results_open(ppcz_analysis *a, const char *path);
int results_write_frame(ppcz_analysis *a);
int results_write_history(ppcz_analysis *a, int iterations, int cutbacks);
/* Close; status is "complete", "not converged", "stopped" or NULL to delete
 * the files (a file reopened by a restart is kept, its status "failed"). */
int results_close(ppcz_analysis *a, const char *status);
/* restart.c: the checkpoint (options.checkpoint_path): all the state an
 * analysis needs to go on from the end of an accepted increment, with the
 * next increment's dt and the count of easy increments before it. */
int restart_write(ppcz_analysis *a, double next_dt, int easy);
/* Read it into a freshly created analysis of the same model; sets resumed. */
int restart_read(ppcz_analysis *a);
/* results_hdf5.c: open an existing RESULTS.h5 to go on from a checkpoint:
 * the history rows and frames written after it (beyond a->total_increments
 * and a->frame_count) are dropped. */
int results_reopen(ppcz_analysis *a, const char *path);
/* path with its extension replaced (malloc'd): field.h5 -> field.xdmf */
char *path_with_extension(const char *path, const char *extension);
/* newton.c: one increment attempt: 0 converged, 1 not converged (cut back with
 * *factor), negative on a fatal error. */
int newton_increment(ppcz_analysis *a, const ppcz_step *step, double dt, int *iterations,
                     double *factor);
/* The first guess of an attempt of length dt, into a->x (free dofs; the
 * loads set the prescribed ones after): with extrapolation, an attempt
 * repeated for UTOL scaled to dt, else the previous increment at dt's rate. */
void newton_first_guess(ppcz_analysis *a, const ppcz_step *step, double dt);
/* The convergence-rate check: 1 if, at iteration it (from check_from on, 0
 * for never), a residual `excess` times the tolerance that fell from `last`
 * at this rate would not reach the tolerance within max_iterations. */
int newton_converging_too_slowly(int check_from, int max_iterations, int it, double excess,
                                 double last);
/* Whether a Newton attempt is getting better, iteration by iteration.  Each
 * field's largest residual is taken over that field's flux at the first
 * iteration (`reference`), not the current one, which a diverging trial
 * state inflates.  A residual worse than the last is stepped back (half the
 * correction, at most twice in a row); after that, two growths in a row from
 * iteration 4 on mean the attempt diverges. */
typedef struct newton_progress {
    double reference[2]; /* force and flow flux of the first iteration */
    double last;         /* the last accepted iteration's worst ratio */
    double worst;        /* this iteration's */
    int growing, backtracks;
} newton_progress;
typedef enum { NEWTON_GOES_ON, NEWTON_STEPS_BACK, NEWTON_DIVERGES } newton_verdict;
void newton_progress_start(newton_progress *p);
newton_verdict newton_progress_judge(newton_progress *p, int it, const double residual_max[2],
                                     const double flux[2]);
double analysis_wall_seconds(void);
/* analysis_queries.c: one line on where the wall time went since the
 * analysis was created: assembly, factorization, solve and the rest. */
void analysis_time_report(const ppcz_analysis *a, char *line, int size);

#endif
