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

/* metrics.csv: every frame, measured about the same wellbore and split along
 * the chosen frame's main direction, so that an element stays in its wing as
 * the fracture grows (the row of the chosen frame equals its JSON). */
static int write_time_series(const char *directory, const ppcz_post_result *result,
                             const ppcz_post_options *chosen, const double wellbore[2],
                             const double direction[2])
{
    ppcz_post_options options = *chosen;
    options.has_split_direction = 1;
    options.split_direction[0] = direction[0];
    options.split_direction[1] = direction[1];
    char path[4200];
    PPCZ_CALL(join_path(directory, "metrics.csv", path, sizeof path));
    FILE *out = fopen(path, "w");
    PPCZ_CHECK(out, PPCZ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    ppcz_post_metrics_write_csv_header(out);
    int status = 0;
    for (long k = 0; k < result->frame_count && status == 0; k++) {
        ppcz_post_frame_fields fields;
        ppcz_post_fracture_metrics m;
        status = ppcz_post_result_read_frame(result, k, &fields);
        if (status == 0) status = ppcz_post_fracture_metrics_compute(&result->mesh, &fields, &options,
                                                                wellbore, &m, NULL);
        if (status == 0) ppcz_post_metrics_write_csv_row(out, &result->frames[k], &m);
        ppcz_post_frame_fields_free(&fields);
    }
    int failed = ferror(out);
    failed |= fclose(out) != 0;
    PPCZ_CALL(status);
    PPCZ_CHECK(!failed, PPCZ_ERR_IO, "%s: write failed", path);
    return 0;
}

static int write_frame_tables(const char *directory, const ppcz_post_result *result,
                              const ppcz_post_frame_info *frame, const ppcz_post_options *options,
                              const ppcz_post_fracture_metrics *m, const ppcz_post_fracture_set *set,
                              const char *wellbore_source)
{
    char path[4200];
    PPCZ_CALL(join_path(directory, "fractures.csv", path, sizeof path));
    PPCZ_CALL(ppcz_post_segments_write_csv(path, set, &result->mesh));
    PPCZ_CALL(join_path(directory, "wings.csv", path, sizeof path));
    PPCZ_CALL(ppcz_post_wings_write_csv(path, m));
    PPCZ_CALL(join_path(directory, "box_counts.csv", path, sizeof path));
    /* the split set covers the same trace: cutting a segment adds no box */
    PPCZ_CALL(ppcz_post_box_counts_write_csv(path, set->segments, set->count, m));
    const char *names[2] = {"metrics.json", "summary.txt"};
    for (int k = 0; k < 2; k++) {
        PPCZ_CALL(join_path(directory, names[k], path, sizeof path));
        FILE *out = fopen(path, "w");
        PPCZ_CHECK(out, PPCZ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
        if (k == 0) ppcz_post_metrics_write_json(out, m);
        else ppcz_post_metrics_write_summary(out, result, frame, options, m, wellbore_source);
        int failed = ferror(out);
        failed |= fclose(out) != 0;
        PPCZ_CHECK(!failed, PPCZ_ERR_IO, "%s: write failed", path);
    }
    return 0;
}

int ppcz_post_write_directory(const char *directory, const ppcz_post_result *result, long frame_index,
                              const ppcz_post_options *options, const double wellbore[2],
                              const char *wellbore_source, const ppcz_post_fracture_metrics *metrics,
                              const ppcz_post_fracture_set *set)
{
    PPCZ_CALL(make_directory(directory));
    PPCZ_CALL(write_time_series(directory, result, options, wellbore, metrics->direction));
    return write_frame_tables(directory, result, &result->frames[frame_index], options, metrics, set,
                              wellbore_source);
}
