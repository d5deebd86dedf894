/* hdf5_read.c: every HDF5 call of ppcz-post, translated into the ppcz error
 * convention.  HDF5's automatic error-stack printing is switched off once, so a
 * bad file gives one message of ours instead of a page of library traces. */
#include "post_hdf5.h"
#include "ppcz_error.h"

#include <hdf5.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(sizeof(hid_t) == sizeof(int64_t), "hid_t is stored as int64_t");

int ppcz_post_h5_open(const char *path, ppcz_post_h5 *file)
{
    file->id = -1;
    file->name = path;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    FILE *probe = fopen(path, "rb");
    PPCZ_CHECK(probe, PPCZ_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    fclose(probe);
    htri_t is_hdf5 = H5Fis_hdf5(path);
    PPCZ_CHECK(is_hdf5 > 0, PPCZ_ERR_INPUT, "%s: not an HDF5 file", path);
    /* Without file locking, a result that ppcz-run is still writing (it flushes
     * every frame) can be read while it runs. */
    hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    if (access >= 0) H5Pset_file_locking(access, 0, 1);
    hid_t id = H5Fopen(path, H5F_ACC_RDONLY, access >= 0 ? access : H5P_DEFAULT);
    if (access >= 0) H5Pclose(access);
    PPCZ_CHECK(id >= 0, PPCZ_ERR_IO, "%s: HDF5 could not open the file", path);
    file->id = id;
    return 0;
}

void ppcz_post_h5_close(ppcz_post_h5 *file)
{
    if (file && file->id >= 0) H5Fclose((hid_t)file->id);
    if (file) file->id = -1;
}

int ppcz_post_h5_exists(const ppcz_post_h5 *file, const char *path)
{
    char partial[1024];
    size_t length = strlen(path);
    if (length >= sizeof partial || path[0] != '/') return 0;
    /* H5Lexists needs every intermediate group to exist: test each prefix. */
    for (size_t k = 1; k <= length; k++) {
        if (path[k] != '/' && path[k] != '\0') continue;
        memcpy(partial, path, k);
        partial[k] = '\0';
        if (H5Lexists((hid_t)file->id, partial, H5P_DEFAULT) <= 0) return 0;
    }
    return 1;
}

/* Opens a dataset and checks its shape; returns the dataset id or a status. */
static int open_shaped(const ppcz_post_h5 *file, const char *path, long rows, int columns,
                       hid_t *dataset, long *rows_found)
{
    PPCZ_CHECK(ppcz_post_h5_exists(file, path), PPCZ_ERR_INPUT, "%s: no dataset %s", file->name, path);
    hid_t id = H5Dopen2((hid_t)file->id, path, H5P_DEFAULT);
    PPCZ_CHECK(id >= 0, PPCZ_ERR_INPUT, "%s: %s is not a readable dataset", file->name, path);
    hid_t space = H5Dget_space(id);
    int rank = space >= 0 ? H5Sget_simple_extent_ndims(space) : -1;
    hsize_t dims[2] = {0, 0};
    if (rank >= 1 && rank <= 2) H5Sget_simple_extent_dims(space, dims, NULL);
    if (space >= 0) H5Sclose(space);
    int cols_found = rank == 2 ? (int)dims[1] : (rank == 1 ? 0 : -1);
    int shape_ok = rank >= 1 && rank <= 2 && (rows < 0 || (long)dims[0] == rows) &&
                   (cols_found == columns || (columns == 0 && cols_found == 1));
    if (!shape_ok) {
        H5Dclose(id);
        char expected[64];
        if (columns) {
            if (rows < 0) snprintf(expected, sizeof expected, "[N,%d]", columns);
            else snprintf(expected, sizeof expected, "[%ld,%d]", rows, columns);
        } else {
            if (rows < 0) snprintf(expected, sizeof expected, "[N]");
            else snprintf(expected, sizeof expected, "[%ld]", rows);
        }
        if (rank == 2)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s has shape [%llu,%llu], expected %s", file->name,
                             path, (unsigned long long)dims[0], (unsigned long long)dims[1], expected);
        if (rank == 1)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s has shape [%llu], expected %s", file->name, path,
                             (unsigned long long)dims[0], expected);
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s has rank %d, expected %s", file->name, path, rank,
                         expected);
    }
    *dataset = id;
    *rows_found = (long)dims[0];
    return 0;
}

