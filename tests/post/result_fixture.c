/* result_fixture.c: result files in the driver's layout, for the post tests. */
#include "result_fixture.h"
#include "ppcz_deck_names.h"

#include <hdf5.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Rows of /mesh/elset_names (write_elset_names). */
enum { ELSET_GRAVEL, ELSET_MATRIX, ELSET_COH_MATRIX, ELSET_COH_GRAVEL, ELSET_COH_WELLBORE,
       ELSET_COUNT };

static long grid_point(const fixture_grid *g, int i, int j) { return (long)j * (g->nx + 1) + i; }

/* Appends one cohesive element on edge p-q with two middle nodes at p and q. */
static long add_cohesive(fixture_grid *g, long p, long q, int gravel)
{
    long e = g->cohesive_count++, m = g->node_count;
    g->node_count += 2;
    for (int d = 0; d < 2; d++) {
        g->nodes[2 * m + d] = g->nodes[2 * p + d];
        g->nodes[2 * (m + 1) + d] = g->nodes[2 * q + d];
    }
    long rows[6] = {p, q, q, p, m, m + 1}; /* 3 faces 2, 4 faces 1: zero thickness */
    memcpy(&g->cohesive[6 * e], rows, sizeof rows);
    g->cohesive_elset[e] = gravel ? ELSET_COH_GRAVEL : ELSET_COH_MATRIX;
    return e;
}

/* A gravel disk of radius 0.3 m centred at (0.5, 0.5) m, by quad centroid. */
static int in_gravel(double x, double y) { return hypot(x - 0.5, y - 0.5) < 0.3; }

int fixture_grid_create(fixture_grid *g, int nx, int ny, double x0, double y0, double spacing)
{
    memset(g, 0, sizeof *g);
    g->nx = nx, g->ny = ny, g->x0 = x0, g->y0 = y0, g->spacing = spacing;
    g->bulk_count = (long)nx * ny;
    long points = (long)(nx + 1) * (ny + 1), edges = 2L * nx * ny + nx + ny;
    g->nodes = malloc((size_t)(points + 2 * edges + 1) * 2 * sizeof(double)); /* + an injection node */
    g->bulk = malloc((size_t)nx * ny * 4 * sizeof(long));
    g->bulk_elset = malloc((size_t)nx * ny * sizeof(long));
    g->cohesive = malloc((size_t)edges * 6 * sizeof(long));
    g->cohesive_elset = malloc((size_t)edges * sizeof(long));
    g->horizontal_edge = malloc((size_t)nx * (ny + 1) * sizeof(long));
    g->vertical_edge = malloc((size_t)(nx + 1) * ny * sizeof(long));
    if (!g->nodes || !g->bulk || !g->bulk_elset || !g->cohesive || !g->cohesive_elset ||
        !g->horizontal_edge || !g->vertical_edge)
        return -1;
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            g->nodes[2 * grid_point(g, i, j)] = x0 + i * spacing;
            g->nodes[2 * grid_point(g, i, j) + 1] = y0 + j * spacing;
        }
    g->node_count = points;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            long q = (long)j * nx + i, *b = &g->bulk[4 * q];
            b[0] = grid_point(g, i, j), b[1] = grid_point(g, i + 1, j);
            b[2] = grid_point(g, i + 1, j + 1), b[3] = grid_point(g, i, j + 1);
            int gravel = in_gravel(x0 + (i + 0.5) * spacing, y0 + (j + 0.5) * spacing);
            g->bulk_elset[q] = gravel ? ELSET_GRAVEL : ELSET_MATRIX;
        }
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i < nx; i++) {
            long *edge = &g->horizontal_edge[(long)j * nx + i];
            *edge = -1;
            if (j == 0 || j == ny) continue;
            int gravel = in_gravel(x0 + (i + 0.5) * spacing, y0 + j * spacing);
            *edge = add_cohesive(g, grid_point(g, i, j), grid_point(g, i + 1, j), gravel);
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i <= nx; i++) {
            long *edge = &g->vertical_edge[(long)j * (nx + 1) + i];
            *edge = -1;
            if (i == 0 || i == nx) continue;
            int gravel = in_gravel(x0 + i * spacing, y0 + (j + 0.5) * spacing);
            *edge = add_cohesive(g, grid_point(g, i, j), grid_point(g, i, j + 1), gravel);
        }
    return 0;
}

