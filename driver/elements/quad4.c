/* quad4.c: geometry of the bilinear quadrilateral: shape functions and their
 * Cartesian derivatives at the 2 x 2 Gauss points. */
#include "elements.h"

#include <math.h>

int ppcz_quad4_points(const double xy[8], ppcz_quad4_point points[4])
{
    static const double xi_node[4] = {-1, 1, 1, -1}, eta_node[4] = {-1, -1, 1, 1};
    const double g = 1.0 / sqrt(3.0);
    static const double xi_gauss[4] = {-1, 1, 1, -1}, eta_gauss[4] = {-1, -1, 1, 1};
    for (int q = 0; q < 4; q++) {
        double xi = g * xi_gauss[q], eta = g * eta_gauss[q];
        double dxi[4], deta[4];
        ppcz_quad4_point *p = &points[q];
        for (int a = 0; a < 4; a++) {
            p->shape[a] = 0.25 * (1 + xi_node[a] * xi) * (1 + eta_node[a] * eta);
            dxi[a] = 0.25 * xi_node[a] * (1 + eta_node[a] * eta);
            deta[a] = 0.25 * eta_node[a] * (1 + xi_node[a] * xi);
        }
        double j11 = 0, j12 = 0, j21 = 0, j22 = 0; /* d(x,y)/d(xi,eta) */
        for (int a = 0; a < 4; a++) {
            j11 += dxi[a] * xy[2 * a];
            j12 += dxi[a] * xy[2 * a + 1];
            j21 += deta[a] * xy[2 * a];
            j22 += deta[a] * xy[2 * a + 1];
        }
        double det = j11 * j22 - j12 * j21;
        if (!(det > 0))
            return -1;
        for (int a = 0; a < 4; a++) {
            p->dx[a] = (j22 * dxi[a] - j12 * deta[a]) / det;
            p->dy[a] = (-j21 * dxi[a] + j11 * deta[a]) / det;
        }
        p->weight = det;
    }
    return 0;
}
