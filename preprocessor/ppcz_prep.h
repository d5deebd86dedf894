/* ppcz_prep.h: the preprocessor ppcz-prep, from a scene (INI) to an Abaqus-style
 * deck with pore-pressure cohesive (PPCZ) elements inserted between the quads.
 *
 * The pipeline, one stage a file:
 *   scene.c           read the scene file and --set overrides (libinih)
 *   grading.c         Fuller curve made planar by Walraven (paper eqs 17-18)
 *   packing.c         random non-overlapping gravel disks reaching a fraction
 *   structured_mesh.c quad grid, phase by element centroid (any packing)
 *   gmsh_mesh.c       conforming all-quad mesh through the gmsh C API, and
 *                     a user's .geo/.msh with named physical groups
 *   geo_writer.c      the specimen as an editable gmsh .geo script
 *   mesh.c            mesh container, orientation and quality checks
 *   cohesive.c        node duplication and cohesive insertion
 *   renumber.c        METIS nested-dissection renumbering of the nodes
 *   deck.c            the .inp deck
 *   deck_native.c     its cohesive part with Abaqus's own keywords (--deck-format native)
 *   random.c          the seedable generator (prep_internal.h)
 * Every global name of the library starts with ppcz_prep_.  All functions
 * that can fail return 0 or a negative PPCZ_ERR_* (ppcz_error.h) and hand
 * back nothing then; destroy functions accept NULL.
 * Lengths are metres, stresses pascals, everywhere inside the program. */
#ifndef PPCZ_PREP_H
#define PPCZ_PREP_H

#include "ppcz_uel.h"

#include <stdint.h>

#define PPCZ_PI 3.14159265358979323846

/* ------------------------------------------------------------------ scene */

enum ppcz_prep_grading { PPCZ_GRADING_FULLER_WALRAVEN = 0, PPCZ_GRADING_UNIFORM = 1 };
enum ppcz_prep_mesh_method { PPCZ_MESH_STRUCTURED = 0, PPCZ_MESH_CONFORMING = 1 };
enum ppcz_prep_wellbore_mesh { PPCZ_WELLBORE_STAIRCASE = 0, PPCZ_WELLBORE_ROUND = 1 };
enum ppcz_prep_insertion {
    PPCZ_INSERT_GLOBAL = 0, PPCZ_INSERT_REGION = 1, PPCZ_INSERT_LINE = 2, PPCZ_INSERT_NONE = 3
};
enum ppcz_prep_penalty_rule { PPCZ_PENALTY_MODULUS = 0, PPCZ_PENALTY_FIXED = 1 };
enum ppcz_prep_injection_location { PPCZ_INJECT_WELLBORE = 0, PPCZ_INJECT_POINT = 1 };
enum ppcz_prep_injection_mode { PPCZ_INJECT_RATE = 0, PPCZ_INJECT_PRESSURE = 1 };
/* How the four faces hold the specimen: rollers (no normal displacement) or
 * loaded by the in-situ total stress, two corners pinned against rigid motion */
enum ppcz_prep_mechanical_boundary { PPCZ_BOUNDARY_ROLLERS = 0, PPCZ_BOUNDARY_TRACTION = 1 };

#define PPCZ_MAX_CLASSES 8
#define PPCZ_MAX_INCLUSIONS 64

/* Bulk phase properties (SI: Pa, m^2, J/m^2). */
struct ppcz_prep_material {
    double young_modulus;       /* Pa */
    double poisson_ratio;
    double permeability;        /* intrinsic, m^2 */
    double porosity;            /* n; the deck writes the void ratio n/(1-n) */
    double tensile_strength;    /* Pa: cohesive tn0 inside this phase */
    double shear_strength;      /* Pa: cohesive ts0 */
    double mode_I_energy;       /* J/m^2: GIc */
    double mode_II_energy;      /* J/m^2: GIIc */
};

/* The gravel-matrix interface: strengths and energies only. */
struct ppcz_prep_interface {
    double tensile_strength, shear_strength, mode_I_energy, mode_II_energy;
};

struct ppcz_prep_scene {
    char path[512];             /* scene file, for messages and the deck header */
    char name[128];