void fixture_grid_free(fixture_grid *g)
{
    free(g->nodes); free(g->bulk); free(g->bulk_elset); free(g->cohesive);
    free(g->cohesive_elset); free(g->horizontal_edge); free(g->vertical_edge);
    memset(g, 0, sizeof *g);
}

int fixture_frame_create(fixture_frame *f, const fixture_grid *g, double time)
{
    f->time = time;
    f->damage = calloc((size_t)g->cohesive_count, sizeof(double));
    f->opening = calloc((size_t)g->cohesive_count, sizeof(double));
    f->fluid_pressure = malloc((size_t)g->node_count * sizeof(double));
    f->displacement = calloc((size_t)g->node_count * 2, sizeof(double));
    if (!f->damage || !f->opening || !f->fluid_pressure || !f->displacement) return -1;
    for (long n = 0; n < g->node_count; n++) f->fluid_pressure[n] = NAN;
    return 0;
}

void fixture_frame_free(fixture_frame *f)
{
    free(f->damage); free(f->opening); free(f->fluid_pressure); free(f->displacement);
    memset(f, 0, sizeof *f);
}

/* The cohesive row of the s-th edge from (i0,j0) towards (i1,j1) along a
 * grid line (abs(i1 - i0) + abs(j1 - j0) edges), -1 if there is none. */
static long edge_along(const fixture_grid *g, int i0, int j0, int i1, int j1, int s)
{
    if (i0 != i1 && j0 != j1) return -1;
    int di = (i1 > i0) - (i1 < i0), dj = (j1 > j0) - (j1 < j0);
    int i = i0 + s * di, j = j0 + s * dj;
    return di ? g->horizontal_edge[(long)j * g->nx + (di > 0 ? i : i - 1)]
              : g->vertical_edge[(long)(dj > 0 ? j : j - 1) * (g->nx + 1) + i];
}

int fixture_frame_fracture(fixture_frame *f, const fixture_grid *g, int i0, int j0, int i1, int j1,
                           double opening, double pressure)
{
    if (i0 != i1 && j0 != j1) return -1;
    for (int s = 0; s < abs(i1 - i0) + abs(j1 - j0); s++) {
        long e = edge_along(g, i0, j0, i1, j1, s);
        if (e < 0) return -1;
        f->damage[e] = 1.0;
        f->opening[e] = opening;
        f->fluid_pressure[g->cohesive[6 * e + 4]] = pressure;
        f->fluid_pressure[g->cohesive[6 * e + 5]] = pressure;
    }
    return 0;
}

int fixture_grid_mark_wellbore(fixture_grid *g, int i0, int j0, int i1, int j1)
{
    if (i0 != i1 && j0 != j1) return -1;
    for (int s = 0; s < abs(i1 - i0) + abs(j1 - j0); s++) {
        long e = edge_along(g, i0, j0, i1, j1, s);
        if (e < 0) return -1;
        g->cohesive_elset[e] = ELSET_COH_WELLBORE;
    }
    return 0;
}

int fixture_join_injection(fixture_grid *g, int i0, int j0, int i1, int j1)
{
    long injection = g->node_count++;
    g->nodes[2 * injection] = g->x0 + 0.5 * (i0 + i1) * g->spacing;
    g->nodes[2 * injection + 1] = g->y0 + 0.5 * (j0 + j1) * g->spacing;
    long joined = 0;
    for (long e = 0; e < g->cohesive_count; e++)
        for (int end = 0; end < 2; end++) {
            long p = g->cohesive[6 * e + end];
            if (p >= (long)(g->nx + 1) * (g->ny + 1)) continue;
            int i = (int)(p % (g->nx + 1)), j = (int)(p / (g->nx + 1));
            int on_ring = i >= i0 && i <= i1 && j >= j0 && j <= j1 &&
                          (i == i0 || i == i1 || j == j0 || j == j1);
            if (on_ring) { g->cohesive[6 * e + 4 + end] = injection; joined++; }
        }
    return joined > 0 ? 0 : -1;
}

