/* analysis.h: the interface of driver/analysis/: a run of a model's steps
 * (options, create, run, destroy) and what a running or finished analysis
 * can be asked.
 *
 *   stepping.c          set-up, steps and increments: cutbacks, growth, UTOL, output
 *   newton.c            one increment: Newton-Raphson with force and flow tolerances
 *   assembly.c          element loop: bulk kernels and uel_ calls into the global system
 *   loads.c             boundary conditions, flows, forces, face pressures, amplitudes
 *   dof_map.c           degrees of freedom of nodes, ties, element dof lists
 *   element_colouring.c colours of the threaded assembly
 *   sparse_pattern.c    the matrix pattern of the model and element scatter maps
 *   volumes.c           fracture, leak-off, bulk-storage volumes; the mass balance
 *   checkpoint.c        the state a stopped run goes on from (--checkpoint, --restart)
 *   analysis_queries.c  what a running analysis can be asked */
#ifndef PPCZ_ANALYSIS_H
#define PPCZ_ANALYSIS_H

#include "model/model.h"
#include "solver/solver.h" /* the orderings and reuse modes of the options */

typedef struct ppcz_analysis ppcz_analysis;


typedef struct ppcz_run_options {
    const char *output_path;   /* RESULTS.h5, or NULL for no file */
    const char *uel_plugin;    /* --uel PLUGIN.so, or NULL for the linked uel_ */
    int quiet;
    const char *solver;        /* linear-solver backend (solver.h); NULL: "umfpack" */
    int ordering;              /* enum ppcz_ordering */
    int reuse_factorization;   /* GMRES on earlier LU factors where cheaper (solver.h) */
    int reuse_solve;           /* enum ppcz_reuse_solve; default single (PPCZ_REUSE_SOLVE=
                                * single|umfpack) */
    int max_cutbacks;          /* per increment; default 5 */
    int max_iterations;        /* per attempt; default 16 (Abaqus' I_C) */
    int rate_check_from;       /* iteration of the first convergence-rate check; default 8
                                * (Abaqus' I_R), 0 for none (PPCZ_RATE_CHECK_FROM=N) */
    double slow_cutback;       /* dt factor after an attempt the rate check gave up; default
                                * 0.25 as after any failure (PPCZ_SLOW_CUTBACK=F, 0 < F < 1;
                                * Abaqus' D_C is 0.5); -1 for a bad value */
    int trace_newton;          /* print every iteration's measures (PPCZ_TRACE_NEWTON=1) */
    /* Checkpoint (checkpoint.c): where the state is written to go on later, or
     * NULL for none; written every checkpoint_seconds of wall time (0: only
     * when a stop is requested) after an accepted increment, and removed
     * when the run completes.  restart: go on from it instead of starting. */
    const char *checkpoint_path;
    double checkpoint_seconds;
    int restart;
    /* Called after each converged increment (tests); may be NULL. */
    void (*on_increment)(const ppcz_analysis *analysis, void *user);
    void *user;
} ppcz_run_options;

void ppcz_run_options_default(ppcz_run_options *options);

/* Results of a run. */
enum ppcz_run_outcome { PPCZ_RUN_DONE = 0, PPCZ_RUN_BAD_INPUT = 1, PPCZ_RUN_NOT_CONVERGED = 2,
                        PPCZ_RUN_STOPPED = 3 };

int ppcz_analysis_create(ppcz_model *model, const ppcz_run_options *options,
                         ppcz_analysis **analysis);
void ppcz_analysis_destroy(ppcz_analysis *analysis);
/* Run every step (or, after a restart, the rest).  Returns 0, PPCZ_RUN_STOPPED
 * when a stop was requested (the checkpoint, if any, and a frame of the
 * last increment are written), or a negative PPCZ_ERR_*; PPCZ_ERR_NUMERIC
 * means "not converged" (the last good frame is written). */
int ppcz_analysis_run(ppcz_analysis *analysis);
/* Ask every running analysis to stop after its current increment.  Only sets
 * a flag, so a signal handler may call it. */
void ppcz_request_stop(void);

/* State of a running or finished analysis. */
double ppcz_analysis_time(const ppcz_analysis *analysis);        /* total time */
double ppcz_analysis_step_time(const ppcz_analysis *analysis);
int ppcz_analysis_step(const ppcz_analysis *analysis);           /* 1-based */
int ppcz_analysis_increment(const ppcz_analysis *analysis);
/* Value of dof (1, 2, 8) at a node row; NaN when the node has no such dof. */
double ppcz_analysis_node_value(const ppcz_analysis *analysis, int node_row, int dof);
/* Effective stress (s11 s22 s33 s12) at Gauss point 0-3 of a bulk element row. */
int ppcz_analysis_bulk_stress(const ppcz_analysis *analysis, int element_row, int point,
                              double stress[4]);
/* Volumes since the start (m^3, with thickness). */
typedef struct ppcz_volumes {
    double injected;      /* integral of *CFLOW */
    double fracture;      /* volume of the cohesive openings now, minus at the start */
    double leakoff;       /* fracture fluid leaked into the formation */
    double bulk_storage;  /* change of fluid stored in the CPE4P bulk */
    double drained;       /* fluid leaving the bulk through prescribed-pressure nodes */
    double vented;        /* fracture fluid leaving through prescribed-pressure nodes */
    double far_field;     /* leak-off to the fixed formation pressure (10-dof form) */
} ppcz_volumes;
void ppcz_analysis_volumes(const ppcz_analysis *analysis, ppcz_volumes *volumes);
/* (injected - stored - drained - vented - far_field) / injected, or absolute when nothing
 * injected. */
double ppcz_volumes_balance_error(const ppcz_volumes *volumes);
int ppcz_analysis_newton_iterations(const ppcz_analysis *analysis); /* total */
int ppcz_analysis_cutbacks(const ppcz_analysis *analysis);          /* total */
int ppcz_analysis_dof_count(const ppcz_analysis *analysis);         /* unknowns solved for */
/* One line on Newton: iterations (with the attempts given up), cutbacks, UTOL repeats. */
void ppcz_analysis_newton_report(const ppcz_analysis *analysis, char *line, int size);
/* One line on where the wall time went since the
 * analysis was created: assembly, factorization, solve and the rest. */
void ppcz_analysis_time_report(const ppcz_analysis *a, char *line, int size);
/* One line on the linear solver: dofs, ordering, factorizations, fill, seconds. */
void ppcz_analysis_solver_report(const ppcz_analysis *analysis, char *line, int size);
/* Opening (m) and damage of a cohesive element row at its end nodes. */
int ppcz_analysis_cohesive_state(const ppcz_analysis *analysis, int element_row,
                                 double *opening, double *damage);

#endif
