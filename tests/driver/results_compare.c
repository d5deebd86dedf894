/* results_compare.c: see results_compare.h. */
#include "results_compare.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A dataset as doubles; *count elements, NULL if absent or unreadable. */
static double *read_doubles(hid_t file, const char *name, long *count)
{
    *count = -1;
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0)
        return NULL;
    hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    if (set < 0)
        return NULL;
    hid_t space = H5Dget_space(set);
    hssize_t n = H5Sget_simple_extent_npoints(space);
    double *v = malloc(((size_t)n + 1) * sizeof *v);
    if (v && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) {
        free(v);
        v = NULL;
    }
    H5Sclose(space);
    H5Dclose(set);
    *count = v ? (long)n : -1;
    return v;
}

static double read_attribute(hid_t file, const char *group, const char *name)
{
    double v = NAN;
    hid_t a = H5Aopen_by_name(file, group, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) {
        H5Aread(a, H5T_NATIVE_DOUBLE, &v);
        H5Aclose(a);
    }
    return v;
}

/* Dataset name_a of one file against name_b of the other into d; 0 or -1
 * (a mismatch recorded). */
static int compare_sets(hid_t fa, const char *name_a, hid_t fb, const char *name_b,
                        results_difference *d)
{
    const char *name = name_a;
    long na, nb;
    double *a = read_doubles(fa, name_a, &na), *b = read_doubles(fb, name_b, &nb);
    int status = 0;
    if (na != nb || (na >= 0 && (!a || !b))) {
        snprintf(d->mismatch, sizeof d->mismatch, "%s: %ld values against %ld", name, na, nb);
        status = -1;
    } else {
        double scale = 0, diff = 0;
        for (long i = 0; i < na; i++) {
            scale = fmax(scale, fabs(a[i]));
            diff = fmax(diff, fabs(a[i] - b[i]));
            if (isnan(a[i]) != isnan(b[i]))
                diff = INFINITY;
        }
        double relative = diff > 0 ? diff / (scale > 0 ? scale : 1e-300) : 0;
        if (relative > d->worst || isnan(relative)) {
            d->worst = isnan(relative) ? INFINITY : relative;
            snprintf(d->where, sizeof d->where, "%s", name);
        }
    }
    free(a);
    free(b);
    return status;
}

static int compare_set(hid_t fa, hid_t fb, const char *name, results_difference *d)
{
    return compare_sets(fa, name, fb, name, d);
}

static int compare_frames(hid_t fa, hid_t fb, results_difference *d)
{
    static const char *fields[] = {"U", "POR", "PF", "OPENING", "SDEG"};
    for (int k = 0;; k++) {
        char group[64], name[96];
        snprintf(group, sizeof group, "/frames/%06d", k);
        int in_a = H5Lexists(fa, group, H5P_DEFAULT) > 0;
        int in_b = H5Lexists(fb, group, H5P_DEFAULT) > 0;
        if (in_a != in_b) {
            snprintf(d->mismatch, sizeof d->mismatch, "frame %d in only one file", k);
            return -1;
        }
        if (!in_a)
            return 0;
        const char *attributes[] = {"time", "step", "increment"};
        for (int i = 0; i < 3; i++) {
            double ta = read_attribute(fa, group, attributes[i]);
            double tb = read_attribute(fb, group, attributes[i]);
            /* the time to round-off: a UTOL-chosen dt follows the solution's digits */
            double close = i == 0 ? 1e-8 * fabs(ta) : 0;
            if (!(fabs(ta - tb) <= close)) {
                snprintf(d->mismatch, sizeof d->mismatch, "frame %d: %s %.17g against %.17g", k,
                         attributes[i], ta, tb);
                return -1;
            }
        }
        for (size_t i = 0; i < sizeof fields / sizeof *fields; i++) {
            snprintf(name, sizeof name, "%s/%s", group, fields[i]);
            if (compare_set(fa, fb, name, d) < 0)
                return -1;
        }
        d->frames++;
    }
}

/* Both files open for reading, d cleared; -1 (nothing left open) if either
 * cannot be opened: a missing file is a status, not an HDF5 error print. */