    double width, height;       /* domain, centred on the origin (m) */
    double thickness;           /* out-of-plane thickness (m) */

    double wellbore_diameter;   /* 0: no wellbore (m) */
    double wellbore_x, wellbore_y;

    int mesh_method;            /* enum ppcz_prep_mesh_method */
    double mesh_size;           /* background element size (m) */
    int wellbore_mesh;          /* structured: enum ppcz_prep_wellbore_mesh */
    double wellbore_mesh_size;  /* on the wellbore wall (conforming, round) (m) */
    double gravel_mesh_size;    /* on gravel boundaries (conforming mesh) (m) */
    double min_quality;         /* smallest scaled Jacobian accepted */
    double core_width, core_height; /* structured: uniform band around x = 0 / y = 0 (0 = all) */
    double growth_ratio;        /* structured: cell growth outside the core band (1 = uniform) */
    int renumber;               /* 1: METIS nested-dissection node order */
    int recombine;              /* 1: a user mesh's triangles made quads by gmsh */

    int grading;                /* enum ppcz_prep_grading */
    int class_count;
    double class_min[PPCZ_MAX_CLASSES], class_max[PPCZ_MAX_CLASSES]; /* diameters (m) */
    double fraction;            /* gravel area / specimen area (wellbore excluded) */
    int count;                  /* >0: draw this many gravels instead of a fraction */
    uint64_t seed;
    double min_gap;             /* between gravels, and to walls and wellbore (m) */
    int inclusion_count;        /* user-placed gravels, placed before the random ones */
    double inclusion[PPCZ_MAX_INCLUSIONS][3]; /* x, y, diameter (m) */

    struct ppcz_prep_material matrix, gravel;
    struct ppcz_prep_interface interface;

    double sigma_H, sigma_h;    /* in-situ compressive stresses, positive (Pa) */
    double sigma_H_azimuth;     /* direction of sigma_H from the x axis (rad) */
    double pore_pressure;       /* initial pore pressure (Pa) */

    double viscosity;           /* fracturing fluid (Pa s, or Pa s^n') */
    double power_law_index;
    double leakoff;             /* m/(Pa s), both faces */
    double pore_fluid_viscosity;/* Pa s: converts permeability to m/s */
    double pore_fluid_density;  /* kg/m^3 */
    double gravity;             /* m/s^2 */
    double fluid_bulk_modulus;  /* Pa; 0 = incompressible */
    double grain_bulk_modulus;  /* Pa; 0 = incompressible */

    int insertion;              /* enum ppcz_prep_insertion */
    double region[4];           /* x0, y0, x1, y1 (m) */
    double line[4];             /* x0, y0, x1, y1 (m) */
    int element_form;           /* 14 (CPE4P bulk) or 10 (CPE4 bulk) */
    int penalty_rule;           /* enum ppcz_prep_penalty_rule */
    double penalty_factor;      /* Kn = factor * E / h */
    double penalty_stiffness;   /* Kn for the fixed rule (Pa/m) */
    double shear_penalty_ratio; /* Ks / Kn */
    double bk_eta;
    double initial_gap;         /* g0 (m) */
    double viscous_regularization; /* zeta (s) */
    double max_damage;          /* Dmax; 0: from residual_traction */
    double residual_traction;   /* broken element's traction at delta_f / strength */
    int integration;            /* JPROPS(1): 0 Gauss (the element's default), 1 nodal */
    int conductance;            /* JPROPS(2): 0 element opening (default), 1 per point */

    int injection_location;     /* enum ppcz_prep_injection_location */
    int injection_mode;         /* enum ppcz_prep_injection_mode */
    double injection_rate;      /* m^3/s into the model of the given thickness */
    double injection_pressure;  /* Pa, pressure mode */
    double injection_duration;  /* s */
    double injection_x, injection_y;
    double connection_half_angle; /* wall vertices within this of +-sigma_H join (rad) */

    double dt_initial, dt_min, dt_max;  /* s */
    double utol;                /* largest pore-pressure change an increment (Pa) */
    int output_frequency;       /* increments between output frames */
    int output_stress;          /* 1: the frames hold the bulk's stress (*ELEMENT OUTPUT, S) */
    int max_increments;

