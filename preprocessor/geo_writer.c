/* geo_writer.c: --write-geo, the specimen as a gmsh geometry script a user can
 * open, edit and give back with --geometry: OpenCASCADE domain minus the
 * wellbore, one Disk per gravel, fragmented, with the physical groups
 * "matrix" and "gravel" that ppcz-prep requires, and the all-quad options. */
#include "ppcz_prep.h"
#include "ppcz_error.h"

#include <stdio.h>

int ppcz_prep_write_geo(const struct ppcz_prep_scene *s, const struct ppcz_prep_packing *p, const char *path)
{
    FILE *f = fopen(path, "w");
    PPCZ_CHECK(f, PPCZ_ERR_IO, "%s: cannot write the geometry script", path);
    double h = s->mesh_size, hg = s->gravel_mesh_size > 0 ? s->gravel_mesh_size : h;
    double hw = s->wellbore_mesh_size > 0 ? s->wellbore_mesh_size : h;
    fprintf(f, "// ppcz-prep specimen: %s (scene %s, seed %llu)\n", s->name, s->path,
            (unsigned long long)s->seed);
    fprintf(f, "// %d gravels, area fraction %.4f\nSetFactory(\"OpenCASCADE\");\n", p->count,
            p->achieved_fraction);
    fprintf(f, "Rectangle(1) = {%.12g, %.12g, 0, %.12g, %.12g};\n", -0.5 * s->width, -0.5 * s->height,
            s->width, s->height);
    int first = 2;
    if (s->wellbore_diameter > 0) {
        fprintf(f, "Disk(2) = {%.12g, %.12g, 0, %.12g};\n", s->wellbore_x, s->wellbore_y,
                0.5 * s->wellbore_diameter);
        fprintf(f, "domain() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; };\n");
        first = 3;
    } else {
        fprintf(f, "domain() = {1};\n");
    }
    for (int k = 0; k < p->count; k++)
        fprintf(f, "Disk(%d) = {%.12g, %.12g, 0, %.12g};\n", first + k, p->gravels[k].x,
                p->gravels[k].y, p->gravels[k].radius);
    if (p->count > 0) {
        fprintf(f, "all() = BooleanFragments{ Surface{domain()}; Delete; }{ Surface{%d:%d}; Delete; };\n",
                first, first + p->count - 1);
        fprintf(f, "matrix() = all();\nmatrix() -= {%d:%d};\n", first, first + p->count - 1);
        fprintf(f, "Physical Surface(\"gravel\") = {%d:%d};\n", first, first + p->count - 1);
        fprintf(f, "MeshSize{ PointsOf{ Surface{%d:%d}; } } = %.12g;\n", first, first + p->count - 1, 2 * hg);
    } else {
        fprintf(f, "matrix() = domain();\n");
        fprintf(f, "// no gravel: an empty group is not possible; add gravel surfaces here\n");
    }
    fprintf(f, "Physical Surface(\"matrix\") = {matrix()};\n");
    fprintf(f, "// sizes are doubled: the subdivision below splits every element in four\n");
    fprintf(f, "Mesh.MeshSizeMax = %.12g;\n", 2 * h);
    if (s->wellbore_diameter > 0)
        fprintf(f, "// wellbore wall size %.12g m (set on its points after editing if needed)\n", hw);
    fprintf(f, "Mesh.Algorithm = 6;\nMesh.RecombineAll = 1;\nMesh.RecombinationAlgorithm = 1;\n"
               "Mesh.SubdivisionAlgorithm = 1;\n");
    int bad = ferror(f);
    if (fclose(f) != 0 || bad)
        return PPCZ_FAIL(PPCZ_ERR_IO, "%s: write failed", path);
    return 0;
}
