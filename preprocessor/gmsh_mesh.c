/* gmsh_mesh.c: meshes through the gmsh C API (the only file that talks to gmsh;
 * gmsh's ierr is translated here, and arrays it returns go back to gmshFree).
 *
 * Conforming mesh: built-in kernel, the domain a plane surface with the
 * wellbore and every gravel circle as holes, each gravel a surface.  gmsh 4.8.4 measured here: the quad algorithm 8 segfaults
 * on dense packings and blossom recombination leaves triangles, so we mesh
 * with Frontal-Delaunay (6), recombine, and split every element once
 * (Mesh.SubdivisionAlgorithm = 1): all quads, sizes doubled beforehand.
 * Every element is checked to be a quad; no triangle survives.
 *
 * User geometry: a .geo (meshed here the same way unless it says otherwise)
 * or a .msh, with surface physical groups named "matrix" and "gravel"; each
 * gravel surface entity is one grain. */
#include "prep_internal.h"
#include "ppcz_clock.h"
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
    set_option("General.Verbosity", getenv("PPCZ_GMSH_VERBOSE") ? 5 : 0);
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
                        struct ppcz_prep_mesh **result)
{
    int rc = 0;
    size_t *node_tags = NULL, node_n = 0, coord_n = 0, param_n = 0;
    double *coord = NULL, *param = NULL;
    int *index_of_tag = NULL;
    struct ppcz_prep_mesh *m = NULL;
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
            m = ppcz_prep_mesh_alloc((int)node_n, quads);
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
        ppcz_prep_mesh_destroy(m);
        return rc;
    }
    *result = m;
    return 0;
}

/* A circle of the built-in kernel: centre point and four quarter arcs (arcs
 * must be below pi); returns the curve loop tag, or a negative gmsh error. */
static int add_circle(double x, double y, double r, double size, int *ierr)
{
    int c = gmshModelGeoAddPoint(x, y, 0, size, -1, ierr), p[4], arc[4];
    for (int k = 0; k < 4 && !*ierr; k++)
        p[k] = gmshModelGeoAddPoint(x + r * cos(0.5 * PPCZ_PI * k), y + r * sin(0.5 * PPCZ_PI * k), 0,
                                    size, -1, ierr);
    for (int k = 0; k < 4 && !*ierr; k++)
        arc[k] = gmshModelGeoAddCircleArc(p[k], c, p[(k + 1) % 4], -1, 0, 0, 0, ierr);
    return *ierr ? -1 : gmshModelGeoAddCurveLoop(arc, 4, -1, 0, ierr);
}

/* The meshed surfaces as a checked, compact mesh. */
static int finish_mesh(const struct surface *surfaces, int count, const char *who,
                       double min_quality, struct ppcz_prep_mesh **m)
{
    PPCZ_CALL(extract_mesh(surfaces, count, who, m));
    PPCZ_CALL(ppcz_prep_mesh_compact(*m));
    return ppcz_prep_mesh_check(*m, min_quality);
}

/* After gmsh, whatever happened: close it, and hand over or free the mesh. */
static int hand_over(int rc, struct ppcz_prep_mesh *m, double t0, struct ppcz_prep_mesh **result)
{
    int ierr = 0;
    gmshFinalize(&ierr);
    if (rc < 0) {
        ppcz_prep_mesh_destroy(m);
        return rc;
    }
    m->seconds = ppcz_clock_seconds() - t0;
    *result = m;
    return 0;
}

/* Why the built-in kernel and not OpenCASCADE fragments: the gravels do not
 * overlap and stay inside the domain, so no boolean operation is needed; the
 * matrix is one plane surface whose holes are the gravel circles, and each
 * gravel a plane surface on the same circle.  Fragmenting 7,000 disks with OCC
 * took over 10 minutes here; this takes seconds. */
