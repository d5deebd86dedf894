/* ppcz_element.c: residual and consistent tangent of the 6-node PPCZ element.
 *
 * Mechanics: the separation jump = u_top - u_bottom, interpolated linearly
 * along the midplane, is split into normal and shear parts in the midplane
 * frame.  The faces carry the cohesive traction minus the fracture-fluid
 * pressure p_f, which pushes them apart.
 *
 * Fracture fluid (middle nodes 5, 6, p_f linear along the element): the
 * continuity equation per unit length,
 *     dw_s/dt + dq/ds + q_top + q_bottom = 0,
 * in weak form, with storage width w_s = delta_n (signed), flow width
 * w = <delta_n> + g0 (at each point, or the element's mean, JPROPS(2)), q from
 * fracture_flow.c, leak-off q_top = ct (p_f - p_top)
 * and q_bottom = cb (p_f - p_bottom).  In the 14-dof form p_top and p_bottom are
 * the corner pore pressures of the faces and the leaked volume enters those
 * corners' flow rows, so volume is conserved exactly; in the 10-dof form they
 * are the fixed formation pressure and the leaked volume leaves the model.
 *
 * Internal vector per row: forces for displacement rows, volume rates leaving
 * the node for flow rows.  RHS = -internal (no element loads), AMATRX =
 * d internal / dU.  Transient storage is backward Euler: the old opening comes
 * from U - DU, so the rate is (w_s(U) - w_s(U - DU)) / DTIME. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "uel_private.h"

#define MAX_DOF 14

/* Where each quantity sits in U for one of the two forms. */
struct dof_layout {
    int displacement[4][2]; /* corner c (node c+1), direction x/y */
    int pore_pressure[4];   /* corner pore pressure, -1 in the 10-dof form */
    int fluid[2];           /* p_f at nodes 5 and 6 */
};

static void layout_for(int ndofel, struct dof_layout *l)
{
    const int per_corner = ndofel == 14 ? 3 : 2;
    for (int c = 0; c < 4; c++) {
        l->displacement[c][0] = per_corner * c;
        l->displacement[c][1] = per_corner * c + 1;
        l->pore_pressure[c] = ndofel == 14 ? per_corner * c + 2 : -1;
    }
    l->fluid[0] = 4 * per_corner;
    l->fluid[1] = 4 * per_corner + 1;
}

/* Midplane geometry: frame, length, and a check against inverted faces. */
struct midplane {
    double tangent[2], normal[2];
    double length;
};

static int midplane_of(const double *coords, int mcrd, struct midplane *g, char *why,
                       size_t why_size)
{
    const double *x1 = coords, *x2 = coords + mcrd, *x3 = coords + 2 * mcrd,
                 *x4 = coords + 3 * mcrd;
    double start[2], end[2];
    for (int i = 0; i < 2; i++) {
        start[i] = 0.5 * (x1[i] + x4[i]);
        end[i] = 0.5 * (x2[i] + x3[i]);
    }
    double dx = end[0] - start[0], dy = end[1] - start[1];
    g->length = hypot(dx, dy);
    double face = hypot(x2[0] - x1[0], x2[1] - x1[1]);
    if (!(g->length > 1e-9 * (face + fabs(x1[0]) + fabs(x1[1])) && g->length > 0)) {
        snprintf(why, why_size, "degenerate element: midplane length %g", g->length);
        return UEL_FATAL;
    }
    g->tangent[0] = dx / g->length;
    g->tangent[1] = dy / g->length;
    g->normal[0] = -g->tangent[1];
    g->normal[1] = g->tangent[0];
    /* The top face must lie on the +normal side of the bottom face (or on it). */
    for (int end_node = 0; end_node < 2; end_node++) {
        const double *bottom = end_node ? x2 : x1, *top = end_node ? x3 : x4;
        double gap = (top[0] - bottom[0]) * g->normal[0] + (top[1] - bottom[1]) * g->normal[1];
        if (gap < -1e-9 * g->length) {
            snprintf(why, why_size,
                     "inverted element: top face lies %g m below the bottom face "
                     "(check the node order 1-2 bottom, 3-4 top)", -gap);
            return UEL_FATAL;
        }
    }
    return UEL_OK;
}

/* Integration points along the element and their weights (in xi). */
static int points_of(int integration, double xi[2], double weight[2])
{
    const double gauss = 1.0 / sqrt(3.0);
    double p = integration == PPCZ_INTEGRATION_GAUSS ? gauss : 1.0;
    xi[0] = -p;
    xi[1] = p;
    weight[0] = weight[1] = 1.0;
    return 2;
}

/* d(separation[k]) / dU for the 8 corner displacement components. */
struct jump_operator {
    int dof[8];
    double row[2][8];
};

