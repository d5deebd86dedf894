/* ppcz_driver.h: the public interface of ppcz-run, the driver that reads an
 * Abaqus-style deck and solves the coupled flow-stress-damage problem.
 *
 * The pieces, each in its own file:
 *   deck_lines.c      lines of a deck: comments, continuation, *INCLUDE, keyword parameters
 *   deck_reader.c     mesh keywords (nodes, elements, sets, user elements) and the dispatch
 *   deck_materials.c  materials, sections, initial conditions, amplitudes, equations
 *   deck_steps.c      history keywords (*STEP ... *END STEP)
 *   model.c           the model: creation, growth, id lookup, load targets
 *   model_resolve.c   labels into rows; the checks that need the whole deck
 *   quad4.c cpe4.c cpe4p.c   the bulk kernels (bulk_elements.h)
 *   dof_map.c         degrees of freedom of nodes, ties, element dof lists
 *   sparse_pattern.c  the CSC pattern, built once, and element scatter maps
 *   linear_solver.c   UMFPACK with a METIS or AMD ordering (the one UMFPACK/METIS wrapper)
 *   assembly.c        element loop: bulk kernels and uel_ calls into the global system
 *   loads.c           boundary conditions, flows, forces, face pressures, amplitudes
 *   newton.c          one increment: full Newton-Raphson with force and flow tolerances
 *   stepping.c        set-up, steps and increments: cutbacks, growth, UTOL, output
 *   analysis_queries.c  what a running analysis can be asked
 *   volumes.c         fracture, leak-off, bulk-storage volumes; the mass balance
 *   results_hdf5.c    RESULTS.h5 and RESULTS.xdmf (HDF5 here and in restart.c only)
 *   restart.c         the checkpoint a stopped run goes on from (--checkpoint, --restart)
 *   user_element.c    the uel_ entry point: linked library or --uel PLUGIN.so
 *   main.c            the ppcz-run command line
 *
 * Conventions (Abaqus): total stress positive in tension, pore pressure positive
 * in compression, effective stress s' = s + alpha p I.  Degrees of freedom 1, 2
 * are displacements, 8 is pore (or fracture-fluid) pressure. */
#ifndef PPCZ_DRIVER_H
#define PPCZ_DRIVER_H

#include <stddef.h>

#define PPCZ_NAME_MAX 80
#define PPCZ_MAX_ELEMENT_NODES 8
#define PPCZ_MAX_ELEMENT_DOFS 24

/* Where a deck item came from, for messages ("deck.inp:812"). */
typedef struct ppcz_source {
    const char *file; /* owned by the model's file-name table */
    int line;
} ppcz_source;

typedef struct ppcz_set {
    char name[PPCZ_NAME_MAX]; /* upper-cased label */
    int *ids;                 /* node or element labels, as read */
    int count, capacity;
    int *rows;                /* resolved 0-based rows (after ppcz_model_resolve) */
    ppcz_source where;
} ppcz_set;

typedef struct ppcz_material {
    char name[PPCZ_NAME_MAX];
    double young, poisson;
    int has_elastic;
    double permeability;      /* k in m/s (Abaqus): k = kappa gamma_w / mu_pore */
    double specific_weight;   /* gamma_w of the pore fluid (N/m^3) */
    int has_permeability;
    double grain_bulk;        /* K_s; 0 = incompressible grains */
    double fluid_bulk;        /* K_f; 0 = incompressible fluid */
    ppcz_source where;
} ppcz_material;

enum ppcz_element_kind { PPCZ_CPE4 = 1, PPCZ_CPE4P = 2, PPCZ_USER = 3 };

/* A *USER ELEMENT definition. */
typedef struct ppcz_user_type {
    char type[PPCZ_NAME_MAX];     /* e.g. U1 */
    int nodes, properties, integer_properties, coordinates, variables, unsymmetric;
    int node_dofs[PPCZ_MAX_ELEMENT_NODES][8]; /* active dofs per element node */
    int node_dof_count[PPCZ_MAX_ELEMENT_NODES];
    int dof_count;                /* NDOFEL */
    ppcz_source where;
} ppcz_user_type;

