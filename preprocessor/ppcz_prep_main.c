/* ppcz_prep_main.c: the ppcz-prep command line.  Reads the scene, packs the
 * gravel (or reads the user's geometry), meshes, inserts the cohesive
 * elements, renumbers and writes the deck, reporting each stage. */
#include "prep_internal.h"
#include "ppcz_alloc.h"
#include "ppcz_clock.h"
#include "ppcz_error.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* gmsh 4.8.4 leaks a little inside its mesher and parser; LeakSanitizer
 * (make ASAN=1) reads this hook, so those leaks, not ours, are suppressed. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libgmsh.so\n"; }

static void usage(FILE *f)
{
    fputs("usage: ppcz-prep SCENE.ini -o DECK.inp [--set section.key=value ...]\n"
          "                 [--write-geo SPECIMEN.geo] [--geometry USER.geo|USER.msh] [--quiet]\n"
          "                 [--deck-format user|native]\n"
          "Builds an Abaqus-style deck with PPCZ cohesive elements (see docs/scene.md).\n",
          f);
}

struct options {
    const char *scene, *deck, *geo_out, *geometry;
    int quiet;
    int native; /* --deck-format native */
};

static void report_packing(FILE *out, const struct ppcz_prep_scene *s,
                           const struct ppcz_prep_packing *packing)
{
    char target[48] = "a count asked"; /* target_fraction is 0 then */
    if (packing->target_fraction > 0)
        snprintf(target, sizeof target, "target %.4f", packing->target_fraction);
    fprintf(out, "packing: %d gravels, area fraction %.4f (%s), %d drawn found no place, "
            "max deviation from the grading %.2f points, %.2f s\n", packing->count,
            packing->achieved_fraction, target, packing->rejected,
            100 * packing->max_grading_deviation, packing->seconds);
    for (int c = 0; c < s->class_count; c++)
        fprintf(out, "  class %d (%g-%g mm): %d gravels, %.4f of the specimen\n", c + 1,
                1e3 * s->class_min[c], 1e3 * s->class_max[c], packing->per_class[c],
                packing->class_area[c] / packing->specimen_area);
}

static void report_mesh(FILE *out, const struct ppcz_prep_mesh *mesh)
{
    int gravel = 0;
    for (int q = 0; q < mesh->quad_count; q++)
        gravel += mesh->phase[q] == PPCZ_PHASE_GRAVEL;
    fprintf(out, "mesh: %d quads (matrix %d, gravel %d), %d nodes, 0 triangles; scaled Jacobian "
            "min %.3f mean %.3f, aspect max %.2f, edges %.4g-%.4g m, %.2f s\n",
            mesh->quad_count, mesh->quad_count - gravel, gravel, mesh->node_count,
            mesh->min_quality, mesh->mean_quality, mesh->max_aspect, mesh->min_edge,
            mesh->max_edge, mesh->seconds);
    if (mesh->ring_wall_nodes > 0)
        fprintf(out, "wellbore: round, %d wall nodes, a ring of %d quads across to a box of %d x %d "
                "grid cells\n", mesh->ring_wall_nodes, mesh->ring_layers, mesh->ring_box_cells[0],
                mesh->ring_box_cells[1]);
}

static void report_model(FILE *out, const struct ppcz_prep_model *model)
{
    fprintf(out, "cohesive: %d elements (matrix %d, gravel %d, interface %d) on %d interior edges; "
            "%d nodes (%d fracture-fluid); %d wall vertices joined to injection node %d; %.2f s\n",
            model->cohesive_count, model->class_count[0], model->class_count[1],
            model->class_count[2], model->interior_edge_count, model->node_count,
            model->node_count - model->bulk_node_count, model->wall_middle_count,
            model->injection_node + 1, model->seconds);
}

