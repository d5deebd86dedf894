/* t04-classes: the cohesive classes agree with the gravel boundaries.  On a
 * conforming (gmsh) mesh of three user inclusions every interface element
 * lies on a circle, gravel-gravel elements inside one, matrix elements
 * outside all; the interface polyline is as long as the circumferences.  On
 * the structured mesh the interface elements hug the circles (staircase). */
#include "prep_test_util.h"

#include <math.h>

static const double disks[3][3] = {{-0.05, 0.0, 0.040}, {0.05, 0.03, 0.030}, {0.02, -0.06, 0.020}};

/* Signed distance of p from the nearest circle boundary (<0 inside); which circle. */
static double circle_distance(double x, double y, int *which)
{
    double best = 1e300;
    for (int i = 0; i < 3; i++) {
        double d = hypot(x - disks[i][0], y - disks[i][1]) - 0.5 * disks[i][2];
        if (fabs(d) < fabs(best)) {
            best = d;
            *which = i;
        }
    }
    return best;
}

static void scene_with_disks(struct ppcz_prep_scene *s, int method)
{
    ppcz_prep_scene_defaults(s);
    s->width = s->height = 0.2;
    s->mesh_method = method;
    s->mesh_size = 0.004;
    s->gravel_mesh_size = 0.003;
    s->min_gap = 0.002;
    s->injection_location = PPCZ_INJECT_POINT;
    s->inclusion_count = 3;
    memcpy(s->inclusion, disks, sizeof disks);
}

static int build(const struct ppcz_prep_scene *s, struct ppcz_prep_mesh **mesh, struct ppcz_prep_model **model)
{
    struct ppcz_prep_packing *p = NULL;
    ppcz_error_clear();
    int rc = ppcz_prep_scene_validate(s);
    if (rc == 0)
        rc = ppcz_prep_packing_create(s, &p);
    if (rc == 0)
        rc = s->mesh_method == PPCZ_MESH_CONFORMING ? ppcz_prep_conforming_mesh(s, p, mesh)
                                                     : ppcz_prep_structured_mesh(s, p, mesh);
    if (rc == 0)
        rc = ppcz_prep_insert_cohesive(s, *mesh, model);
    if (rc != 0)
        printf("  build failed: %s\n", ppcz_error_message());
    ppcz_prep_packing_destroy(p);
    return rc;
}

int main(void)
{
    struct ppcz_prep_scene s;
    struct ppcz_prep_mesh *mesh = NULL;
    struct ppcz_prep_model *m = NULL;
    double circumference = 0;
    for (int i = 0; i < 3; i++)
        circumference += PPCZ_PI * disks[i][2];

    scene_with_disks(&s, PPCZ_MESH_CONFORMING);
    CHECK(build(&s, &mesh, &m) == 0);
    if (m) {
        printf("     conforming: %d quads, %d cohesive (matrix %d, gravel %d, interface %d), "
               "scaled Jacobian min %.3f mean %.3f\n", m->quad_count, m->cohesive_count,
               m->class_count[0], m->class_count[1], m->class_count[2], mesh->min_quality,
               mesh->mean_quality);
        CHECK(m->cohesive_count == m->interior_edge_count);
        CHECK(mesh->min_quality > 0.2);
        int on_circle = 1, inside = 1, outside = 1, per_circle[3] = {0, 0, 0};
        double length = 0;
        for (int e = 0; e < m->cohesive_count; e++) {
            const int *n = &m->cohesive[6 * e];
            const double *a = &m->xy[2 * n[0]], *b = &m->xy[2 * n[1]];
            int ca = -1, cb = -1, cm = -1;
            double da = circle_distance(a[0], a[1], &ca), db = circle_distance(b[0], b[1], &cb);
            double dm = circle_distance(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), &cm);
            if (m->cohesive_class[e] == PPCZ_COH_INTERFACE) {
                on_circle &= fabs(da) < 1e-7 && fabs(db) < 1e-7 && ca == cb;
                per_circle[ca]++;
                length += hypot(b[0] - a[0], b[1] - a[1]);
            } else if (m->cohesive_class[e] == PPCZ_COH_GRAVEL) {
                inside &= dm < 0 && da < 1e-7 && db < 1e-7;
            } else {
                outside &= dm > 0 && da > -1e-7 && db > -1e-7;
            }
        }
        CHECK_MSG(on_circle, "interface elements lie on the gravel circles");
        CHECK_MSG(inside, "gravel-gravel elements lie inside a gravel");
        CHECK_MSG(outside, "matrix elements lie outside every gravel");
        CHECK(per_circle[0] > 0 && per_circle[1] > 0 && per_circle[2] > 0);
        printf("     interface elements per circle: %d, %d, %d\n", per_circle[0], per_circle[1], per_circle[2]);
        test_error_bound("conforming interface length / circumferences - 1", length / circumference - 1, 0.01);
    }
    ppcz_prep_model_destroy(m);
    ppcz_prep_mesh_destroy(mesh);
    m = NULL;
    mesh = NULL;

    scene_with_disks(&s, PPCZ_MESH_STRUCTURED);
    s.mesh_size = 0.001; /* 20 cells per radius of the smallest disk */
    CHECK(build(&s, &mesh, &m) == 0);
    if (m) {
        double h = s.width / 200;
        int near = 1, gravel_inside = 1;
        double length = 0;
        for (int e = 0; e < m->cohesive_count; e++) {
            const int *n = &m->cohesive[6 * e];
            const double *a = &m->xy[2 * n[0]], *b = &m->xy[2 * n[1]];
            int c = -1;
            double dm = circle_distance(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), &c);
            if (m->cohesive_class[e] == PPCZ_COH_INTERFACE) {
                near &= fabs(dm) <= h;
                length += h;
            } else if (m->cohesive_class[e] == PPCZ_COH_GRAVEL) {
                gravel_inside &= dm < 0.5 * h;
            }
        }
        CHECK_MSG(near, "structured: interface elements within one cell of a circle");
        CHECK_MSG(gravel_inside, "structured: gravel-gravel elements inside a gravel");
        /* A staircase of a circle is 4/pi as long as the circle. */
        test_error_bound("structured interface length / (4/pi circumferences) - 1",
                         length / (4 / PPCZ_PI * circumference) - 1, 0.05);
    }
    ppcz_prep_model_destroy(m);
    ppcz_prep_mesh_destroy(mesh);
    return test_summary();
}
