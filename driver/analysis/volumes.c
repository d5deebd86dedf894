/* volumes.c: fluid volumes for the history and the mass balance, computed from
 * the nodal state independently of the elements' own bookkeeping:
 *   fracture volume   sum over PPCZ elements of the signed normal opening
 *   leak-off rate     ct (p_f - p_top) + cb (p_f - p_bottom) along each element
 *   bulk storage      integral of alpha eps_v + S p over the CPE4P elements
 * All with the out-of-plane thickness.  Linear fields along an element are
 * integrated exactly by the trapezoid rule used here. */
#include "analysis_private.h"

#include <math.h>

#include "ppcz_uel.h"

/* The PPCZ element layout: 6 nodes, dofs 1, 2 at the corners. */
static int is_ppcz(const ppcz_analysis *a, const ppcz_element *e)
{
    if (e->kind != PPCZ_USER || e->node_count != 6)
        return 0;
    const ppcz_user_type *t = &a->model->user_types[e->user_type];
    return t->dof_count == 10 || t->dof_count == 14;
}

static double prop(const ppcz_analysis *a, const ppcz_element *e, int index, double fallback)
{
    const ppcz_user_property *p = &a->model->user_properties[e->property];
    return index < p->nprops ? p->props[index] : fallback;
}

static double value(const ppcz_analysis *a, const double *x, int node, int slot)
{
    int g = a->node_dof[3 * node + slot];
    return g >= 0 ? x[g] : 0.0;
}

/* Unit normal of the midplane (from the midpoints of 1-4 to those of 2-3,
 * turned +90 degrees) and its length, as the element defines them. */
static double face_normal(const ppcz_model *m, const ppcz_element *e, double n[2])
{
    const double *p1 = &m->coords[2 * e->nodes[0]], *p2 = &m->coords[2 * e->nodes[1]];
    const double *p3 = &m->coords[2 * e->nodes[2]], *p4 = &m->coords[2 * e->nodes[3]];
    double tx = 0.5 * (p2[0] + p3[0] - p1[0] - p4[0]), ty = 0.5 * (p2[1] + p3[1] - p1[1] - p4[1]);
    double length = hypot(tx, ty);
    n[0] = length > 0 ? -ty / length : 0;
    n[1] = length > 0 ? tx / length : 0;
    return length;
}

/* Fracture volume: the stored width is the signed normal opening at the
 * element's two integration points (nodal by default, Gauss with JPROPS(1) =
 * 1), as in the element's storage term (negative: penalty contact). */
double ppcz_volumes_fracture(const ppcz_analysis *a, const double *x)
{
    const ppcz_model *m = a->model;
    double volume = 0;
    for (int i = 0; i < m->element_count; i++) {
        const ppcz_element *e = &m->elements[i];
        if (!is_ppcz(a, e))
            continue;
        const ppcz_user_property *p = &m->user_properties[e->property];
        int gauss = !(p->njprops > 0 && p->jprops[0] == PPCZ_INTEGRATION_NODAL);
        double n[2], length = face_normal(m, e, n);
        double jump[2][2]; /* at the node pairs (1, 4) and (2, 3) */
        static const int bottom[2] = {0, 1}, top[2] = {3, 2};
        for (int k = 0; k < 2; k++)
            for (int d = 0; d < 2; d++)
                jump[k][d] = value(a, x, e->nodes[top[k]], d) - value(a, x, e->nodes[bottom[k]], d);
        double xi = gauss ? 1 / sqrt(3.0) : 1.0, sum = 0;
        for (int q = 0; q < 2; q++) {
            double s = q ? xi : -xi, n1 = 0.5 * (1 - s), n2 = 0.5 * (1 + s);
            double opening = (n1 * jump[0][0] + n2 * jump[1][0]) * n[0] +
                             (n1 * jump[0][1] + n2 * jump[1][1]) * n[1];
            sum += opening;
        }
        volume += 0.5 * length * sum * prop(a, e, PPCZ_PROP_THICK, 1.0);
    }
    return volume;
}

void ppcz_volumes_leakoff_rates(const ppcz_analysis *a, const double *x, double *leakoff,
                           double *far_field)
{
    const ppcz_model *m = a->model;
    *leakoff = *far_field = 0;
    for (int i = 0; i < m->element_count; i++) {
        const ppcz_element *e = &m->elements[i];
        if (!is_ppcz(a, e))
            continue;
        const ppcz_user_type *t = &m->user_types[e->user_type];
        int coupled = t->dof_count == 14;
        double n[2], length = face_normal(m, e, n);
        double ct = prop(a, e, PPCZ_PROP_CT, 0), cb = prop(a, e, PPCZ_PROP_CB, 0);
        double p_far = prop(a, e, PPCZ_PROP_P_FAR, 0);
        static const int bottom[2] = {0, 1}, top[2] = {3, 2}, middle[2] = {4, 5};
        double rate = 0;
        for (int k = 0; k < 2; k++) {
            double pf = value(a, x, e->nodes[middle[k]], 2);
            double p_top = coupled ? value(a, x, e->nodes[top[k]], 2) : p_far;
            double p_bottom = coupled ? value(a, x, e->nodes[bottom[k]], 2) : p_far;
            rate += ct * (pf - p_top) + cb * (pf - p_bottom);
        }
        rate *= 0.5 * length * prop(a, e, PPCZ_PROP_THICK, 1.0);
        *leakoff += rate;
        if (!coupled)
            *far_field += rate;
    }
}

double ppcz_volumes_bulk_storage(const ppcz_analysis *a, const double *x)
{
    const ppcz_model *m = a->model;
    double stored = 0;
    for (int i = 0; i < m->element_count; i++) {
        const ppcz_element *e = &m->elements[i];
        if (e->kind != PPCZ_CPE4P)
            continue;
        double xy[8], u[12], porosity[4];
        for (int k = 0; k < 4; k++) {
            xy[2 * k] = m->coords[2 * e->nodes[k]];
            xy[2 * k + 1] = m->coords[2 * e->nodes[k] + 1];
            porosity[k] = a->porosity[e->nodes[k]];
            for (int s = 0; s < 3; s++)
                u[3 * k + s] = value(a, x, e->nodes[k], s);
        }
        ppcz_quad4_point points[4];
        if (ppcz_quad4_points(xy, points) < 0)
            continue;
        for (int q = 0; q < 4; q++)
            stored += points[q].weight * e->thickness *
                      ppcz_cpe4p_fluid_content(&a->materials[e->material], &points[q], porosity, u);
    }
    return stored;
}

void ppcz_analysis_volumes(const ppcz_analysis *a, ppcz_volumes *v)
{
    v->injected = a->injected_volume;
    v->fracture = ppcz_volumes_fracture(a, a->x_start) - a->fracture_volume_initial;
    v->leakoff = a->leakoff_volume;
    v->bulk_storage = ppcz_volumes_bulk_storage(a, a->x_start) - a->bulk_storage_initial;
    v->drained = a->drained_volume;
    v->vented = a->vented_volume;
    v->far_field = a->far_field_volume;
}

double ppcz_volumes_balance_error(const ppcz_volumes *v)
{
    double missing = v->injected - v->fracture - v->bulk_storage - v->drained - v->vented -
                     v->far_field;
    return v->injected != 0 ? missing / v->injected : missing;
}
