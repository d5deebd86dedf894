/* t08-mesh-check: the structured grid, uniform and graded; and every mesh is
 * checked before insertion.  A clockwise quad is
 * only reoriented; an inverted (bow-tie), non-convex or degenerate quad is
 * refused naming the element; the quality figures are those of the corners. */
#include "prep_test_util.h"

#include <math.h>

/* One quad from four points. */
static struct ppcz_prep_mesh *one_quad(const double p[8])
{
    struct ppcz_prep_mesh *m = NULL;
    if (ppcz_prep_mesh_create(4, 1, &m) < 0)
        return NULL;
    memcpy(m->xy, p, 8 * sizeof(double));
    for (int k = 0; k < 4; k++)
        m->quad[k] = k;
    return m;
}

static int check(const double p[8], double min_quality, struct ppcz_prep_mesh **out)
{
    struct ppcz_prep_mesh *m = one_quad(p);
    ppcz_error_clear();
    int rc = m ? ppcz_prep_mesh_check(m, min_quality) : -99;
    if (out)
        *out = m;
    else
        ppcz_prep_mesh_destroy(m);
    return rc;
}

/* Sorted distinct x coordinates of the mesh nodes; returns their count. */
static int grid_x(const struct ppcz_prep_mesh *m, double *x, int max)
{
    int n = 0;
    for (int v = 0; v < m->node_count; v++) {
        int seen = 0;
        for (int i = 0; i < n && !seen; i++)
            seen = fabs(x[i] - m->xy[2 * v]) < 1e-12;
        if (!seen && n < max)
            x[n++] = m->xy[2 * v];
    }
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && x[j - 1] > x[j]; j--) {
            double t = x[j];
            x[j] = x[j - 1];
            x[j - 1] = t;
        }
    return n;
}

static void check_grids(void)
{
    struct ppcz_prep_scene s;
    struct ppcz_prep_mesh *m = NULL;
    double x[512];
    ppcz_prep_scene_defaults(&s);
    s.width = 2;
    s.height = 1;
    s.mesh_size = 0.1;
    CHECK(ppcz_prep_structured_mesh(&s, NULL, &m) == 0);
    CHECK(m && m->quad_count == 20 * 10 && m->node_count == 21 * 11);
    ppcz_prep_mesh_destroy(m);
    /* Graded: uniform 0.1 in |x| < 0.5, then growing by 1.2 to x = +-5. */
    s.width = 10;
    s.core_width = 1;
    s.growth_ratio = 1.2;
    CHECK(ppcz_prep_structured_mesh(&s, NULL, &m) == 0);
    if (!m)
        return;
    int n = grid_x(m, x, 512), symmetric = 1, core = 1, growth = 1;
    for (int i = 0; i < n; i++)
        symmetric &= fabs(x[i] + x[n - 1 - i]) < 1e-12;
    int centre = n / 2;
    for (int i = centre; i < n - 1; i++) {
        double cell = x[i + 1] - x[i];
        if (x[i + 1] <= 0.5 + 1e-12)
            core &= fabs(cell - 0.1) < 1e-12;
        else if (x[i] >= 0.5 + 1e-12)
            growth &= fabs(cell / (x[i] - x[i - 1]) - 1.2) < 1e-9;
    }
    CHECK(fabs(x[0] + 5) < 1e-12 && fabs(x[n - 1] - 5) < 1e-12 && fabs(x[centre]) < 1e-12);
    CHECK_MSG(symmetric, "graded grid symmetric about x = 0");
    CHECK_MSG(core, "graded grid uniform in the core");
    CHECK_MSG(growth, "graded grid grows by the ratio outside the core");
    printf("     graded grid: %d lines in x, outer cell %.3f m\n", n, x[n - 1] - x[n - 2]);
    ppcz_prep_mesh_destroy(m);
}

int main(void)
{
    check_grids();
    const double square_ccw[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double square_cw[8] = {0, 0, 0, 1, 1, 1, 1, 0};
    const double bow_tie[8] = {0, 0, 1, 1, 1, 0, 0, 1};
    const double dart[8] = {0, 0, 1, 0, 0.2, 0.2, 0, 1};     /* re-entrant corner */
    const double sliver[8] = {0, 0, 1, 0, 2, 0.01, 1, 0.01}; /* 0.57 degree corners */
    const double rhombus[8] = {0, 0, 1, 0, 1.5, 0.8660254037844386, 0.5, 0.8660254037844386};
    struct ppcz_prep_mesh *m = NULL;

    CHECK(check(square_ccw, 0.05, &m) == 0);
    CHECK(m && fabs(m->min_quality - 1) < 1e-15 && fabs(m->max_aspect - 1) < 1e-15);
    ppcz_prep_mesh_destroy(m);
    CHECK(check(square_cw, 0.05, &m) == 0);
    CHECK(m && m->quad[1] == 3 && m->quad[3] == 1); /* reoriented, not refused */
    ppcz_prep_mesh_destroy(m);
    CHECK(check(rhombus, 0.05, &m) == 0);
    CHECK(m && fabs(m->min_quality - sin(PPCZ_PI / 3)) < 1e-12); /* 60 degree corners */
    ppcz_prep_mesh_destroy(m);

    CHECK(check(bow_tie, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "mesh element 1") && strstr(ppcz_error_message(), "inverted"));
    CHECK(check(dart, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "non-convex"));
    CHECK(check(sliver, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "degenerate") && strstr(ppcz_error_message(), "mesh.min_quality"));
    CHECK(check(sliver, 0.0, NULL) == 0); /* accepted when the user lowers the bar */
    return test_summary();
}
