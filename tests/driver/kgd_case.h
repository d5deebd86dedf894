/* kgd_case.h: the plane-strain KGD hydraulic fracture as a deck (half model in
 * x, both halves in y, a line of 10-dof PPCZ elements on y = 0 in an elastic
 * CPE4 plate), its closed forms (docs/verification sections 1 and 2), and
 * what is measured from a run: half-length, wellbore opening, net pressure,
 * mass balance.  Shared by t10-kgd and the kgd-bench benchmark. */
#ifndef PPCZ_KGD_CASE_H
#define PPCZ_KGD_CASE_H

#include "ppcz_driver.h"

enum kgd_regime { KGD_VISCOSITY = 0, KGD_TOUGHNESS = 1 };

typedef struct kgd_case {
    int regime;
    double young, poisson, injection; /* Q0: both wings, per unit thickness (m^2/s) */
    double viscosity, fracture_energy, strength, penalty, gap, duration;
    double cell;                      /* cell size along the fracture path */
    double path_length;               /* cohesive elements from 0 to here */
    double domain;                    /* plate half-size */
    double tolerance;                 /* flow R_n */
    double regularization;            /* viscous regularization time zeta (s) */
    double max_increment;             /* largest time increment (s) */
    int integration;                  /* JPROPS(1): 0 default (Gauss), 1 Gauss, 2 nodal */
    int conductance;                  /* JPROPS(2): 0 default (element), 1 per point, 2 element */
    double leakoff;                   /* ct = cb (m/(Pa s)), to the formation at p_far = 0 */
} kgd_case;

typedef struct kgd_result {
    double length, opening, pressure;       /* measured at the end; length: the
                                               traction-free tip (M), the
                                               equivalent elastic crack (K) */
    double traction_free_tip;               /* opening = 2 G_c / tn0 */
    double process_zone_front;              /* where damage begins */
    double length_ref, opening_ref, pressure_ref;
    double balance_error, toughness_number; /* K_m */
    double seconds;
    int increments, iterations, cutbacks, status, dofs;
} kgd_result;

/* The M-vertex gap g0 of the accuracy runs (t10, kgd-bench).  g0 joins the
 * flow width everywhere, so it must stay small beside the fully-broken
 * opening 2 G_c / tn0, which falls as the cells shrink (3.5, 2.5, 1.8 um at
 * 1, 0.5, 0.25 m): g0 = 1 um carried much of the process zone's flow and ran
 * the crack 2 % long at 0.25 m; 10 nm and 1 nm agree there (docs/accuracy.md).
 * The cases keep 1 um (K-vertex: 1 % of its 88 um; 10 nm gained nothing and
 * took 107 cutbacks at 0.5 m), as do the solver comparisons of t30: with
 * 10 nm, PETSc + MUMPS did not converge the 2 m M-vertex's first increment. */
#define KGD_M_GAP 1e-8

/* The documented M-vertex (K_m < 0.1) and K-vertex (K_m > 5) cases at a cell size. */
kgd_case kgd_viscosity_case(double cell);
kgd_case kgd_toughness_case(double cell);
/* Write the deck, run it in process, measure. */
int kgd_run(const kgd_case *c, const char *deck_path, kgd_result *result);

#endif