int ppcz_post_h5_read(const ppcz_post_h5 *file, const char *path, ppcz_post_h5_type type, long rows,
                 int columns, void **data, long *rows_read)
{
    *data = NULL;
    hid_t dataset;
    long found;
    PPCZ_CALL(open_shaped(file, path, rows, columns, &dataset, &found));
    if (type == PPCZ_POST_H5_LONG) {
        hid_t file_type = H5Dget_type(dataset);
        H5T_class_t class = file_type >= 0 ? H5Tget_class(file_type) : H5T_NO_CLASS;
        if (file_type >= 0) H5Tclose(file_type);
        if (class != H5T_INTEGER) {
            H5Dclose(dataset);
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s holds no integers (row numbers must be)",
                             file->name, path);
        }
    }
    size_t item = type == PPCZ_POST_H5_DOUBLE ? sizeof(double) : sizeof(long);
    size_t values = (size_t)found * (size_t)(columns ? columns : 1);
    void *buffer = malloc(values ? values * item : 1);
    if (!buffer) {
        H5Dclose(dataset);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory for %s (%zu values)", file->name, path, values);
    }
    hid_t memory_type = type == PPCZ_POST_H5_DOUBLE ? H5T_NATIVE_DOUBLE : H5T_NATIVE_LONG;
    herr_t status = values ? H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) : 0;
    H5Dclose(dataset);
    if (status < 0) {
        free(buffer);
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s could not be read as %s", file->name, path,
                         type == PPCZ_POST_H5_DOUBLE ? "numbers" : "integers");
    }
    *data = buffer;
    if (rows_read) *rows_read = found;
    return 0;
}

/* Copies fixed-length or variable-length strings into malloc'ed C strings. */
static int read_string_values(hid_t dataset, hid_t file_type, size_t count, char **out)
{
    if (H5Tis_variable_str(file_type) > 0) {
        char **raw = calloc(count ? count : 1, sizeof *raw);
        if (!raw) return -1;
        hid_t memory_type = H5Tcopy(H5T_C_S1);
        H5Tset_size(memory_type, H5T_VARIABLE);
        herr_t status = H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw);
        for (size_t k = 0; k < count && status >= 0; k++) out[k] = strdup(raw[k] ? raw[k] : "");
        if (status >= 0) {
            hid_t space = H5Dget_space(dataset);
            H5Dvlen_reclaim(memory_type, space, H5P_DEFAULT, raw);
            H5Sclose(space);
        }
        H5Tclose(memory_type);
        free(raw);
        return status < 0 ? -1 : 0;
    }
    size_t size = H5Tget_size(file_type);
    char *raw = calloc(count ? count : 1, size + 1);
    if (!raw || size == 0) { free(raw); return -1; }
    hid_t memory_type = H5Tcopy(H5T_C_S1);
    H5Tset_size(memory_type, size + 1); /* room for the terminator of a space-padded name */
    herr_t status = H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw);
    H5Tclose(memory_type);
    for (size_t k = 0; k < count && status >= 0; k++) {
        char *name = raw + k * (size + 1);
        name[size] = '\0';
        for (size_t end = strlen(name); end > 0 && name[end - 1] == ' '; end--) name[end - 1] = '\0';
        out[k] = strdup(name);
    }
    free(raw);
    return status < 0 ? -1 : 0;
}

int ppcz_post_h5_read_strings(const ppcz_post_h5 *file, const char *path, long *count, char ***strings)
{
    *strings = NULL;
    *count = 0;
    hid_t dataset;
    long found;
    PPCZ_CALL(open_shaped(file, path, -1, 0, &dataset, &found));
    hid_t file_type = H5Dget_type(dataset);
    char **out = calloc(found ? (size_t)found : 1, sizeof *out);
    int status = -1;
    if (out && file_type >= 0 && H5Tget_class(file_type) == H5T_STRING)
        status = read_string_values(dataset, file_type, (size_t)found, out);
    if (file_type >= 0) H5Tclose(file_type);
    H5Dclose(dataset);
    for (long k = 0; k < found && status == 0 && out; k++)
        if (!out[k]) status = -1;
    if (status < 0) {
        for (long k = 0; out && k < found; k++) free(out[k]);
        free(out);
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: %s could not be read as strings", file->name, path);
    }
    *strings = out;
    *count = found;
    return 0;
}

