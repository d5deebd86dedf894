/* test_decks.c: structured-grid decks and run helpers for the driver tests. */
#include "test_decks.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ppcz_error.h"
#include "test_report.h"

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
    static char path[16][512];
    static int next;
    mkdir("build", 0777);
    /* one folder per process: concurrent runs of the same test must not
     * overwrite each other's decks */
    char folder[256];
    snprintf(folder, sizeof folder, "%s/%ld", PPCZ_TEST_TMP, (long)getpid());
    /* a test that reruns another for its decks names the folder (t30) */
    if (getenv("PPCZ_TEST_DIR"))
        snprintf(folder, sizeof folder, "%s", getenv("PPCZ_TEST_DIR"));
    for (char *c = folder + 1; *c; c++)
        if (*c == '/') {
            *c = '\0';
            mkdir(folder, 0777);
            *c = '/';
        }
    mkdir(folder, 0777);
    char *out = path[next++ % 16];
    snprintf(out, 512, "%s/%s", folder, name);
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
    int status = ppcz_deck_read(deck, model);
    if (status == 0)
        status = ppcz_analysis_create(*model, options, analysis);
    if (status == 0)
        status = ppcz_analysis_run(*analysis);
    if (status < 0)
        printf("run of %s: %s\n", deck, ppcz_error_message());
    return status;
}

int test_run_quiet(const char *deck, ppcz_model **model, ppcz_analysis **analysis)
{
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    return test_run(deck, &options, model, analysis);
}

int test_run_results(const char *deck, const char *h5)
{
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    options.output_path = h5;
    remove(h5);
    ppcz_model *model = NULL;
    ppcz_analysis *analysis = NULL;
    int status = test_run(deck, &options, &model, &analysis);
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    return status;
}

int test_run_program(const char *arguments, char *message, size_t size)
{
    return test_run_launched("", arguments, message, size);
}

int test_run_launched(const char *launcher, const char *arguments, char *message, size_t size)
{
    char program[1024];
    snprintf(program, sizeof program, "%s%s", launcher, PPCZ_RUN_PATH);
    return test_run_tool(program, arguments, message, size);
}