static int open_pair(const char *reference, const char *other, results_difference *d, hid_t *fa,
                     hid_t *fb)
{
    memset(d, 0, sizeof *d);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    *fa = H5Fopen(reference, H5F_ACC_RDONLY, H5P_DEFAULT);
    *fb = *fa < 0 ? -1 : H5Fopen(other, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (*fa >= 0 && *fb < 0)
        H5Fclose(*fa);
    return *fa < 0 || *fb < 0 ? -1 : 0;
}

/* The last /frames/NNNNNN of a file into group (64 bytes); -1 if none. */
static int last_frame(hid_t file, char *group)
{
    int k = 0;
    for (;; k++) {
        char next[64];
        snprintf(next, sizeof next, "/frames/%06d", k);
        if (H5Lexists(file, next, H5P_DEFAULT) <= 0)
            break;
        memcpy(group, next, sizeof next);
    }
    return k > 0 ? 0 : -1;
}

/* The history's columns; with effort 0, not the two the solver's work
 * writes (the last two). */
static void compare_history(hid_t fa, hid_t fb, results_difference *d, int effort)
{
    static const char *history[] = {
        "time",           "injection_pressure", "injected_volume",   "fracture_volume",
        "leakoff_volume", "vented_volume",      "newton_iterations", "cutbacks"};
    size_t count = sizeof history / sizeof *history - (effort ? 0 : 2);
    for (size_t i = 0; i < count; i++) {
        char name[64];
        snprintf(name, sizeof name, "/history/%s", history[i]);
        if (compare_set(fa, fb, name, d) < 0)
            break;
    }
}

int results_compare_end(const char *reference, const char *other, results_difference *d)
{
    hid_t fa, fb;
    if (open_pair(reference, other, d, &fa, &fb) < 0)
        return -1;
    static const char *fields[] = {"U", "POR", "PF", "OPENING", "SDEG"};
    char ga[64], gb[64], name[96];
    if (last_frame(fa, ga) < 0 || last_frame(fb, gb) < 0) {
        snprintf(d->mismatch, sizeof d->mismatch, "a file without frames");
    } else {
        double ta = read_attribute(fa, ga, "time"), tb = read_attribute(fb, gb, "time");
        if (!(fabs(ta - tb) <= 1e-8 * fabs(ta)))
            snprintf(d->mismatch, sizeof d->mismatch, "last frames at %.17g and %.17g", ta, tb);
        for (size_t i = 0; i < sizeof fields / sizeof *fields && !d->mismatch[0]; i++) {
            snprintf(name, sizeof name, "%s/%s", ga, fields[i]);
            char other_name[96];
            snprintf(other_name, sizeof other_name, "%s/%s", gb, fields[i]);
            compare_sets(fa, name, fb, other_name, d);
        }
        d->frames = 1;
        if (!d->mismatch[0])
            compare_history(fa, fb, d, 1);
    }
    H5Fclose(fb);
    H5Fclose(fa);
    return 0;
}

static int compare_whole(const char *reference, const char *other, results_difference *d,
                         int effort)
{
    hid_t fa, fb;
    if (open_pair(reference, other, d, &fa, &fb) < 0)
        return -1;
    if (compare_frames(fa, fb, d) == 0)
        compare_history(fa, fb, d, effort);
    H5Fclose(fb);
    H5Fclose(fa);
    return 0;
}

int results_compare(const char *reference, const char *other, results_difference *d)
{
    return compare_whole(reference, other, d, 1);
}

int results_compare_state(const char *reference, const char *other, results_difference *d)
{
    return compare_whole(reference, other, d, 0);
}

double results_largest(const char *path, const char *dataset, int columns)
{
    double largest = NAN;
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return NAN;
    hid_t set = H5Dopen2(file, dataset, H5P_DEFAULT);
    hid_t space = set >= 0 ? H5Dget_space(set) : -1;
    hsize_t dims[2] = {0, 1};
    int rank = space >= 0 ? H5Sget_simple_extent_dims(space, dims, NULL) : -1;
    hsize_t count = rank == 1 || rank == 2 ? dims[0] * (rank == 2 ? dims[1] : 1) : 0;
    double *v = count > 0 ? malloc(sizeof *v * (size_t)count) : NULL;
    if (v && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0) {
        hsize_t width = rank == 2 ? dims[1] : 1;
        hsize_t used = columns > 0 && (hsize_t)columns < width ? (hsize_t)columns : width;
        largest = 0;
        for (hsize_t i = 0; i < count; i++)
            if (i % width < used)
                largest = fmax(largest, fabs(v[i]));
    }
    free(v);
    if (space >= 0)
        H5Sclose(space);
    if (set >= 0)
        H5Dclose(set);
    H5Fclose(file);
    return largest;
}

void results_status(const char *path, char *text)
{
    memset(text, 0, 64);
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t attr = file < 0 ? -1 : H5Aopen(file, "status", H5P_DEFAULT);
    if (attr >= 0) {
        hid_t type = H5Aget_type(attr);
        if (H5Tget_class(type) == H5T_STRING && H5Tget_size(type) < 64)
            H5Aread(attr, type, text);
        H5Tclose(type);
        H5Aclose(attr);
    }
    if (file >= 0)
        H5Fclose(file);
}
