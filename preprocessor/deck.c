/* deck.c: the Abaqus-format deck, in the keyword subset ppcz-run reads
 * (docs/preprocessor.md lists what each block is for).  Units are SI; the
 * permeability is written as Abaqus wants it, k = kappa gamma_w / mu_pore in
 * m/s with SPECIFIC = gamma_w, and the porosity n as the void ratio n/(1-n).
 * PROPS and JPROPS are written through the indices of uel/ppcz_uel.h, set
 * names through common/ppcz_deck_names.h.  The deck is written to a
 * temporary file in the target's directory and renamed at the end, so a
 * failed run never leaves a deck that looks done. */
#include "prep_internal.h"
#include "ppcz_alloc.h"
#include "ppcz_deck_names.h"
#include "ppcz_error.h"
#include "ppcz_path.h"
#include "ppcz_uel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* JPROPS written when the scene asks for a scheme (ppcz_uel.h has no count). */

static const char *class_elset[PPCZ_COH_CLASSES] = {
    PPCZ_ELSET_COH_MATRIX, PPCZ_ELSET_COH_GRAVEL, PPCZ_ELSET_COH_INTERFACE};
static const char *class_title[PPCZ_COH_CLASSES] = {"matrix-matrix", "gravel-gravel",
                                                    "matrix-gravel interface"};
/* by enum ppcz_prep_phase */
static const char *phase_elset[2] = {PPCZ_ELSET_MATRIX, PPCZ_ELSET_GRAVEL};
static const char *phase_nset[2] = {PPCZ_NSET_MATRIX_NODES, PPCZ_NSET_GRAVEL_NODES};

/* Dmax at which a broken element, stretched to its final separation delta_f,
 * still carries `residual` of its strength: (1 - Dmax) K delta_f = residual t0.
 * With r = delta_0 / delta_f = t0^2 / (2 K Gc) that is 1 - Dmax = residual r,
 * so the residual stiffness (1 - Dmax) K = residual t0^2 / (2 Gc) does not
 * depend on the penalty.  A fixed Dmax would leave (1 - Dmax) K growing with
 * K: at 10^4 E/h and Dmax 0.9999 a broken element kept 92 % of its strength
 * and the demo's peak pressure went from 32 to 81 MPa (docs/reliability.md).
 * The smaller of the two modes' r keeps both residuals within the bound. */
static double residual_damage_cap(double residual, const double p[PPCZ_PROP_MAX_COUNT])
{
    double r1 = p[PPCZ_PROP_TN0] * p[PPCZ_PROP_TN0] / (2 * p[PPCZ_PROP_KN] * p[PPCZ_PROP_GIC]);
    double r2 = p[PPCZ_PROP_TS0] * p[PPCZ_PROP_TS0] / (2 * p[PPCZ_PROP_KS] * p[PPCZ_PROP_GIIC]);
    return 1 - residual * fmin(fmin(r1, r2), 1.0); /* residual <= 0.1 (scene.c): Dmax >= 0.9 */
}

void ppcz_prep_cohesive_properties(const struct ppcz_prep_scene *s, int cls, double h,
                                   double p[PPCZ_PROP_MAX_COUNT])
{
    double tn0, ts0, g1, g2, modulus;
    if (cls == PPCZ_COH_MATRIX) {
        tn0 = s->matrix.tensile_strength; ts0 = s->matrix.shear_strength;
        g1 = s->matrix.mode_I_energy; g2 = s->matrix.mode_II_energy;
        modulus = s->matrix.young_modulus;
    } else if (cls == PPCZ_COH_GRAVEL) {
        tn0 = s->gravel.tensile_strength; ts0 = s->gravel.shear_strength;
        g1 = s->gravel.mode_I_energy; g2 = s->gravel.mode_II_energy;
        modulus = s->gravel.young_modulus;
    } else {
        tn0 = s->interface.tensile_strength; ts0 = s->interface.shear_strength;
        g1 = s->interface.mode_I_energy; g2 = s->interface.mode_II_energy;
        /* the stiffer side: the added compliance stays small on both */
        modulus = fmax(s->matrix.young_modulus, s->gravel.young_modulus);
    }
    double kn = s->penalty_rule == PPCZ_PENALTY_FIXED ? s->penalty_stiffness
                                                       : s->penalty_factor * modulus / h;
    p[PPCZ_PROP_KN] = kn;
    p[PPCZ_PROP_KS] = s->shear_penalty_ratio * kn;
    p[PPCZ_PROP_TN0] = tn0;
    p[PPCZ_PROP_TS0] = ts0;
    p[PPCZ_PROP_GIC] = g1;
    p[PPCZ_PROP_GIIC] = g2;
    p[PPCZ_PROP_BK_ETA] = s->bk_eta;
    p[PPCZ_PROP_MU] = s->viscosity;
    p[PPCZ_PROP_N_POWER] = s->power_law_index;
    p[PPCZ_PROP_CT] = s->leakoff;
    p[PPCZ_PROP_CB] = s->leakoff;
    p[PPCZ_PROP_GAP0] = s->initial_gap;
    p[PPCZ_PROP_ZETA] = s->viscous_regularization;
    p[PPCZ_PROP_THICK] = s->thickness;
    p[PPCZ_PROP_P_FAR] = s->pore_pressure;
    p[PPCZ_PROP_DMAX] = s->max_damage > 0 ? s->max_damage
                                          : residual_damage_cap(s->residual_traction, p);
}