    int drained_boundary;       /* 1: outer boundary pore pressure fixed */
    int fracture_outlet;        /* 1: fracture fluid at the outer boundary held at p0 */
    int mechanical_boundary;    /* enum ppcz_prep_mechanical_boundary */
};

/* Fill *scene with the documented defaults. */
void ppcz_prep_scene_defaults(struct ppcz_prep_scene *scene);
/* Read path over the current contents of *scene (call defaults first). */
int ppcz_prep_scene_read(struct ppcz_prep_scene *scene, const char *path);
/* Apply one "section.key=value" override (--set). */
int ppcz_prep_scene_set(struct ppcz_prep_scene *scene, const char *assignment);
/* Consistency checks across keys, after reading and overrides. */
int ppcz_prep_scene_validate(const struct ppcz_prep_scene *scene);
/* "file:line" where a key was set, or "default" / "--set": for messages. */
const char *ppcz_prep_scene_origin(const struct ppcz_prep_scene *scene, const char *section,
                                   const char *key);
/* How many keys a scene knows (the table of scene.c, one row a key). */
int ppcz_prep_scene_key_count(void);

/* ---------------------------------------------------------------- grading */

/* Walraven's planar passing fraction for A = D0/Dmax (eq 18 with P_k = 1). */
double ppcz_prep_walraven_passing(double a);

/* Target area share of each class (sums to 1). */
void ppcz_prep_grading_class_shares(const struct ppcz_prep_scene *scene, double *share);
/* Target share of gravel area with diameter below d (0..1), from the classes. */
double ppcz_prep_grading_target_passing(const struct ppcz_prep_scene *scene, double d);

/* --------------------------------------------------------------- packing */

struct ppcz_prep_gravel {
    double x, y, radius;
    int size_class;             /* index into the scene's classes; -1 user inclusion */
};

struct ppcz_prep_packing {
    int count;
    struct ppcz_prep_gravel *gravels;
    double specimen_area;       /* domain minus wellbore (m^2) */
    double achieved_fraction;
    double target_fraction;     /* 0 when a count was requested */
    int per_class[PPCZ_MAX_CLASSES];
    double class_area[PPCZ_MAX_CLASSES];
    int rejected;               /* drawn gravels that found no place */
    double max_grading_deviation; /* largest |placed - Walraven| passing share */
    double seconds;
};

int ppcz_prep_packing_create(const struct ppcz_prep_scene *scene, struct ppcz_prep_packing **packing);
void ppcz_prep_packing_destroy(struct ppcz_prep_packing *packing);
/* Largest |placed - target| cumulative passing share, over sieves spanning the classes. */
double ppcz_prep_packing_grading_deviation(const struct ppcz_prep_scene *scene,
                                           const struct ppcz_prep_packing *packing);

/* ------------------------------------------------------------------ mesh */

enum ppcz_prep_phase { PPCZ_PHASE_MATRIX = 0, PPCZ_PHASE_GRAVEL = 1 };

struct ppcz_prep_mesh {
    int node_count;
    double *xy;                 /* 2 per node */
    int quad_count;
    int *quad;                  /* 4 node indices per quad, counter-clockwise */
    int *phase;                 /* enum ppcz_prep_phase per quad */
    int *grain;                 /* gravel index (or entity tag) per quad, -1 matrix */
    double min_quality, mean_quality;   /* scaled Jacobian */
    double max_aspect;
    double min_edge, max_edge;
    double seconds;
    /* The structured mesh's round wellbore (0 without): nodes on the wall,
     * quads across the ring, the box's cells across in x and y. */
    int ring_wall_nodes, ring_layers, ring_box_cells[2];
};

/* A mesh of node_count nodes and quad_count quads, coordinates and corners
 * unset, every quad matrix (grain -1). */
int ppcz_prep_mesh_create(int node_count, int quad_count, struct ppcz_prep_mesh **mesh);
void ppcz_prep_mesh_destroy(struct ppcz_prep_mesh *mesh);
/* Orient every quad counter-clockwise, then measure quality; refuse inverted,
 * non-convex or degenerate quads (scaled Jacobian below min_quality). */
