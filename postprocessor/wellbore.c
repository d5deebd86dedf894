/* wellbore.c: where the wellbore is, the centre of the wing split.  In order:
 * the --wellbore option; the centre and radius the results file records on
 * /mesh (ppcz-run writes them from the deck's *PARAMETER block, read by
 * result_file.c).  A file without them gets a guess, in order: the centre of
 * the wellbore wall joined to the injection node (ppcz-prep joins the fluid
 * nodes of the wall's vertices into one injection node, shared by many more
 * cohesive elements than any other middle node); the node of highest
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

/* The middle node shared by the most cohesive elements, and by how many
 * (shared[nodes] is the workspace); 1 if it stands out as the joined
 * injection node: at least 8 elements and twice as many as any other node. */
static int joined_injection_node(const ppcz_post_mesh *mesh, long *shared, long *node, long *count)
{
    for (long e = 0; e < mesh->cohesive_count; e++) {
        const long *middle = &mesh->cohesive[6 * e + 4];
        shared[middle[0]]++;
        if (middle[1] != middle[0]) shared[middle[1]]++;
    }
    long best = 0, next = 0;
    for (long n = 1; n < mesh->node_count; n++) {
        if (shared[n] > shared[best]) {
            next = shared[best] > next ? shared[best] : next;
            best = n;
        } else if (shared[n] > next) {
            next = shared[n];
        }
    }
    *node = best;
    *count = shared[best];
    return *count >= 8 && *count >= 2 * next;
}

/* The mean of the distinct points among wall[points][2] (sorted here). */
static void distinct_centre(double *wall, long points, double centre[2])
{
    qsort(wall, (size_t)points, 2 * sizeof *wall, compare_points);
    double sum[2] = {0, 0};
    long distinct = 0;
    for (long k = 0; k < points; k++) {
        if (k > 0 && wall[2 * k] == wall[2 * k - 2] && wall[2 * k + 1] == wall[2 * k - 1]) continue;
        sum[0] += wall[2 * k];
        sum[1] += wall[2 * k + 1];
        distinct++;
    }
    centre[0] = sum[0] / distinct;
    centre[1] = sum[1] / distinct;
}

/* *found = 1 and the centre of the distinct face-node positions of the joined
 * injection node's elements, when there is such a node. */
static int injection_wall_centre(const ppcz_post_mesh *mesh, double centre[2], int *found)
{
    int status = 0;
    long *shared = NULL, injection, count, points = 0;
    double *wall = NULL;
    *found = 0;
    if (mesh->cohesive_count == 0) return 0;
    shared = calloc((size_t)mesh->node_count, sizeof *shared);
    PPCZ_CHECK_GOTO(shared, PPCZ_ERR_NOMEM, "wellbore: no memory for %ld nodes", mesh->node_count);
    if (!joined_injection_node(mesh, shared, &injection, &count)) goto done;
    wall = malloc((size_t)(2 * count) * 2 * sizeof *wall);
    PPCZ_CHECK_GOTO(wall, PPCZ_ERR_NOMEM, "wellbore: no memory for %ld wall points", count);
    for (long e = 0; e < mesh->cohesive_count; e++)
        for (int end = 0; end < 2; end++) /* middle node 5 sits at node 1, 6 at node 2 */
            if (mesh->cohesive[6 * e + 4 + end] == injection) {
                long face = mesh->cohesive[6 * e + end];
                wall[2 * points] = mesh->nodes[2 * face];
                wall[2 * points + 1] = mesh->nodes[2 * face + 1];
                points++;
            }
    distinct_centre(wall, points, centre);
    *found = 1;
done:
    free(shared);
    free(wall);
    return status;
}

/* 1 and the position if some node carries a finite PF, else 0. */
static int highest_fluid_pressure(const ppcz_post_mesh *mesh, const ppcz_post_frame_fields *fields,
                                  double centre[2])
{
    if (!fields->fluid_pressure) return 0;
    long best = -1;
    for (long n = 0; n < mesh->node_count; n++)
        if (isfinite(fields->fluid_pressure[n]) &&
            (best < 0 || fields->fluid_pressure[n] > fields->fluid_pressure[best]))
            best = n;
    if (best < 0) return 0;
    centre[0] = mesh->nodes[2 * best];
    centre[1] = mesh->nodes[2 * best + 1];
    return 1;
}

/* 1 and the length-weighted centre of the set, if it has any length, else 0. */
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

/* The four guesses, in order, for a results file that does not record the wellbore. */
static int guess_centre(const ppcz_post_result *result, const ppcz_post_options *options,
                        ppcz_post_wellbore *wellbore)
{
    int status = 0, found;
    long fractured;
    ppcz_post_frame_fields fields = {0};
    ppcz_post_fracture_set set = {0};
    PPCZ_CALL_GOTO(injection_wall_centre(&result->mesh, wellbore->centre, &found));
    wellbore->source = "wall joined to the injection node";
    if (found) goto done;
    PPCZ_CALL_GOTO(ppcz_post_result_read_frame(result, result->frame_count - 1, &fields));
    wellbore->source = "highest fracture-fluid pressure";
    if (highest_fluid_pressure(&result->mesh, &fields, wellbore->centre)) goto done;
    PPCZ_CALL_GOTO(ppcz_post_fracture_extract(&result->mesh, &fields, options->damage_threshold, 0,
                                              &set, &fractured));
    wellbore->source = "centre of the fractured trace";
    if (trace_centre(&set, wellbore->centre)) goto done;
    wellbore->centre[0] = wellbore->centre[1] = 0;
    wellbore->source = "origin (no other clue)";
done:
    ppcz_post_fracture_set_free(&set);
    ppcz_post_frame_fields_free(&fields);
    return status;
}

int ppcz_post_wellbore_locate(const ppcz_post_result *result, const ppcz_post_options *options,
                              ppcz_post_wellbore *wellbore)
{
    /* the radius belongs to the file's circle: a centre from elsewhere is a point */
    wellbore->radius = NAN;
    if (options->has_wellbore) {
        wellbore->centre[0] = options->wellbore[0];
        wellbore->centre[1] = options->wellbore[1];
        wellbore->source = "command line";
        return 0;
    }
    if (result->mesh.has_wellbore) {
        wellbore->centre[0] = result->mesh.wellbore[0];
        wellbore->centre[1] = result->mesh.wellbore[1];
        wellbore->radius = result->mesh.wellbore_radius;
        wellbore->source = "results file";
        return 0;
    }
    return guess_centre(result, options, wellbore);
}
