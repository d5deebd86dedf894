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

/* A path under the test scratch folder (created on first use). */
const char *test_path(const char *name);
/* Write text to a file; returns 0 on success. */
int test_write_file(const char *path, const char *text);

/* Read and run a deck in process; the analysis stays for queries. */
int test_run(const char *deck, ppcz_run_options *options, ppcz_model **model,
             ppcz_analysis **analysis);
/* Run ppcz-run with arguments; captures stderr into message (size bytes). */
int test_run_program(const char *arguments, char *message, size_t size);

#endif