/* What every writer needs; the counts are those of the model. */
struct deck {
    FILE *f;
    const char *path;           /* the deck's final name, for messages */
    const struct ppcz_prep_scene *s;
    const struct ppcz_prep_model *m;
    const struct ppcz_prep_deck_info *info;
    int *quad_id;               /* deck number of each quad */
    int phase_count[2];         /* quads of each enum ppcz_prep_phase */
    int poro;                   /* CPE4P bulk (14-dof form) */
    int well;                   /* the well fluid elements on the wellbore wall */
    int outlet;                 /* a FRACTURE_OUTLET set */
    int native;                 /* COH2D4P and Abaqus's cohesive keywords (deck_native.c) */
};

/* The cohesive elements' type name in *ELEMENT. */
static const char *cohesive_type(const struct deck *d)
{
    return d->native ? "COH2D4P" : "U1";
}

/* A writer's status: the stream's error, if any, with the deck named. */
static int written(const struct deck *d)
{
    PPCZ_CHECK(!ferror(d->f), PPCZ_ERR_IO, "%s: write failed (disk full?)", d->path);
    return 0;
}

struct writer {
    FILE *f;
    int count; /* items on the current line */
};

static void list_item(struct writer *w, int id)
{
    fprintf(w->f, w->count == 0 ? "%d" : ", %d", id);
    if (++w->count == 16) {
        fputc('\n', w->f);
        w->count = 0;
    }
}

static void list_end(struct writer *w)
{
    if (w->count)
        fputc('\n', w->f);
    w->count = 0;
}

static void write_nset_flag(FILE *f, const struct ppcz_prep_model *m, const char *name, int flags)
{
    struct writer w = {f, 0};
    fprintf(f, "*NSET, NSET=%s\n", name);
    for (int v = 0; v < m->bulk_node_count; v++)
        if (m->boundary_flags[v] & flags)
            list_item(&w, v + 1);
    list_end(&w);
}

/* A fracture-fluid node on the outer boundary (not the injection node):
 * where a fracture reaching a face vents. */
static int is_fracture_outlet(const struct ppcz_prep_model *m, int v)
{
    return v >= m->bulk_node_count && m->boundary_flags[v] != 0 && v != m->injection_node;
}

static int fracture_outlet_count(const struct ppcz_prep_model *m)
{
    int count = 0;
    for (int v = m->bulk_node_count; v < m->node_count; v++)
        count += is_fracture_outlet(m, v);
    return count;
}

/* Whether the deck gets the well fluid elements on the wellbore wall. */
static int has_well_fluid(const struct ppcz_prep_model *m)
{
    return m->wall_face_count > 0 && m->injection_node >= 0;
}

static void write_header(FILE *f, const struct ppcz_prep_scene *s, const struct ppcz_prep_model *m,
                         const struct ppcz_prep_deck_info *info)
{
    int phase_count[2] = {0, 0};
    for (int q = 0; q < m->quad_count; q++)
        phase_count[m->phase[q]]++;
    fprintf(f, "** ppcz-prep deck: %s\n", s->name);
    fprintf(f, "** scene: %s\n", info->scene_path ? info->scene_path : "(none)");
    if (info->geometry_path)
        fprintf(f, "** geometry: %s\n", info->geometry_path);
    else
        fprintf(f, "** mesh: %s, size %g m; seed %llu\n",
                s->mesh_method == PPCZ_MESH_CONFORMING ? "conforming (gmsh)"
                : s->wellbore_diameter > 0 && s->wellbore_mesh == PPCZ_WELLBORE_ROUND
                    ? "structured, round wellbore"
                    : "structured",
                s->mesh_size, (unsigned long long)s->seed);
    if (info->packing) {
        const struct ppcz_prep_packing *p = info->packing;
        char target[48] = "a count asked"; /* target_fraction is 0 then */
        if (p->target_fraction > 0)
            snprintf(target, sizeof target, "target %.4f", p->target_fraction);
        fprintf(f, "** gravels: %d, area fraction %.4f (%s), max deviation from the grading "
                "%.2f points\n", p->count, p->achieved_fraction, target,
                100 * p->max_grading_deviation);
        for (int c = 0; c < s->class_count; c++)
            fprintf(f, "**   class %d, %g-%g mm: %d gravels, %.4f of the specimen\n", c + 1,
                    1e3 * s->class_min[c], 1e3 * s->class_max[c], p->per_class[c],
                    p->class_area[c] / p->specimen_area);
    }
    fprintf(f, "** nodes: %d (bulk %d, fracture-fluid %d)", m->node_count, m->bulk_node_count,
            m->node_count - m->bulk_node_count);
    /* the solver counts their (fixed) dofs too, 3 a node */
    if (has_well_fluid(m))
        fprintf(f, "; and %d fixed ghost nodes of the wellbore", 2 * m->wall_face_count);
    fputc('\n', f);
    fprintf(f, "** quads: %d (matrix %d, gravel %d); interior edges %d\n", m->quad_count,
            phase_count[0], phase_count[1], m->interior_edge_count);
    fprintf(f, "** cohesive elements: %d (matrix %d, gravel %d, interface %d)\n", m->cohesive_count,
            m->class_count[0], m->class_count[1], m->class_count[2]);
    if (info->mesh)
        fprintf(f, "** mesh quality: scaled Jacobian min %.3f mean %.3f; aspect ratio max %.2f; "
                "edges %.4g-%.4g m\n", info->mesh->min_quality, info->mesh->mean_quality,
                info->mesh->max_aspect, info->mesh->min_edge, info->mesh->max_edge);
    fprintf(f, "** element form: %d dof (bulk %s); injection node %d\n", s->element_form,
            s->element_form == 14 ? "CPE4P" : "CPE4", m->injection_node + 1);
    if (info->native)
        fputs("** deck format: native (COH2D4P with Abaqus's cohesive keywords)\n", f);
    if (s->fracture_outlet)
        fprintf(f, "** fracture outlet: %d fracture-fluid nodes on the outer boundary held at "
                "%g Pa\n", fracture_outlet_count(m), s->pore_pressure);
}

