/* gmsh_mesh.c: meshes through the gmsh C API (the only file that talks to gmsh;
 * gmsh's ierr is translated here, and arrays it returns go back to gmshFree).
 *
 * Conforming mesh: OpenCASCADE rectangle, minus the wellbore, fragmented by
 * the gravel disks.  gmsh 4.8.4 measured here: the quad algorithm 8 segfaults
 * on dense packings and blossom recombination leaves triangles, so we mesh
 * with Frontal-Delaunay (6), recombine, and split every element once
 * (Mesh.SubdivisionAlgorithm = 1): all quads, sizes doubled beforehand.
 * Every element is checked to be a quad; no triangle survives.
 *
 * User geometry: a .geo (meshed here the same way unless it says otherwise)
 * or a .msh, with surface physical groups named "matrix" and "gravel"; each
 * gravel surface entity is one grain. */
#include "prep_internal.h"
#include "ppcz_error.h"

#include <gmshc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int gmsh_status(int ierr, const char *what)
{
    if (ierr == 0)
        return 0;
    return PPCZ_FAIL(PPCZ_ERR_LIBRARY, "gmsh: %s failed (error %d)", what, ierr);
}

#define GMSH_TRY(call, what)                    \
    do {                                        \
        int ierr = 0;                           \
        call;                                   \
        rc = gmsh_status(ierr, what);           \
        if (rc < 0)                             \
            goto done;                          \
    } while (0)

static void set_option(const char *name, double value)
{
    int ierr = 0;
    gmshOptionSetNumber(name, value, &ierr);
}

static void start_gmsh(void)
{
    int ierr = 0;
    gmshInitialize(0, NULL, 0, &ierr);
    set_option("General.Verbosity", getenv("PPCZ_GMSH_VERBOSE") ? 5 : 1);
}

static void all_quad_options(void)
{
    set_option("Mesh.Algorithm", 6);
    set_option("Mesh.RecombineAll", 1);
    set_option("Mesh.RecombinationAlgorithm", 1);
    set_option("Mesh.SubdivisionAlgorithm", 1);
    set_option("Mesh.ElementOrder", 1);
}

/* One surface entity and the phase its quads get. */
struct surface { int tag, phase, grain; };

/* Collect nodes and quads of the given surfaces into a new mesh. */
static int extract_mesh(const struct surface *surfaces, int count, const char *who,
                        struct ppcz_mesh **result)
{
    int rc = 0;
    size_t *node_tags = NULL, node_n = 0, coord_n = 0, param_n = 0;
    double *coord = NULL, *param = NULL;
    int *index_of_tag = NULL;
    struct ppcz_mesh *m = NULL;
    GMSH_TRY(gmshModelMeshGetNodes(&node_tags, &node_n, &coord, &coord_n, &param, &param_n, -1, -1,
                                   0, 0, &ierr), "reading the mesh nodes");
    size_t max_tag = 0;
    for (size_t i = 0; i < node_n; i++)
        max_tag = node_tags[i] > max_tag ? node_tags[i] : max_tag;
    index_of_tag = malloc((max_tag + 1) * sizeof(int));
    if (!index_of_tag) {
        rc = PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory for %zu nodes", who, node_n);
        goto done;
    }
    for (size_t i = 0; i <= max_tag; i++)
        index_of_tag[i] = -1;
    for (size_t i = 0; i < node_n; i++)
        index_of_tag[node_tags[i]] = (int)i;

    /* Two passes: count the quads, then fill. */
    for (int pass = 0; pass < 2; pass++) {
        int quads = 0;
        for (int s = 0; s < count; s++) {
            int *types = NULL;
            size_t types_n = 0, **etags = NULL, *etags_n = NULL, etags_nn = 0, **ntags = NULL,
                   *ntags_n = NULL, ntags_nn = 0;
            GMSH_TRY(gmshModelMeshGetElements(&types, &types_n, &etags, &etags_n, &etags_nn, &ntags,
                                              &ntags_n, &ntags_nn, 2, surfaces[s].tag, &ierr),
                     "reading the mesh elements");
            for (size_t t = 0; t < types_n && rc == 0; t++) {
                if (types[t] != 3) {
                    rc = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: surface %d has %zu elements that are not "
                                   "4-node quads (gmsh type %d%s): the mesh must be all quads",
                                   who, surfaces[s].tag, etags_n[t], types[t],
                                   types[t] == 2 ? ", triangles" : "");
                    break;
                }
                for (size_t e = 0; pass == 1 && e < etags_n[t]; e++) {
                    for (int k = 0; k < 4; k++) {
                        size_t tag = ntags[t][4 * e + (size_t)k];
                        m->quad[4 * (quads + (int)e) + k] = tag <= max_tag ? index_of_tag[tag] : -1;
                    }
                    m->phase[quads + (int)e] = surfaces[s].phase;
                    m->grain[quads + (int)e] = surfaces[s].grain;
                }
                quads += (int)etags_n[t];
            }
            for (size_t t = 0; t < types_n; t++) {
                gmshFree(etags[t]);
                gmshFree(ntags[t]);
            }
            gmshFree(types);
            gmshFree(etags);
            gmshFree(etags_n);
            gmshFree(ntags);
            gmshFree(ntags_n);
            if (rc < 0)
                goto done;
        }
        if (pass == 0) {
            m = ppcz_mesh_alloc((int)node_n, quads);
            if (!m) {
                rc = PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory for %d quads", who, quads);
                goto done;
            }
            for (size_t i = 0; i < node_n; i++) {
                m->xy[2 * i] = coord[3 * i];
                m->xy[2 * i + 1] = coord[3 * i + 1];
            }
        }
    }
