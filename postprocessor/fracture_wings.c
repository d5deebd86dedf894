/* fracture_wings.c: splitting the fracture set into the two wings either side of
 * the wellbore.  The fracture set's main direction through the wellbore is the
 * principal axis of its length-weighted second moment about the wellbore (the
 * direction of the line through the wellbore that the trace hugs best).  The
 * line through the wellbore perpendicular to it divides the wings: wing 1 lies
 * on the negative side ("left" when the direction is along +x), wing 2 on the
 * positive side.  A segment crossing the dividing line is cut there. */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <math.h>

void ppcz_post_fracture_principal_direction(const ppcz_post_fracture_set *set,
                                            const double wellbore[2], double direction[2])
{
    double mxx = 0, mxy = 0, myy = 0;
    for (long s = 0; s < set->count; s++) {
        const ppcz_post_segment *g = &set->segments[s];
        double p[2] = {g->a[0] - wellbore[0], g->a[1] - wellbore[1]};
        double d[2] = {g->b[0] - g->a[0], g->b[1] - g->a[1]};
        double length = hypot(d[0], d[1]);
        /* integral over the segment of (x - w)(x - w)^T */
        mxx += length * (p[0] * p[0] + p[0] * d[0] + d[0] * d[0] / 3);
        myy += length * (p[1] * p[1] + p[1] * d[1] + d[1] * d[1] / 3);
        mxy += length * (p[0] * p[1] + 0.5 * (p[0] * d[1] + d[0] * p[1]) + d[0] * d[1] / 3);
    }
    double angle = 0.5 * atan2(2 * mxy, mxx - myy);
    direction[0] = cos(angle);
    direction[1] = sin(angle);
    if (direction[0] < -1e-12 || (fabs(direction[0]) <= 1e-12 && direction[1] < 0)) {
        direction[0] = -direction[0];
        direction[1] = -direction[1];
    }
}

static double side(const double point[2], const double wellbore[2], const double direction[2])
{
    return (point[0] - wellbore[0]) * direction[0] + (point[1] - wellbore[1]) * direction[1];
}

int ppcz_post_wings_split(ppcz_post_fracture_set *set, const double wellbore[2],
                          const double direction[2])
{
    long original = set->count;
    for (long s = 0; s < original; s++) {
        ppcz_post_segment *g = &set->segments[s];
        double sa = side(g->a, wellbore, direction), sb = side(g->b, wellbore, direction);
        if (sa * sb < 0) {
            double t = sa / (sa - sb);
            double cut[2] = {g->a[0] + t * (g->b[0] - g->a[0]), g->a[1] + t * (g->b[1] - g->a[1])};
            ppcz_post_segment beyond = {{cut[0], cut[1]}, {g->b[0], g->b[1]}};
            g->b[0] = cut[0];
            g->b[1] = cut[1];
            PPCZ_CALL(ppcz_post_fracture_set_add(set, &beyond, set->element[s], set->opening[s]));
            set->wing[set->count - 1] = sb < 0 ? 1 : 2;
            g = &set->segments[s]; /* the add may have moved the array */
        }
        /* An end on the dividing line takes the side of the other end. */
        double decisive = sa != 0 ? sa : sb;
        set->wing[s] = decisive < 0 ? 1 : 2;
    }
    return 0;
}
