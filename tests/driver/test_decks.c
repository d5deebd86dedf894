/* test_decks.c: structured-grid decks and run helpers for the driver tests. */
#include "test_decks.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "ppcz_error.h"

int test_grid_node(const test_grid *g, int i, int j)
{
    return g->first_node + i + (g->nx + 1) * j;
}

/* Coordinate of grid line k of n over length, cells growing geometrically so
 * that the last is grade times the first. */
static double graded(int k, int n, double length, double grade)
{
    if (!(grade > 0) || fabs(grade - 1) < 1e-12 || n == 1)
        return length * k / n;
    double r = pow(grade, 1.0 / (n - 1));
    return length * (pow(r, k) - 1) / (pow(r, n) - 1);
}

double test_grid_x(const test_grid *g, int i) { return g->x0 + graded(i, g->nx, g->width, g->grade_x); }
double test_grid_y(const test_grid *g, int j) { return g->y0 + graded(j, g->ny, g->height, g->grade_y); }

static void write_set(FILE *f, const test_grid *g, const char *name, int i0, int i1, int j0,
                      int j1)
{
    fprintf(f, "*NSET, NSET=%s%s\n", g->prefix ? g->prefix : "", name);
    int count = 0;
    for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++)
            fprintf(f, "%d%s", test_grid_node(g, i, j), ++count % 8 == 0 ? "\n" : ", ");
    if (count % 8 != 0)
        fprintf(f, "\n");
}

void test_write_grid(FILE *f, const test_grid *g)
{
    fprintf(f, "*NODE\n");
    for (int j = 0; j <= g->ny; j++)
        for (int i = 0; i <= g->nx; i++)
            fprintf(f, "%d, %.17g, %.17g\n", test_grid_node(g, i, j), test_grid_x(g, i),
                    test_grid_y(g, j));
    fprintf(f, "*ELEMENT, TYPE=%s, ELSET=%s\n", g->type, g->elset);
    for (int j = 0; j < g->ny; j++)
        for (int i = 0; i < g->nx; i++)
            fprintf(f, "%d, %d, %d, %d, %d\n", g->first_element + i + g->nx * j,
                    test_grid_node(g, i, j), test_grid_node(g, i + 1, j),
                    test_grid_node(g, i + 1, j + 1), test_grid_node(g, i, j + 1));
    write_set(f, g, "LEFT", 0, 0, 0, g->ny);
    write_set(f, g, "RIGHT", g->nx, g->nx, 0, g->ny);
    write_set(f, g, "BOTTOM", 0, g->nx, 0, 0);
    write_set(f, g, "TOP", 0, g->nx, g->ny, g->ny);
    write_set(f, g, "ALLNODES", 0, g->nx, 0, g->ny);
}

const char *test_path(const char *name)
{
    static char path[4][512];
    static int next;
    mkdir("build", 0777);
    char folder[256];
    snprintf(folder, sizeof folder, "%s", PPCZ_TEST_TMP);
    for (char *c = folder + 1; *c; c++)
        if (*c == '/') {
            *c = '\0';
            mkdir(folder, 0777);
            *c = '/';
        }
    mkdir(folder, 0777);
    char *out = path[next++ % 4];
    snprintf(out, 512, "%s/%s", PPCZ_TEST_TMP, name);
    return out;
}

int test_write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}

int test_run(const char *deck, ppcz_run_options *options, ppcz_model **model,
             ppcz_analysis **analysis)
{
    *model = NULL;
    *analysis = NULL;
    ppcz_error_clear();
    int status = ppcz_model_read(deck, model);
    if (status == 0)
        status = ppcz_analysis_create(*model, options, analysis);
    if (status == 0)
        status = ppcz_analysis_run(*analysis);
    if (status < 0)
        printf("run of %s: %s\n", deck, ppcz_error_message());
    return status;
}

int test_run_program(const char *arguments, char *message, size_t size)
{
    char command[2048];
    const char *log = test_path("program-stderr.txt");
    snprintf(command, sizeof command, "%s %s 2>%s >/dev/null", PPCZ_RUN_PATH, arguments, log);
    int status = system(command);
    message[0] = '\0';
    FILE *f = fopen(log, "r");
    if (f) {
        size_t n = fread(message, 1, size - 1, f);
        message[n] = '\0';
        fclose(f);
    }
    if (status == -1 || !WIFEXITED(status))
        return -1;
    return WEXITSTATUS(status);
}
