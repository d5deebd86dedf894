/* t02-wing-geometry: the wing split and each wing's L_i (reach from the
 * wellbore) and H_i (width across the wing) on hand-made fracture sets whose
 * answers are known: the paper's Figure 7 numbers (L1 = 0.75, H1 = 0.24,
 * L2 = 0.65, H2 = 0.30 m, so L = 1.4 m, SRS = 0.375 m^2), the same set turned
 * and moved, a segment crossing the wellbore, a kinked wing, and none. */
#include "ppcz_post.h"
#include "test_report.h"

#include <math.h>
#include <stdlib.h>

static ppcz_post_fracture_set set;

/* A straight fracture as `pieces` element-size segments. */
static void fracture(double ax, double ay, double bx, double by, int pieces)
{
    for (int k = 0; k < pieces; k++) {
        ppcz_post_segment s = {{ax + (bx - ax) * k / pieces, ay + (by - ay) * k / pieces},
                          {ax + (bx - ax) * (k + 1) / pieces, ay + (by - ay) * (k + 1) / pieces}};
        if (ppcz_post_fracture_set_add(&set, &s, set.count, 1e-4) < 0) { puts("no memory"); exit(1); }
    }
}

static void measure(const double wellbore[2], ppcz_post_wing_extent wing[2], double direction[2])
{
    ppcz_post_fracture_principal_direction(&set, wellbore, direction);
    CHECK(ppcz_post_wings_split(&set, wellbore, direction) == 0);
    for (int w = 0; w < 2; w++) ppcz_post_wing_extent_compute(&set, w + 1, wellbore, &wing[w]);
}

/* Rotates every segment by `angle` about the origin, then shifts it. */
static void move_set(double angle, double dx, double dy)
{
    double c = cos(angle), s = sin(angle);
    for (long k = 0; k < set.count; k++) {
        double *p[2] = {set.segments[k].a, set.segments[k].b};
        for (int e = 0; e < 2; e++) {
            double x = p[e][0], y = p[e][1];
            p[e][0] = c * x - s * y + dx;
            p[e][1] = s * x + c * y + dy;
        }
    }
}

int main(void)
{
    ppcz_post_wing_extent wing[2];
    double direction[2], tol = 1e-12;

    /* The paper's Figure 7: a left wing from the wellbore wall at x = -0.083 to
     * -0.75 m with a branch 0.24 m up at x = -0.5, a right wing from 0.083 to
     * 0.65 m with a branch from y = -0.15 to 0.15 at x = 0.4; wellbore (0.166 m
     * across) at the origin.  The reach counts from the wellbore's centre. */
    double origin[2] = {0, 0};
    fracture(-0.083, 0, -0.75, 0, 67);
    fracture(-0.5, 0, -0.5, 0.24, 24);
    fracture(0.083, 0, 0.65, 0, 57);
    fracture(0.4, -0.15, 0.4, 0.15, 30);
    measure(origin, wing, direction);
    test_error_bound("Figure 7: L1 - 0.75", wing[0].length - 0.75, tol);
    test_error_bound("Figure 7: H1 - 0.24", wing[0].width - 0.24, tol);
    test_error_bound("Figure 7: L2 - 0.65", wing[1].length - 0.65, tol);
    test_error_bound("Figure 7: H2 - 0.30", wing[1].width - 0.30, tol);
    double L = wing[0].length + wing[1].length;
    double srs = wing[0].length * wing[0].width + wing[1].length * wing[1].width;
    test_error_bound("Figure 7: L - 1.400", L - 1.4, tol);
    test_error_bound("Figure 7: SRS - 0.375", srs - 0.375, tol);
    CHECK(wing[0].segment_count == 91 && wing[1].segment_count == 87);
    CHECK(direction[0] > 0.99); /* main direction along +x: wing 1 is the left one */

    /* The same set turned by 35 degrees and moved, the wellbore with it: the
     * measures do not depend on the frame of reference. */
    for (long k = 0; k < set.count; k++) set.wing[k] = 0;
    double angle = 35 * 3.14159265358979323846 / 180, well[2] = {3.0, -2.0};
    move_set(angle, well[0], well[1]);
    measure(well, wing, direction);
    test_error_bound("turned Figure 7: L1 - 0.75", wing[0].length - 0.75, 1e-9);
    test_error_bound("turned Figure 7: H1 - 0.24", wing[0].width - 0.24, 1e-9);
    test_error_bound("turned Figure 7: L2 - 0.65", wing[1].length - 0.65, 1e-9);
    test_error_bound("turned Figure 7: H2 - 0.30", wing[1].width - 0.30, 1e-9);
    /* the branches tilt the principal axis by 0.03 rad, the turn moves it by 35 degrees */
    CHECK(fabs(direction[0] * cos(angle) + direction[1] * sin(angle)) > 0.99);
    ppcz_post_fracture_set_free(&set);

    /* A straight fracture through the wellbore, as one long segment crossing
     * it: the split cuts it, L1 = 0.4, L2 = 0.6, no width. */
    ppcz_post_segment through = {{-0.4, 0}, {0.6, 0}};
    CHECK(ppcz_post_fracture_set_add(&set, &through, 0, 0) == 0);
    move_set(1.0, 0, 0);
    measure(origin, wing, direction);
    CHECK(set.count == 2);
    test_error_bound("crossing segment: L1 - 0.4", wing[0].length - 0.4, 1e-12);
    test_error_bound("crossing segment: L2 - 0.6", wing[1].length - 0.6, 1e-12);
    test_error_bound("crossing segment: H1", wing[0].width, 1e-12);
    test_error_bound("crossing segment: H2", wing[1].width, 1e-12);
    ppcz_post_fracture_set_free(&set);

    /* One wing only, kinked: from the wellbore wall along +y to (0, 0.3), then
     * to (0.4, 0.6).  The farthest point (0.4, 0.6) sets the direction and the
     * reach |(0.4, 0.6)|; across it the wing spans from the tip's line (0) to
     * the kink at (0, 0.3), at distance (0.3 x 0.4) / |(0.4, 0.6)|. */
    fracture(0, 0.05, 0, 0.3, 5);
    fracture(0, 0.3, 0.4, 0.6, 5);
    measure(origin, wing, direction);
    double far = hypot(0.4, 0.6);
    CHECK(wing[0].segment_count == 0 && wing[0].length == 0 && wing[0].width == 0);
    test_error_bound("one wing: L2 - |tip|", wing[1].length - far, 1e-12);
    test_error_bound("one wing: H2 - kink offset", wing[1].width - 0.3 * 0.4 / far, 1e-12);
    ppcz_post_fracture_set_free(&set);

    /* Nothing fractured: all zero. */
    measure(origin, wing, direction);
    CHECK(wing[0].length == 0 && wing[1].length == 0 && wing[0].width == 0 && wing[1].width == 0);
    return test_summary();
}
