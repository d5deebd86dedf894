/* wing_geometry.c: a wing's length L_i and width H_i, the paper's Figure 7.  The
 * wing's main direction is the unit vector from the wellbore to the wing's
 * point farthest from the wellbore.  L_i is the wing's reach, that distance
 * (the wing's largest projection on its direction: tip to wellbore centre, so
 * L = L1 + L2 is tip to tip and never shrinks as the damage grows); H_i is the
 * wing's extent across the direction.  L_i x H_i is the rectangle from the
 * wellbore along the wing that holds the wing's width, and their sum the
 * stimulated reservoir square SRS (equation 20).  Segment end points suffice:
 * the extremes of a straight segment's projection are its ends. */
#include "ppcz_post.h"

#include <math.h>

static void farthest_direction(const ppcz_post_fracture_set *set, int wing,
                               const double wellbore[2], double direction[2])
{
    double best = -1;
    direction[0] = 1;
    direction[1] = 0;
    for (long s = 0; s < set->count; s++) {
        if (set->wing[s] != wing) continue;
        const double *ends[2] = {set->segments[s].a, set->segments[s].b};
        for (int k = 0; k < 2; k++) {
            double dx = ends[k][0] - wellbore[0], dy = ends[k][1] - wellbore[1];
            double distance = hypot(dx, dy);
            if (distance > best && distance > 0) {
                best = distance;
                direction[0] = dx / distance;
                direction[1] = dy / distance;
            }
        }
    }
}

void ppcz_post_wing_extent_compute(const ppcz_post_fracture_set *set, int wing,
                                   const double wellbore[2], ppcz_post_wing_extent *extent)
{
    *extent = (ppcz_post_wing_extent){0};
    farthest_direction(set, wing, wellbore, extent->direction);
    const double *e = extent->direction;
    double along[2] = {INFINITY, -INFINITY}, across[2] = {INFINITY, -INFINITY};
    for (long s = 0; s < set->count; s++) {
        if (set->wing[s] != wing) continue;
        extent->segment_count++;
        const double *ends[2] = {set->segments[s].a, set->segments[s].b};
        for (int k = 0; k < 2; k++) {
            double dx = ends[k][0] - wellbore[0], dy = ends[k][1] - wellbore[1];
            double u = dx * e[0] + dy * e[1], v = -dx * e[1] + dy * e[0];
            along[0] = fmin(along[0], u);
            along[1] = fmax(along[1], u);
            across[0] = fmin(across[0], v);
            across[1] = fmax(across[1], v);
        }
    }
    if (extent->segment_count == 0) return;
    extent->along[0] = along[0];
    extent->along[1] = along[1];
    extent->across[0] = across[0];
    extent->across[1] = across[1];
    extent->length = along[1]; /* = the distance to the farthest point */
    extent->width = across[1] - across[0];
}
