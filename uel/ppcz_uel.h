/* ppcz_uel.h: the pore-pressure cohesive zone (PPCZ) user element, behind the
 * Abaqus/Standard UEL interface.
 *
 * The library exports `uel_`, the symbol gfortran and ifort give the Fortran
 * subroutine UEL, with the full Abaqus argument list: every argument by
 * reference, reals double, integers int, arrays column-major; and, for C
 * hosts, ppcz_uel_last_error and ppcz_uel_clear_error.  Nothing else is
 * exported.  The same code links into Abaqus/Standard (see docs/uel.md) and
 * into ppcz-run.
 *
 * Element (6 nodes, as COH2D4P):
 *
 *     4 ---- 3      top face
 *     5 ---- 6      middle nodes: fracture-fluid pressure p_f
 *     1 ---- 2      bottom face
 *
 * The tangent runs from node 1 to node 2; the normal is the tangent turned by
 * +90 degrees and points from the bottom face to the top face.
 *
 * Degrees of freedom in U, RHS and AMATRX, node by node:
 *   NDOFEL = 14: nodes 1-4 carry (ux, uy, p) with p the formation pore pressure,
 *                nodes 5, 6 carry p_f:  [u1 v1 p1 u2 v2 p2 u3 v3 p3 u4 v4 p4 pf5 pf6]
 *   NDOFEL = 10: nodes 1-4 carry (ux, uy), nodes 5, 6 carry p_f; leak-off goes
 *                to the fixed formation pressure PROPS(15):
 *                [u1 v1 u2 v2 u3 v3 u4 v4 pf5 pf6]
 *
 * Sign conventions (Abaqus): RHS = external - internal generalized forces;
 * AMATRX = -dRHS/dU (unsymmetric: declare UNSYMM).  A flow row's internal
 * part is the volume rate leaving the node (storage + leak-off + outflow), so
 * an injection enters RHS positive.  The fracture-fluid pressure pushes the
 * faces apart: the total face traction is the cohesive traction minus p_f.
 *
 * How the element signals trouble (it never prints, stops or exits):
 *   - a state it cannot evaluate in this increment (NaN or infinite input):
 *     PNEWDT = 0.25, RHS and AMATRX zero: the host cuts the increment back;
 *   - bad input that no cutback can mend (bad PROPS, NDOFEL other than 10/14,
 *     an unsupported LFLAGS, a degenerate element): PNEWDT = PPCZ_UEL_FATAL
 *     (a negative value), RHS and AMATRX zero, and the reason is kept for
 *     ppcz_uel_last_error().  Built with -DPPCZ_ABAQUS, the library instead
 *     writes the message with STDB_ABQERR and calls XIT, as Abaqus expects.
 */
#ifndef PPCZ_UEL_H
#define PPCZ_UEL_H

