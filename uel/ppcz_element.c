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
/* The jump operator factors into a corner weight and a frame vector:
 *     d separation[i] / d u(corner c, direction d) = shape[c] R[i][d],
 * shape = (-N1, -N2, N2, N1) for nodes 1-4 (the bottom face enters the jump
 * negatively) and R[0], R[1] the normal and tangent.  N1, N2 are also the
 * p_f shape functions, so every Jacobian block is a sum over the points of
 * ds N_a N_b times a small factor: the element keeps those sums and writes
 * AMATRX once, instead of adding 8 x 8 products at each point. */
static const int corner_end[4] = {0, 1, 1, 0};       /* which of N1, N2 */
static const double corner_sign[4] = {-1, -1, 1, 1}; /* bottom -, top + */

static void shape_at(double xi, double shape[4])
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    shape[0] = -n1;
    shape[1] = -n2;
    shape[2] = n2;
    shape[3] = n1;
}

/* The face jumps u_top - u_bottom at the two node pairs (1-4 and 2-3), formed
 * pair by pair, so a rigid motion gives exactly zero: round-off in the
 * displacements is not multiplied by the penalty stiffness. */
static void end_jumps_of(const struct dof_layout *l, const double *u, double jump[2][2])
{
    for (int d = 0; d < 2; d++) {
        jump[0][d] = u[l->displacement[3][d]] - u[l->displacement[0][d]];
        jump[1][d] = u[l->displacement[2][d]] - u[l->displacement[1][d]];
    }
}

/* Normal and shear separation at xi from the end jumps. */
static void separation_of(const double jump[2][2], const struct midplane *g, double xi,
                          double separation[2])
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    double at[2];
    for (int d = 0; d < 2; d++)
        at[d] = n1 * jump[0][d] + n2 * jump[1][d];
    separation[0] = g->normal[0] * at[0] + g->normal[1] * at[1];
    separation[1] = g->tangent[0] * at[0] + g->tangent[1] * at[1];
}

/* The element's mean open width <delta_n> over its integration points and its
 * derivative by U.  As the width of the whole flow channel it keeps a tip
 * element, open at one end and shut at the other, from conducting as if it
 * were half open: a per-point conductance gives it (w1^3 + w2^3)/2. */
static double mean_opening(const struct dof_layout *l, const struct midplane *g, const double *xi,
                           int npoints, const double jump[2][2], int nd, double *d_mean)
{
    double mean = 0.0;
    for (int k = 0; k < nd; k++)
        d_mean[k] = 0.0;
    for (int ip = 0; ip < npoints; ip++) {
        double separation[2], shape[4];
        separation_of(jump, g, xi[ip], separation);
        if (separation[0] <= 0)
            continue;
        shape_at(xi[ip], shape);
        mean += separation[0] / npoints;
        for (int c = 0; c < 4; c++)
            for (int d = 0; d < 2; d++)
                d_mean[l->displacement[c][d]] += shape[c] * g->normal[d] / npoints;
    }
    return mean;
}

/* What stays fixed over the integration points of one call. */
struct element_frame {
    const struct uel_material *m;
    const struct uel_element_call *call;
    struct dof_layout l;
    struct midplane g;
    double jump[2][2], jump_old[2][2]; /* face jumps at the node pairs, of U and U - DU */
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
    double separation[2], separation_old[2];
    double pf;                  /* p_f at the point */
};

/* The element's sums: internal vector, the Jacobian's factors (see
 * corner_end) and the energy bookkeeping.  Indices a, b are ends (N1, N2),
 * d, e directions x, y, f, h the p_f nodes 5, 6. */
struct element_sums {
    int nd;
    double internal[MAX_DOF];
    double end_force[2][2];       /* [a][d]: ds N_a (R^T (traction - p_f e_n))[d] */
    double stiffness[2][2][2][2]; /* [a][b][d][e]: ds N_a N_b (R^T T R)[d][e] */
    double mass[2][2];            /* ds N_a N_b */
    double opening[2][2];         /* [f][a]: flow row f by the opening's weight N_a */
    double channel[2];            /* flow row f by the element's mean opening */
    double fluid[2][2];           /* flow row f by p_f at node h */
    double elastic_energy, work_increment, elastic_old;
};