/* The wellbore's centre and radius, as deck parameters (ppcz_deck_names.h):
 * ppcz-run copies them into the results, where ppcz-post finds the well. */
static int write_parameters(const struct deck *d)
{
    const struct ppcz_prep_scene *s = d->s;
    if (s->wellbore_diameter <= 0)
        return 0;
    fprintf(d->f, "*PARAMETER\n%s = %.10g\n%s = %.10g\n%s = %.10g\n", PPCZ_PARAM_WELLBORE_X,
            s->wellbore_x, PPCZ_PARAM_WELLBORE_Y, s->wellbore_y, PPCZ_PARAM_WELLBORE_RADIUS,
            0.5 * s->wellbore_diameter);
    return written(d);
}

/* The model's nodes, then the fixed ghost nodes of the well fluid elements. */
static int write_nodes(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    const int n = m->node_count;
    fputs("*NODE\n", d->f);
    for (int v = 0; v < n; v++)
        fprintf(d->f, "%d, %.12g, %.12g\n", v + 1, m->xy[2 * v], m->xy[2 * v + 1]);
    if (d->well) {
        fputs("** ghost nodes of the wellbore fluid elements (fixed)\n", d->f);
        for (int i = 0; i < m->wall_face_count; i++) {
            const int *v = &m->quad[4 * m->wall_face[2 * i]];
            int k = m->wall_face[2 * i + 1];
            const double *a = &m->xy[2 * v[k]], *b = &m->xy[2 * v[(k + 1) % 4]];
            fprintf(d->f, "%d, %.12g, %.12g\n%d, %.12g, %.12g\n", n + 2 * i + 1, a[0], a[1],
                    n + 2 * i + 2, b[0], b[1]);
        }
    }
    return written(d);
}

