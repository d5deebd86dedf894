/* t12-round-wellbore: the structured mesh's round wellbore (mesh.wellbore =
 * round).  The wall nodes lie on the circle and no node inside it; the quads
 * tile the domain less the wall polygon exactly (areas sum, none inverted);
 * a centred hole gets equal wall spacing near mesh.wellbore_size_m and
 * corners no worse than 45 degrees; off-centre and graded grids work too; the
 * wall is found by insertion (one wall face a wall edge); a hole whose ring
 * leaves the domain is refused naming the key. */
#include "prep_test_util.h"

#include <math.h>

/* Signed area of quad q (shoelace). */
static double quad_area(const struct ppcz_prep_mesh *m, int q)
{
    double a = 0;
    for (int k = 0; k < 4; k++) {
        const double *p = &m->xy[2 * m->quad[4 * q + k]], *n = &m->xy[2 * m->quad[4 * q + (k + 1) % 4]];
        a += p[0] * n[1] - n[0] * p[1];
    }
    return 0.5 * a;
}

struct wall {
    int count;               /* nodes on the circle */
    int inside;              /* nodes strictly inside it */
    double polygon_area;     /* of the wall nodes, in angle order */
    double min_chord, max_chord;
};

static int by_angle(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static struct wall measure_wall(const struct ppcz_prep_mesh *m, const struct ppcz_prep_scene *s)
{
    struct wall w = {0, 0, 0, 1e300, 0};
    double r = 0.5 * s->wellbore_diameter, *phi = malloc((size_t)m->node_count * sizeof(double));
    if (!phi)
        return w;
    for (int v = 0; v < m->node_count; v++) {
        double d = hypot(m->xy[2 * v] - s->wellbore_x, m->xy[2 * v + 1] - s->wellbore_y);
        if (fabs(d - r) < 1e-12 * r)
            phi[w.count++] = atan2(m->xy[2 * v + 1] - s->wellbore_y, m->xy[2 * v] - s->wellbore_x);
        else if (d < r)
            w.inside++;
    }
    qsort(phi, (size_t)w.count, sizeof(double), by_angle);
    for (int k = 0; k < w.count; k++) {
        double a = phi[k], b = k + 1 < w.count ? phi[k + 1] : phi[0] + 2 * PPCZ_PI;
        w.polygon_area += 0.5 * r * r * sin(b - a);
        w.min_chord = fmin(w.min_chord, 2 * r * sin(0.5 * (b - a)));
        w.max_chord = fmax(w.max_chord, 2 * r * sin(0.5 * (b - a)));
    }
    free(phi);
    return w;
}

/* Mesh s; check the tiling; return the mesh (NULL on failure). */
static struct ppcz_prep_mesh *mesh_and_check(const char *what, const struct ppcz_prep_scene *s,
                                             struct wall *w)
{
    struct ppcz_prep_mesh *m = NULL;
    ppcz_error_clear();
    int rc = ppcz_prep_structured_mesh(s, NULL, &m);
    if (rc != 0) {
        printf("  %s: %s\n", what, ppcz_error_message());
        CHECK(rc == 0);
        return NULL;
    }
    double area = 0, smallest = 1e300;
    for (int q = 0; q < m->quad_count; q++) {
        double a = quad_area(m, q);
        area += a;
        smallest = fmin(smallest, a);
    }
    *w = measure_wall(m, s);
    double expected = s->width * s->height - w->polygon_area;
    printf("  %s: %d quads, %d wall nodes, chords %.4g-%.4g m, scaled Jacobian min %.3f, "
           "area error %.2e\n", what, m->quad_count, w->count, w->min_chord, w->max_chord,
           m->min_quality, fabs(area - expected) / expected);
    CHECK(smallest > 0);
    char name[160];
    snprintf(name, sizeof name, "%s: quad areas less the domain's without the wall polygon", what);
    test_error_bound(name, fabs(area - expected) / expected, 1e-12);
    CHECK(w->inside == 0);
    CHECK(m->ring_wall_nodes == w->count && m->ring_layers >= 2); /* what ppcz-prep reports */
    CHECK(w->count >= 16);
    CHECK(m->min_quality >= 0.5);
    return m;
}

int main(void)
{
    struct ppcz_prep_scene s;
    struct wall w;
    /* Centred: the field's wellbore on a 1 m square at 2 cm, wall cells 5 mm. */
    ppcz_prep_scene_defaults(&s);
    s.width = s.height = 1;
    s.mesh_size = 0.02;
    s.wellbore_diameter = 0.166;
    s.wellbore_mesh = PPCZ_WELLBORE_ROUND;
    s.wellbore_mesh_size = 0.005;
    struct ppcz_prep_mesh *m = mesh_and_check("centred, 2 cm, wall 5 mm", &s, &w);
    if (m) {
        CHECK(w.max_chord / w.min_chord < 1 + 1e-9);
        CHECK(fabs(w.min_chord - 0.005) < 0.2 * 0.005);
        CHECK(m->min_quality > sin(PPCZ_PI / 4) - 1e-9);
    }
    ppcz_prep_mesh_destroy(m);

    /* The wall cell left at the grid's: the ring keeps two cells of margin. */
    s.wellbore_mesh_size = 0;
    m = mesh_and_check("centred, wall at the grid size", &s, &w);
    ppcz_prep_mesh_destroy(m);

    /* Off-centre, on a grid graded outside a 0.6 m core. */
    s.width = s.height = 4;
    s.core_width = s.core_height = 0.6;
    s.growth_ratio = 1.15;
    s.wellbore_x = 0.13;
    s.wellbore_y = -0.07;
    s.wellbore_mesh_size = 0.01;
    m = mesh_and_check("off-centre, graded", &s, &w);
    ppcz_prep_mesh_destroy(m);

    /* Insertion finds the wall: one wall face for each wall edge. */
    struct ppcz_prep_model *model = NULL;
    ppcz_prep_scene_defaults(&s);
    s.width = s.height = 0.6;
    s.mesh_size = 0.03;
    s.wellbore_diameter = 0.166;
    s.wellbore_mesh = PPCZ_WELLBORE_ROUND;
    s.insertion = PPCZ_INSERT_GLOBAL;
    s.injection_location = PPCZ_INJECT_WELLBORE;
    m = mesh_and_check("0.6 m, insertion", &s, &w);
    ppcz_error_clear();
    CHECK(m && ppcz_prep_insert_cohesive(&s, m, &model) == 0);
    if (model) {
        printf("  wall faces %d, wall nodes %d\n", model->wall_face_count, w.count);
        CHECK(model->wall_face_count == w.count);
        CHECK(model->cohesive_count == model->interior_edge_count);
    }
    ppcz_prep_model_destroy(model);
    ppcz_prep_mesh_destroy(m);

    /* A ring that leaves the domain: refused, naming the key. */
    ppcz_prep_scene_defaults(&s);
    s.width = s.height = 1;
    s.mesh_size = 0.02;
    s.wellbore_diameter = 0.166;
    s.wellbore_x = 0.38;
    s.wellbore_mesh = PPCZ_WELLBORE_ROUND;
    m = NULL;
    ppcz_error_clear();
    int rc = ppcz_prep_structured_mesh(&s, NULL, &m);
    printf("  near the edge: %s\n", ppcz_error_message());
    CHECK(rc == PPCZ_ERR_INPUT && !m);
    CHECK(strstr(ppcz_error_message(), "wellbore") && strstr(ppcz_error_message(), "round"));
    ppcz_prep_mesh_destroy(m);
    return test_summary();
}