static int run(const struct options *o, struct ppcz_prep_scene *s)
{
    double t0 = ppcz_clock_seconds();
    struct ppcz_prep_packing *packing = NULL;
    struct ppcz_prep_mesh *mesh = NULL;
    struct ppcz_prep_model *model = NULL;
    int status = 0;
    FILE *out = o->quiet ? NULL : stdout;
    if (!o->geometry) {
        PPCZ_CALL_GOTO(ppcz_prep_packing_create(s, &packing));
        if (out)
            report_packing(out, s, packing);
        if (o->geo_out) {
            PPCZ_CALL_GOTO(ppcz_prep_write_geo(s, packing, o->geo_out));
            if (out)
                fprintf(out, "geometry script: %s\n", o->geo_out);
        }
    }
    if (!o->deck)
        goto done;
    if (o->geometry)
        PPCZ_CALL_GOTO(ppcz_prep_user_mesh(s, o->geometry, &mesh));
    else if (s->mesh_method == PPCZ_MESH_CONFORMING)
        PPCZ_CALL_GOTO(ppcz_prep_conforming_mesh(s, packing, &mesh));
    else
        PPCZ_CALL_GOTO(ppcz_prep_structured_mesh(s, packing, &mesh));
    if (out)
        report_mesh(out, mesh);
    PPCZ_CALL_GOTO(ppcz_prep_insert_cohesive(s, mesh, &model));
    if (s->renumber)
        PPCZ_CALL_GOTO(ppcz_prep_renumber(model));
    if (out)
        report_model(out, model);
    struct ppcz_prep_deck_info info = {o->scene, o->geometry, packing, mesh, o->native};
    PPCZ_CALL_GOTO(ppcz_prep_write_deck(s, model, &info, o->deck));
    if (out)
        fprintf(out, "deck: %s, %.2f s in all\n", o->deck, ppcz_clock_seconds() - t0);
done:
    ppcz_prep_model_destroy(model);
    ppcz_prep_mesh_destroy(mesh);
    ppcz_prep_packing_destroy(packing);
    return status;
}

int main(int argc, char **argv)
{
    struct options o = {0};
    static struct ppcz_prep_scene scene;
    const char **sets = ppcz_calloc((size_t)argc, sizeof *sets);
    int set_count = 0;
    if (!sets)
        return 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < argc;
        if (strcmp(a, "-o") == 0 && has_value)
            o.deck = argv[++i];
        else if (strcmp(a, "--set") == 0 && has_value)
            sets[set_count++] = argv[++i];
        else if (strcmp(a, "--write-geo") == 0 && has_value)
            o.geo_out = argv[++i];
        else if (strcmp(a, "--geometry") == 0 && has_value)
            o.geometry = argv[++i];
        else if (strcmp(a, "--quiet") == 0)
            o.quiet = 1;
        else if (strcmp(a, "--deck-format") == 0 && has_value) {
            const char *format = argv[++i];
            if (strcmp(format, "user") != 0 && strcmp(format, "native") != 0) {
                fprintf(stderr,
                        "ppcz-prep: --deck-format %s: the formats are user (the PPCZ "
                        "*USER ELEMENT, the default) and native (Abaqus's COH2D4P)\n",
                        format);
                free(sets);
                return 1;
            }
            o.native = strcmp(format, "native") == 0;
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            free(sets);
            return 0;
        } else if (a[0] != '-' && !o.scene)
            o.scene = a;
        else {
            fprintf(stderr, "ppcz-prep: unexpected argument '%s'%s\n", a,
                    has_value ? "" : " (or its value is missing)");
            usage(stderr);
            free(sets);
            return 1;
        }
    }
    if (!o.scene || (!o.deck && !o.geo_out)) {
        usage(stderr);
        free(sets);
        return 1;
    }
    ppcz_prep_scene_defaults(&scene);
    int rc = ppcz_prep_scene_read(&scene, o.scene);
    for (int i = 0; rc == 0 && i < set_count; i++)
        rc = ppcz_prep_scene_set(&scene, sets[i]);
    if (rc == 0)
        rc = ppcz_prep_scene_validate(&scene);
    if (rc == 0)
        rc = run(&o, &scene);
    free(sets);
    if (rc < 0) {
        fprintf(stderr, "ppcz-prep: %s\n", ppcz_error_message());
        return 1;
    }
    return 0;
}
