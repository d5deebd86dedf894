/* result_file.c: opening a ppcz-run result, reading its mesh and the list of its
 * frames.  The layout (docs/postprocessor.md, written by the driver):
 *   /mesh/nodes [N,2], /mesh/bulk [Eb,4], /mesh/cohesive [Ec,6] (0-based rows),
 *   optional /mesh/node_ids, *_ids, *_elset (indices into /mesh/elset_names),
 *   /frames/NNNNNN/ with attributes time, step, increment.
 * Optional parts are tolerated when absent; present but malformed is an error. */
#include "ppcz_post.h"
#include "post_hdf5.h"
#include "ppcz_error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int check_rows(const ppcz_post_h5 *file, const char *path, const long *rows, long count,
                      int columns, long node_count)
{
    for (long k = 0; k < count * columns; k++)
        PPCZ_CHECK(rows[k] >= 0 && rows[k] < node_count, PPCZ_ERR_INPUT,
                   "%s: %s row %ld refers to node row %ld, outside 0..%ld", file->name, path,
                   k / columns, rows[k], node_count - 1);
    return 0;
}

/* An optional per-element elset index; -1 where unknown or out of range. */
static int read_elset(const ppcz_post_h5 *file, const char *path, long count, int elset_count, int **out)
{
    *out = malloc((size_t)(count ? count : 1) * sizeof **out);
    PPCZ_CHECK(*out, PPCZ_ERR_NOMEM, "%s: no memory for %s", file->name, path);
    for (long k = 0; k < count; k++) (*out)[k] = -1;
    if (!ppcz_post_h5_exists(file, path)) return 0;
    long *index;
    PPCZ_CALL(ppcz_post_h5_read(file, path, PPCZ_POST_H5_LONG, count, 0, (void **)&index, NULL));
    for (long k = 0; k < count; k++)
        (*out)[k] = index[k] >= 0 && index[k] < elset_count ? (int)index[k] : -1;
    free(index);
    return 0;
}

static int read_mesh(const ppcz_post_h5 *file, ppcz_post_mesh *mesh)
{
    PPCZ_CALL(ppcz_post_h5_read(file, "/mesh/nodes", PPCZ_POST_H5_DOUBLE, -1, 2, (void **)&mesh->nodes,
                           &mesh->node_count));
    PPCZ_CALL(ppcz_post_h5_read(file, "/mesh/cohesive", PPCZ_POST_H5_LONG, -1, 6, (void **)&mesh->cohesive,
                           &mesh->cohesive_count));
    PPCZ_CALL(check_rows(file, "/mesh/cohesive", mesh->cohesive, mesh->cohesive_count, 6,
                         mesh->node_count));
    if (ppcz_post_h5_exists(file, "/mesh/bulk")) {
        PPCZ_CALL(ppcz_post_h5_read(file, "/mesh/bulk", PPCZ_POST_H5_LONG, -1, 4, (void **)&mesh->bulk,
                               &mesh->bulk_count));
        PPCZ_CALL(check_rows(file, "/mesh/bulk", mesh->bulk, mesh->bulk_count, 4, mesh->node_count));
    }
    if (ppcz_post_h5_exists(file, "/mesh/cohesive_ids")) {
        PPCZ_CALL(ppcz_post_h5_read(file, "/mesh/cohesive_ids", PPCZ_POST_H5_LONG, mesh->cohesive_count, 0,
                               (void **)&mesh->cohesive_ids, NULL));
    } else {
        mesh->cohesive_ids = malloc((size_t)(mesh->cohesive_count + 1) * sizeof(long));
        PPCZ_CHECK(mesh->cohesive_ids, PPCZ_ERR_NOMEM, "%s: no memory for element ids", file->name);
        for (long k = 0; k < mesh->cohesive_count; k++) mesh->cohesive_ids[k] = k + 1;
    }
    if (ppcz_post_h5_exists(file, "/mesh/elset_names")) {
        long count;
        PPCZ_CALL(ppcz_post_h5_read_strings(file, "/mesh/elset_names", &count, &mesh->elset_names));
        mesh->elset_count = (int)count;
    }
    PPCZ_CALL(read_elset(file, "/mesh/bulk_elset", mesh->bulk_count, mesh->elset_count,
                         &mesh->bulk_elset));
    PPCZ_CALL(read_elset(file, "/mesh/cohesive_elset", mesh->cohesive_count, mesh->elset_count,
                         &mesh->cohesive_elset));
    /* The wellbore, where the driver records it. */
    int found = ppcz_post_h5_read_attribute(file, "/mesh", "wellbore", 2, mesh->wellbore);
    if (found == 0) found = ppcz_post_h5_read_attribute(file, "/", "wellbore", 2, mesh->wellbore);
    PPCZ_CALL(found);
    mesh->has_wellbore = found == 1 && isfinite(mesh->wellbore[0]) && isfinite(mesh->wellbore[1]);
    return 0;
}

