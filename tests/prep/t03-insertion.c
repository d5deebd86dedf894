/* t03-insertion: cohesive insertion on meshes small enough to count by hand.
 * Global insertion: one element per interior edge, faces on the two quads'
 * edges with the normal pointing from the bottom quad into the top quad, every
 * quad owning its corners, one middle node per vertex shared by all elements
 * meeting there, never two middle nodes at one place.  Line and region
 * insertion, and the wellbore wall joined to the injection node. */
#include "prep_test_util.h"

#include <math.h>

static struct ppcz_prep_model *build(const struct ppcz_prep_scene *s, int renumber)
{
    struct ppcz_prep_mesh *mesh = NULL;
    struct ppcz_prep_model *model = NULL;
    ppcz_error_clear();
    if (ppcz_prep_structured_mesh(s, NULL, &mesh) == 0 && ppcz_prep_insert_cohesive(s, mesh, &model) == 0 &&
        renumber && ppcz_prep_renumber(model) != 0) {
        ppcz_prep_model_destroy(model);
        model = NULL;
    }
    if (!model)
        printf("  build failed: %s\n", ppcz_error_message());
    ppcz_prep_mesh_destroy(mesh);
    return model;
}

static int same_point(const struct ppcz_prep_model *m, int a, int b)
{
    return fabs(m->xy[2 * a] - m->xy[2 * b]) < 1e-12 && fabs(m->xy[2 * a + 1] - m->xy[2 * b + 1]) < 1e-12;
}

/* Position of node in quad q, or -1. */
static int corner_in(const struct ppcz_prep_model *m, int q, int node)
{
    for (int k = 0; k < 4; k++)
        if (m->quad[4 * q + k] == node)
            return k;
    return -1;
}

/* Quads holding node (the first two), and how many. */
static int quads_of(const struct ppcz_prep_model *m, int node, int *first)
{
    int n = 0;
    for (int q = 0; q < m->quad_count; q++)
        if (corner_in(m, q, node) >= 0) {
            if (n == 0)
                *first = q;
            n++;
        }
    return n;
}

/* Invariants of any insertion; global adds "every quad owns its corners". */
static void check_invariants(const char *label, const struct ppcz_prep_model *m, int global)
{
    int faces_ok = 1, normal_ok = 1, owned = 1, middle_ok = 1, fluid_at_vertex = 1;
    for (int v = 0; global && v < m->bulk_node_count; v++) {
        int q;
        owned &= quads_of(m, v, &q) == 1;
    }
    for (int e = 0; e < m->cohesive_count; e++) {
        const int *n = &m->cohesive[6 * e];
        int qa = -1, qb = -1;
        /* bottom face: quad B runs n2 -> n1; top face: quad A runs n4 -> n3 */
        for (int q = 0; q < m->quad_count; q++) {
            int k1 = corner_in(m, q, n[0]), k2 = corner_in(m, q, n[1]);
            int k3 = corner_in(m, q, n[2]), k4 = corner_in(m, q, n[3]);
            if (k1 >= 0 && k2 >= 0 && (k2 + 1) % 4 == k1)
                qb = q;
            if (k3 >= 0 && k4 >= 0 && (k4 + 1) % 4 == k3)
                qa = q;
        }
        faces_ok &= qa >= 0 && qb >= 0 && qa != qb && same_point(m, n[0], n[3]) && same_point(m, n[1], n[2]);
        middle_ok &= n[4] >= m->bulk_node_count && n[5] >= m->bulk_node_count && n[4] != n[5];
        if (n[4] != m->injection_node || m->wall_middle_count == 0)
            fluid_at_vertex &= same_point(m, n[4], n[0]);
        if (n[5] != m->injection_node || m->wall_middle_count == 0)
            fluid_at_vertex &= same_point(m, n[5], n[1]);
        if (qa >= 0) {
            double tx = m->xy[2 * n[1]] - m->xy[2 * n[0]], ty = m->xy[2 * n[1] + 1] - m->xy[2 * n[0] + 1];
            double cx = 0, cy = 0;
            for (int k = 0; k < 4; k++) {
                cx += 0.25 * m->xy[2 * m->quad[4 * qa + k]];
                cy += 0.25 * m->xy[2 * m->quad[4 * qa + k] + 1];
            }
            double mx = 0.5 * (m->xy[2 * n[0]] + m->xy[2 * n[1]]), my = 0.5 * (m->xy[2 * n[0] + 1] + m->xy[2 * n[1] + 1]);
            normal_ok &= (-ty) * (cx - mx) + tx * (cy - my) > 0; /* normal = tangent turned +90 deg */
        }
    }
    int distinct = 1;
    for (int a = m->bulk_node_count; a < m->node_count; a++)
        for (int b = a + 1; b < m->node_count; b++)
            distinct &= !same_point(m, a, b);
    char what[200];
    snprintf(what, sizeof what, "%s: faces coincide with the two quads' edges", label);
    CHECK_MSG(faces_ok, what);
    snprintf(what, sizeof what, "%s: normal points from the bottom into the top quad", label);
    CHECK_MSG(normal_ok, what);
    snprintf(what, sizeof what, "%s: every quad owns its corners", label);
    CHECK_MSG(owned, what);
    snprintf(what, sizeof what, "%s: middle nodes are fluid nodes, two per element", label);
    CHECK_MSG(middle_ok, what);
    snprintf(what, sizeof what, "%s: middle nodes sit at their vertex", label);
    CHECK_MSG(fluid_at_vertex, what);
    snprintf(what, sizeof what, "%s: no two middle nodes at one place", label);
    CHECK_MSG(distinct, what);
}