#ifdef __cplusplus
extern "C" {
#endif

/* The library is compiled with -fvisibility=hidden; the entry points below
 * are the only symbols it exports (docs/uel.md, "Exported symbols"). */
#if defined(__GNUC__) || defined(__clang__)
#define PPCZ_UEL_EXPORT __attribute__((visibility("default")))
#else
#define PPCZ_UEL_EXPORT
#endif

/* The Abaqus UEL.  Dimensions: RHS(MLVARX,NRHS) AMATRX(NDOFEL,NDOFEL)
 * SVARS(NSVARS) ENERGY(8) PROPS(NPROPS) JPROPS(NJPROP) COORDS(MCRD,NNODE)
 * U(NDOFEL) DU(MLVARX,*) V(NDOFEL) A(NDOFEL) TIME(2) PARAMS(*)
 * JDLTYP(MDLOAD,*) ADLMAG(MDLOAD,*) DDLMAG(MDLOAD,*) PREDEF(2,NPREDF,NNODE)
 * LFLAGS(*).  Outputs: RHS, AMATRX, SVARS, ENERGY, PNEWDT; SVARS and ENERGY
 * arrive holding their start-of-increment values. */
PPCZ_UEL_EXPORT
void uel_(double *rhs, double *amatrx, double *svars, double *energy,
          const int *ndofel, const int *nrhs, const int *nsvars,
          const double *props, const int *nprops, const double *coords,
          const int *mcrd, const int *nnode, const double *u, const double *du,
          const double *v, const double *a, const int *jtype, const double *time,
          const double *dtime, const int *kstep, const int *kinc, const int *jelem,
          const double *params, const int *ndload, const int *jdltyp,
          const double *adlmag, const double *predef, const int *npredf,
          const int *lflags, const int *mlvarx, const double *ddlmag,
          const int *mdload, double *pnewdt, const int *jprops, const int *njprop,
          const double *period);

/* PROPS, 0-based indices into the C array (Abaqus PROPS(i+1)).  SI units. */
enum ppcz_uel_prop {
    PPCZ_PROP_KN = 0,        /* normal penalty stiffness (Pa/m) */
    PPCZ_PROP_KS = 1,        /* shear penalty stiffness (Pa/m) */
    PPCZ_PROP_TN0 = 2,       /* normal (tensile) strength (Pa) */
    PPCZ_PROP_TS0 = 3,       /* shear strength (Pa) */
    PPCZ_PROP_GIC = 4,       /* mode I fracture energy (J/m^2) */
    PPCZ_PROP_GIIC = 5,      /* mode II fracture energy (J/m^2) */
    PPCZ_PROP_BK_ETA = 6,    /* Benzeggagh-Kenane exponent */
    PPCZ_PROP_MU = 7,        /* viscosity (Pa s); power-law consistency (Pa s^n') if n' != 1 */
    PPCZ_PROP_N_POWER = 8,   /* power-law index n'; 1 = Newtonian */
    PPCZ_PROP_CT = 9,        /* leak-off coefficient, top face (m/(Pa s)) */
    PPCZ_PROP_CB = 10,       /* leak-off coefficient, bottom face (m/(Pa s)) */
    PPCZ_PROP_GAP0 = 11,     /* initial gap for tangential flow (m) */
    PPCZ_PROP_ZETA = 12,     /* viscous regularization time (s); 0 = off */
    PPCZ_PROP_THICK = 13,    /* out-of-plane thickness (m) */
    PPCZ_PROP_P_FAR = 14,    /* formation pore pressure, 10-dof form (Pa); default 0 */
    PPCZ_PROP_DMAX = 15,     /* largest damage reached; default 1 */
    PPCZ_PROP_MIN_COUNT = 14,
    PPCZ_PROP_MAX_COUNT = 16
};

/* JPROPS (optional integer properties). */
enum ppcz_uel_jprop {
    PPCZ_JPROP_INTEGRATION = 0, /* 0 default (Gauss), 1 Gauss, 2 nodal (Newton-Cotes) */
    PPCZ_JPROP_CONDUCTANCE = 1, /* 0 default (element opening), 1 per point, 2 element opening */
    PPCZ_JPROP_COUNT = 2
};
/* NNODE of the element (the node order above). */
enum { PPCZ_UEL_NODES = 6 };
enum ppcz_uel_integration {
    PPCZ_INTEGRATION_DEFAULT = 0,
    PPCZ_INTEGRATION_GAUSS = 1,
    PPCZ_INTEGRATION_NODAL = 2
};
/* Where the fracture conductance w^3/(12 mu) takes its width: at each
 * integration point, or once from the element's mean opening (the aperture
 * of the element as a flow channel; see docs/uel.md). */
enum ppcz_uel_conductance {
    PPCZ_CONDUCTANCE_DEFAULT = 0,
    PPCZ_CONDUCTANCE_POINT = 1,
    PPCZ_CONDUCTANCE_ELEMENT = 2
};

/* SVARS: two integration points along the element, four values each. */
enum ppcz_uel_svar {
    PPCZ_SVAR_DAMAGE = 0,         /* damage D in [0, Dmax] (inviscid, irreversible) */
    PPCZ_SVAR_MAX_SEPARATION = 1, /* largest effective separation reached (m) */
    PPCZ_SVAR_VISCOUS_DAMAGE = 2, /* regularized damage acting on the tractions */
    PPCZ_SVAR_OPENING = 3,        /* normal opening (m), negative in contact */
    PPCZ_SVARS_PER_POINT = 4,
    PPCZ_SVARS_COUNT = 8
};

/* ENERGY slots the element fills (0-based; Abaqus ENERGY(i+1)), per element. */
enum ppcz_uel_energy {
    PPCZ_ENERGY_ELASTIC = 1,     /* recoverable energy in the cohesive springs (J) */
    PPCZ_ENERGY_DISSIPATED = 3   /* cumulative cohesive dissipation (J) */
};

/* LFLAGS(1) procedures and LFLAGS(3) requests the element supports. */
enum ppcz_uel_procedure {
    PPCZ_PROC_STATIC_AUTO = 1, PPCZ_PROC_STATIC_FIXED = 2,
    PPCZ_PROC_GEOSTATIC = 61,
    PPCZ_PROC_STEADY_AUTO = 62, PPCZ_PROC_STEADY_FIXED = 63,
    PPCZ_PROC_TRANSIENT_FIXED = 64, PPCZ_PROC_TRANSIENT_AUTO = 65
};
enum ppcz_uel_request {
    PPCZ_REQUEST_RESIDUAL_AND_JACOBIAN = 1,
    PPCZ_REQUEST_JACOBIAN = 2,
    PPCZ_REQUEST_MASS = 4,
    PPCZ_REQUEST_RESIDUAL = 5
};

/* PNEWDT after a fatal input error (see the header comment). */
#define PPCZ_UEL_FATAL (-1.0)
/* PNEWDT asked for when the input state is not finite. */
#define PPCZ_UEL_CUTBACK 0.25

/* The last fatal error of this thread's uel_ calls: 0 and "" when none.
 * The message names the element (JELEM) and the offending value. */
PPCZ_UEL_EXPORT int ppcz_uel_last_error(const char **message);
PPCZ_UEL_EXPORT void ppcz_uel_clear_error(void);

#ifdef __cplusplus
}
#endif
#endif