static void jump_operator_at(const struct dof_layout *l, const struct midplane *g, double xi,
                             struct jump_operator *b)
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    /* corner c: node 1 bottom (n1), 2 bottom (n2), 3 top (n2), 4 top (n1) */
    const double shape[4] = {-n1, -n2, n2, n1};
    for (int c = 0; c < 4; c++)
        for (int d = 0; d < 2; d++) {
            int k = 2 * c + d;
            b->dof[k] = l->displacement[c][d];
            b->row[0][k] = shape[c] * g->normal[d];
            b->row[1][k] = shape[c] * g->tangent[d];
        }
}

/* Separation from a displacement vector.  The face jumps are formed first,
 * pair by pair, so a rigid motion gives exactly zero: round-off in the
 * displacements is not multiplied by the penalty stiffness. */
static void separation_of(const struct dof_layout *l, const struct midplane *g, double xi,
                          const double *u, double separation[2])
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    double jump[2];
    for (int d = 0; d < 2; d++)
        jump[d] = n1 * (u[l->displacement[3][d]] - u[l->displacement[0][d]]) +
                  n2 * (u[l->displacement[2][d]] - u[l->displacement[1][d]]);
    separation[0] = g->normal[0] * jump[0] + g->normal[1] * jump[1];
    separation[1] = g->tangent[0] * jump[0] + g->tangent[1] * jump[1];
}

/* The element's mean open width <delta_n> over its integration points and its
 * derivative by U.  As the width of the whole flow channel it keeps a tip
 * element, open at one end and shut at the other, from conducting as if it
 * were half open: a per-point conductance gives it (w1^3 + w2^3)/2. */
static double mean_opening(const struct dof_layout *l, const struct midplane *g, const double *xi,
                           int npoints, const double *u, int nd, double *d_mean)
{
    double mean = 0.0;
    for (int k = 0; k < nd; k++)
        d_mean[k] = 0.0;
    for (int ip = 0; ip < npoints; ip++) {
        double separation[2];
        separation_of(l, g, xi[ip], u, separation);
        if (separation[0] <= 0)
            continue;
        struct jump_operator b;
        jump_operator_at(l, g, xi[ip], &b);
        mean += separation[0] / npoints;
        for (int c = 0; c < 8; c++)
            d_mean[b.dof[c]] += b.row[0][c] / npoints;
    }
    return mean;
}

/* What stays fixed over the integration points of one call. */
struct element_frame {
    const struct uel_material *m;
    const struct uel_element_call *call;
    struct dof_layout l;
    struct midplane g;
    double u_old[MAX_DOF];      /* start-of-increment values, U - DU */
    double pf5, pf6;            /* fracture-fluid pressures at nodes 5, 6 */
    double gradient;            /* dp_f/ds */
    double dpsi_ds[2];          /* derivatives of the p_f shape functions */
    double rate_factor;         /* 1/DTIME with storage, else 0 */
    int element_channel;        /* conductance from the element's mean opening */
    double channel;             /* that mean opening */
    double d_channel[MAX_DOF];  /* its derivative by U */
};

/* One integration point: shape values, area weight, separations. */
struct element_point {
    double psi[2];              /* N1, N2 along the element */
    double ds;                  /* area weight: weight * L/2 * thickness */
    struct jump_operator b;
    double separation[2], separation_old[2];
    double pf;                  /* p_f at the point */
};

/* The element's sums: internal vector, Jacobian (column-major nd x nd) and
 * the energy bookkeeping. */
struct element_sums {
    int nd;
    double internal[MAX_DOF];
    double k[MAX_DOF * MAX_DOF];
    double elastic_energy, work_increment, elastic_old;
};
#define K(s, i, j) ((s)->k[(i) + (j) * (s)->nd])

static void point_at(const struct element_frame *e, double xi, double weight,
                     struct element_point *p)
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    p->psi[0] = n1;
    p->psi[1] = n2;
    p->ds = weight * 0.5 * e->g.length * e->m->thickness;
    jump_operator_at(&e->l, &e->g, xi, &p->b);
    separation_of(&e->l, &e->g, xi, e->call->u, p->separation);
    separation_of(&e->l, &e->g, xi, e->u_old, p->separation_old);
    p->pf = n1 * e->pf5 + n2 * e->pf6;
}

/* Work and energy bookkeeping (trapezoidal work on the increment). */
static void add_energy(const struct element_frame *e, const struct element_point *p,
                       const struct uel_cohesive_state *start,
                       const struct uel_cohesive_response *r, struct element_sums *s)
{
    double traction_old[2], energy_old;
    uel_cohesive_law_traction(e->m, p->separation_old, start->viscous_damage, traction_old,
                              &energy_old);
    for (int i = 0; i < 2; i++)
        s->work_increment += p->ds * 0.5 * (traction_old[i] + r->traction[i]) *
                             (p->separation[i] - p->separation_old[i]);
    s->elastic_energy += p->ds * r->elastic_energy;
    s->elastic_old += p->ds * energy_old;
}

