/* deck.c: the Abaqus-format deck, in the keyword subset ppcz-run reads
 * (docs/preprocessor.md lists what each block is for).  Units are SI; the
 * permeability is written as Abaqus wants it, k = kappa gamma_w / mu_pore in
 * m/s with SPECIFIC = gamma_w, and the porosity n as the void ratio n/(1-n).
 * The deck is written to a temporary file in the target's directory and
 * renamed at the end, so a failed run never leaves a deck that looks done. */
#include "ppcz_prep.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *class_elset[PPCZ_COH_CLASSES] = {"COH_MATRIX", "COH_GRAVEL", "COH_INTERFACE"};
static const char *class_title[PPCZ_COH_CLASSES] = {"matrix-matrix", "gravel-gravel",
                                                    "matrix-gravel interface"};

void ppcz_prep_cohesive_properties(const struct ppcz_prep_scene *s, int cls, double h, double p[16])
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
    double values[16] = {kn, s->shear_penalty_ratio * kn, tn0, ts0, g1, g2, s->bk_eta,
                         s->viscosity, s->power_law_index, s->leakoff, s->leakoff,
                         s->initial_gap, s->viscous_regularization, s->thickness,
                         s->pore_pressure, s->max_damage};
    memcpy(p, values, sizeof values);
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
                s->mesh_method == PPCZ_MESH_CONFORMING ? "conforming (gmsh)" : "structured",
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
    if (s->fracture_outlet)
        fprintf(f, "** fracture outlet: %d fracture-fluid nodes on the outer boundary held at "
                "%g Pa\n", fracture_outlet_count(m), s->pore_pressure);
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

/* JPROPS of the PPCZ type (docs/uel.md): written only when the scene asks
 * for other than the element's defaults, so default decks stay unchanged. */
static int element_scheme_set(const struct ppcz_prep_scene *s)
{
    return s->integration != 0 || s->conductance != 0;
}

/* The JPROPS line: integration rule, conductance rule. */
static void write_element_scheme(FILE *f, const struct ppcz_prep_scene *s)
{
    if (element_scheme_set(s))
        fprintf(f, "%d, %d\n", s->integration ? 1 : 2, s->conductance ? 2 : 1);
}