done:
    gmshFree(node_tags);
    gmshFree(coord);
    gmshFree(param);
    free(index_of_tag);
    if (rc < 0) {
        ppcz_mesh_destroy(m);
        return rc;
    }
    *result = m;
    return 0;
}

/* Size at the boundary points of an entity list. */
static void set_boundary_size(int *dim_tags, size_t n, double size)
{
    int ierr = 0, *points = NULL;
    size_t points_n = 0;
    if (n == 0)
        return;
    gmshModelGetBoundary(dim_tags, n, &points, &points_n, 0, 0, 1, &ierr);
    if (ierr == 0)
        gmshModelMeshSetSize(points, points_n, size, &ierr);
    gmshFree(points);
}

int ppcz_conforming_mesh(const struct ppcz_scene *s, const struct ppcz_packing *packing,
                         struct ppcz_mesh **result)
{
    double t0 = prep_seconds();
    int rc = 0, matrix_tag = 0;
    int *tools = NULL, *out = NULL, **map = NULL;
    size_t out_n = 0, *map_n = NULL, map_nn = 0;
    struct surface *surfaces = NULL;
    int gravel_count = packing ? packing->count : 0;
    struct ppcz_mesh *m = NULL;
    *result = NULL;
    /* Subdivision splits each element in two along each direction. */
    const double h = 2 * s->mesh_size;
    const double h_gravel = 2 * (s->gravel_mesh_size > 0 ? s->gravel_mesh_size : s->mesh_size);
    const double h_well = 2 * (s->wellbore_mesh_size > 0 ? s->wellbore_mesh_size : s->mesh_size);
    start_gmsh();
    GMSH_TRY(gmshModelAdd("specimen", &ierr), "creating the model");
    GMSH_TRY(matrix_tag = gmshModelOccAddRectangle(-0.5 * s->width, -0.5 * s->height, 0, s->width,
                                                   s->height, -1, 0, &ierr), "adding the domain");
    if (s->wellbore_diameter > 0) {
        int object[2] = {2, matrix_tag}, tool[2] = {2, 0}, *cut = NULL, **cut_map = NULL;
        size_t cut_n = 0, *cut_map_n = NULL, cut_map_nn = 0;
        double r = 0.5 * s->wellbore_diameter;
        GMSH_TRY(tool[1] = gmshModelOccAddDisk(s->wellbore_x, s->wellbore_y, 0, r, r, -1, &ierr),
                 "adding the wellbore");
        int ierr = 0;
        gmshModelOccCut(object, 2, tool, 2, &cut, &cut_n, &cut_map, &cut_map_n, &cut_map_nn, -1, 1, 1,
                        &ierr);
        if (ierr == 0 && cut_n >= 2)
            matrix_tag = cut[1];
        for (size_t i = 0; i < cut_map_nn; i++)
            gmshFree(cut_map[i]);
        gmshFree(cut_map);
        gmshFree(cut_map_n);
        gmshFree(cut);
        GMSH_TRY(ierr = ierr ? ierr : (cut_n < 2 ? -1 : 0), "cutting the wellbore out");
    }
    tools = malloc((size_t)(2 * gravel_count + 2) * sizeof(int));
    surfaces = malloc((size_t)(2 * gravel_count + 16) * sizeof *surfaces);
    if (!tools || !surfaces) {
        rc = PPCZ_FAIL(PPCZ_ERR_NOMEM, "conforming mesh: no memory");
        goto done;
    }
    for (int k = 0; k < gravel_count; k++) {
        const struct ppcz_gravel *g = &packing->gravels[k];
        tools[2 * k] = 2;
        GMSH_TRY(tools[2 * k + 1] = gmshModelOccAddDisk(g->x, g->y, 0, g->radius, g->radius, -1, &ierr),
                 "adding a gravel disk");
    }
    int count = 0;
    if (gravel_count > 0) {
        int object[2] = {2, matrix_tag};
        GMSH_TRY(gmshModelOccFragment(object, 2, tools, (size_t)(2 * gravel_count), &out, &out_n, &map,
                                      &map_n, &map_nn, -1, 1, 1, &ierr),
                 "fragmenting the domain by the gravels");
        GMSH_TRY(gmshModelOccSynchronize(&ierr), "synchronizing the geometry");
        /* map[0] is the matrix object, map[1 + k] gravel k's pieces. */
        int *is_gravel = calloc(out_n / 2 + 1, sizeof(int));
        if (!is_gravel) {
            rc = PPCZ_FAIL(PPCZ_ERR_NOMEM, "conforming mesh: no memory");
            goto done;
        }
        for (size_t k = 1; k < map_nn; k++)
            for (size_t i = 0; i + 1 < map_n[k]; i += 2)
                if (map[k][i] == 2) {
                    surfaces[count++] = (struct surface){map[k][i + 1], PPCZ_PHASE_GRAVEL, (int)k - 1};
                    for (size_t j = 0; j + 1 < out_n; j += 2)
                        if (out[j] == 2 && out[j + 1] == map[k][i + 1])
                            is_gravel[j / 2] = 1;
                }
        for (size_t j = 0; j + 1 < out_n; j += 2)
            if (out[j] == 2 && !is_gravel[j / 2])
                surfaces[count++] = (struct surface){out[j + 1], PPCZ_PHASE_MATRIX, -1};
        free(is_gravel);
    } else {
        GMSH_TRY(gmshModelOccSynchronize(&ierr), "synchronizing the geometry");
        surfaces[count++] = (struct surface){matrix_tag, PPCZ_PHASE_MATRIX, -1};
    }
    set_option("Mesh.MeshSizeMax", h);
    set_option("Mesh.MeshSizeMin", 0.25 * fmin(h, fmin(h_gravel, h_well)));
    set_option("Mesh.MeshSizeFromCurvature", 0);
    set_option("Mesh.MeshSizeExtendFromBoundary", 1);
    {
        int all[2] = {2, 0};
        for (int i = 0; i < count; i++) {
            all[1] = surfaces[i].tag;
            set_boundary_size(all, 2, surfaces[i].phase == PPCZ_PHASE_GRAVEL ? h_gravel : h);
        }
        if (s->wellbore_diameter > 0) { /* the wall points: those on the wellbore circle */
            int *points = NULL, ierr = 0;
            size_t points_n = 0;
            gmshModelGetEntities(&points, &points_n, 0, &ierr);
            for (size_t i = 0; ierr == 0 && i + 1 < points_n; i += 2) {
                double *xyz = NULL;
                size_t xyz_n = 0;
                gmshModelGetValue(0, points[i + 1], NULL, 0, &xyz, &xyz_n, &ierr);
                int on_wall = ierr == 0 && xyz_n >= 3 &&
                              fabs(hypot(xyz[0] - s->wellbore_x, xyz[1] - s->wellbore_y) -
                                   0.5 * s->wellbore_diameter) < 1e-9 * s->width;
                gmshFree(xyz);
                if (on_wall)
                    gmshModelMeshSetSize(&points[i], 2, h_well, &ierr);
            }
            gmshFree(points);
        }
    }
    all_quad_options();
    GMSH_TRY(gmshModelMeshGenerate(2, &ierr), "meshing (try a larger packing.min_gap_mm or "
             "mesh.method = structured)");
    rc = extract_mesh(surfaces, count, "conforming mesh", &m);
    if (rc == 0)
        rc = ppcz_mesh_compact(m);
    if (rc == 0)
        rc = ppcz_mesh_check(m, s->min_quality);
done:
    if (map) {
        for (size_t i = 0; i < map_nn; i++)
            gmshFree(map[i]);
    }
    gmshFree(map);
    gmshFree(map_n);
    gmshFree(out);
    free(tools);
    free(surfaces);
    {
        int ierr = 0;
        gmshFinalize(&ierr);
    }
    if (rc < 0) {
        ppcz_mesh_destroy(m);
        return rc;
    }
    m->seconds = prep_seconds() - t0;
    *result = m;
    return 0;
}