/* A *UEL PROPERTY block: the properties of one element set. */
typedef struct ppcz_user_property {
    char elset[PPCZ_NAME_MAX];
    double *props; int nprops;
    int *jprops; int njprops;
    ppcz_source where;
} ppcz_user_property;

/* A *SOLID SECTION. */
typedef struct ppcz_section {
    char elset[PPCZ_NAME_MAX], material[PPCZ_NAME_MAX];
    double thickness;
    int material_row;
    ppcz_source where;
} ppcz_section;

typedef struct ppcz_element {
    int id;
    int kind;                  /* enum ppcz_element_kind */
    int user_type;             /* row in model.user_types, or -1 */
    int node_count;
    int node_ids[PPCZ_MAX_ELEMENT_NODES];
    int nodes[PPCZ_MAX_ELEMENT_NODES]; /* 0-based node rows (resolved) */
    int elset;                 /* row in model.elsets of the ELSET= of *ELEMENT, or -1 */
    int material;              /* bulk: row in model.materials */
    double thickness;          /* bulk: section thickness */
    int property;              /* user: row in model.user_properties */
    double initial_stress[4];  /* bulk: effective s11 s22 s33 s12 (tension +) */
    ppcz_source where;
} ppcz_element;

/* A *PARAMETER value: `name = number` (Abaqus takes any Python expression;
 * ppcz-run reads plain numbers, which is what ppcz-prep writes). */
typedef struct ppcz_parameter {
    char name[PPCZ_NAME_MAX]; /* as written (Abaqus parameter names are case-sensitive) */
    double value;
    ppcz_source where;
} ppcz_parameter;

typedef struct ppcz_amplitude {
    char name[PPCZ_NAME_MAX];
    double *time, *value; int count;
    ppcz_source where;
} ppcz_amplitude;

/* Loads and boundary conditions of a step (history data). */
enum ppcz_load_kind {
    PPCZ_LOAD_BOUNDARY = 1, /* prescribed value of a dof */
    PPCZ_LOAD_CFLOW,        /* concentrated pore-fluid flow, + = into the model */
    PPCZ_LOAD_CLOAD,        /* concentrated force */
    PPCZ_LOAD_DLOAD         /* face pressure on a bulk element, + = compressive */
};
typedef struct ppcz_load {
    int kind;
    char target[PPCZ_NAME_MAX]; /* node/element label or set name */
    int dof;                    /* BOUNDARY/CLOAD: 1, 2 or 8; DLOAD: face 1-4 */
    double magnitude;
    char amplitude[PPCZ_NAME_MAX]; /* "" = the step's RAMP/STEP */
    int op_new;                 /* OP=NEW on this keyword */
    ppcz_source where;
} ppcz_load;

enum ppcz_procedure {
    PPCZ_PROCEDURE_STATIC = 1,
    PPCZ_PROCEDURE_GEOSTATIC,
    PPCZ_PROCEDURE_STEADY,       /* *SOILS without CONSOLIDATION */
    PPCZ_PROCEDURE_CONSOLIDATION /* *SOILS, CONSOLIDATION (backward Euler) */
};

typedef struct ppcz_step {
    char name[PPCZ_NAME_MAX];
    int procedure;
    int automatic;               /* automatic incrementation */
    double initial_increment, period, min_increment, max_increment;
    double utol;                 /* largest pore-pressure change per increment; 0 = none */
    int max_increments;          /* INC= */
    int amplitude_step;          /* 1: AMPLITUDE=STEP, 0: RAMP */
    int extrapolate;             /* EXTRAPOLATION=LINEAR (default) 1, NO 0 */
    int output_frequency;        /* frames every n increments (last always) */
    double force_tolerance, correction_tolerance; /* R_n, C_n (displacement field) */
    double flow_tolerance, flow_correction_tolerance; /* R_n, C_n (pore fluid field) */
    ppcz_load *loads; int load_count, load_capacity;
    ppcz_source where;
} ppcz_step;

/* Initial conditions, applied when the model is resolved. */
typedef struct ppcz_initial {
    int type;                 /* 1 pore pressure, 2 ratio, 3 stress, 4 stress geostatic */
    char target[PPCZ_NAME_MAX];
    double values[8]; int count;
    ppcz_source where;
} ppcz_initial;