static int write_dataset(hid_t location, const char *name, hid_t type, int rank, hsize_t rows,
                         hsize_t columns, const void *data)
{
    hsize_t dims[2] = {rows, columns};
    hid_t space = H5Screate_simple(rank, dims, NULL);
    hid_t dataset = H5Dcreate2(location, name, type == H5T_NATIVE_DOUBLE ? H5T_IEEE_F64LE : H5T_STD_I64LE,
                               space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = dataset >= 0 ? H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : -1;
    if (dataset >= 0) H5Dclose(dataset);
    H5Sclose(space);
    return status < 0 ? -1 : 0;
}

static int write_attribute(hid_t location, const char *name, int count, const double *values)
{
    hsize_t dims[1] = {(hsize_t)count};
    hid_t space = H5Screate_simple(1, dims, NULL);
    hid_t attribute = H5Acreate2(location, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = attribute >= 0 ? H5Awrite(attribute, H5T_NATIVE_DOUBLE, values) : -1;
    if (attribute >= 0) H5Aclose(attribute);
    H5Sclose(space);
    return status < 0 ? -1 : 0;
}

static int write_elset_names(hid_t mesh)
{
    const char *names[ELSET_COUNT] = {PPCZ_ELSET_GRAVEL, PPCZ_ELSET_MATRIX, PPCZ_ELSET_COH_MATRIX,
                                      PPCZ_ELSET_COH_GRAVEL, PPCZ_ELSET_COH_WELLBORE};
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    hsize_t dims[1] = {ELSET_COUNT};
    hid_t space = H5Screate_simple(1, dims, NULL);
    hid_t dataset = H5Dcreate2(mesh, "elset_names", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = dataset >= 0 ? H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, names) : -1;
    if (dataset >= 0) H5Dclose(dataset);
    H5Sclose(space);
    H5Tclose(type);
    return status < 0 ? -1 : 0;
}

/* The wellbore's centre and radius, as ppcz-run writes them from the deck's *PARAMETER. */
static int write_wellbore(hid_t mesh, const fixture_options *o)
{
    int status = 0;
    if (o->write_wellbore)
        status = write_attribute(mesh, PPCZ_RESULTS_WELLBORE,
                                 o->wellbore_values ? o->wellbore_values : 2, o->wellbore);
    if (status == 0 && o->write_wellbore_radius)
        status = write_attribute(mesh, PPCZ_RESULTS_WELLBORE_RADIUS,
                                 o->wellbore_radius_values ? o->wellbore_radius_values : 1,
                                 o->wellbore_radius);
    return status;
}

static int write_mesh(hid_t file, const fixture_grid *g, const fixture_options *o)
{
    hid_t mesh = H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (mesh < 0) return -1;
    long *cohesive = malloc((size_t)g->cohesive_count * 6 * sizeof(long));
    long *ids = malloc((size_t)(g->node_count + g->cohesive_count + g->bulk_count + 1) * sizeof(long));
    int status = cohesive && ids ? 0 : -1;
    for (long k = 0; status == 0 && k < 6 * g->cohesive_count; k++)
        cohesive[k] = g->cohesive[k] + o->node_row_offset;
    for (long k = 0; status == 0 && k < g->node_count + g->cohesive_count + (long)g->nx * g->ny; k++)
        ids[k] = k + 1;
    long quads = (long)g->nx * g->ny;
    if (status == 0) status = write_dataset(mesh, "nodes", H5T_NATIVE_DOUBLE, 2, g->node_count, 2, g->nodes);
    if (status == 0) status = write_dataset(mesh, "node_ids", H5T_NATIVE_LONG, 1, g->node_count, 1, ids);
    if (status == 0) status = write_dataset(mesh, "bulk", H5T_NATIVE_LONG, 2, quads, 4, g->bulk);
    if (status == 0) status = write_dataset(mesh, "bulk_ids", H5T_NATIVE_LONG, 1, quads, 1, ids);
    if (status == 0) status = write_dataset(mesh, "bulk_elset", H5T_NATIVE_LONG, 1, quads, 1, g->bulk_elset);
    if (status == 0) status = write_dataset(mesh, "cohesive", H5T_NATIVE_LONG, 2, g->cohesive_count, 6, cohesive);
    if (status == 0) status = write_dataset(mesh, "cohesive_ids", H5T_NATIVE_LONG, 1, g->cohesive_count, 1, ids + quads);
    if (status == 0) status = write_dataset(mesh, "cohesive_elset", H5T_NATIVE_LONG, 1, g->cohesive_count, 1, g->cohesive_elset);
    if (status == 0) status = write_elset_names(mesh);
    if (status == 0) status = write_wellbore(mesh, o);
    free(cohesive);
    free(ids);
    H5Gclose(mesh);
    return status;
}

static int write_frames(hid_t file, const fixture_grid *g, const fixture_options *o)
{
    hid_t frames = H5Gcreate2(file, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int status = frames >= 0 ? 0 : -1;
    for (int k = 0; k < o->frame_count && status == 0; k++) {
        char name[16];
        snprintf(name, sizeof name, "%06d", k);
        hid_t frame = H5Gcreate2(frames, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (frame < 0) { status = -1; break; }
        const fixture_frame *f = &o->frames[k];
        double attributes[3] = {f->time, 1, k};
        status = write_attribute(frame, "time", 1, &attributes[0]);
        if (status == 0) status = write_attribute(frame, "step", 1, &attributes[1]);
        if (status == 0) status = write_attribute(frame, "increment", 1, &attributes[2]);
        double *por = malloc((size_t)g->node_count * sizeof(double));
        for (long n = 0; por && n < g->node_count; n++) por[n] = n < (long)(g->nx + 1) * (g->ny + 1) ? 0 : NAN;
        if (!por) status = -1;
        if (status == 0) status = write_dataset(frame, "U", H5T_NATIVE_DOUBLE, 2, g->node_count, 2, f->displacement);
        if (status == 0) status = write_dataset(frame, "POR", H5T_NATIVE_DOUBLE, 1, g->node_count, 1, por);
        if (status == 0) status = write_dataset(frame, "PF", H5T_NATIVE_DOUBLE, 1, g->node_count, 1, f->fluid_pressure);
        if (status == 0) status = write_dataset(frame, "SDEG", H5T_NATIVE_DOUBLE, 1, g->cohesive_count, 1, f->damage);
        if (status == 0) status = write_dataset(frame, "OPENING", H5T_NATIVE_DOUBLE, 1, g->cohesive_count, 1, f->opening);
        free(por);
        H5Gclose(frame);
    }
    if (frames >= 0) H5Gclose(frames);
    return status;
}

static int write_history(hid_t file, const fixture_options *o)
{
    const char *names[8] = {"time", "injection_pressure", "injected_volume", "fracture_volume",
                            "leakoff_volume", "newton_iterations", "cutbacks", "wall_seconds"};
    hid_t history = H5Gcreate2(file, "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int n = o->frame_count > 0 ? o->frame_count : 1, status = history >= 0 ? 0 : -1;
    double *values = malloc((size_t)n * sizeof(double));
    for (int c = 0; c < 8 && status == 0 && values; c++) {
        for (int k = 0; k < n; k++) {
            double t = o->frame_count > 0 ? o->frames[k].time : 0;
            values[k] = c == 0 ? t : c == 1 ? 3e7 - 1e6 * t : c == 2 ? 1e-3 * t : c == 3 ? 0.8e-3 * t
                      : c == 4 ? 0.2e-3 * t : c == 5 ? 4 : c == 6 ? 0 : 0.1 * k;
        }
        status = write_dataset(history, names[c], H5T_NATIVE_DOUBLE, 1, (hsize_t)n, 1, values);
    }
    if (!values) status = -1;
    free(values);
    if (history >= 0) H5Gclose(history);
    return status;
}

/* The driver's root attribute "status", a fixed-length string. */
static int write_status(hid_t file, const char *text)
{
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, strlen(text));
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attribute = H5Acreate2(file, "status", type, space, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = attribute >= 0 ? H5Awrite(attribute, type, text) : -1;
    if (attribute >= 0) H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    return status < 0 ? -1 : 0;
}

int fixture_write(const char *path, const fixture_grid *g, const fixture_options *o)
{
    hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) return -1;
    int status = write_status(file, "complete");
    if (status == 0) status = write_mesh(file, g, o);
    if (status == 0 && o->write_frames) status = write_frames(file, g, o);
    if (status == 0) status = write_history(file, o);
    H5Fclose(file);
    return status;
}