int test_run_tool(const char *program, const char *arguments, char *message, size_t size)
{
    char command[4096];
    /* its own copy: test_path's buffers rotate and the caller holds some */
    char log[512];
    snprintf(log, sizeof log, "%s", test_path("program-stderr.txt"));
    snprintf(command, sizeof command, "%s %s 2>%s >/dev/null", program, arguments, log);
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

int test_graded_lines(double h, int n_uniform, double ratio, double xmax, double *lines, int max)
{
    int n = 0;
    lines[n++] = 0;
    for (int i = 1; i <= n_uniform && n < max; i++)
        lines[n++] = i * h;
    double size = h;
    while (lines[n - 1] < xmax - 1e-9 && n < max) {
        size *= ratio;
        double next = lines[n - 1] + size;
        if (next > xmax || xmax - next < 0.5 * size)
            next = xmax;
        lines[n++] = next;
    }
    return n - 1; /* cells */
}

int test_crack_upper(const test_crack *c, int i, int j) { return 1 + i + (c->nx + 1) * j; }

int test_crack_lower(const test_crack *c, int i, int j)
{
    if (j == 0 && i >= c->path_cells)
        return test_crack_upper(c, i, 0);
    return TEST_LOWER_BASE + i + (c->nx + 1) * j;
}

static void list_line(FILE *f, int *count, int id)
{
    fprintf(f, "%d%s", id, ++*count % 8 == 0 ? "\n" : ", ");
}

static void end_list(FILE *f, int count)
{
    if (count % 8 != 0)
        fprintf(f, "\n");
}

void test_write_crack_mesh(FILE *f, const test_crack *c)
{
    fprintf(f, "*NODE\n");
    for (int j = 0; j <= c->ny; j++)
        for (int i = 0; i <= c->nx; i++) {
            fprintf(f, "%d, %.17g, %.17g\n", test_crack_upper(c, i, j), c->xs[i], c->ys[j]);
            if (test_crack_lower(c, i, j) != test_crack_upper(c, i, j))
                fprintf(f, "%d, %.17g, %.17g\n", test_crack_lower(c, i, j), c->xs[i], -c->ys[j]);
        }
    for (int i = 0; i <= c->path_cells; i++)
        fprintf(f, "%d, %.17g, 0.0\n", TEST_FLUID_BASE + i, c->xs[i]);
    fprintf(f, "*ELEMENT, TYPE=%s, ELSET=BULK\n", c->bulk_type ? c->bulk_type : "CPE4");
    int id = 1;
    for (int j = 0; j < c->ny; j++)
        for (int i = 0; i < c->nx; i++) {
            fprintf(f, "%d, %d, %d, %d, %d\n", id++, test_crack_upper(c, i, j),
                    test_crack_upper(c, i + 1, j), test_crack_upper(c, i + 1, j + 1),
                    test_crack_upper(c, i, j + 1));
            fprintf(f, "%d, %d, %d, %d, %d\n", id++, test_crack_lower(c, i, j + 1),
                    test_crack_lower(c, i + 1, j + 1), test_crack_lower(c, i + 1, j),
                    test_crack_lower(c, i, j));
        }
    char integer_properties[32];
    snprintf(integer_properties, sizeof integer_properties, ", I PROPERTIES=%d",
             c->integer_properties);
    fprintf(f, "*USER ELEMENT, NODES=6, TYPE=U1, PROPERTIES=16, COORDINATES=2, VARIABLES=8, "
               "UNSYMM%s\n%s\n5, 8\n*ELEMENT, TYPE=U1, ELSET=CRACK\n",
            c->integer_properties ? integer_properties : "", c->coupled ? "1, 2, 8" : "1, 2");
    for (int i = 0; i < c->path_cells; i++)
        fprintf(f, "%d, %d, %d, %d, %d, %d, %d\n", TEST_CRACK_BASE + i,
                test_crack_lower(c, i, 0), test_crack_lower(c, i + 1, 0),
                test_crack_upper(c, i + 1, 0), test_crack_upper(c, i, 0), TEST_FLUID_BASE + i,
                TEST_FLUID_BASE + i + 1);
    int count = 0;
    fprintf(f, "*NSET, NSET=XSYMM\n");
    for (int j = 0; j <= c->ny; j++) {
        list_line(f, &count, test_crack_upper(c, 0, j));
        if (test_crack_lower(c, 0, j) != test_crack_upper(c, 0, j))
            list_line(f, &count, test_crack_lower(c, 0, j));
    }
    end_list(f, count);
    count = 0;
    fprintf(f, "*NSET, NSET=FAR_X\n");
    for (int j = 0; j <= c->ny; j++) {
        list_line(f, &count, test_crack_upper(c, c->nx, j));
        if (j > 0)
            list_line(f, &count, test_crack_lower(c, c->nx, j));
    }
    end_list(f, count);
    count = 0;
    fprintf(f, "*NSET, NSET=FAR_Y\n");
    for (int i = 0; i <= c->nx; i++) {
        list_line(f, &count, test_crack_upper(c, i, c->ny));
        list_line(f, &count, test_crack_lower(c, i, c->ny));
    }
    end_list(f, count);
    count = 0;
    fprintf(f, "*NSET, NSET=ALLBULK\n");
    for (int j = 0; j <= c->ny; j++)
        for (int i = 0; i <= c->nx; i++) {
            list_line(f, &count, test_crack_upper(c, i, j));
            if (test_crack_lower(c, i, j) != test_crack_upper(c, i, j))
                list_line(f, &count, test_crack_lower(c, i, j));
        }
    end_list(f, count);
    fprintf(f, "*NSET, NSET=FLUID, GENERATE\n%d, %d, 1\n", TEST_FLUID_BASE,
            TEST_FLUID_BASE + c->path_cells);
    fprintf(f, "*NSET, NSET=INJECT\n%d\n", TEST_FLUID_BASE);
    count = 0;
    fprintf(f, "*NSET, NSET=CRACK_TOP\n");
    for (int i = 0; i <= c->path_cells; i++)
        list_line(f, &count, test_crack_upper(c, i, 0));
    end_list(f, count);
    count = 0;
    fprintf(f, "*NSET, NSET=CRACK_BOTTOM\n");
    for (int i = 0; i <= c->path_cells; i++)
        list_line(f, &count, test_crack_lower(c, i, 0));
    end_list(f, count);
}

void test_write_coupled_injection(FILE *f, double normal_stiffness, double period,
                                  double max_increment, int output_frequency, const int *jprops)
{
    char integers[32] = "";
    if (jprops)
        snprintf(integers, sizeof integers, ", %d, %d", jprops[0], jprops[1]);
    fprintf(f, "*NSET, NSET=FAR\nFAR_X, FAR_Y\n"
               "*SOLID SECTION, ELSET=BULK, MATERIAL=SANDSTONE\n1.0\n*MATERIAL, NAME=SANDSTONE\n"
               "*ELASTIC\n10e9, 0.25\n*PERMEABILITY, SPECIFIC=1e4\n1e-7\n"
               "*POROUS BULK MODULI\n40e9, 2e9\n"
               "*INITIAL CONDITIONS, TYPE=RATIO\nALLBULK, 0.2\n");
    fprintf(f, "*UEL PROPERTY, ELSET=CRACK\n%g, 1e12, 1e5, 1e5, 1.0, 1.0, 2.0, 1e-3,\n"
               "1.0, 1e-12, 1e-12, 1e-6, 0.0, 1.0, 0.0, 1.0%s\n"
               "*BOUNDARY\nXSYMM, 1, 1\nFAR, 1, 2\nFAR, 8, 8, 0.0\n"
               "*STEP, NAME=inject, AMPLITUDE=STEP, INC=1000\n*SOILS, CONSOLIDATION, UTOL=1e7\n"
               "0.01, %g, 1e-8, %g\n*CONTROLS, PARAMETERS=FIELD\n1e-10, 1e-4\n"
               "*CFLOW\nINJECT, , 5e-5\n", normal_stiffness, integers, period, max_increment);
    if (output_frequency > 0)
        fprintf(f, "*OUTPUT, FIELD, FREQUENCY=%d\n", output_frequency);
    fprintf(f, "*END STEP\n");
}

void test_expect_refused(const char *deck, const char *name, int line, const char *what)
{
    char message[4096], arguments[2200], where[256], output[1024];
    snprintf(output, sizeof output, "%s", test_path("refused.h5"));
    remove(output);
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet", deck, output);
    int code = test_run_program(arguments, message, sizeof message);
    snprintf(where, sizeof where, "%s:%d:", name, line);
    int named = strstr(message, where) && strstr(message, what);
    if (code != 1 || !named)
        printf("%s: exit %d, message: %s", name, code, message);
    CHECK_MSG(code == 1 && named, name);
    CHECK_MSG(access(output, F_OK) != 0, "no result file after bad input");
}