int ppcz_prep_mesh_check(struct ppcz_prep_mesh *mesh, double min_quality);
/* Drop nodes no quad references; renumber densely. */
int ppcz_prep_mesh_compact(struct ppcz_prep_mesh *mesh);

int ppcz_prep_structured_mesh(const struct ppcz_prep_scene *scene, const struct ppcz_prep_packing *packing,
                              struct ppcz_prep_mesh **mesh);
int ppcz_prep_conforming_mesh(const struct ppcz_prep_scene *scene, const struct ppcz_prep_packing *packing,
                              struct ppcz_prep_mesh **mesh);
/* A user's .geo (meshed here) or .msh: surface physical groups "matrix" and "gravel". */
int ppcz_prep_user_mesh(const struct ppcz_prep_scene *scene, const char *path, struct ppcz_prep_mesh **mesh);

int ppcz_prep_write_geo(const struct ppcz_prep_scene *scene, const struct ppcz_prep_packing *packing,
                        const char *path);

/* -------------------------------------------------------------- cohesive */

enum ppcz_prep_cohesive_class {
    PPCZ_COH_MATRIX = 0, PPCZ_COH_GRAVEL = 1, PPCZ_COH_INTERFACE = 2, PPCZ_COH_CLASSES = 3
};

/* The model after insertion: bulk nodes first, then middle (fluid) nodes. */
struct ppcz_prep_model {
    int node_count;
    int bulk_node_count;        /* nodes [0, bulk_node_count) carry ux, uy (, p) */
    double *xy;
    int quad_count;
    int *quad;                  /* 4 per quad, CCW, into the model's nodes */
    int *phase;
    int cohesive_count;
    int *cohesive;              /* 6 per element, the PPCZ node order */
    int *cohesive_class;        /* enum ppcz_prep_cohesive_class */
    int class_count[PPCZ_COH_CLASSES];
    int interior_edge_count;    /* edges shared by two quads, inserted or not */
    int injection_node;         /* middle node receiving the injection, -1 none */
    int wall_middle_count;      /* wall vertices whose middle node is the injection node */
    int wall_face_count;
    int *wall_face;             /* 2 per face on the wellbore wall: quad, local face 0-3 */
    int *boundary_flags;        /* per node (bulk and middle): bits PPCZ_ON_LEFT..PPCZ_ON_TOP */
    double mesh_size;           /* typical edge length, for the penalty rule */
    double seconds;
};
enum { PPCZ_ON_LEFT = 1, PPCZ_ON_RIGHT = 2, PPCZ_ON_BOTTOM = 4, PPCZ_ON_TOP = 8 };

int ppcz_prep_insert_cohesive(const struct ppcz_prep_scene *scene, const struct ppcz_prep_mesh *mesh,
                              struct ppcz_prep_model **model);
void ppcz_prep_model_destroy(struct ppcz_prep_model *model);

/* Renumber nodes by METIS nested dissection of the nodal graph (locality and
 * fill), then order each element list by its smallest node. */
int ppcz_prep_renumber(struct ppcz_prep_model *model);

/* ------------------------------------------------------------------ deck */

struct ppcz_prep_deck_info {
    const char *scene_path;
    const char *geometry_path;  /* user geometry, or NULL */
    const struct ppcz_prep_packing *packing;  /* NULL for user geometry */
    const struct ppcz_prep_mesh *mesh;
    int native;                 /* 1: COH2D4P and Abaqus's keywords; 0: *USER ELEMENT */
};

/* Write the deck to path through a temporary file renamed at the end. */
int ppcz_prep_write_deck(const struct ppcz_prep_scene *scene, const struct ppcz_prep_model *model,
                         const struct ppcz_prep_deck_info *info, const char *path);
/* The PROPS of one cohesive class, by the indices of uel/ppcz_uel.h. */
void ppcz_prep_cohesive_properties(const struct ppcz_prep_scene *scene, int cohesive_class,
                                   double mesh_size, double props[PPCZ_PROP_MAX_COUNT]);

#endif