/* Mechanical rows: faces carry traction - p_f (normal). */
static void add_mechanical_rows(const struct element_frame *e, const struct element_point *p,
                                const struct uel_cohesive_response *r, struct element_sums *s)
{
    const struct jump_operator *b = &p->b;
    const double ds = p->ds;
    const double face_traction[2] = {r->traction[0] - p->pf, r->traction[1]};
    for (int a = 0; a < 8; a++) {
        const int row = b->dof[a];
        s->internal[row] += ds * (b->row[0][a] * face_traction[0] + b->row[1][a] * face_traction[1]);
        for (int c = 0; c < 8; c++) {
            double kac = 0.0;
            for (int i = 0; i < 2; i++)
                for (int j = 0; j < 2; j++)
                    kac += b->row[i][a] * r->tangent[i][j] * b->row[j][c];
            K(s, row, b->dof[c]) += ds * kac;
        }
        for (int f = 0; f < 2; f++)
            K(s, row, e->l.fluid[f]) -= ds * b->row[0][a] * p->psi[f];
    }
}

/* The leaked volume arrives at the faces' corner pore-pressure nodes
 * (14-dof form): the leak-off terms of the corners' flow rows. */
static void add_leakoff_to_corners(const struct element_frame *e, const struct element_point *p,
                                   double leak_top, double leak_bottom, struct element_sums *s)
{
    const struct uel_material *m = e->m;
    const struct dof_layout *l = &e->l;
    const double ds = p->ds, *psi = p->psi;
    const int top[2] = {l->pore_pressure[3], l->pore_pressure[2]};
    const int bottom[2] = {l->pore_pressure[0], l->pore_pressure[1]};
    for (int c = 0; c < 2; c++) {
        s->internal[top[c]] -= ds * psi[c] * leak_top;
        s->internal[bottom[c]] -= ds * psi[c] * leak_bottom;
        for (int h = 0; h < 2; h++) {
            K(s, top[c], l->fluid[h]) -= ds * psi[c] * m->leakoff_top * psi[h];
            K(s, bottom[c], l->fluid[h]) -= ds * psi[c] * m->leakoff_bottom * psi[h];
            K(s, top[c], top[h]) += ds * psi[c] * m->leakoff_top * psi[h];
            K(s, bottom[c], bottom[h]) += ds * psi[c] * m->leakoff_bottom * psi[h];
            K(s, l->fluid[h], top[c]) -= ds * psi[h] * m->leakoff_top * psi[c];
            K(s, l->fluid[h], bottom[c]) -= ds * psi[h] * m->leakoff_bottom * psi[c];
        }
    }
}

/* Flow rows.  The stored width is the signed normal opening: in contact it is
 * the penalty's (small, negative) interpenetration, whose change is the
 * compliance that lets a pressurized closed element take fluid before it
 * opens; with <delta_n> a closed element would store nothing and an injection
 * into intact elements would leave the pressure undetermined.  The flow width
 * is <delta_n> + g0. */
static void add_flow_rows(const struct element_frame *e, const struct element_point *p,
                          struct element_sums *s)
{
    const struct uel_material *m = e->m;
    const struct dof_layout *l = &e->l;
    const struct jump_operator *b = &p->b;
    const double ds = p->ds, *psi = p->psi, *dpsi_ds = e->dpsi_ds;
    const double *u = e->call->u;
    const double open = p->separation[0] > 0 ? p->separation[0] : 0.0;
    const double d_open = p->separation[0] > 0 ? 1.0 : 0.0;
    const double storage_rate = e->rate_factor * (p->separation[0] - p->separation_old[0]);
    struct uel_fracture_flux q;
    uel_fracture_flow_flux(m, (e->element_channel ? e->channel : open) + m->initial_gap,
                           e->gradient, &q);

    double p_top = m->formation_pressure, p_bottom = m->formation_pressure;
    if (l->pore_pressure[0] >= 0) {
        p_top = psi[0] * u[l->pore_pressure[3]] + psi[1] * u[l->pore_pressure[2]];
        p_bottom = psi[0] * u[l->pore_pressure[0]] + psi[1] * u[l->pore_pressure[1]];
    }
    const double leak_top = m->leakoff_top * (p->pf - p_top);
    const double leak_bottom = m->leakoff_bottom * (p->pf - p_bottom);