/* The quads, phase by phase; *next_id is the last element number used. */
static int write_bulk_elements(const struct deck *d, int *next_id)
{
    const struct ppcz_prep_model *m = d->m;
    for (int ph = 0; ph < 2; ph++) {
        if (d->phase_count[ph] == 0)
            continue; /* an empty set would be an error in Abaqus */
        fprintf(d->f, "*ELEMENT, TYPE=%s, ELSET=%s\n", d->poro ? "CPE4P" : "CPE4", phase_elset[ph]);
        for (int q = 0; q < m->quad_count; q++)
            if (m->phase[q] == ph) {
                const int *v = &m->quad[4 * q];
                d->quad_id[q] = ++*next_id;
                fprintf(d->f, "%d, %d, %d, %d, %d\n", *next_id, v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
            }
    }
    return written(d);
}

/* JPROPS of the PPCZ type (docs/uel.md): written only when the scene asks
 * for other than the element's defaults, so default decks stay unchanged. */
static int element_scheme_set(const struct ppcz_prep_scene *s)
{
    return s->integration != 0 || s->conductance != 0;
}

/* The user element's definition: its nodes, the PROPS and SVARS of ppcz_uel.h;
 * active dofs 1, 2 (and 8, pore pressure) at the corners, 8 at the middle. */
static int write_user_element(const struct deck *d)
{
    if (d->native)
        return 0;
    fprintf(d->f, "*USER ELEMENT, NODES=%d, TYPE=U1, PROPERTIES=%d, COORDINATES=2, VARIABLES=%d, "
                  "UNSYMM", PPCZ_UEL_NODES, PPCZ_PROP_MAX_COUNT, PPCZ_SVARS_COUNT);
    if (element_scheme_set(d->s))
        fprintf(d->f, ", I PROPERTIES=%d", PPCZ_JPROP_COUNT);
    fprintf(d->f, "\n%s\n5, 8\n", d->poro ? "1, 2, 8" : "1, 2");
    return written(d);
}

/* The PPCZ elements, one elset per class. */
static int write_cohesive_elements(const struct deck *d, int *next_id)
{
    const struct ppcz_prep_model *m = d->m;
    for (int cls = 0; cls < PPCZ_COH_CLASSES; cls++) {
        if (m->class_count[cls] == 0)
            continue;
        fprintf(d->f, "** %s cohesive elements: %d\n*ELEMENT, TYPE=%s, ELSET=%s\n",
                class_title[cls], m->class_count[cls], cohesive_type(d), class_elset[cls]);
        for (int e = 0; e < m->cohesive_count; e++)
            if (m->cohesive_class[e] == cls) {
                const int *v = &m->cohesive[6 * e];
                fprintf(d->f, "%d, %d, %d, %d, %d, %d, %d\n", ++*next_id, v[0] + 1, v[1] + 1,
                        v[2] + 1, v[3] + 1, v[4] + 1, v[5] + 1);
            }
    }
    return written(d);
}

/* A property in 10 significant digits, and its distance to 1 too:
 * Dmax = 1 - 2e-8 must keep its 1 - Dmax (deck_native.c writes through it too). */
void ppcz_prep_write_property(FILE *f, double v, const char *end)
{
    char text[40];
    int digits = 10;
    do
        snprintf(text, sizeof text, "%.*g", digits, v);
    while (fabs(strtod(text, NULL) - v) > 1e-9 * fmin(fabs(v), fabs(1 - v)) && ++digits < 17);
    fprintf(f, "%s%s", text, end);
}

/* One *UEL PROPERTY: the PROPS, 8 a line, then the JPROPS if any. */
static void write_properties(FILE *f, const struct ppcz_prep_scene *s, const char *elset,
                             const double p[PPCZ_PROP_MAX_COUNT])
{
    fprintf(f, "*UEL PROPERTY, ELSET=%s\n", elset);
    for (int i = 0; i < PPCZ_PROP_MAX_COUNT; i++)
        ppcz_prep_write_property(f, p[i], i % 8 == 7 || i == PPCZ_PROP_MAX_COUNT - 1 ? "\n" : ", ");
    if (element_scheme_set(s)) {
        int jprops[PPCZ_JPROP_COUNT];
        jprops[PPCZ_JPROP_INTEGRATION] = s->integration ? PPCZ_INTEGRATION_NODAL
                                                        : PPCZ_INTEGRATION_GAUSS;
        jprops[PPCZ_JPROP_CONDUCTANCE] = s->conductance ? PPCZ_CONDUCTANCE_POINT
                                                        : PPCZ_CONDUCTANCE_ELEMENT;
        for (int i = 0; i < PPCZ_JPROP_COUNT; i++)
            fprintf(f, i == PPCZ_JPROP_COUNT - 1 ? "%d\n" : "%d, ", jprops[i]);
    }
}

/* One element set's properties: *UEL PROPERTY, or the native section. */
static void write_element_properties(const struct deck *d, const char *elset,
                                     const double p[PPCZ_PROP_MAX_COUNT])
{
    if (d->native)
        ppcz_prep_write_native_section(d->f, elset, p);
    else
        write_properties(d->f, d->s, elset, p);
}

/* The well: one PPCZ element on each wall face, between the quad's face
 * (top) and fixed ghost nodes (bottom), its fluid nodes the injection node.
 * The well fluid so pushes the wall at the injection pressure, and the
 * wall's motion is the well's storage. */
static int write_well_fluid(const struct deck *d, int *next_id)
{
    const struct ppcz_prep_model *m = d->m;
    if (!d->well)
        return 0;
    fprintf(d->f,
            "** wellbore fluid elements (the well, not fractures): %d\n"
            "*ELEMENT, TYPE=%s, ELSET=%s\n",
            m->wall_face_count, cohesive_type(d), PPCZ_ELSET_COH_WELLBORE);
    for (int i = 0; i < m->wall_face_count; i++) {
        const int *v = &m->quad[4 * m->wall_face[2 * i]];
        int k = m->wall_face[2 * i + 1];
        int a = v[k] + 1, b = v[(k + 1) % 4] + 1, ghost = m->node_count + 2 * i + 1;
        int inj = m->injection_node + 1;
        fprintf(d->f, "%d, %d, %d, %d, %d, %d, %d\n", ++*next_id, ghost, ghost + 1, b, a, inj, inj);
    }
    /* Traction-free at once: negligible stiffness, strength and energy;
     * no leak-off (the wall's leak-off is the fractures'). */
    double p[PPCZ_PROP_MAX_COUNT];
    ppcz_prep_cohesive_properties(d->s, PPCZ_COH_MATRIX, m->mesh_size, p);
    p[PPCZ_PROP_KN] = p[PPCZ_PROP_KS] = 1.0;
    p[PPCZ_PROP_TN0] = p[PPCZ_PROP_TS0] = 1e-3;
    p[PPCZ_PROP_GIC] = p[PPCZ_PROP_GIIC] = 1e-6;
    p[PPCZ_PROP_CT] = p[PPCZ_PROP_CB] = 0.0;
    p[PPCZ_PROP_ZETA] = 0.0;
    p[PPCZ_PROP_DMAX] = 1.0;
    write_element_properties(d, PPCZ_ELSET_COH_WELLBORE, p);
    return written(d);
}

static int write_cohesive_properties(const struct deck *d)
{
    for (int cls = 0; cls < PPCZ_COH_CLASSES; cls++) {
        double p[PPCZ_PROP_MAX_COUNT];
        if (d->m->class_count[cls] == 0)
            continue;
        ppcz_prep_cohesive_properties(d->s, cls, d->m->mesh_size, p);
        if (!d->native)
            fputs("** Kn Ks tn0 ts0 GIc GIIc eta mu / n' ct cb g0 zeta thick p_far Dmax\n", d->f);
        write_element_properties(d, class_elset[cls], p);
    }
    return written(d);
}

/* Node sets by role: bulk and fracture fluid (ranges), the faces, the
 * injection node, the ghosts, the fracture outlet. */
static int write_node_sets(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    const int nb = m->bulk_node_count, n = m->node_count;
    FILE *f = d->f;
    fprintf(f, "*NSET, NSET=%s, GENERATE\n1, %d, 1\n", PPCZ_NSET_BULK, nb);
    if (n > nb)
        fprintf(f, "*NSET, NSET=%s, GENERATE\n%d, %d, 1\n", PPCZ_NSET_FRACTURE_FLUID, nb + 1, n);
    write_nset_flag(f, m, PPCZ_NSET_LEFT, PPCZ_ON_LEFT);
    write_nset_flag(f, m, PPCZ_NSET_RIGHT, PPCZ_ON_RIGHT);
    write_nset_flag(f, m, PPCZ_NSET_BOTTOM, PPCZ_ON_BOTTOM);
    write_nset_flag(f, m, PPCZ_NSET_TOP, PPCZ_ON_TOP);
    write_nset_flag(f, m, PPCZ_NSET_OUTER, PPCZ_ON_LEFT | PPCZ_ON_RIGHT | PPCZ_ON_BOTTOM | PPCZ_ON_TOP);
    if (m->injection_node >= 0)
        fprintf(f, "*NSET, NSET=%s\n%d\n", PPCZ_NSET_INJECTION, m->injection_node + 1);
    if (d->well)
        fprintf(f, "*NSET, NSET=%s, GENERATE\n%d, %d, 1\n", PPCZ_NSET_WELL_GHOSTS, n + 1,
                n + 2 * m->wall_face_count);
    if (d->outlet) {
        struct writer w = {f, 0};
        fprintf(f, "*NSET, NSET=%s\n", PPCZ_NSET_FRACTURE_OUTLET);
        for (int v = m->bulk_node_count; v < m->node_count; v++)
            if (is_fracture_outlet(m, v))
                list_item(&w, v + 1);
        list_end(&w);
    }
    return written(d);
}

/* The nodes of each phase, for the void ratio (14-dof form): a node is
 * gravel where every quad at it is gravel. */
static int write_phase_node_sets(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    const int nb = m->bulk_node_count;
    int status = 0;
    if (!d->poro)
        return 0;
    int *gravel_only = ppcz_malloc((size_t)(nb ? nb : 1) * sizeof(int));
    PPCZ_CHECK_GOTO(gravel_only, PPCZ_ERR_NOMEM, "%s: no memory for the node sets %s and %s (%d nodes)",
                    d->path, PPCZ_NSET_MATRIX_NODES, PPCZ_NSET_GRAVEL_NODES, nb);
    for (int v = 0; v < nb; v++)
        gravel_only[v] = -1;
    for (int q = 0; q < m->quad_count; q++)
        for (int k = 0; k < 4; k++) {
            int v = m->quad[4 * q + k];
            gravel_only[v] = (gravel_only[v] != 0) && m->phase[q] == PPCZ_PHASE_GRAVEL;
        }
    for (int ph = 0; ph < 2; ph++) {
        struct writer w = {d->f, 0};
        if (d->phase_count[ph] == 0)
            continue;
        fprintf(d->f, "*NSET, NSET=%s\n", phase_nset[ph]);
        for (int v = 0; v < nb; v++)
            if (gravel_only[v] == ph)
                list_item(&w, v + 1);
        list_end(&w);
    }
    PPCZ_CALL_GOTO(written(d));
done:
    free(gravel_only);
    return status;
}

static double void_ratio(double porosity) { return porosity / (1 - porosity); }

static void write_material(FILE *f, const struct ppcz_prep_scene *s, const char *name,
                           const struct ppcz_prep_material *mat)
{
    fprintf(f, "*SOLID SECTION, ELSET=%s, MATERIAL=%s\n%.10g\n", name, name, s->thickness);
    fprintf(f, "*MATERIAL, NAME=%s\n*ELASTIC\n%.10g, %.10g\n", name, mat->young_modulus,
            mat->poisson_ratio);
    if (s->element_form == 14) {
        double gamma = s->pore_fluid_density * s->gravity;
        fprintf(f, "*PERMEABILITY, SPECIFIC=%.10g\n%.10g\n", gamma,
                mat->permeability * gamma / s->pore_fluid_viscosity);
        if (s->grain_bulk_modulus > 0 || s->fluid_bulk_modulus > 0)
            fprintf(f, "*POROUS BULK MODULI\n%.10g, %.10g\n", s->grain_bulk_modulus,
                    s->fluid_bulk_modulus);
    }
}

static int write_materials(const struct deck *d)
{
    if (d->phase_count[PPCZ_PHASE_MATRIX])
        write_material(d->f, d->s, phase_elset[PPCZ_PHASE_MATRIX], &d->s->matrix);
    if (d->phase_count[PPCZ_PHASE_GRAVEL])
        write_material(d->f, d->s, phase_elset[PPCZ_PHASE_GRAVEL], &d->s->gravel);
    return written(d);
}

/* Initial stress, tension positive: effective for CPE4P, total for CPE4. */
/* The in-situ total stress from the far-field stresses (xx, yy, xy;
 * tension positive): sigma_H along its azimuth, sigma_h across it. */
static void in_situ_total_stress(const struct ppcz_prep_scene *s, double out[3])
{
    double c = cos(s->sigma_H_azimuth), sn = sin(s->sigma_H_azimuth);
    out[0] = -(s->sigma_H * c * c + s->sigma_h * sn * sn);
    out[1] = -(s->sigma_H * sn * sn + s->sigma_h * c * c);
    out[2] = -(s->sigma_H - s->sigma_h) * c * sn;
}

static void initial_stress(const struct ppcz_prep_scene *s, double nu, double out[4])
{
    double total[3];
    in_situ_total_stress(s, total);
    /* CPE4P carries the effective stress, CPE4 the total one */
    double shift = s->element_form == 14 ? s->pore_pressure : 0.0;
    out[0] = total[0] + shift;
    out[1] = total[1] + shift;
    out[2] = nu * (out[0] + out[1]); /* plane strain */
    out[3] = total[2];
}

/* In-situ total normal stress on face `face` (0-3: nodes k, k+1) of a quad,
 * as a pressure (compression positive): the wall load that keeps the drilled
 * specimen in equilibrium with its initial stress. */
static double in_situ_wall_pressure(const struct ppcz_prep_scene *s, const struct ppcz_prep_model *m,
                                    int quad, int face)
{
    const int *v = &m->quad[4 * quad];
    const double *a = &m->xy[2 * v[face]], *b = &m->xy[2 * v[(face + 1) % 4]];
    double area2 = 0;
    for (int k = 0; k < 4; k++) {
        const double *p = &m->xy[2 * v[k]], *q = &m->xy[2 * v[(k + 1) % 4]];
        area2 += p[0] * q[1] - q[0] * p[1];
    }
    double nx = b[1] - a[1], ny = -(b[0] - a[0]); /* outward for counter-clockwise */
    double length = hypot(nx, ny), sign = area2 > 0 ? 1.0 : -1.0;
    nx *= sign / length;
    ny *= sign / length;
    double total[3];
    in_situ_total_stress(s, total);
    return -(nx * nx * total[0] + 2 * nx * ny * total[2] + ny * ny * total[1]);
}

/* Pore pressure (bulk and fracture fluid), void ratio and stress at the start. */
static int write_initial_conditions(const struct deck *d)
{
    const struct ppcz_prep_scene *s = d->s;
    const struct ppcz_prep_model *m = d->m;
    FILE *f = d->f;
    if (d->poro)
        fprintf(f, "*INITIAL CONDITIONS, TYPE=PORE PRESSURE\n%s, %.10g\n", PPCZ_NSET_BULK,
                s->pore_pressure);
    if (m->node_count > m->bulk_node_count)
        fprintf(f, "*INITIAL CONDITIONS, TYPE=PORE PRESSURE\n%s, %.10g\n", PPCZ_NSET_FRACTURE_FLUID,
                s->pore_pressure);
    if (d->poro) {
        fputs("*INITIAL CONDITIONS, TYPE=RATIO\n", f);
        if (d->phase_count[PPCZ_PHASE_MATRIX])
            fprintf(f, "%s, %.10g\n", PPCZ_NSET_MATRIX_NODES, void_ratio(s->matrix.porosity));
        if (d->phase_count[PPCZ_PHASE_GRAVEL])
            fprintf(f, "%s, %.10g\n", PPCZ_NSET_GRAVEL_NODES, void_ratio(s->gravel.porosity));
    }
    fprintf(f, "** %s stress, tension positive\n*INITIAL CONDITIONS, TYPE=STRESS\n",
            d->poro ? "effective" : "total");
    for (int ph = 0; ph < 2; ph++) {
        double st[4];
        if (d->phase_count[ph] == 0)
            continue;
        initial_stress(s, ph ? s->gravel.poisson_ratio : s->matrix.poisson_ratio, st);
        fprintf(f, "%s, %.10g, %.10g, %.10g, %.10g\n", phase_elset[ph], st[0], st[1], st[2], st[3]);
    }
    return written(d);
}

/* The lowest bulk node on both sides of a corner, -1 if none. */
static int corner_node(const struct ppcz_prep_model *m, int sides)
{
    for (int v = 0; v < m->bulk_node_count; v++)
        if ((m->boundary_flags[v] & sides) == sides)
            return v;
    return -1;
}

/* The side a quad's face lies on: both its nodes on one face of the box
 * (a straight side, so the edge between them is on it too); 0 if none. */
static int outer_face_side(const struct ppcz_prep_model *m, int quad, int face)
{
    const int *v = &m->quad[4 * quad];
    return m->boundary_flags[v[face]] & m->boundary_flags[v[(face + 1) % 4]];
}

/* Traction on the faces: the specimen held against rigid motion by the
 * bottom-left corner (x and y) and the bottom-right one (y); the reactions
 * there stay zero while the face loads balance the initial stress. */
static int write_corner_pins(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    int left = corner_node(m, PPCZ_ON_LEFT | PPCZ_ON_BOTTOM), right = corner_node(m, PPCZ_ON_RIGHT | PPCZ_ON_BOTTOM);
    PPCZ_CHECK(left >= 0 && right >= 0, PPCZ_ERR_INPUT,
               "%s: traction on the faces pins the bottom corners, but the mesh has no node at the %s "
               "corner", ppcz_prep_scene_origin(d->s, "boundary", "mechanical"),
               left < 0 ? "bottom-left" : "bottom-right");
    fprintf(d->f, "%d, 1, 2\n%d, 2, 2\n", left + 1, right + 1);
    return 0;
}

/* Each outer face loaded by the in-situ total stress, so that the initial
 * state is in equilibrium, as with rollers. */
static int write_face_tractions(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    fputs("** outer faces held at the in-situ total stress\n*DLOAD\n", d->f);
    for (int q = 0; q < m->quad_count; q++)
        for (int k = 0; k < 4; k++)
            if (outer_face_side(m, q, k))
                fprintf(d->f, "%d, P%d, %.10g\n", d->quad_id[q], k + 1, in_situ_wall_pressure(d->s, m, q, k));
    return written(d);
}

/* The geostatic step: rollers on the four faces (or their in-situ traction),
 * the drained boundary, the outlet, the ghosts fixed, the wall held at the
 * in-situ stress. */
static int write_geostatic_step(const struct deck *d)
{
    const struct ppcz_prep_scene *s = d->s;
    const struct ppcz_prep_model *m = d->m;
    FILE *f = d->f;
    int traction = s->mechanical_boundary == PPCZ_BOUNDARY_TRACTION;
    fputs("*STEP, NAME=GEOSTATIC\n*GEOSTATIC\n*BOUNDARY\n", f);
    if (traction)
        PPCZ_CALL(write_corner_pins(d));
    else
        fprintf(f, "%s, 1, 1\n%s, 1, 1\n%s, 2, 2\n%s, 2, 2\n", PPCZ_NSET_LEFT, PPCZ_NSET_RIGHT,
                PPCZ_NSET_BOTTOM, PPCZ_NSET_TOP);
    if (d->poro && s->drained_boundary)
        fprintf(f, "%s, 8, 8, %.10g\n", PPCZ_NSET_OUTER, s->pore_pressure);
    /* held from the start, so a fracture reaching a face vents there */
    if (d->outlet)
        fprintf(f, "%s, 8, 8, %.10g\n", PPCZ_NSET_FRACTURE_OUTLET, s->pore_pressure);
    if (d->well) {
        fprintf(f, "%s, 1, 2\n", PPCZ_NSET_WELL_GHOSTS);
        if (d->poro)
            fprintf(f, "%s, 8, 8, %.10g\n", PPCZ_NSET_WELL_GHOSTS, s->pore_pressure);
    }
    if (m->wall_face_count > 0) {
        /* The well fluid elements push with the well pressure (p0 at first);
         * the wall load adds what the in-situ stress needs beyond it. */
        fprintf(f, "** wellbore wall held at the in-situ total stress%s\n*DLOAD\n",
                d->well ? " (with the well fluid's p0)" : "");
        for (int i = 0; i < m->wall_face_count; i++)
            fprintf(f, "%d, P%d, %.10g\n", d->quad_id[m->wall_face[2 * i]], m->wall_face[2 * i + 1] + 1,
                    in_situ_wall_pressure(s, m, m->wall_face[2 * i], m->wall_face[2 * i + 1]) -
                        (d->well ? s->pore_pressure : 0.0));
    }
    if (traction)
        PPCZ_CALL(write_face_tractions(d));
    fputs("*END STEP\n", f);
    return written(d);
}

/* The specimen is drilled in two steps: the geostatic step holds the
 * wellbore wall at the in-situ stress, so the initial state is in
 * equilibrium; the drilling step then lowers the wall load to the well
 * fluid pressure with automatic increments, so the stress concentration
 * (and any damage it causes around the hole) builds up gradually and a
 * cutback can mend a hard increment. */
static int write_drilling_step(const struct deck *d)
{
    const struct ppcz_prep_model *m = d->m;
    if (m->wall_face_count == 0)
        return 0;
    fprintf(d->f, "*STEP, NAME=DRILLING, INC=%d\n*SOILS\n0.1, 1, 1e-05, 0.25\n"
                  "** wellbore wall: %s\n*DLOAD\n", d->s->max_increments,
            d->well ? "only the well fluid, at the well pressure" : "the well fluid at p0");
    for (int i = 0; i < m->wall_face_count; i++)
        fprintf(d->f, "%d, P%d, %.10g\n", d->quad_id[m->wall_face[2 * i]], m->wall_face[2 * i + 1] + 1,
                d->well ? 0.0 : d->s->pore_pressure);
    fputs("*END STEP\n", d->f);
    return written(d);
}

/* The last step: the fracture fluid held at the injection pressure, or the
 * injection rate into the injection node. */
static int write_injection_step(const struct deck *d)
{
    const struct ppcz_prep_scene *s = d->s;
    const struct ppcz_prep_model *m = d->m;
    FILE *f = d->f;
    if (s->injection_mode == PPCZ_INJECT_PRESSURE) {
        fprintf(f, "*STEP, NAME=PRESSURE, INC=%d, AMPLITUDE=RAMP\n*STATIC\n%.10g, 1, %.10g, %.10g\n"
                   "*BOUNDARY\n%s, 8, 8, %.10g\n",
                s->max_increments, fmin(1.0, s->dt_initial / s->injection_duration),
                fmin(1.0, s->dt_min / s->injection_duration), fmin(1.0, s->dt_max / s->injection_duration),
                PPCZ_NSET_FRACTURE_FLUID, s->injection_pressure);
    } else {
        fprintf(f, "*STEP, NAME=INJECTION, INC=%d, AMPLITUDE=STEP\n*SOILS, CONSOLIDATION, UTOL=%.10g\n"
                   "%.10g, %.10g, %.10g, %.10g\n", s->max_increments, s->utol, s->dt_initial,
                s->injection_duration, s->dt_min, s->dt_max);
        if (m->injection_node >= 0)
            fprintf(f, "** injection: %.10g m^3/s into the model of thickness %g m\n*CFLOW\n%d, , %.10g\n",
                    s->injection_rate, s->thickness, m->injection_node + 1, s->injection_rate);
    }
    fprintf(f, "*OUTPUT, FIELD, FREQUENCY=%d\n*NODE OUTPUT\nU, POR\n", s->output_frequency);
    if (s->output_stress) /* the effective and total stress: the fracture's stress shadow */
        fprintf(f, "*ELEMENT OUTPUT\nS\n");
    fprintf(f, "*END STEP\n");
    return written(d);
}

static int write_body(struct deck *d)
{
    int id = 0; /* element numbers run on through bulk, cohesive and well elements */
    write_header(d->f, d->s, d->m, d->info);
    PPCZ_CALL(written(d));
    PPCZ_CALL(write_parameters(d));
    PPCZ_CALL(write_nodes(d));
    PPCZ_CALL(write_bulk_elements(d, &id));
    PPCZ_CALL(write_user_element(d));
    PPCZ_CALL(write_cohesive_elements(d, &id));
    PPCZ_CALL(write_well_fluid(d, &id));
    PPCZ_CALL(write_cohesive_properties(d));
    PPCZ_CALL(write_node_sets(d));
    PPCZ_CALL(write_phase_node_sets(d));
    PPCZ_CALL(write_materials(d));
    PPCZ_CALL(write_initial_conditions(d));
    PPCZ_CALL(write_geostatic_step(d));
    PPCZ_CALL(write_drilling_step(d));
    return write_injection_step(d);
}

int ppcz_prep_write_deck(const struct ppcz_prep_scene *s, const struct ppcz_prep_model *m,
                         const struct ppcz_prep_deck_info *info, const char *path)
{
    static char buffer[1 << 20];
    int status = 0, fd = -1;
    size_t len = strlen(path);
    char *tmp = ppcz_malloc(len + 16);
    int *quad_id = ppcz_malloc((size_t)(m->quad_count ? m->quad_count : 1) * sizeof(int));
    PPCZ_CHECK_GOTO(tmp && quad_id, PPCZ_ERR_NOMEM, "%s: no memory to write the deck", path);
    if (info->native)
        PPCZ_CALL_GOTO(ppcz_prep_native_check(s));
    PPCZ_CALL_GOTO(ppcz_path_check_output(path, "deck"));
    snprintf(tmp, len + 16, "%s.tmp.XXXXXX", path);
    fd = mkstemp(tmp);
    PPCZ_CHECK_GOTO(fd >= 0, PPCZ_ERR_IO, "%s: cannot create the deck (temporary %s)", path, tmp);
    fchmod(fd, 0644);
    FILE *f = fdopen(fd, "w");
    if (!f)
        close(fd);
    PPCZ_CHECK_GOTO(f, PPCZ_ERR_IO, "%s: cannot write the deck", path);
    setvbuf(f, buffer, _IOFBF, sizeof buffer);
    struct deck d = {.f = f, .path = path, .s = s, .m = m, .info = info, .quad_id = quad_id,
                     .poro = s->element_form == 14, .well = has_well_fluid(m),
                     .outlet = s->fracture_outlet && fracture_outlet_count(m) > 0,
                     .native = info->native};
    for (int q = 0; q < m->quad_count; q++)
        d.phase_count[m->phase[q]]++;
    status = write_body(&d);
    int bad = ferror(f);
    bad |= fclose(f) != 0;
    PPCZ_CALL_GOTO(status);
    PPCZ_CHECK_GOTO(!bad, PPCZ_ERR_IO, "%s: write failed (disk full?)", path);
    PPCZ_CHECK_GOTO(rename(tmp, path) == 0, PPCZ_ERR_IO,
                    "%s: cannot rename the finished deck into place", path);
done:
    if (status < 0 && fd >= 0)
        unlink(tmp);
    free(tmp);
    free(quad_id);
    return status;
}