int ppcz_post_h5_read_attribute(const ppcz_post_h5 *file, const char *object, const char *name,
                           int count, double *values)
{
    if (!ppcz_post_h5_exists(file, object) && strcmp(object, "/") != 0) return 0;
    if (H5Aexists_by_name((hid_t)file->id, object, name, H5P_DEFAULT) <= 0) return 0;
    hid_t attribute = H5Aopen_by_name((hid_t)file->id, object, name, H5P_DEFAULT, H5P_DEFAULT);
    PPCZ_CHECK(attribute >= 0, PPCZ_ERR_INPUT, "%s: attribute %s of %s cannot be opened",
               file->name, name, object);
    hid_t space = H5Aget_space(attribute);
    hssize_t points = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    if (space >= 0) H5Sclose(space);
    herr_t status = -1;
    if (points == count) status = H5Aread(attribute, H5T_NATIVE_DOUBLE, values);
    H5Aclose(attribute);
    PPCZ_CHECK(status >= 0, PPCZ_ERR_INPUT, "%s: attribute %s of %s is not %d number%s",
               file->name, name, object, count, count == 1 ? "" : "s");
    return 1;
}

int ppcz_post_h5_list_groups(const ppcz_post_h5 *file, const char *path, long *count, char ***names)
{
    *names = NULL;
    *count = 0;
    PPCZ_CHECK(ppcz_post_h5_exists(file, path), PPCZ_ERR_INPUT, "%s: no group %s", file->name, path);
    H5G_info_t info;
    PPCZ_CHECK(H5Gget_info_by_name((hid_t)file->id, path, &info, H5P_DEFAULT) >= 0,
               PPCZ_ERR_INPUT, "%s: %s is not a group", file->name, path);
    char **out = calloc(info.nlinks ? info.nlinks : 1, sizeof *out);
    PPCZ_CHECK(out, PPCZ_ERR_NOMEM, "%s: no memory to list %s", file->name, path);
    long found = 0;
    for (hsize_t k = 0; k < info.nlinks; k++) {
        char name[256], child[1024];
        ssize_t length = H5Lget_name_by_idx((hid_t)file->id, path, H5_INDEX_NAME, H5_ITER_INC, k,
                                            name, sizeof name, H5P_DEFAULT);
        if (length <= 0 || (size_t)length >= sizeof name) continue;
        snprintf(child, sizeof child, "%s/%s", path, name);
        H5O_info_t object;
        if (H5Oget_info_by_name2((hid_t)file->id, child, &object, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
            object.type != H5O_TYPE_GROUP)
            continue;
        out[found] = strdup(name);
        if (out[found]) found++;
    }
    *names = out;
    *count = found;
    return 0;
}

int ppcz_post_h5_read_text_attribute(const ppcz_post_h5 *file, const char *object, const char *name,
                                char *text, size_t size)
{
    text[0] = '\0';
    if (!ppcz_post_h5_exists(file, object) && strcmp(object, "/") != 0) return 0;
    if (H5Aexists_by_name((hid_t)file->id, object, name, H5P_DEFAULT) <= 0) return 0;
    hid_t attribute = H5Aopen_by_name((hid_t)file->id, object, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t type = attribute >= 0 ? H5Aget_type(attribute) : -1;
    herr_t status = -1;
    if (type >= 0 && H5Tget_class(type) != H5T_STRING) { /* not text: as if absent */
        H5Tclose(type);
        H5Aclose(attribute);
        return 0;
    }
    if (type >= 0) {
        hid_t memory = H5Tcopy(H5T_C_S1);
        if (H5Tis_variable_str(type) > 0) {
            char *value = NULL;
            H5Tset_size(memory, H5T_VARIABLE);
            status = H5Aread(attribute, memory, &value);
            if (status >= 0 && value) snprintf(text, size, "%s", value);
            if (value) H5free_memory(value);
        } else {
            size_t length = H5Tget_size(type);
            char *value = calloc(length + 1, 1);
            H5Tset_size(memory, length + 1);
            status = value ? H5Aread(attribute, memory, value) : -1;
            if (status >= 0) snprintf(text, size, "%s", value);
            free(value);
        }
        H5Tclose(memory);
    }
    if (type >= 0) H5Tclose(type);
    if (attribute >= 0) H5Aclose(attribute);
    PPCZ_CHECK(status >= 0, PPCZ_ERR_INPUT, "%s: attribute %s of %s is not text", file->name, name,
               object);
    for (size_t end = strlen(text); end > 0 && text[end - 1] == ' '; end--) text[end - 1] = '\0';
    return 1;
}
