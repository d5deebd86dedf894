/* uel_harness.h: a minimal Abaqus-like host for unit tests of uel_: holds one
 * element's arguments and calls uel_ the way Abaqus does. */
#ifndef UEL_HARNESS_H
#define UEL_HARNESS_H

#include "ppcz_uel.h"

struct uel_host {
    int ndofel;
    int nprops;
    double props[16];
    int jprops[2];
    int njprop;
    double coords[12];     /* COORDS(2, 6) */
    double svars[8];       /* start-of-increment state, updated by calls */
    double energy[8];
    int lflags[5];
    double dtime;
    int jelem;
    double pnewdt;         /* what the element asked for on the last call */
};

/* Matrix-like properties of Table 1 with a stiff penalty (see the .c). */
void host_init(struct uel_host *h, int ndofel);
/* Zero-thickness element from (x0, y0), length `length`, at `angle` radians. */
void host_place(struct uel_host *h, double x0, double y0, double length, double angle);
/* One call with the given U and DU; svars/energy are updated in h. */
void host_call(struct uel_host *h, const double *u, const double *du, double *rhs,
               double *amatrx);
/* The same without touching h's svars and energy (for finite differences). */
void host_call_pure(const struct uel_host *h, const double *u, const double *du,
                    double *rhs, double *amatrx);

/* Displacement dof index of corner c (0..3) direction d, and fluid index f (0, 1). */
int host_u_dof(const struct uel_host *h, int c, int d);
int host_pf_dof(const struct uel_host *h, int f);
int host_p_dof(const struct uel_host *h, int c); /* -1 in the 10-dof form */

/* U that puts local separation (normal, shear) at the element's two ends
 * (end 0 at nodes 1/4, end 1 at nodes 2/3), on top of a base displacement. */
void host_set_separation(const struct uel_host *h, double *u, const double normal[2],
                         const double shear[2]);

#endif
