/* uel_entry.c: the Abaqus UEL entry point of the PPCZ element.  It checks
 * what Abaqus passes, picks the form and procedure, and turns the kernel's
 * status into the way a user element talks to its host: PNEWDT. */
#include <stdio.h>
#include <string.h>

#include "uel_private.h"

static int procedure_is_transient(int procedure, int *known)
{
    *known = 1;
    switch (procedure) {
    case PPCZ_PROC_STATIC_AUTO: case PPCZ_PROC_STATIC_FIXED: case PPCZ_PROC_GEOSTATIC:
    case PPCZ_PROC_STEADY_AUTO: case PPCZ_PROC_STEADY_FIXED:
        return 0;
    case PPCZ_PROC_TRANSIENT_FIXED: case PPCZ_PROC_TRANSIENT_AUTO:
        return 1;
    default:
        *known = 0;
        return 0;
    }
}

/* Zero what the host reads, so a rejected call leaves nothing half-made. */
static void clear_outputs(double *rhs, double *amatrx, int ndofel, int mlvarx)
{
    if (ndofel <= 0 || ndofel > 14)
        return;
    memset(rhs, 0, sizeof(double) * (size_t)(mlvarx > ndofel ? mlvarx : ndofel));
    memset(amatrx, 0, sizeof(double) * (size_t)(ndofel * ndofel));
}

/* The call's shape and request, checked against what the element supports.
 * Leaves why[] empty when all is well, else explains the first problem. */
static void check_call(int nd, int nnode, int mcrd, int nsvars, int mlvarx, int nrhs,
                       const int *lflags, int known_procedure, const double *coords,
                       double dtime, char *why, size_t why_size)
{
    const int request = lflags[2];
    if (nd != 14 && nd != 10)
        snprintf(why, why_size, "NDOFEL = %d: the PPCZ element has 14 (pore-pressure "
                 "bulk) or 10 (impermeable bulk) degrees of freedom", nd);
    else if (nnode != 6)
        snprintf(why, why_size, "NNODE = %d: the PPCZ element has 6 nodes", nnode);
    else if (mcrd < 2)
        snprintf(why, why_size, "MCRD = %d: the element needs 2 coordinates", mcrd);
    else if (nsvars < PPCZ_SVARS_COUNT)
        snprintf(why, why_size, "NSVARS = %d: the element keeps %d state variables",
                 nsvars, PPCZ_SVARS_COUNT);
    else if (mlvarx < nd || nrhs != 1)
        snprintf(why, why_size, "MLVARX = %d, NRHS = %d: one right-hand side of at least "
                 "NDOFEL rows expected (no Riks)", mlvarx, nrhs);
    else if (!known_procedure)
        snprintf(why, why_size, "LFLAGS(1) = %d: procedure not supported (1, 2, 61, 62, "
                 "63, 64, 65)", lflags[0]);
    else if (lflags[1] != 0)
        snprintf(why, why_size, "LFLAGS(2) = %d: NLGEOM is not supported; the element "
                 "is geometrically linear", lflags[1]);
    else if (request != PPCZ_REQUEST_RESIDUAL_AND_JACOBIAN && request != PPCZ_REQUEST_JACOBIAN &&
             request != PPCZ_REQUEST_MASS && request != PPCZ_REQUEST_RESIDUAL)
        snprintf(why, why_size, "LFLAGS(3) = %d: request not supported (1, 2, 4, 5)",
                 request);
    else if (!uel_all_finite(coords, mcrd * 6))
        snprintf(why, why_size, "non-finite nodal coordinates");
    else if (!(dtime >= 0))
        snprintf(why, why_size, "DTIME = %g: a time increment must not be negative", dtime);
}

/* Ask the host for a smaller increment (never a larger one than it offered). */
static void ask_cutback(double *pnewdt)
{
    if (*pnewdt > PPCZ_UEL_CUTBACK)
        *pnewdt = PPCZ_UEL_CUTBACK;
}

/* Record a fatal error: the reason for ppcz_uel_last_error, PNEWDT < 0. */
static void fail(int jelem, const char *why, double *pnewdt)
{
    uel_record_error(jelem, why);
    *pnewdt = PPCZ_UEL_FATAL;
}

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
          const double *period)
{
    (void)v; (void)a; (void)jtype; (void)time; (void)kstep; (void)kinc; (void)params;
    (void)ndload; (void)jdltyp; (void)adlmag; (void)predef; (void)npredf; (void)ddlmag;
    (void)mdload; (void)period;
    char why[256];
    why[0] = '\0'; /* set, not filled: the message is written only on failure */
    const int nd = *ndofel;
    clear_outputs(rhs, amatrx, nd, *mlvarx);

    int known = 0;
    const int transient = procedure_is_transient(lflags[0], &known);
    const int request = lflags[2];
    check_call(nd, *nnode, *mcrd, *nsvars, *mlvarx, *nrhs, lflags, known, coords, *dtime, why,
               sizeof why);
    struct uel_material material;
    if (!why[0])
        uel_read_material(props, *nprops, jprops, *njprop, &material, why, sizeof why);
    if (why[0]) {
        fail(*jelem, why, pnewdt);
        return;
    }
    if (request == PPCZ_REQUEST_MASS)
        return; /* zero mass: the outputs are already cleared */

    if (!uel_all_finite(u, nd) || !uel_all_finite(du, nd) || !uel_all_finite(svars, PPCZ_SVARS_COUNT)) {
        ask_cutback(pnewdt);
        return;
    }

    struct uel_element_call call = {
        .material = &material, .coords = coords, .mcrd = *mcrd, .ndofel = nd,
        .u = u, .du = du, .dtime = *dtime, .transient = transient,
        .want_residual = request != PPCZ_REQUEST_JACOBIAN,
        .want_jacobian = request != PPCZ_REQUEST_RESIDUAL,
    };
    /* The kernel writes svars and energy only on success: work on copies. */
    double svars_new[PPCZ_SVARS_COUNT], energy_new[8];
    memcpy(svars_new, svars, sizeof svars_new);
    memcpy(energy_new, energy, sizeof energy_new);
    int status = uel_element_evaluate(&call, rhs, amatrx, svars_new, energy_new, why,
                                      sizeof why);
    if (status == UEL_OK) {
        memcpy(svars, svars_new, sizeof svars_new);
        memcpy(energy, energy_new, sizeof energy_new);
        return;
    }
    clear_outputs(rhs, amatrx, nd, *mlvarx);
    if (status == UEL_CUTBACK)
        ask_cutback(pnewdt);
    else
        fail(*jelem, why, pnewdt);
}