/* The surfaces of the physical group named name (dim 2), or -1 when absent. */
static int group_surfaces(const char *name, int **tags, size_t *tags_n)
{
    int *groups = NULL, ierr = 0, found = -1;
    size_t groups_n = 0;
    gmshModelGetPhysicalGroups(&groups, &groups_n, 2, &ierr);
    for (size_t i = 0; ierr == 0 && i + 1 < groups_n && found < 0; i += 2) {
        char *group_name = NULL;
        gmshModelGetPhysicalName(2, groups[i + 1], &group_name, &ierr);
        if (ierr == 0 && group_name && strcasecmp(group_name, name) == 0) {
            gmshModelGetEntitiesForPhysicalGroup(2, groups[i + 1], tags, tags_n, &ierr);
            found = ierr == 0;
        }
        gmshFree(group_name);
    }
    gmshFree(groups);
    return found;
}

int ppcz_user_mesh(const struct ppcz_scene *s, const char *path, struct ppcz_mesh **result)
{
    double t0 = prep_seconds();
    int rc = 0, *matrix = NULL, *gravel = NULL, *entities = NULL;
    size_t matrix_n = 0, gravel_n = 0, entities_n = 0;
    struct surface *surfaces = NULL;
    struct ppcz_mesh *m = NULL;
    *result = NULL;
    FILE *probe = fopen(path, "r");
    if (!probe)
        return PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot open the geometry", path);
    fclose(probe);
    start_gmsh();
    {
        int ierr = 0;
        gmshOpen(path, &ierr);
        if (ierr) {
            rc = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: gmsh could not read it (error %d; run gmsh on it "
                           "to see why)", path, ierr);
            goto done;
        }
    }
    if (group_surfaces("matrix", &matrix, &matrix_n) < 1 || group_surfaces("gravel", &gravel, &gravel_n) < 1) {
        rc = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: missing surface physical group '%s' (a user geometry "
                       "needs Physical Surface(\"matrix\") and Physical Surface(\"gravel\"))", path,
                       matrix ? "gravel" : "matrix");
        goto done;
    }
    GMSH_TRY(gmshModelGetEntities(&entities, &entities_n, 2, &ierr), "listing surfaces");
    surfaces = malloc((matrix_n + gravel_n + 1) * sizeof *surfaces);
    if (!surfaces) {
        rc = PPCZ_FAIL(PPCZ_ERR_NOMEM, "%s: no memory", path);
        goto done;
    }
    int count = 0;
    for (size_t i = 0; i + 1 < entities_n; i += 2) {
        int tag = entities[i + 1], in_matrix = 0, in_gravel = 0;
        for (size_t j = 0; j < matrix_n; j++)
            in_matrix |= matrix[j] == tag;
        for (size_t j = 0; j < gravel_n; j++)
            in_gravel |= gravel[j] == tag;
        if (in_matrix == in_gravel) {
            rc = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s: surface %d is in %s of the groups 'matrix' and 'gravel'",
                           path, tag, in_matrix ? "both" : "neither");
            goto done;
        }
        surfaces[count++] = (struct surface){tag, in_gravel ? PPCZ_PHASE_GRAVEL : PPCZ_PHASE_MATRIX,
                                             in_gravel ? tag : -1};
    }
    {
        size_t *tags = NULL, tags_n = 0;
        double *coord = NULL, *param = NULL;
        size_t coord_n = 0, param_n = 0;
        int ierr = 0;
        gmshModelMeshGetNodes(&tags, &tags_n, &coord, &coord_n, &param, &param_n, 2, -1, 1, 0, &ierr);
        gmshFree(tags);
        gmshFree(coord);
        gmshFree(param);
        if (tags_n == 0) { /* a geometry, not a mesh: mesh it, all quads unless it chose */
            double subdivision = 0, recombine = 0;
            gmshOptionGetNumber("Mesh.SubdivisionAlgorithm", &subdivision, &ierr);
            gmshOptionGetNumber("Mesh.RecombineAll", &recombine, &ierr);
            if (subdivision == 0 && recombine == 0)
                all_quad_options();
            if (s->mesh_size > 0)
                set_option("Mesh.MeshSizeMax", fmin(1e22, 2 * s->mesh_size));
            GMSH_TRY(gmshModelMeshGenerate(2, &ierr), "meshing the user geometry");
        }
    }
    rc = extract_mesh(surfaces, count, path, &m);
    if (rc == 0)
        rc = ppcz_mesh_compact(m);
    if (rc == 0)
        rc = ppcz_mesh_check(m, s->min_quality);
done:
    gmshFree(matrix);
    gmshFree(gravel);
    gmshFree(entities);
    free(surfaces);
    {
        int ierr = 0;
        gmshFinalize(&ierr);
    }
    if (rc < 0) {
        ppcz_mesh_destroy(m);
        return rc;
    }
    m->seconds = prep_seconds() - t0;
    *result = m;
    return 0;
}
