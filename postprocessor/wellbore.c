/* wellbore.c: where the wellbore is, the centre of the wing split.  In order:
 * the --wellbore option; the attribute "wellbore" of /mesh or / in the result;
 * the centre of the wellbore wall joined to the injection node (ppcz-prep joins
 * the fluid nodes of the wall's vertices into one injection node, shared by
 * many more cohesive elements than any other middle node); the node of highest
 * fracture-fluid pressure PF in the last frame (the fluid flows away from the
 * injection, so PF peaks there); the length-weighted centre of the last
 * frame's fractured trace; the origin.  One position serves every frame, so
 * the wings of a time series are comparable. */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>

static int compare_points(const void *a, const void *b)
{
    const double *p = a, *q = b;
    if (p[0] != q[0]) return (p[0] > q[0]) - (p[0] < q[0]);
    return (p[1] > q[1]) - (p[1] < q[1]);
}

/* 1 and the centre of the distinct face-node positions of the joined injection
 * node's elements, when one middle node is shared by at least 8 elements and
 * twice as many as the next; 0 if there is no such node; negative on no memory. */
static int injection_wall_centre(const ppcz_post_mesh *mesh, double wellbore[2])
{
    long nodes = mesh->node_count, elements = mesh->cohesive_count;
    if (elements == 0) return 0;
    long *shared = calloc((size_t)nodes, sizeof *shared);
    PPCZ_CHECK(shared, PPCZ_ERR_NOMEM, "wellbore: no memory for %ld nodes", nodes);
    for (long e = 0; e < elements; e++) {
        shared[mesh->cohesive[6 * e + 4]]++;
        if (mesh->cohesive[6 * e + 5] != mesh->cohesive[6 * e + 4]) shared[mesh->cohesive[6 * e + 5]]++;
    }
    long best = 0, next = 0;
    for (long n = 1; n < nodes; n++) {
        if (shared[n] > shared[best]) { next = shared[best] > next ? shared[best] : next; best = n; }
        else if (shared[n] > next) next = shared[n];
    }
    long count = shared[best];
    free(shared);
    if (count < 8 || count < 2 * next) return 0;
    double *wall = malloc((size_t)(2 * count) * 2 * sizeof *wall);
    PPCZ_CHECK(wall, PPCZ_ERR_NOMEM, "wellbore: no memory for %ld wall points", count);
    long points = 0;
    for (long e = 0; e < elements; e++)
        for (int end = 0; end < 2; end++) /* middle node 5 sits at node 1, 6 at node 2 */
            if (mesh->cohesive[6 * e + 4 + end] == best) {
                long face = mesh->cohesive[6 * e + end];
                wall[2 * points] = mesh->nodes[2 * face];
                wall[2 * points + 1] = mesh->nodes[2 * face + 1];
                points++;
            }
    qsort(wall, (size_t)points, 2 * sizeof *wall, compare_points);
    double sum[2] = {0, 0};
    long distinct = 0;
    for (long k = 0; k < points; k++) {
        if (k > 0 && wall[2 * k] == wall[2 * k - 2] && wall[2 * k + 1] == wall[2 * k - 1]) continue;
        sum[0] += wall[2 * k];
        sum[1] += wall[2 * k + 1];
        distinct++;
    }
    free(wall);
    wellbore[0] = sum[0] / distinct;
    wellbore[1] = sum[1] / distinct;
    return 1;
}

/* 1 and the position if some node carries a finite PF, else 0. */
static int highest_fluid_pressure(const ppcz_post_mesh *mesh, const ppcz_post_frame_fields *fields,
                                  double wellbore[2])
{
    if (!fields->fluid_pressure) return 0;
    long best = -1;
    for (long n = 0; n < mesh->node_count; n++)
        if (isfinite(fields->fluid_pressure[n]) &&
            (best < 0 || fields->fluid_pressure[n] > fields->fluid_pressure[best]))
            best = n;
    if (best < 0) return 0;
    wellbore[0] = mesh->nodes[2 * best];
    wellbore[1] = mesh->nodes[2 * best + 1];
    return 1;
}

static int trace_centre(const ppcz_post_fracture_set *set, double centre[2])
{
    double total = 0, sum[2] = {0, 0};
    for (long s = 0; s < set->count; s++) {
        const ppcz_post_segment *g = &set->segments[s];
        double length = hypot(g->b[0] - g->a[0], g->b[1] - g->a[1]);
        for (int d = 0; d < 2; d++) sum[d] += length * 0.5 * (g->a[d] + g->b[d]);
        total += length;
    }
    if (!(total > 0)) return 0;
    centre[0] = sum[0] / total;
    centre[1] = sum[1] / total;
    return 1;
}

int ppcz_post_wellbore_locate(const ppcz_post_result *result, const ppcz_post_options *options,
                         double wellbore[2], const char **source)
{
    if (options->has_wellbore) {
        wellbore[0] = options->wellbore[0];
        wellbore[1] = options->wellbore[1];
        *source = "command line";
        return 0;
    }
    if (result->mesh.has_wellbore) {
        wellbore[0] = result->mesh.wellbore[0];
        wellbore[1] = result->mesh.wellbore[1];
        *source = "result file";
        return 0;
    }
    int joined = injection_wall_centre(&result->mesh, wellbore);
    PPCZ_CALL(joined);
    if (joined) {
        *source = "wall joined to the injection node";
        return 0;
    }
    ppcz_post_frame_fields fields;
    PPCZ_CALL(ppcz_post_result_read_frame(result, result->frame_count - 1, &fields));
    int found = highest_fluid_pressure(&result->mesh, &fields, wellbore);
    *source = "highest fracture-fluid pressure";
    if (!found) {
        ppcz_post_fracture_set set = {0};
        long fractured;
        int status = ppcz_post_fracture_extract(&result->mesh, &fields, options->damage_threshold, 0,
                                           &set, &fractured);
        found = status == 0 && trace_centre(&set, wellbore);
        ppcz_post_fracture_set_free(&set);
        *source = "centre of the fractured trace";
        if (status < 0) { ppcz_post_frame_fields_free(&fields); return status; }
    }
    ppcz_post_frame_fields_free(&fields);
    if (!found) {
        wellbore[0] = wellbore[1] = 0;
        *source = "origin (no other clue)";
    }
    return 0;
}