/* How many cohesive elements use middle node v. */
static int uses(const struct ppcz_prep_model *m, int v)
{
    int n = 0;
    for (int e = 0; e < m->cohesive_count; e++)
        n += (m->cohesive[6 * e + 4] == v) + (m->cohesive[6 * e + 5] == v);
    return n;
}

/* Histogram of middle-node use counts: hist[k] = nodes used by k elements. */
static void use_histogram(const struct ppcz_prep_model *m, int hist[8])
{
    memset(hist, 0, 8 * sizeof(int));
    for (int v = m->bulk_node_count; v < m->node_count; v++) {
        int u = uses(m, v);
        hist[u < 8 ? u : 7]++;
    }
}

/* Middle nodes flagged on the box's sides: how many, and whether each
 * flagged one lies on the box and each unflagged one does not. */
static int flagged_middle_nodes(const struct ppcz_prep_model *m, double half_width, int *right)
{
    int count = 0;
    *right = 1;
    for (int v = m->bulk_node_count; v < m->node_count; v++) {
        double x = m->xy[2 * v], y = m->xy[2 * v + 1];
        int on_box = fabs(fabs(x) - half_width) < 1e-12 || fabs(fabs(y) - half_width) < 1e-12;
        *right &= (m->boundary_flags[v] != 0) == on_box;
        count += m->boundary_flags[v] != 0;
    }
    return count;
}

/* Long on purpose: the checks in the order a reader meets the feature, each
 * a few lines; named apart they would say no more. */