typedef struct ppcz_model {
    char **files; int file_count;      /* names, for ppcz_source */
    int node_count, node_capacity;
    int *node_ids; double *coords;     /* coords[2*row] */
    int *node_order;                   /* rows sorted by id, for lookup */
    ppcz_element *elements; int element_count, element_capacity;
    int *element_order;
    ppcz_set *nsets; int nset_count, nset_capacity;
    ppcz_set *elsets; int elset_count, elset_capacity;
    ppcz_material *materials; int material_count, material_capacity;
    ppcz_section *sections; int section_count, section_capacity;
    ppcz_user_type *user_types; int user_type_count, user_type_capacity;
    ppcz_user_property *user_properties; int user_property_count, user_property_capacity;
    ppcz_amplitude *amplitudes; int amplitude_count, amplitude_capacity;
    ppcz_parameter *parameters; int parameter_count, parameter_capacity;
    ppcz_initial *initials; int initial_count, initial_capacity;
    ppcz_step *steps; int step_count, step_capacity;
    /* Dof 8 ties and simple equations: node rows tied to a master (u_i = u_master). */
    int *tie_slave, *tie_master, *tie_dof; int tie_count, tie_capacity;
    ppcz_step base;                    /* model-data *BOUNDARY: active in every step */
    /* Nodal initial fields, after resolution. */
    double *initial_pore_pressure;     /* [node_count] */
    double *void_ratio;                /* [node_count], 0 when not given */
    int warnings;                      /* count of warnings printed */
    int quiet;
} ppcz_model;

/* --- model (model.c) --- */
int ppcz_model_create(ppcz_model **model);
void ppcz_model_destroy(ppcz_model *model);
/* Read a deck (and its *INCLUDEs) into a model and resolve every reference. */
int ppcz_model_read(const char *path, ppcz_model **model);
int ppcz_model_resolve(ppcz_model *model);
int ppcz_model_node_row(const ppcz_model *model, int id);    /* -1 if absent */
int ppcz_model_element_row(const ppcz_model *model, int id); /* -1 if absent */
ppcz_set *ppcz_model_nset(const ppcz_model *model, const char *name);
ppcz_set *ppcz_model_elset(const ppcz_model *model, const char *name);
/* A *PARAMETER by name, or NULL. */
const ppcz_parameter *ppcz_model_parameter(const ppcz_model *model, const char *name);
/* Node rows (or element rows) a load target names: a label or a set. */
int ppcz_model_target_nodes(const ppcz_model *model, const char *target,
                            const ppcz_source *where, int **rows, int *count);
int ppcz_model_target_elements(const ppcz_model *model, const char *target,
                               const ppcz_source *where, int **rows, int *count);
void ppcz_model_warn(ppcz_model *model, const ppcz_source *where, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* --- analysis (stepping.c and friends) --- */
typedef struct ppcz_analysis ppcz_analysis;

enum ppcz_ordering { PPCZ_ORDERING_METIS = 0, PPCZ_ORDERING_AMD = 1 };
/* How reused factors are applied (lu_factors.c); -1 marks a bad
 * PPCZ_REUSE_SOLVE for ppcz_analysis_create to report. */
enum ppcz_reuse_solve { PPCZ_REUSE_SOLVE_SINGLE = 0, PPCZ_REUSE_SOLVE_UMFPACK = 1 };

typedef struct ppcz_run_options {
    const char *output_path;   /* RESULTS.h5, or NULL for no file */
    const char *uel_plugin;    /* --uel PLUGIN.so, or NULL for the linked uel_ */
    int quiet;
    int ordering;              /* enum ppcz_ordering */
    int reuse_factorization;   /* GMRES on earlier LU factors where cheaper (linear_solver.c) */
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
    /* Checkpoint (restart.c): where the state is written to go on later, or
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
/* One line on the linear solver: dofs, ordering, factorizations, fill, seconds. */
void ppcz_analysis_solver_report(const ppcz_analysis *analysis, char *line, int size);
/* Opening (m) and damage of a cohesive element row at its end nodes. */
int ppcz_analysis_cohesive_state(const ppcz_analysis *analysis, int element_row,
                                 double *opening, double *damage);

#endif