static int compare_frames(const void *a, const void *b)
{
    long x = ((const ppcz_post_frame_info *)a)->number, y = ((const ppcz_post_frame_info *)b)->number;
    return (x > y) - (x < y);
}

static int read_frame_list(const ppcz_post_h5 *file, ppcz_post_result *result)
{
    PPCZ_CHECK(ppcz_post_h5_exists(file, "/frames"), PPCZ_ERR_INPUT, "%s: no frames (no group /frames)",
               file->name);
    long count;
    char **names;
    PPCZ_CALL(ppcz_post_h5_list_groups(file, "/frames", &count, &names));
    result->frames = calloc((size_t)(count ? count : 1), sizeof *result->frames);
    int status = result->frames ? 0 : PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory for frames", file->name);
    for (long k = 0; k < count && status == 0; k++) {
        char *end, path[300];
        long number = strtol(names[k], &end, 10);
        if (end == names[k] || *end != '\0' || number < 0 || strlen(names[k]) >= sizeof result->frames->group)
            continue; /* not a frame */
        ppcz_post_frame_info *frame = &result->frames[result->frame_count];
        double value[3];
        snprintf(path, sizeof path, "/frames/%s", names[k]);
        frame->number = number;
        snprintf(frame->group, sizeof frame->group, "%s", names[k]);
        status = ppcz_post_h5_read_attribute(file, path, "time", 1, &value[0]);
        frame->time = status == 1 ? value[0] : NAN;
        if (status >= 0) status = ppcz_post_h5_read_attribute(file, path, "step", 1, &value[1]);
        frame->step = status == 1 ? (long)value[1] : -1;
        if (status >= 0) status = ppcz_post_h5_read_attribute(file, path, "increment", 1, &value[2]);
        frame->increment = status == 1 ? (long)value[2] : -1;
        if (status >= 0) { status = 0; result->frame_count++; }
    }
    for (long k = 0; k < count; k++) free(names[k]);
    free(names);
    PPCZ_CALL(status);
    PPCZ_CHECK(result->frame_count > 0, PPCZ_ERR_INPUT, "%s: no frames in /frames", file->name);
    qsort(result->frames, (size_t)result->frame_count, sizeof *result->frames, compare_frames);
    return 0;
}

int ppcz_post_result_open(const char *path, ppcz_post_result **out)
{
    *out = NULL;
    ppcz_post_result *result = calloc(1, sizeof *result);
    PPCZ_CHECK(result, PPCZ_ERR_NOMEM, "%s: no memory", path);
    ppcz_post_h5 file;
    int status = ppcz_post_h5_open(path, &file);
    result->file = file.id;
    result->path = strdup(path);
    if (status == 0 && !result->path) status = PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory", path);
    if (status == 0) status = read_mesh(&file, &result->mesh);
    if (status == 0)
        status = ppcz_post_h5_read_text_attribute(&file, "/", "status", result->run_status,
                                             sizeof result->run_status);
    if (status > 0) status = 0;
    if (status == 0) status = read_frame_list(&file, result);
    if (status < 0) {
        ppcz_post_result_close(result);
        return status;
    }
    *out = result;
    return 0;
}

void ppcz_post_result_close(ppcz_post_result *result)
{
    if (!result) return;
    ppcz_post_h5 file = {result->file, result->path};
    ppcz_post_h5_close(&file);
    ppcz_post_mesh *mesh = &result->mesh;
    free(mesh->nodes);
    free(mesh->bulk);
    free(mesh->bulk_elset);
    free(mesh->cohesive);
    free(mesh->cohesive_ids);
    free(mesh->cohesive_elset);
    for (int k = 0; k < mesh->elset_count; k++) free(mesh->elset_names[k]);
    free(mesh->elset_names);
    free(result->frames);
    free(result->path);
    free(result);
}

int ppcz_post_result_find_frame(const ppcz_post_result *result, long number, long *index)
{
    for (long k = 0; k < result->frame_count; k++)
        if (result->frames[k].number == number) { *index = k; return 0; }
    return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: no frame %ld (the file has %ld frames, numbered %ld..%ld)",
                     result->path, number, result->frame_count, result->frames[0].number,
                     result->frames[result->frame_count - 1].number);
}