int main(void)
{
    struct ppcz_prep_scene s;
    int hist[8];

    /* 2 x 2 quads: 4 interior edges meeting at the centre. */
    small_scene(&s, 2);
    struct ppcz_prep_model *m = build(&s, 0);
    CHECK(m && m->quad_count == 4 && m->interior_edge_count == 4 && m->cohesive_count == 4);
    CHECK(m && m->bulk_node_count == 16 && m->node_count == 16 + 5);
    if (m) {
        check_invariants("2x2 global", m, 1);
        use_histogram(m, hist);
        CHECK(hist[4] == 1 && hist[1] == 4); /* centre shared by all four, 4 boundary ends */
        CHECK(uses(m, m->injection_node) == 4 && fabs(m->xy[2 * m->injection_node]) < 1e-15);
        CHECK(m->class_count[PPCZ_COH_MATRIX] == 4);
    }
    ppcz_prep_model_destroy(m);

    /* 4 x 4 quads: 24 interior edges, 9 four-way junctions, 12 boundary ends. */
    small_scene(&s, 4);
    m = build(&s, 0);
    CHECK(m && m->cohesive_count == 24 && m->interior_edge_count == 24);
    CHECK(m && m->bulk_node_count == 64 && m->node_count == 64 + 21);
    if (m) {
        check_invariants("4x4 global", m, 1);
        use_histogram(m, hist);
        CHECK(hist[4] == 9 && hist[1] == 12);
        /* the 12 boundary ends are where a fracture outlet vents */
        int right = 0;
        CHECK(flagged_middle_nodes(m, 0.5 * s.width, &right) == 12 && right);
    }
    ppcz_prep_model_destroy(m);

    /* Renumbered by METIS: same counts, same invariants. */
    small_scene(&s, 6);
    m = build(&s, 1);
    CHECK(m && m->cohesive_count == 2 * 6 * 5 && m->bulk_node_count == 4 * 36);
    if (m) {
        check_invariants("6x6 global renumbered", m, 1);
        use_histogram(m, hist);
        CHECK(hist[4] == 25 && hist[1] == 20);
        int right = 0; /* the flags follow the renumbering */
        CHECK(flagged_middle_nodes(m, 0.5 * s.width, &right) == 20 && right);
    }
    ppcz_prep_model_destroy(m);

    /* Line across the whole 4 x 4 mesh: 4 elements, the 5 line vertices split. */
    small_scene(&s, 4);
    s.insertion = PPCZ_INSERT_LINE;
    double full[4] = {-0.5, 0, 0.5, 0}, crack[4] = {-0.25, 0, 0.25, 0};
    memcpy(s.line, full, sizeof full);
    m = build(&s, 0);
    CHECK(m && m->cohesive_count == 4 && m->interior_edge_count == 24);
    CHECK(m && m->bulk_node_count == 25 + 5 && m->node_count == 30 + 5);
    if (m) {
        check_invariants("4x4 line across", m, 0);
        use_histogram(m, hist);
        CHECK(hist[2] == 3 && hist[1] == 2);
    }
    ppcz_prep_model_destroy(m);
    /* An interior crack: the tips stay one node, only the centre vertex splits. */
    memcpy(s.line, crack, sizeof crack);
    m = build(&s, 1);
    CHECK(m && m->cohesive_count == 2 && m->bulk_node_count == 25 + 1 && m->node_count == 26 + 3);
    if (m)
        check_invariants("4x4 interior crack", m, 0);
    ppcz_prep_model_destroy(m);

    /* Region: the left half of the 4 x 4 mesh holds 14 edge midpoints. */
    small_scene(&s, 4);
    s.insertion = PPCZ_INSERT_REGION;
    double half[4] = {-0.5, -0.5, 0, 0.5};
    memcpy(s.region, half, sizeof half);
    m = build(&s, 0);
    CHECK(m && m->cohesive_count == 14);
    if (m)
        check_invariants("4x4 region", m, 0);
    ppcz_prep_model_destroy(m);

    /* Wellbore: 8 x 8 with a hole of 2 x 2 quads; 8 wall vertices, 8 wall faces,
     * 12 radial edges leave the wall, all joined to the one injection node. */
    small_scene(&s, 8);
    s.wellbore_diameter = 0.3;
    s.injection_location = PPCZ_INJECT_WELLBORE;
    m = build(&s, 0);
    CHECK(m && m->quad_count == 60 && m->wall_face_count == 8 && m->wall_middle_count == 8);
    if (m) {
        check_invariants("8x8 wellbore", m, 1);
        CHECK(uses(m, m->injection_node) == 12);
        CHECK(m->cohesive_count == m->interior_edge_count);
    }
    ppcz_prep_model_destroy(m);
    /* Only the wall vertices on the sigma_H axis (x axis): 2 of them, 2 radial edges. */
    s.connection_half_angle = 0;
    m = build(&s, 1);
    CHECK(m && m->wall_middle_count == 2);
    if (m) {
        CHECK(uses(m, m->injection_node) == 2);
        check_invariants("8x8 wellbore, perforation on the sigma_H axis", m, 1);
    }
    ppcz_prep_model_destroy(m);

    /* Nothing to insert along a line off the grid lines: refused by name. */
    small_scene(&s, 4);
    s.insertion = PPCZ_INSERT_LINE;
    double off[4] = {-0.5, 0.1, 0.5, 0.1};
    memcpy(s.line, off, sizeof off);
    CHECK(build(&s, 0) == NULL && strstr(ppcz_error_message(), "cohesive.line_m"));
    return test_summary();
}