    for (int f = 0; f < 2; f++) {
        const int row = l->fluid[f];
        s->internal[row] += ds * (psi[f] * (storage_rate + leak_top + leak_bottom) -
                                  dpsi_ds[f] * q.flux);
        /* opening: storage rate and conductivity */
        for (int c = 0; c < 8; c++)
            K(s, row, b->dof[c]) += ds * psi[f] * e->rate_factor * b->row[0][c];
        if (e->element_channel)
            for (int c = 0; c < s->nd; c++)
                K(s, row, c) -= ds * dpsi_ds[f] * q.d_width * e->d_channel[c];
        else
            for (int c = 0; c < 8; c++)
                K(s, row, b->dof[c]) -= ds * dpsi_ds[f] * q.d_width * d_open * b->row[0][c];
        for (int h = 0; h < 2; h++)
            K(s, row, l->fluid[h]) += ds * (psi[f] * (m->leakoff_top + m->leakoff_bottom) * psi[h] -
                                            dpsi_ds[f] * q.d_gradient * dpsi_ds[h]);
    }
    if (l->pore_pressure[0] >= 0)
        add_leakoff_to_corners(e, p, leak_top, leak_bottom, s);
}
#undef K

/* The frame of one call: layout, midplane, old values, pressure gradient. */
static int frame_of(const struct uel_element_call *call, const double xi[2], int npoints,
                    struct element_frame *e, char *why, size_t why_size)
{
    const int nd = call->ndofel;
    e->m = call->material;
    e->call = call;
    layout_for(nd, &e->l);
    if (midplane_of(call->coords, call->mcrd, &e->g, why, why_size) != UEL_OK)
        return UEL_FATAL;
    for (int i = 0; i < nd; i++)
        e->u_old[i] = call->u[i] - call->du[i];
    e->pf5 = call->u[e->l.fluid[0]];
    e->pf6 = call->u[e->l.fluid[1]];
    e->gradient = (e->pf6 - e->pf5) / e->g.length;
    e->dpsi_ds[0] = -1.0 / e->g.length;
    e->dpsi_ds[1] = 1.0 / e->g.length;
    e->rate_factor = call->transient && call->dtime > 0 ? 1.0 / call->dtime : 0.0;
    e->element_channel = e->m->conductance == PPCZ_CONDUCTANCE_ELEMENT;
    e->channel = e->element_channel
                     ? mean_opening(&e->l, &e->g, xi, npoints, call->u, nd, e->d_channel)
                     : 0.0;
    return UEL_OK;
}

int uel_element_evaluate(const struct uel_element_call *call, double *rhs, double *amatrx,
                         double *svars, double *energy, char *why, size_t why_size)
{
    const int nd = call->ndofel;
    double xi[2], weight[2];
    const int npoints = points_of(call->material->integration, xi, weight);
    struct element_frame e;
    if (frame_of(call, xi, npoints, &e, why, why_size) != UEL_OK)
        return UEL_FATAL;

    struct element_sums s = {.nd = nd};
    for (int ip = 0; ip < npoints; ip++) {
        struct element_point p;
        point_at(&e, xi[ip], weight[ip], &p);
        double *point_svars = svars + PPCZ_SVARS_PER_POINT * ip;
        struct uel_cohesive_state start = {point_svars[PPCZ_SVAR_DAMAGE],
                                           point_svars[PPCZ_SVAR_MAX_SEPARATION],
                                           point_svars[PPCZ_SVAR_VISCOUS_DAMAGE]};
        struct uel_cohesive_response r;
        if (uel_cohesive_law_evaluate(e.m, p.separation, &start, call->dtime, &r) != UEL_OK) {
            snprintf(why, why_size,
                     "mixed-mode softening snaps back at integration point %d: raise the "
                     "penalty stiffness or the fracture energies", ip + 1);
            return UEL_FATAL;
        }
        add_energy(&e, &p, &start, &r, &s);
        add_mechanical_rows(&e, &p, &r, &s);
        add_flow_rows(&e, &p, &s);

        point_svars[PPCZ_SVAR_DAMAGE] = r.state.damage;
        point_svars[PPCZ_SVAR_MAX_SEPARATION] = r.state.max_separation;
        point_svars[PPCZ_SVAR_VISCOUS_DAMAGE] = r.state.viscous_damage;
        point_svars[PPCZ_SVAR_OPENING] = p.separation[0];
    }

    for (int i = 0; i < nd; i++)
        if (!isfinite(s.internal[i])) {
            snprintf(why, why_size, "non-finite residual in row %d", i + 1);
            return UEL_CUTBACK;
        }
    if (call->want_residual)
        for (int i = 0; i < nd; i++)
            rhs[i] = -s.internal[i];
    if (call->want_jacobian)
        memcpy(amatrx, s.k, sizeof(double) * (size_t)(nd * nd));
    /* Dissipation = work done on the springs minus what they store now. */
    energy[PPCZ_ENERGY_DISSIPATED] += s.work_increment - (s.elastic_energy - s.elastic_old);
    energy[PPCZ_ENERGY_ELASTIC] = s.elastic_energy;
    return UEL_OK;
}
