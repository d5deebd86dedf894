/* uel_private.h: the pieces of the PPCZ element behind uel_: material
 * properties, the cohesive law at a point, the fracture-fluid flux law, and
 * the element kernel.  All are pure: no allocation, no printing, no exit.
 *
 * Included by uel/ only (the element's unit tests use the public header).
 * Every name here carries the uel_ prefix.  The library is compiled with
 * -fvisibility=hidden: these functions are global in libppcz_uel.a but not
 * exported by libppcz_uel.so, and they are made local in the Abaqus object;
 * only what ppcz_uel.h marks PPCZ_UEL_EXPORT leaves the library. */
#ifndef PPCZ_UEL_PRIVATE_H
#define PPCZ_UEL_PRIVATE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ppcz_uel.h"

/* Status codes of the element's internal functions. */
enum uel_status {
    UEL_OK = 0,
    UEL_FATAL = -1,   /* bad input: no cutback can mend it */
    UEL_CUTBACK = -2  /* state not evaluable now: ask for a smaller increment */
};

/* The element's properties, read once from PROPS/JPROPS. */
struct uel_material {
    double normal_stiffness;      /* Kn (Pa/m) */
    double shear_stiffness;       /* Ks (Pa/m) */
    double normal_strength;       /* tn0 (Pa) */
    double shear_strength;        /* ts0 (Pa) */
    double mode1_energy;          /* GIc (J/m^2) */
    double mode2_energy;          /* GIIc (J/m^2) */
    double bk_exponent;           /* Benzeggagh-Kenane eta */
    double viscosity;             /* mu (Pa s), or power-law consistency K (Pa s^n) */
    double power_index;           /* n'; 1 = Newtonian */
    double leakoff_top;           /* ct (m/(Pa s)) */
    double leakoff_bottom;        /* cb (m/(Pa s)) */
    double initial_gap;           /* g0 (m) */
    double viscous_time;          /* zeta (s); 0 = no regularization */
    double thickness;             /* out-of-plane thickness (m) */
    double formation_pressure;    /* p_far (Pa), 10-dof form */
    double max_damage;            /* Dmax in (0, 1] */
    int integration;              /* PPCZ_INTEGRATION_GAUSS or _NODAL */
    int conductance;              /* PPCZ_CONDUCTANCE_POINT or _ELEMENT */
};

/* Read and validate PROPS and JPROPS.  On failure writes the reason into
 * why[why_size] and returns UEL_FATAL. */
int uel_read_material(const double *props, int nprops, const int *jprops, int njprop,
                      struct uel_material *material, char *why, size_t why_size);

/* Damage state at one integration point, as kept in SVARS. */
struct uel_cohesive_state {
    double damage;          /* inviscid damage, irreversible */
    double max_separation;  /* largest effective separation reached */
    double viscous_damage;  /* regularized damage the tractions use */
};

/* Local separation and traction order: [0] normal, [1] shear. */
struct uel_cohesive_response {
    double traction[2];
    double tangent[2][2];     /* d traction[i] / d separation[j] */
    struct uel_cohesive_state state;
    double elastic_energy;    /* per unit area (J/m^2) */
};

/* Bilinear law with quadratic-stress initiation, BK mixed-mode linear
 * softening, irreversibility, penalty contact and viscous regularization.
 * `dtime` drives the regularization only.  Returns UEL_OK, or UEL_FATAL when
 * the properties give a snap-back (softening steeper than unloading). */
int uel_cohesive_law_evaluate(const struct uel_material *material, const double separation[2],
                              const struct uel_cohesive_state *start, double dtime,
                              struct uel_cohesive_response *response);

/* Traction and recoverable energy for a given separation and (viscous)
 * damage, with no evolution: the start-of-increment side of the work sum. */
void uel_cohesive_law_traction(const struct uel_material *material, const double separation[2],
                               double damage, double traction[2], double *elastic_energy);

/* Tangential volume flux per unit out-of-plane length along the fracture,
 * q = -k_t(w, G) G with G = dp_f/ds, and its derivatives. */
struct uel_fracture_flux {
    double flux;           /* q (m^2/s) */
    double d_width;        /* dq/dw */
    double d_gradient;     /* dq/dG */
};
void uel_fracture_flow_flux(const struct uel_material *material, double width, double gradient,
                            struct uel_fracture_flux *out);

/* Below this pressure gradient (Pa/m) the power-law flux is continued
 * linearly, so the conductivity of a stagnant fracture is not zero. */
#define PPCZ_POWER_LAW_GRADIENT_FLOOR 1.0

/* One call of the element: everything uel_ unpacked and checked. */
struct uel_element_call {
    const struct uel_material *material;
    const double *coords;   /* COORDS(MCRD, 6), column-major, mcrd leading */
    int mcrd;
    int ndofel;             /* 14 or 10 */
    const double *u;        /* end-of-increment values */
    const double *du;       /* increment */
    double dtime;
    int transient;          /* storage terms present (LFLAGS(1) 64/65) */
    int want_residual;
    int want_jacobian;
};

/* Residual (RHS, column 1), Jacobian (AMATRX, column-major ndofel x ndofel),
 * end state into svars and energy.  rhs is fully written when requested;
 * amatrx must arrive zeroed (uel_ clears its outputs first) and gets the
 * element's nonzero blocks.  Returns UEL_OK, UEL_FATAL (degenerate or inverted geometry,
 * snap-back) or UEL_CUTBACK (a non-finite result); why[] explains. */
int uel_element_evaluate(const struct uel_element_call *call, double *rhs, double *amatrx,
                         double *svars, double *energy, char *why, size_t why_size);

/* Whether none of x[0..n) is an infinity or a NaN.  It tests the exponent
 * bits without a branch per value, so the loop vectorizes: adding 1 to an
 * all-ones exponent carries into the sign bit, which nothing else sets (the
 * sign itself is masked off).  Every call checks some 50 values this way. */
static inline int uel_all_finite(const double *x, int n)
{
    const uint64_t exponent = 0x7ff0000000000000u, one = 0x0010000000000000u;
    uint64_t carry = 0;
    for (int i = 0; i < n; i++) {
        uint64_t bits;
        memcpy(&bits, &x[i], sizeof bits);
        carry |= (bits & exponent) + one;
    }
    return !(carry >> 63);
}

/* The thread's last fatal error, recorded by uel_. */
void uel_record_error(int jelem, const char *why);

#endif