static void write_body(FILE *f, const struct ppcz_prep_scene *s, const struct ppcz_prep_model *m,
                       const struct ppcz_prep_deck_info *info, int *quad_id)
{
    const int nb = m->bulk_node_count, n = m->node_count;
    const int poro = s->element_form == 14;
    int phase_count[2] = {0, 0};
    for (int q = 0; q < m->quad_count; q++)
        phase_count[m->phase[q]]++;
    write_header(f, s, m, info);
    fputs("*NODE\n", f);
    for (int v = 0; v < n; v++)
        fprintf(f, "%d, %.12g, %.12g\n", v + 1, m->xy[2 * v], m->xy[2 * v + 1]);
    if (has_well_fluid(m)) {
        fputs("** ghost nodes of the wellbore fluid elements (fixed)\n", f);
        for (int i = 0; i < m->wall_face_count; i++) {
            const int *v = &m->quad[4 * m->wall_face[2 * i]];
            int k = m->wall_face[2 * i + 1];
            const double *a = &m->xy[2 * v[k]], *b = &m->xy[2 * v[(k + 1) % 4]];
            fprintf(f, "%d, %.12g, %.12g\n%d, %.12g, %.12g\n", n + 2 * i + 1, a[0], a[1],
                    n + 2 * i + 2, b[0], b[1]);
        }
    }
    int id = 0;
    const char *phase_name[2] = {"MATRIX", "GRAVEL"};
    for (int ph = 0; ph < 2; ph++) {
        if (phase_count[ph] == 0)
            continue; /* an empty set would be an error in Abaqus */
        fprintf(f, "*ELEMENT, TYPE=%s, ELSET=%s\n", poro ? "CPE4P" : "CPE4", phase_name[ph]);
        for (int q = 0; q < m->quad_count; q++)
            if (m->phase[q] == ph) {
                const int *v = &m->quad[4 * q];
                quad_id[q] = ++id;
                fprintf(f, "%d, %d, %d, %d, %d\n", id, v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
            }
    }
    fprintf(f, "*USER ELEMENT, NODES=6, TYPE=U1, PROPERTIES=16, COORDINATES=2, VARIABLES=8, "
               "UNSYMM%s\n%s\n5, 8\n", element_scheme_set(s) ? ", I PROPERTIES=2" : "",
            poro ? "1, 2, 8" : "1, 2");
    for (int cls = 0; cls < PPCZ_COH_CLASSES; cls++) {
        if (m->class_count[cls] == 0)
            continue;
        fprintf(f, "** %s cohesive elements: %d\n*ELEMENT, TYPE=U1, ELSET=%s\n", class_title[cls],
                m->class_count[cls], class_elset[cls]);
        for (int e = 0; e < m->cohesive_count; e++)
            if (m->cohesive_class[e] == cls) {
                const int *v = &m->cohesive[6 * e];
                fprintf(f, "%d, %d, %d, %d, %d, %d, %d\n", ++id, v[0] + 1, v[1] + 1, v[2] + 1,
                        v[3] + 1, v[4] + 1, v[5] + 1);
            }
    }
    if (has_well_fluid(m)) {
        /* The well: one PPCZ element on each wall face, between the quad's
         * face (top) and fixed ghost nodes (bottom), its fluid nodes the
         * injection node.  The well fluid so pushes the wall at the injection
         * pressure, and the wall's motion is the well's storage. */
        fprintf(f, "** wellbore fluid elements (the well, not fractures): %d\n"
                   "*ELEMENT, TYPE=U1, ELSET=COH_WELLBORE\n", m->wall_face_count);
        for (int i = 0; i < m->wall_face_count; i++) {
            const int *v = &m->quad[4 * m->wall_face[2 * i]];
            int k = m->wall_face[2 * i + 1];
            int a = v[k] + 1, b = v[(k + 1) % 4] + 1, ghost = n + 2 * i + 1;
            int inj = m->injection_node + 1;
            fprintf(f, "%d, %d, %d, %d, %d, %d, %d\n", ++id, ghost, ghost + 1, b, a, inj, inj);
        }
        /* Traction-free at once: negligible stiffness, strength and energy;
         * no leak-off (the wall's leak-off is the fractures'). */
        double p[16];
        ppcz_prep_cohesive_properties(s, PPCZ_COH_MATRIX, m->mesh_size, p);
        p[0] = p[1] = 1.0;
        p[2] = p[3] = 1e-3;
        p[4] = p[5] = 1e-6;
        p[9] = p[10] = 0.0;
        p[12] = 0.0;
        p[15] = 1.0;
        fputs("*UEL PROPERTY, ELSET=COH_WELLBORE\n", f);
        for (int i = 0; i < 16; i++)
            fprintf(f, i % 8 == 7 ? "%.10g\n" : "%.10g, ", p[i]);
        write_element_scheme(f, s);
    }
    for (int cls = 0; cls < PPCZ_COH_CLASSES; cls++) {
        double p[16];
        if (m->class_count[cls] == 0)
            continue;
        ppcz_prep_cohesive_properties(s, cls, m->mesh_size, p);
        fprintf(f, "** Kn Ks tn0 ts0 GIc GIIc eta mu / n' ct cb g0 zeta thick p_far Dmax\n"
                   "*UEL PROPERTY, ELSET=%s\n", class_elset[cls]);
        for (int i = 0; i < 16; i++)
            fprintf(f, i % 8 == 7 ? "%.10g\n" : "%.10g, ", p[i]);
        write_element_scheme(f, s);
    }
    fprintf(f, "*NSET, NSET=BULK_NODES, GENERATE\n1, %d, 1\n", nb);
    if (n > nb)
        fprintf(f, "*NSET, NSET=FRACTURE_FLUID, GENERATE\n%d, %d, 1\n", nb + 1, n);
    write_nset_flag(f, m, "LEFT", PPCZ_ON_LEFT);
    write_nset_flag(f, m, "RIGHT", PPCZ_ON_RIGHT);
    write_nset_flag(f, m, "BOTTOM", PPCZ_ON_BOTTOM);
    write_nset_flag(f, m, "TOP", PPCZ_ON_TOP);
    write_nset_flag(f, m, "OUTER", PPCZ_ON_LEFT | PPCZ_ON_RIGHT | PPCZ_ON_BOTTOM | PPCZ_ON_TOP);
    if (m->injection_node >= 0)
        fprintf(f, "*NSET, NSET=INJECTION\n%d\n", m->injection_node + 1);
    if (has_well_fluid(m))
        fprintf(f, "*NSET, NSET=WELL_GHOSTS, GENERATE\n%d, %d, 1\n", n + 1,
                n + 2 * m->wall_face_count);
    const int outlet = s->fracture_outlet && fracture_outlet_count(m) > 0;
    if (outlet) {
        struct writer w = {f, 0};
        fputs("*NSET, NSET=FRACTURE_OUTLET\n", f);
        for (int v = m->bulk_node_count; v < m->node_count; v++)
            if (is_fracture_outlet(m, v))
                list_item(&w, v + 1);
        list_end(&w);
    }
    /* Void ratio by node: gravel where every quad at the node is gravel. */
    int *gravel_only = malloc((size_t)(nb ? nb : 1) * sizeof(int));
    if (poro && gravel_only) {
        for (int v = 0; v < nb; v++)
            gravel_only[v] = -1;
        for (int q = 0; q < m->quad_count; q++)
            for (int k = 0; k < 4; k++) {
                int v = m->quad[4 * q + k];
                gravel_only[v] = (gravel_only[v] != 0) && m->phase[q] == PPCZ_PHASE_GRAVEL;
            }
        for (int ph = 0; ph < 2; ph++) {
            struct writer w = {f, 0};
            if (phase_count[ph] == 0)
                continue;
            fprintf(f, "*NSET, NSET=%s_NODES\n", phase_name[ph]);
            for (int v = 0; v < nb; v++)
                if (gravel_only[v] == ph)
                    list_item(&w, v + 1);
            list_end(&w);
        }
    }
    free(gravel_only);
    if (phase_count[0])
        write_material(f, s, "MATRIX", &s->matrix);
    if (phase_count[1])
        write_material(f, s, "GRAVEL", &s->gravel);

    if (poro)
        fprintf(f, "*INITIAL CONDITIONS, TYPE=PORE PRESSURE\nBULK_NODES, %.10g\n", s->pore_pressure);
    if (n > nb)
        fprintf(f, "*INITIAL CONDITIONS, TYPE=PORE PRESSURE\nFRACTURE_FLUID, %.10g\n", s->pore_pressure);
    if (poro) {
        fputs("*INITIAL CONDITIONS, TYPE=RATIO\n", f);
        if (phase_count[0])
            fprintf(f, "MATRIX_NODES, %.10g\n", void_ratio(s->matrix.porosity));
        if (phase_count[1])
            fprintf(f, "GRAVEL_NODES, %.10g\n", void_ratio(s->gravel.porosity));
    }
    fprintf(f, "** %s stress, tension positive\n*INITIAL CONDITIONS, TYPE=STRESS\n",
            poro ? "effective" : "total");
    for (int ph = 0; ph < 2; ph++) {
        double st[4];
        if (phase_count[ph] == 0)
            continue;
        initial_stress(s, ph ? s->gravel.poisson_ratio : s->matrix.poisson_ratio, st);
        fprintf(f, "%s, %.10g, %.10g, %.10g, %.10g\n", phase_name[ph], st[0], st[1], st[2], st[3]);
    }

    fputs("*STEP, NAME=GEOSTATIC\n*GEOSTATIC\n*BOUNDARY\nLEFT, 1, 1\nRIGHT, 1, 1\n"
          "BOTTOM, 2, 2\nTOP, 2, 2\n", f);
    if (poro && s->drained_boundary)
        fprintf(f, "OUTER, 8, 8, %.10g\n", s->pore_pressure);
    /* held from the start, so a fracture reaching a face vents there */
    if (outlet)
        fprintf(f, "FRACTURE_OUTLET, 8, 8, %.10g\n", s->pore_pressure);
    /* The specimen is drilled in two steps: the geostatic step holds the
     * wellbore wall at the in-situ stress, so the initial state is in
     * equilibrium; the drilling step then lowers the wall load to the well
     * fluid pressure with automatic increments, so the stress concentration
     * (and any damage it causes around the hole) builds up gradually and a
     * cutback can mend a hard increment. */
    const int well = has_well_fluid(m);
    if (well) {
        fputs("WELL_GHOSTS, 1, 2\n", f);
        if (poro)
            fprintf(f, "WELL_GHOSTS, 8, 8, %.10g\n", s->pore_pressure);
    }
    if (m->wall_face_count > 0) {
        /* The well fluid elements push with the well pressure (p0 at first);
         * the wall load adds what the in-situ stress needs beyond it. */
        fprintf(f, "** wellbore wall held at the in-situ total stress%s\n*DLOAD\n",
                well ? " (with the well fluid's p0)" : "");
        for (int i = 0; i < m->wall_face_count; i++)
            fprintf(f, "%d, P%d, %.10g\n", quad_id[m->wall_face[2 * i]], m->wall_face[2 * i + 1] + 1,
                    in_situ_wall_pressure(s, m, m->wall_face[2 * i], m->wall_face[2 * i + 1]) -
                        (well ? s->pore_pressure : 0.0));
    }
    fputs("*END STEP\n", f);
    if (m->wall_face_count > 0) {
        fprintf(f, "*STEP, NAME=DRILLING, INC=%d\n*SOILS\n0.1, 1, 1e-05, 0.25\n"
                   "** wellbore wall: %s\n*DLOAD\n", s->max_increments,
                well ? "only the well fluid, at the well pressure" : "the well fluid at p0");
        for (int i = 0; i < m->wall_face_count; i++)
            fprintf(f, "%d, P%d, %.10g\n", quad_id[m->wall_face[2 * i]], m->wall_face[2 * i + 1] + 1,
                    well ? 0.0 : s->pore_pressure);
        fputs("*END STEP\n", f);
    }
    if (s->injection_mode == PPCZ_INJECT_PRESSURE) {
        fprintf(f, "*STEP, NAME=PRESSURE, INC=%d, AMPLITUDE=RAMP\n*STATIC\n%.10g, 1, %.10g, %.10g\n"
                   "*BOUNDARY\nFRACTURE_FLUID, 8, 8, %.10g\n",
                s->max_increments, fmin(1.0, s->dt_initial / s->injection_duration),
                fmin(1.0, s->dt_min / s->injection_duration), fmin(1.0, s->dt_max / s->injection_duration),
                s->injection_pressure);
    } else {
        fprintf(f, "*STEP, NAME=INJECTION, INC=%d, AMPLITUDE=STEP\n*SOILS, CONSOLIDATION, UTOL=%.10g\n"
                   "%.10g, %.10g, %.10g, %.10g\n", s->max_increments, s->utol, s->dt_initial,
                s->injection_duration, s->dt_min, s->dt_max);
        if (m->injection_node >= 0)
            fprintf(f, "** injection: %.10g m^3/s into the model of thickness %g m\n*CFLOW\n%d, , %.10g\n",
                    s->injection_rate, s->thickness, m->injection_node + 1, s->injection_rate);
    }
    fprintf(f, "*OUTPUT, FIELD, FREQUENCY=%d\n*NODE OUTPUT\nU, POR\n*END STEP\n", s->output_frequency);
}

int ppcz_prep_write_deck(const struct ppcz_prep_scene *s, const struct ppcz_prep_model *m,
                         const struct ppcz_prep_deck_info *info, const char *path)
{
    size_t len = strlen(path);
    char *tmp = malloc(len + 16);
    int *quad_id = malloc((size_t)(m->quad_count ? m->quad_count : 1) * sizeof(int));
    if (!tmp || !quad_id) {
        free(tmp);
        free(quad_id);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "deck: no memory");
    }
    snprintf(tmp, len + 16, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int rc = PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot create the deck (temporary %s)", path, tmp);
        free(tmp);
        free(quad_id);
        return rc;
    }
    fchmod(fd, 0644);
    FILE *f = fdopen(fd, "w");
    int rc = 0;
    if (!f) {
        close(fd);
        rc = PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot write the deck", path);
    } else {
        static char buffer[1 << 20];
        setvbuf(f, buffer, _IOFBF, sizeof buffer);
        write_body(f, s, m, info, quad_id);
        int bad = ferror(f);
        if (fclose(f) != 0 || bad)
            rc = PPCZ_FAIL(PPCZ_ERR_IO, "%s: write failed (disk full?)", path);
    }
    if (rc == 0 && rename(tmp, path) != 0)
        rc = PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot rename the finished deck into place", path);
    if (rc < 0)
        unlink(tmp);
    free(tmp);
    free(quad_id);
    return rc;
}