int ppcz_prep_conforming_mesh(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *packing,
                              struct ppcz_prep_mesh **result)
{
    double t0 = ppcz_clock_seconds();
    int rc = 0, count = 0;
    int gravel_count = packing ? packing->count : 0;
    int *loops = malloc((size_t)(gravel_count + 2) * sizeof(int));
    struct surface *surfaces = malloc((size_t)(gravel_count + 1) * sizeof *surfaces);
    struct ppcz_prep_mesh *m = NULL;
    *result = NULL;
    if (!loops || !surfaces) {
        free(loops);
        free(surfaces);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "conforming mesh: no memory for %d gravels", gravel_count);
    }
    /* Subdivision splits each element in two along each direction. */
    const double h = 2 * s->mesh_size;
    const double h_gravel = 2 * (s->gravel_mesh_size > 0 ? s->gravel_mesh_size : s->mesh_size);
    const double h_well = 2 * (s->wellbore_mesh_size > 0 ? s->wellbore_mesh_size : s->mesh_size);
    const double x0 = -0.5 * s->width, y0 = -0.5 * s->height;
    start_gmsh();
    GMSH_TRY(gmshModelAdd("specimen", &ierr), "creating the model");
    {
        int ierr = 0, p[4], line[4];
        const double corner[4][2] = {{x0, y0}, {-x0, y0}, {-x0, -y0}, {x0, -y0}};
        for (int k = 0; k < 4 && !ierr; k++)
            p[k] = gmshModelGeoAddPoint(corner[k][0], corner[k][1], 0, h, -1, &ierr);
        for (int k = 0; k < 4 && !ierr; k++)
            line[k] = gmshModelGeoAddLine(p[k], p[(k + 1) % 4], -1, &ierr);
        if (!ierr)
            loops[0] = gmshModelGeoAddCurveLoop(line, 4, -1, 0, &ierr);
        GMSH_TRY((void)0, "adding the domain");
    }
    int loop_count = 1;
    if (s->wellbore_diameter > 0)
        GMSH_TRY(loops[loop_count++] = add_circle(s->wellbore_x, s->wellbore_y,
                                                  0.5 * s->wellbore_diameter, h_well, &ierr),
                 "adding the wellbore");
    for (int k = 0; k < gravel_count; k++) {
        const struct ppcz_prep_gravel *g = &packing->gravels[k];
        int loop = 0;
        GMSH_TRY(loop = add_circle(g->x, g->y, g->radius, h_gravel, &ierr),
                 "adding a gravel");
        loops[loop_count++] = loop;
        GMSH_TRY(surfaces[count].tag = gmshModelGeoAddPlaneSurface(&loop, 1, -1, &ierr),
                 "adding a gravel surface");
        surfaces[count].phase = PPCZ_PHASE_GRAVEL;
        surfaces[count].grain = k;
        count++;
    }
    GMSH_TRY(surfaces[count].tag = gmshModelGeoAddPlaneSurface(loops, (size_t)loop_count, -1, &ierr),
             "adding the matrix surface");
    surfaces[count].phase = PPCZ_PHASE_MATRIX;
    surfaces[count].grain = -1;
    count++;
    GMSH_TRY(gmshModelGeoSynchronize(&ierr), "synchronizing the geometry");
    set_option("Mesh.MeshSizeMax", h);
    set_option("Mesh.MeshSizeFromCurvature", 0);
    set_option("Mesh.MeshSizeExtendFromBoundary", 1);
    all_quad_options();
    GMSH_TRY(gmshModelMeshGenerate(2, &ierr), "meshing (try a larger packing.min_gap_mm or "
             "mesh.method = structured)");
    rc = finish_mesh(surfaces, count, "conforming mesh", s->min_quality, &m);
done:
    free(loops);
    free(surfaces);
    return hand_over(rc, m, t0, result);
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

int ppcz_prep_user_mesh(const struct ppcz_prep_scene *s, const char *path, struct ppcz_prep_mesh **result)
{
    double t0 = ppcz_clock_seconds();
    int rc = 0, *matrix = NULL, *gravel = NULL, *entities = NULL;
    size_t matrix_n = 0, gravel_n = 0, entities_n = 0;
    struct surface *surfaces = NULL;
    struct ppcz_prep_mesh *m = NULL;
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
    rc = finish_mesh(surfaces, count, path, s->min_quality, &m);
done:
    gmshFree(matrix);
    gmshFree(gravel);
    gmshFree(entities);
    free(surfaces);
    return hand_over(rc, m, t0, result);
}