static void point_at(const struct element_frame *e, double xi, double weight,
                     struct element_point *p)
{
    const double n1 = 0.5 * (1 - xi), n2 = 0.5 * (1 + xi);
    p->psi[0] = n1;
    p->psi[1] = n2;
    p->ds = weight * 0.5 * e->g.length * e->m->thickness;
    separation_of(e->jump, &e->g, xi, p->separation);
    separation_of(e->jump_old, &e->g, xi, p->separation_old);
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

/* Mechanical rows: faces carry traction - p_f (normal).  The point adds to
 * the end sums only; the corners' rows are written from them once (see
 * finish_sums).  Every sum is symmetric in the ends a, b, so
 * only a <= b is kept. */
static void add_mechanical_rows(const struct element_frame *e, const struct element_point *p,
                                const struct uel_cohesive_response *r, struct element_sums *s)
{
    const double ds = p->ds, *psi = p->psi;
    const double *n = e->g.normal, *t = e->g.tangent;
    const double face_traction[2] = {r->traction[0] - p->pf, r->traction[1]};
    for (int d = 0; d < 2; d++) {
        const double force = n[d] * face_traction[0] + t[d] * face_traction[1];
        for (int a = 0; a < 2; a++)
            s->end_force[a][d] += ds * psi[a] * force;
    }
    /* The point's tangent in x, y directions: R^T T R, R = (n; t). */
    const double (*T)[2] = r->tangent;
    double global[2][2];
    for (int d = 0; d < 2; d++)
        for (int f = 0; f < 2; f++)
            global[d][f] = n[d] * (T[0][0] * n[f] + T[0][1] * t[f]) +
                           t[d] * (T[1][0] * n[f] + T[1][1] * t[f]);
    for (int a = 0; a < 2; a++)
        for (int b = a; b < 2; b++) {
            const double w = ds * psi[a] * psi[b];
            s->mass[a][b] += w;
            for (int d = 0; d < 2; d++)
                for (int f = 0; f < 2; f++)
                    s->stiffness[a][b][d][f] += w * global[d][f];
        }
}

/* After the points: the corners' displacement rows of the internal vector
 * from the end sums (d separation / d u(corner c) = corner_sign[c] N_end(c) R),
 * and the b < a halves of the symmetric sums. */
static void finish_sums(const struct element_frame *e, struct element_sums *s)
{
    for (int c = 0; c < 4; c++)
        for (int d = 0; d < 2; d++)
            s->internal[e->l.displacement[c][d]] = corner_sign[c] * s->end_force[corner_end[c]][d];
    s->mass[1][0] = s->mass[0][1];
    for (int d = 0; d < 2; d++)
        for (int f = 0; f < 2; f++)
            s->stiffness[1][0][d][f] = s->stiffness[0][1][d][f];
}

/* The leaked volume arrives at the faces' corner pore-pressure nodes
 * (14-dof form): the leak-off terms of the corners' flow rows. */
static void add_leakoff_to_corners(const struct element_frame *e, const struct element_point *p,
                                   double leak_top, double leak_bottom, struct element_sums *s)
{
    const struct dof_layout *l = &e->l;
    const double ds = p->ds, *psi = p->psi;
    const int top[2] = {l->pore_pressure[3], l->pore_pressure[2]};
    const int bottom[2] = {l->pore_pressure[0], l->pore_pressure[1]};
    for (int c = 0; c < 2; c++) {
        s->internal[top[c]] -= ds * psi[c] * leak_top;
        s->internal[bottom[c]] -= ds * psi[c] * leak_bottom;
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
    /* The conductance's opening: this point's, or the element's (d_channel). */
    const double d_point_width = e->element_channel ? 0.0 : q.d_width * d_open;

    for (int f = 0; f < 2; f++) {
        s->internal[l->fluid[f]] +=
            ds * (psi[f] * (storage_rate + leak_top + leak_bottom) - dpsi_ds[f] * q.flux);
        for (int a = 0; a < 2; a++)
            s->opening[f][a] +=
                ds * psi[a] * (psi[f] * e->rate_factor - dpsi_ds[f] * d_point_width);
        if (e->element_channel)
            s->channel[f] += ds * dpsi_ds[f] * q.d_width;
        for (int h = 0; h < 2; h++)
            s->fluid[f][h] += ds * (psi[f] * (m->leakoff_top + m->leakoff_bottom) * psi[h] -
                                    dpsi_ds[f] * q.d_gradient * dpsi_ds[h]);
    }
    if (l->pore_pressure[0] >= 0)
        add_leakoff_to_corners(e, p, leak_top, leak_bottom, s);
}

/* The corners' pore-pressure rows and columns (14-dof form): leak-off only. */
static void write_leakoff_jacobian(const struct element_frame *e, const struct element_sums *s,
                                   double *amatrx)
{
    const int nd = s->nd;
    const struct dof_layout *l = &e->l;
    const double ct = e->m->leakoff_top, cb = e->m->leakoff_bottom;
    const int top[2] = {l->pore_pressure[3], l->pore_pressure[2]};
    const int bottom[2] = {l->pore_pressure[0], l->pore_pressure[1]};
#define AT(i, j) amatrx[(i) + (size_t)(j) * (size_t)nd]
    for (int c = 0; c < 2; c++)
        for (int h = 0; h < 2; h++) {
            AT(top[c], l->fluid[h]) = -ct * s->mass[c][h];
            AT(bottom[c], l->fluid[h]) = -cb * s->mass[c][h];
            AT(top[c], top[h]) = ct * s->mass[c][h];
            AT(bottom[c], bottom[h]) = cb * s->mass[c][h];
            AT(l->fluid[h], top[c]) = -ct * s->mass[h][c];
            AT(l->fluid[h], bottom[c]) = -cb * s->mass[h][c];
        }
#undef AT
}

/* AMATRX from the sums, column by column, for a form with `per_corner`
 * dofs at each corner node (3 or 2, a constant at each call site so the
 * index arithmetic folds).  Every entry it does not name is zero, as uel_
 * handed it over. */
static inline void write_jacobian_form(const struct element_frame *e, const struct element_sums *s,
                                       double *amatrx, const int per_corner)
{
    const int nd = 4 * per_corner + 2, fluid = 4 * per_corner;
    const double *normal = e->g.normal;
    for (int c2 = 0; c2 < 4; c2++)
        for (int d2 = 0; d2 < 2; d2++) {
            const int column = per_corner * c2 + d2, b = corner_end[c2];
            double *col = amatrx + (size_t)nd * (size_t)column;
            for (int c = 0; c < 4; c++) {
                const double sign = corner_sign[c] * corner_sign[c2];
                for (int d = 0; d < 2; d++)
                    col[per_corner * c + d] = sign * s->stiffness[corner_end[c]][b][d][d2];
            }
            for (int f = 0; f < 2; f++) {
                col[fluid + f] = corner_sign[c2] * normal[d2] * s->opening[f][b];
                if (e->element_channel)
                    col[fluid + f] -= s->channel[f] * e->d_channel[column];
            }
        }
    for (int h = 0; h < 2; h++) {
        double *col = amatrx + (size_t)nd * (size_t)(fluid + h);
        for (int c = 0; c < 4; c++)
            for (int d = 0; d < 2; d++)
                col[per_corner * c + d] = -corner_sign[c] * normal[d] * s->mass[corner_end[c]][h];
        for (int f = 0; f < 2; f++)
            col[fluid + f] = s->fluid[f][h];
    }
}

static void write_jacobian(const struct element_frame *e, const struct element_sums *s,
                           double *amatrx)
{
    if (s->nd == 14) {
        write_jacobian_form(e, s, amatrx, 3);
        write_leakoff_jacobian(e, s, amatrx);
    } else {
        write_jacobian_form(e, s, amatrx, 2);
    }
}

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
    double u_old[MAX_DOF]; /* start-of-increment values, U - DU */
    for (int i = 0; i < nd; i++)
        u_old[i] = call->u[i] - call->du[i];
    end_jumps_of(&e->l, call->u, e->jump);
    end_jumps_of(&e->l, u_old, e->jump_old);
    e->pf5 = call->u[e->l.fluid[0]];
    e->pf6 = call->u[e->l.fluid[1]];
    e->gradient = (e->pf6 - e->pf5) / e->g.length;
    e->dpsi_ds[0] = -1.0 / e->g.length;
    e->dpsi_ds[1] = 1.0 / e->g.length;
    e->rate_factor = call->transient && call->dtime > 0 ? 1.0 / call->dtime : 0.0;
    e->element_channel = e->m->conductance == PPCZ_CONDUCTANCE_ELEMENT;
    e->channel = e->element_channel
                     ? mean_opening(&e->l, &e->g, xi, npoints, e->jump, nd, e->d_channel)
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
    finish_sums(&e, &s);

    if (!uel_all_finite(s.internal, nd))
        for (int i = 0; i < nd; i++)
            if (!isfinite(s.internal[i])) {
                snprintf(why, why_size, "non-finite residual in row %d", i + 1);
                return UEL_CUTBACK;
            }
    if (call->want_residual)
        for (int i = 0; i < nd; i++)
            rhs[i] = -s.internal[i];
    if (call->want_jacobian)
        write_jacobian(&e, &s, amatrx);
    /* Dissipation = work done on the springs minus what they store now. */
    energy[PPCZ_ENERGY_DISSIPATED] += s.work_increment - (s.elastic_energy - s.elastic_old);
    energy[PPCZ_ENERGY_ELASTIC] = s.elastic_energy;
    return UEL_OK;
}
