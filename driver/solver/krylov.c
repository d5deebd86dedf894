/* krylov.c: right-preconditioned GMRES without restart, for solving a Newton
 * system with the LU factors of an earlier Jacobian as the preconditioner.
 * The preconditioned vectors z_k = P v_k are kept (as flexible GMRES does),
 * so the solution costs no extra preconditioner application; Arnoldi uses
 * modified Gram-Schmidt and the least-squares problem Givens rotations.
 * The vector operations are OpenBLAS's (vectorized, on the one thread the
 * solver gives it): the compiler's own loops kept one sum in flight and took
 * twice as long (2.2 against 1.0 ms an iteration at the field model). */
#include "solver_private.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"

struct ppcz_krylov_workspace {
    int n, capacity;
    double *v, *z;           /* [(capacity + 1) n], [capacity n] */
    double *h;               /* [(capacity + 1) capacity], column k at h + k (capacity + 1) */
    double *cs, *sn, *g, *y; /* rotations, rotated right-hand side, coefficients */
};

int ppcz_krylov_workspace_create(int n, int capacity, ppcz_krylov_workspace **out)
{
    *out = NULL;
    int status = 0;
    ppcz_krylov_workspace *w = ppcz_calloc(1, sizeof *w);
    PPCZ_CHECK_GOTO(w, PPCZ_ERR_NOMEM, "out of memory for the Krylov workspace");
    w->n = n;
    w->capacity = capacity;
    size_t vn = (size_t)n;
    w->v = ppcz_malloc(sizeof(double) * vn * (size_t)(capacity + 1));
    w->z = ppcz_malloc(sizeof(double) * vn * (size_t)capacity);
    w->h = ppcz_calloc((size_t)(capacity + 1) * (size_t)capacity, sizeof(double));
    w->cs = ppcz_malloc(sizeof(double) * (size_t)capacity);
    w->sn = ppcz_malloc(sizeof(double) * (size_t)capacity);
    w->g = ppcz_malloc(sizeof(double) * (size_t)(capacity + 1));
    w->y = ppcz_malloc(sizeof(double) * (size_t)capacity);
    PPCZ_CHECK_GOTO(w->v && w->z && w->h && w->cs && w->sn && w->g && w->y, PPCZ_ERR_NOMEM,
                    "out of memory for the Krylov workspace (%d vectors of %d)", 2 * capacity + 1,
                    n);
done:
    if (status < 0)
        ppcz_krylov_workspace_destroy(w);
    else
        *out = w;
    return status;
}

void ppcz_krylov_workspace_destroy(ppcz_krylov_workspace *w)
{
    if (!w)
        return;
    free(w->v);
    free(w->z);
    free(w->h);
    free(w->cs);
    free(w->sn);
    free(w->g);
    free(w->y);
    free(w);
}

int ppcz_krylov_gmres(ppcz_krylov_workspace *w, const ppcz_krylov_operator *op, const double *b,
                      double *x, int max_iterations, double tolerance, double *relative_residual)
{
    /* returns k + 1 on convergence at iteration k, -1 after max_iterations */
    const int n = w->n;
    const size_t vn = (size_t)n;
    if (max_iterations > w->capacity)
        max_iterations = w->capacity;
    const int ld = w->capacity + 1;
    double beta = sqrt(cblas_ddot(n, b, 1, b, 1));
    *relative_residual = 0;
    if (beta == 0) {
        memset(x, 0, sizeof(double) * vn);
        return 0;
    }
    for (int i = 0; i < n; i++)
        w->v[i] = b[i] / beta;
    w->g[0] = beta;
    for (int k = 0; k < max_iterations; k++) {
        double *vk = w->v + (size_t)k * vn, *zk = w->z + (size_t)k * vn;
        double *next = w->v + (size_t)(k + 1) * vn, *hk = w->h + (size_t)k * (size_t)ld;
        op->precondition(op->context, vk, zk);
        op->multiply(op->context, zk, next);
        for (int i = 0; i <= k; i++) {
            const double *vi = w->v + (size_t)i * vn;
            hk[i] = cblas_ddot(n, next, 1, vi, 1);
            cblas_daxpy(n, -hk[i], vi, 1, next, 1);
        }
        hk[k + 1] = sqrt(cblas_ddot(n, next, 1, next, 1));
        if (hk[k + 1] > 0)
            cblas_dscal(n, 1.0 / hk[k + 1], next, 1);
        for (int i = 0; i < k; i++) {
            double t = w->cs[i] * hk[i] + w->sn[i] * hk[i + 1];
            hk[i + 1] = -w->sn[i] * hk[i] + w->cs[i] * hk[i + 1];
            hk[i] = t;
        }
        double rho = hypot(hk[k], hk[k + 1]);
        if (!(rho > 0) || !isfinite(rho))
            return -1; /* breakdown without convergence: let the caller factor */
        w->cs[k] = hk[k] / rho;
        w->sn[k] = hk[k + 1] / rho;
        hk[k] = rho;
        hk[k + 1] = 0;
        w->g[k + 1] = -w->sn[k] * w->g[k];
        w->g[k] *= w->cs[k];
        *relative_residual = fabs(w->g[k + 1]) / beta;
        if (*relative_residual <= tolerance) {
            for (int i = k; i >= 0; i--) {
                double s = w->g[i];
                for (int j = i + 1; j <= k; j++)
                    s -= w->h[(size_t)j * (size_t)ld + (size_t)i] * w->y[j];
                w->y[i] = s / w->h[(size_t)i * (size_t)ld + (size_t)i];
            }
            memset(x, 0, sizeof(double) * vn);
            for (int j = 0; j <= k; j++)
                cblas_daxpy(n, w->y[j], w->z + (size_t)j * vn, 1, x, 1);
            return k + 1;
        }
    }
    return -1;
}
