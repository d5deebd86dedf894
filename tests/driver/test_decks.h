/* test_decks.h: helpers of the driver tests: write structured-grid decks,
 * run them in process or through the ppcz-run program. */
#ifndef PPCZ_TEST_DECKS_H
#define PPCZ_TEST_DECKS_H

#include <stdio.h>

#include "ppcz_driver.h"

#ifndef PPCZ_RUN_PATH
#define PPCZ_RUN_PATH "build/bin/ppcz-run"
#endif
#ifndef PPCZ_TEST_TMP
#define PPCZ_TEST_TMP "build/tmp"
#endif

/* A structured grid of nx x ny quads on [x0, x0 + width] x [y0, y0 + height],
 * with optional grading (ratio of last to first cell height, 1 = uniform).
 * Node (i, j) has id first_node + i + (nx + 1) j; element (i, j) has id
 * first_element + i + nx j.  Writes *NODE, *ELEMENT (ELSET=elset) and node
 * sets <prefix>LEFT, RIGHT, BOTTOM, TOP, ALLNODES. */
typedef struct test_grid {
    int nx, ny;
    double x0, y0, width, height;
    double grade_x, grade_y; /* 0 or 1 = uniform */
    int first_node, first_element;
    const char *type, *elset, *prefix;
} test_grid;

int test_grid_node(const test_grid *g, int i, int j);
double test_grid_x(const test_grid *g, int i);
double test_grid_y(const test_grid *g, int j);
void test_write_grid(FILE *f, const test_grid *g);

/* A path under the test scratch folder (created on first use; one a
 * process, or $PPCZ_TEST_DIR); the result stays valid for the next 15 calls. */
const char *test_path(const char *name);
/* Write text to a file; returns 0 on success. */
int test_write_file(const char *path, const char *text);

/* Read and run a deck in process; the analysis stays for queries. */
int test_run(const char *deck, ppcz_run_options *options, ppcz_model **model,
             ppcz_analysis **analysis);
/* test_run with the default options, quiet. */
int test_run_quiet(const char *deck, ppcz_model **model, ppcz_analysis **analysis);
/* Run a deck quietly in process into the results file h5 (removed first),
 * keeping nothing else; the run's status. */
int test_run_results(const char *deck, const char *h5);
/* Run ppcz-run with arguments; captures stderr into message (size bytes). */
int test_run_program(const char *arguments, char *message, size_t size);
/* Run ppcz-run on deck (a file named name under test_path) and check that it
 * refuses it: exit 1, a message naming name:line and what, no result file. */
void test_expect_refused(const char *deck, const char *name, int line, const char *what);
/* The same started by a launcher ("mpirun -n 2 "; "" for none). */
int test_run_launched(const char *launcher, const char *arguments, char *message, size_t size);
/* Any program (ppcz-prep, say) with arguments; its exit code, its stderr in message. */
int test_run_tool(const char *program, const char *arguments, char *message, size_t size);

#endif

/* A plane with a line of PPCZ elements (10-dof form, type U1) on y = 0 from
 * x = 0 to x = xs[path_cells], mirrored about y = 0, for Sneddon and KGD:
 *   bulk nodes U(i, j) above (id 1 + i + (nx+1) j), L(i, j) below (id
 *   lower_base + i + (nx+1) j; on y = 0 beyond the path the same as U), fluid
 *   nodes F(i) = fluid_base + i on the path; bulk elements ELSET=BULK (CPE4),
 *   cohesive elements ELSET=CRACK, ids crack_base + i, nodes
 *   L(i,0) L(i+1,0) U(i+1,0) U(i,0) F(i) F(i+1).
 * Node sets: XSYMM (x = 0), FAR_X (x = xmax), FAR_Y (y = +-ymax), ALLBULK, FLUID,
 * INJECT (F(0)), CRACK_TOP, CRACK_BOTTOM. */
typedef struct test_crack {
    const double *xs; int nx;   /* x lines, xs[0] = 0 */
    const double *ys; int ny;   /* y lines of the upper half, ys[0] = 0 */
    int path_cells;             /* cohesive elements along x */
    int integer_properties;     /* JPROPS count: 1 integration rule, 2 and the conductance */
    const char *bulk_type;      /* NULL: CPE4 */
    int coupled;                /* 1: the 14-dof form (corners carry dof 8 too) */
} test_crack;

enum { TEST_LOWER_BASE = 1000000, TEST_FLUID_BASE = 2000000, TEST_CRACK_BASE = 3000000 };
int test_crack_upper(const test_crack *c, int i, int j);
int test_crack_lower(const test_crack *c, int i, int j);
void test_write_crack_mesh(FILE *f, const test_crack *c);
/* After test_write_crack_mesh of a coupled CPE4P crack: a poroelastic
 * sandstone, the 14-dof PPCZ properties with this normal stiffness, the far
 * sides drained and fixed, and one consolidation step injecting 5e-5 at
 * INJECT over period (dt0 0.01, dtmax max_increment; *OUTPUT every
 * output_frequency increments when > 0); jprops, when not NULL, the element's
 * JPROPS(1..2) (the crack then needs integer_properties = 2). */
void test_write_coupled_injection(FILE *f, double normal_stiffness, double period,
                                  double max_increment, int output_frequency, const int *jprops);
/* Lines 0 = x_0 < ... : n_uniform cells of size h, then cells growing by ratio up to xmax. */
int test_graded_lines(double h, int n_uniform, double ratio, double xmax, double *lines, int max);
