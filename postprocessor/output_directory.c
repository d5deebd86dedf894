/* output_directory.c: what -o DIR holds: metrics.csv (every frame, measured
 * alike) and, for the chosen frame, metrics.json, summary.txt, fractures.csv,
 * wings.csv and box_counts.csv.  DIR is created with its parents. */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

static int make_directory(const char *path)
{
    char partial[4096];
    size_t length = strlen(path);
    PPCZ_CHECK(length > 0 && length < sizeof partial, PPCZ_ERR_INPUT, "-o %s: bad directory name", path);
    for (size_t k = 1; k <= length; k++) {
        if (path[k] != '/' && path[k] != '\0') continue;
        memcpy(partial, path, k);
        partial[k] = '\0';
        if (mkdir(partial, 0777) != 0 && errno != EEXIST)
            return PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot create directory: %s", partial, strerror(errno));
    }
    struct stat info;
    PPCZ_CHECK(stat(path, &info) == 0 && S_ISDIR(info.st_mode), PPCZ_ERR_IO,
               "%s: not a directory", path);
    return 0;
}

static int join_path(const char *directory, const char *name, char *path, size_t size)
{
    int n = snprintf(path, size, "%s/%s", directory, name);
    PPCZ_CHECK(n > 0 && (size_t)n < size, PPCZ_ERR_INPUT, "%s/%s: path too long", directory, name);
    return 0;
}

static int close_written(const char *path, FILE *out)
{
    int failed = ferror(out);
    failed |= fclose(out) != 0;
    PPCZ_CHECK(!failed, PPCZ_ERR_IO, "%s: write failed", path);
    return 0;
}

/* metrics.csv: every frame, measured about the same wellbore and split along
 * the chosen frame's main direction, so that an element stays in its wing as
 * the fracture grows (the row of the chosen frame equals its JSON). */
static int write_time_series(const char *directory, const ppcz_post_result *result,
                             const ppcz_post_options *chosen,
                             const ppcz_post_fracture_metrics *chosen_metrics)
{
    int status = 0, closed;
    char path[4200];
    FILE *out = NULL;
    ppcz_post_frame_fields fields = {0};
    ppcz_post_options options = *chosen;
    options.has_split_direction = 1;
    options.split_direction[0] = chosen_metrics->direction[0];
    options.split_direction[1] = chosen_metrics->direction[1];
    PPCZ_CALL(join_path(directory, "metrics.csv", path, sizeof path));
    out = fopen(path, "w");
    PPCZ_CHECK(out, PPCZ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    ppcz_post_metrics_write_csv_header(out);
    for (long k = 0; k < result->frame_count; k++) {
        ppcz_post_fracture_metrics m;
        PPCZ_CALL_GOTO(ppcz_post_result_read_frame(result, k, &fields));
        PPCZ_CALL_GOTO(ppcz_post_fracture_metrics_compute(&result->mesh, &fields, &options,
                                                          &chosen_metrics->wellbore, &m, NULL));
        ppcz_post_metrics_write_csv_row(out, &result->frames[k], &m);
        ppcz_post_frame_fields_free(&fields);
    }
done:
    ppcz_post_frame_fields_free(&fields);
    closed = close_written(path, out);
    return status < 0 ? status : closed;
}

/* metrics.json (summary == 0) or summary.txt of the chosen frame. */
static int write_report(const char *path, int summary, const ppcz_post_result *result,
                        const ppcz_post_frame_info *frame, const ppcz_post_options *options,
                        const ppcz_post_fracture_metrics *m)
{
    FILE *out = fopen(path, "w");
    PPCZ_CHECK(out, PPCZ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    if (summary) ppcz_post_metrics_write_summary(out, result, frame, options, m);
    else ppcz_post_metrics_write_json(out, m);
    return close_written(path, out);
}

static int write_frame_tables(const char *directory, const ppcz_post_result *result,
                              const ppcz_post_frame_info *frame, const ppcz_post_options *options,
                              const ppcz_post_fracture_metrics *m,
                              const ppcz_post_fracture_set *set)
{
    char path[4200];
    PPCZ_CALL(join_path(directory, "fractures.csv", path, sizeof path));
    PPCZ_CALL(ppcz_post_segments_write_csv(path, set, &result->mesh));
    PPCZ_CALL(join_path(directory, "wings.csv", path, sizeof path));
    PPCZ_CALL(ppcz_post_wings_write_csv(path, m));
    PPCZ_CALL(join_path(directory, "box_counts.csv", path, sizeof path));
    /* the split set covers the same trace: cutting a segment adds no box */
    PPCZ_CALL(ppcz_post_box_counts_write_csv(path, set->segments, set->count, m));
    PPCZ_CALL(join_path(directory, "metrics.json", path, sizeof path));
    PPCZ_CALL(write_report(path, 0, result, frame, options, m));
    PPCZ_CALL(join_path(directory, "summary.txt", path, sizeof path));
    return write_report(path, 1, result, frame, options, m);
}

int ppcz_post_write_directory(const char *directory, const ppcz_post_result *result,
                              long frame_index, const ppcz_post_options *options,
                              const ppcz_post_fracture_metrics *metrics,
                              const ppcz_post_fracture_set *set)
{
    PPCZ_CALL(make_directory(directory));
    PPCZ_CALL(write_time_series(directory, result, options, metrics));
    return write_frame_tables(directory, result, &result->frames[frame_index], options, metrics,
                              set);
}
