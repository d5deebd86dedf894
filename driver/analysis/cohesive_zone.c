/* cohesive_zone.c: does the mesh resolve each cohesive class's process zone?
 *
 * The process zone of a linear-softening cohesive law is of the order of
 * Hillerborg's length l = E' G_c / t0^2 (mode I: G_Ic, t_n0; mode II: G_IIc,
 * t_s0), E' the plane modulus of the bulk around it.  With fewer than two
 * elements along it the traction is sampled too coarsely: the crack snaps
 * forward element by element, and the time step collapses to follow each
 * snap (a KGD deck with a 3 cm zone on 5 cm cells crawled at 2e-4 s for 13
 * minutes).  Read once per *UEL PROPERTY block of ppcz's own element, after
 * the model is resolved, and said with the numbers at the block's line. */
#include "analysis_private.h"

#include <math.h>
#include <stdlib.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"
#include "ppcz_uel.h"

/* Elements per Hillerborg length below which a class is under-resolved (the
 * KGD verification runs at 2 and 4, docs/accuracy.md). */
#define COHESIVE_ZONE_MIN_CELLS 2.0

/* The plane modulus E' of a bulk element: E / (1 - nu^2) in plane strain,
 * E in plane stress. */
static double plane_modulus(const ppcz_model *m, const ppcz_element *e)
{
    const ppcz_material *mat = &m->materials[e->material];
    return e->kind == PPCZ_CPS4 ? mat->young : mat->young / (1 - mat->poisson * mat->poisson);
}

/* Is the user element ppcz's own (linked, not a --uel plugin) with its layout? */
static int is_ppcz_element(const ppcz_analysis *a, const ppcz_element *e)
{
    const ppcz_model *m = a->model;
    if (a->library.handle || e->kind != PPCZ_USER || e->property < 0)
        return 0;
    const ppcz_user_type *t = &m->user_types[e->user_type];
    return t->nodes == PPCZ_UEL_NODES && m->user_properties[e->property].nprops >= PPCZ_PROP_MIN_COUNT;
}

struct zone_class {
    double longest;        /* longest element of the class (m) */
    double softest;        /* smallest E' of the bulk at its corners (Pa) */
};

static void warn_class(ppcz_analysis *a, const ppcz_user_property *p, const struct zone_class *c,
                       int mode, double *worst)
{
    const double *props = p->props;
    double energy = props[mode == 1 ? PPCZ_PROP_GIC : PPCZ_PROP_GIIC];
    double strength = props[mode == 1 ? PPCZ_PROP_TN0 : PPCZ_PROP_TS0];
    if (!(strength > 0 && energy > 0 && c->longest > 0 && isfinite(c->softest)))
        return;
    double length = c->softest * energy / (strength * strength), cells = length / c->longest;
    *worst = fmin(*worst, cells);
    if (cells >= COHESIVE_ZONE_MIN_CELLS * (1 - 1e-9))
        return; /* a zone made exactly 2 elements long (the KGD cases) may round below */
    ppcz_model_warn(a->model, &p->where,
                    "cohesive elements of %s under-resolve their mode %s process zone: "
                    "E' G_%sc / t_%s0^2 = %.3g m (E' = %.3g GPa of the bulk around them, "
                    "G = %.3g J/m^2, t0 = %.3g MPa) is %.2f times their longest element, "
                    "%.3g m; below %g elements the traction is sampled too coarsely, the crack "
                    "advances element by element and the increments can collapse: use "
                    "elements of at most %.3g m, or a lower strength", p->elset, mode == 1 ? "I" : "II", mode == 1 ? "I" : "II",
                    mode == 1 ? "n" : "s", length, c->softest / 1e9, energy, strength / 1e6,
                    cells, c->longest, COHESIVE_ZONE_MIN_CELLS,
                    length / COHESIVE_ZONE_MIN_CELLS);
}

int ppcz_cohesive_zone_check(ppcz_analysis *a)
{
    const ppcz_model *m = a->model;
    int status = 0;
    double *node_modulus = ppcz_malloc(((size_t)m->node_count + 1) * sizeof *node_modulus);
    struct zone_class *classes =
        ppcz_calloc((size_t)m->user_property_count + 1, sizeof *classes);
    PPCZ_CHECK_GOTO(node_modulus && classes, PPCZ_ERR_NOMEM, "out of memory");
    for (int n = 0; n < m->node_count; n++)
        node_modulus[n] = INFINITY;
    for (int i = 0; i < m->element_count; i++) {
        const ppcz_element *e = &m->elements[i];
        if (e->kind == PPCZ_USER)
            continue;
        double modulus = plane_modulus(m, e);
        for (int k = 0; k < e->node_count; k++)
            node_modulus[e->nodes[k]] = fmin(node_modulus[e->nodes[k]], modulus);
    }
    for (int p = 0; p < m->user_property_count; p++)
        classes[p].softest = INFINITY;
    for (int i = 0; i < m->element_count; i++) {
        const ppcz_element *e = &m->elements[i];
        if (!is_ppcz_element(a, e))
            continue;
        struct zone_class *c = &classes[e->property];
        const double *x1 = &m->coords[2 * e->nodes[0]], *x2 = &m->coords[2 * e->nodes[1]];
        c->longest = fmax(c->longest, hypot(x2[0] - x1[0], x2[1] - x1[1]));
        for (int k = 0; k < 4; k++)
            c->softest = fmin(c->softest, node_modulus[e->nodes[k]]);
    }
    a->cohesive_zone_cells = INFINITY;
    for (int p = 0; p < m->user_property_count; p++)
        for (int mode = 1; mode <= 2; mode++)
            warn_class(a, &m->user_properties[p], &classes[p], mode, &a->cohesive_zone_cells);
done:
    free(node_modulus);
    free(classes);
    return status;
}
