/* t08-mesh-check: every mesh is checked before insertion.  A clockwise quad is
 * only reoriented; an inverted (bow-tie), non-convex or degenerate quad is
 * refused naming the element; the quality figures are those of the corners. */
#include "prep_test_util.h"

#include <math.h>

/* One quad from four points. */
static struct ppcz_mesh *one_quad(const double p[8])
{
    struct ppcz_mesh *m = ppcz_mesh_alloc(4, 1);
    if (!m)
        return NULL;
    memcpy(m->xy, p, 8 * sizeof(double));
    for (int k = 0; k < 4; k++)
        m->quad[k] = k;
    return m;
}

static int check(const double p[8], double min_quality, struct ppcz_mesh **out)
{
    struct ppcz_mesh *m = one_quad(p);
    ppcz_error_clear();
    int rc = m ? ppcz_mesh_check(m, min_quality) : -99;
    if (out)
        *out = m;
    else
        ppcz_mesh_destroy(m);
    return rc;
}

int main(void)
{
    const double square_ccw[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double square_cw[8] = {0, 0, 0, 1, 1, 1, 1, 0};
    const double bow_tie[8] = {0, 0, 1, 1, 1, 0, 0, 1};
    const double dart[8] = {0, 0, 1, 0, 0.2, 0.2, 0, 1};     /* re-entrant corner */
    const double sliver[8] = {0, 0, 1, 0, 2, 0.01, 1, 0.01}; /* 0.57 degree corners */
    const double rhombus[8] = {0, 0, 1, 0, 1.5, 0.8660254037844386, 0.5, 0.8660254037844386};
    struct ppcz_mesh *m = NULL;

    CHECK(check(square_ccw, 0.05, &m) == 0);
    CHECK(m && fabs(m->min_quality - 1) < 1e-15 && fabs(m->max_aspect - 1) < 1e-15);
    ppcz_mesh_destroy(m);
    CHECK(check(square_cw, 0.05, &m) == 0);
    CHECK(m && m->quad[1] == 3 && m->quad[3] == 1); /* reoriented, not refused */
    ppcz_mesh_destroy(m);
    CHECK(check(rhombus, 0.05, &m) == 0);
    CHECK(m && fabs(m->min_quality - sin(PPCZ_PI / 3)) < 1e-12); /* 60 degree corners */
    ppcz_mesh_destroy(m);

    CHECK(check(bow_tie, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "mesh element 1") && strstr(ppcz_error_message(), "inverted"));
    CHECK(check(dart, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "non-convex"));
    CHECK(check(sliver, 0.05, NULL) == PPCZ_ERR_INPUT);
    CHECK(strstr(ppcz_error_message(), "degenerate") && strstr(ppcz_error_message(), "mesh.min_quality"));
    CHECK(check(sliver, 0.0, NULL) == 0); /* accepted when the user lowers the bar */
    return test_summary();
}
