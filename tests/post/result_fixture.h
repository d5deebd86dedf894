/* result_fixture.h: writes small result files in the layout ppcz-run writes
 * (docs/postprocessor.md), so the post-processor can be tested without the
 * driver: a structured grid of quads with a zero-thickness cohesive element on
 * every interior edge, gravel shaded by a disk, and frames whose damage follows
 * fracture paths drawn along grid lines. */
#ifndef RESULT_FIXTURE_H
#define RESULT_FIXTURE_H

typedef struct {
    int nx, ny;              /* quads per side */
    double x0, y0, spacing;  /* lower-left corner and quad side, m */
    long node_count, bulk_count, cohesive_count;
    double *nodes;           /* [node_count][2]: grid points, then the middle nodes */
    long *bulk, *bulk_elset;
    long *cohesive, *cohesive_elset;
    long *horizontal_edge;   /* [(nx)*(ny+1)] cohesive row of edge (i,j)-(i+1,j), or -1 */
    long *vertical_edge;     /* [(nx+1)*(ny)] cohesive row of edge (i,j)-(i,j+1), or -1 */
} fixture_grid;

typedef struct {
    double time;
    double *damage, *opening;   /* [cohesive_count] */
    double *fluid_pressure;     /* [node_count], NaN except middle nodes of damaged elements */
    double *displacement;       /* [node_count][2] */
} fixture_frame;

typedef struct {
    /* The wellbore's attributes of /mesh, named by ppcz_deck_names.h.  The
     * layout has 2 numbers for the centre and 1 for the radius; another count
     * (*_values, 0 = the layout's) makes a malformed file. */
    int write_wellbore;         /* write PPCZ_RESULTS_WELLBORE */
    double wellbore[3];
    int wellbore_values;
    int write_wellbore_radius;  /* write PPCZ_RESULTS_WELLBORE_RADIUS */
    double wellbore_radius[2];
    int wellbore_radius_values;
    int write_frames;           /* 0: a result with no /frames group at all */
    int frame_count;
    const fixture_frame *frames;
    long node_row_offset;       /* added to every connectivity row: 0, or a bad value */
} fixture_options;

int fixture_grid_create(fixture_grid *grid, int nx, int ny, double x0, double y0, double spacing);
void fixture_grid_free(fixture_grid *grid);
int fixture_frame_create(fixture_frame *frame, const fixture_grid *grid, double time);
void fixture_frame_free(fixture_frame *frame);
/* Fully damages (SDEG = 1, the given opening) the edges along the grid line
 * from grid point (i0,j0) to (i1,j1) (same i or same j), with PF = pressure
 * at their middle nodes. */
int fixture_frame_fracture(fixture_frame *frame, const fixture_grid *grid, int i0, int j0, int i1,
                           int j1, double opening, double pressure);
/* Puts the edges along the grid line from (i0,j0) to (i1,j1) into the elset
 * COH_WELLBORE, the well's own fluid elements, which are never a fracture. */
int fixture_grid_mark_wellbore(fixture_grid *grid, int i0, int j0, int i1, int j1);
/* As ppcz-prep joins a wellbore wall: the middle nodes of every cohesive end on
 * the ring of grid points around the rectangle (i0,j0)-(i1,j1) become one new
 * injection node at its centre.  Call before creating frames. */
int fixture_join_injection(fixture_grid *grid, int i0, int j0, int i1, int j1);
/* Writes the file; 0 on success. */
int fixture_write(const char *path, const fixture_grid *grid, const fixture_options *options);

#endif
