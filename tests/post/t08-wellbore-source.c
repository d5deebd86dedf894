/* t08-wellbore-source: where ppcz-post takes the wellbore from, on result files
 * written by the fixture.  A file with the centre and radius on /mesh gives
 * exactly them, as source "results file", and the wings are split there; the
 * option overrides them; a file without them falls back to each of the four
 * guesses in turn (joined wall, highest PF, trace centre, origin); a malformed
 * attribute (wrong count, NaN, negative radius) fails with a message naming
 * the file and the attribute.  The well's own COH_WELLBORE elements are never
 * a fracture. */
#include "ppcz_post.h"
#include "ppcz_deck_names.h"
#include "ppcz_error.h"
#include "program_runs.h"
#include "result_fixture.h"
#include "test_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char program[512], data[512];

/* A 40 x 40 grid of 0.05 m quads over [-1, 1]^2 (grid point (20, 20) is the
 * origin) with one frame: a straight fracture on y = 0 from x = -0.5 to 0.7,
 * PF highest at the origin. */
static fixture_grid grid;
static fixture_frame frame;

static int draw_fracture(void)
{
    if (fixture_grid_create(&grid, 40, 40, -1, -1, 0.05) < 0) return -1;
    if (fixture_frame_create(&frame, &grid, 1.0) < 0) return -1;
    int bad = fixture_frame_fracture(&frame, &grid, 20, 20, 10, 20, 1e-4, 29e6);
    bad |= fixture_frame_fracture(&frame, &grid, 20, 20, 34, 20, 1e-4, 29e6);
    frame.fluid_pressure[(long)20 * 41 + 20] = 31e6;
    return bad;
}

static void write_result(const char *name, const fixture_options *options, char *path, size_t size)
{
    snprintf(path, size, "%s/%s", data, name);
    CHECK_MSG(fixture_write(path, &grid, options) == 0, name);
}

/* Opens the file and locates the wellbore with the default options (or the
 * given --wellbore); 0 on success. */
static int locate(const char *path, const double *option, ppcz_post_wellbore *wellbore)
{
    ppcz_post_result *result;
    ppcz_post_options options;
    ppcz_post_options_default(&options);
    if (option) {
        options.has_wellbore = 1;
        options.wellbore[0] = option[0];
        options.wellbore[1] = option[1];
    }
    ppcz_error_clear();
    int status = ppcz_post_result_open(path, &result);
    if (status == 0) status = ppcz_post_wellbore_locate(result, &options, wellbore);
    if (status == 0) printf("%s: wellbore (%g, %g), radius %g, from the %s\n", path,
                            wellbore->centre[0], wellbore->centre[1], wellbore->radius,
                            wellbore->source);
    ppcz_post_result_close(result);
    return status;
}

static void check_source(const char *label, const ppcz_post_wellbore *wellbore, double x, double y,
                         const char *source)
{
    CHECK_MSG(wellbore->centre[0] == x && wellbore->centre[1] == y, label);
    CHECK_MSG(strcmp(wellbore->source, source) == 0, source);
}

/* The file's attributes, exactly, and the program splits the wings there. */
static void from_the_file(void)
{
    char path[700], command[2048], out[8192];
    fixture_options options = {.write_wellbore = 1, .wellbore = {-0.1, 0}, .write_wellbore_radius = 1,
                               .wellbore_radius = {0.05}, .write_frames = 1, .frame_count = 1,
                               .frames = &frame};
    write_result("circle.h5", &options, path, sizeof path);
    ppcz_post_wellbore wellbore;
    CHECK(locate(path, NULL, &wellbore) == 0);
    check_source("results file: the centre", &wellbore, -0.1, 0, "results file");
    CHECK(wellbore.radius == 0.05);

    snprintf(command, sizeof command, "%s %s --json 2>&1", program, path);
    CHECK(run_capture(command, out, sizeof out) == 0);
    test_error_bound("results file: L1 - 0.4", json_number(out, "L1", NULL) - 0.4, 1e-9);
    test_error_bound("results file: L2 - 0.8", json_number(out, "L2", NULL) - 0.8, 1e-9);
    snprintf(command, sizeof command, "%s %s -o %s/circle 2>&1", program, path, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("%s", out);
    CHECK(strstr(out, "wellbore (-0.1, 0) m, radius 0.05 m, from the results file;") != NULL);
    snprintf(command, sizeof command, "grep -c ',0.05$' %s/circle/wings.csv", data);
    CHECK(run_capture(command, out, sizeof out) == 0 && atoi(out) == 2);

    /* the option wins; the file's radius belongs to the file's centre */
    double option[2] = {0.2, 0.1};
    CHECK(locate(path, option, &wellbore) == 0);
    check_source("option over the file", &wellbore, 0.2, 0.1, "command line");
    CHECK(isnan(wellbore.radius));

    /* the centre without a radius: a point */
    options.write_wellbore_radius = 0;
    write_result("centre-only.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    check_source("centre only", &wellbore, -0.1, 0, "results file");
    CHECK(isnan(wellbore.radius));
    snprintf(command, sizeof command, "%s %s 2>&1", program, path);
    CHECK(run_capture(command, out, sizeof out) == 0);
    CHECK(strstr(out, "wellbore (-0.1, 0) m, from the results file;") != NULL);
}

/* Without the attributes, the guesses in order. */
static void guessed(void)
{
    char path[700];
    ppcz_post_wellbore wellbore;
    fixture_options options = {.write_frames = 1, .frame_count = 1, .frames = &frame};
    write_result("no-wellbore.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    check_source("no attributes: highest PF", &wellbore, 0, 0, "highest fracture-fluid pressure");
    CHECK(isnan(wellbore.radius));

    /* a radius alone says nothing of where */
    options.write_wellbore_radius = 1;
    options.wellbore_radius[0] = 0.05;
    write_result("radius-only.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    check_source("radius only: highest PF", &wellbore, 0, 0, "highest fracture-fluid pressure");
    CHECK(isnan(wellbore.radius));
    options.write_wellbore_radius = 0;

    /* no PF: the length-weighted centre of the trace, (0.1, 0) */
    for (long n = 0; n < grid.node_count; n++) frame.fluid_pressure[n] = NAN;
    write_result("no-pf.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    CHECK(strcmp(wellbore.source, "centre of the fractured trace") == 0);
    test_error_bound("trace centre: x - 0.1", wellbore.centre[0] - 0.1, 1e-12);
    test_error_bound("trace centre: y", wellbore.centre[1], 1e-12);

    /* nothing fractured either: the origin */
    for (long e = 0; e < grid.cohesive_count; e++) frame.damage[e] = 0;
    write_result("intact.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    check_source("nothing to go by", &wellbore, 0, 0, "origin (no other clue)");
}

/* A wall joined to one injection node around (-0.1..0.1)^2, as ppcz-prep
 * writes it; its ring edges are the well's own COH_WELLBORE elements, which
 * do not count even when damaged. */
static void joined_wall(void)
{
    char path[700], command[2048], out[8192];
    ppcz_post_wellbore wellbore;
    fixture_frame_free(&frame);
    fixture_grid_free(&grid);
    CHECK(fixture_grid_create(&grid, 40, 40, -1, -1, 0.05) == 0);
    CHECK(fixture_join_injection(&grid, 18, 18, 22, 22) == 0);
    CHECK(fixture_grid_mark_wellbore(&grid, 18, 18, 22, 18) == 0);
    CHECK(fixture_frame_create(&frame, &grid, 1.0) == 0);
    CHECK(fixture_frame_fracture(&frame, &grid, 22, 20, 30, 20, 1e-4, NAN) == 0);
    CHECK(fixture_frame_fracture(&frame, &grid, 18, 18, 22, 18, 1e-4, NAN) == 0); /* the well */
    fixture_options options = {.write_frames = 1, .frame_count = 1, .frames = &frame};
    write_result("joined.h5", &options, path, sizeof path);
    CHECK(locate(path, NULL, &wellbore) == 0);
    CHECK(strcmp(wellbore.source, "wall joined to the injection node") == 0);
    /* the mean of the 16 wall vertices, off the origin by rounding only */
    test_error_bound("joined wall: |centre|", hypot(wellbore.centre[0], wellbore.centre[1]), 1e-15);
    snprintf(command, sizeof command, "%s %s --json 2>&1", program, path);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("%s", out);
    CHECK_MSG(json_number(out, "n_fractured", NULL) == 8, "the 4 damaged " PPCZ_ELSET_COH_WELLBORE
              " elements are not counted");
    test_error_bound("joined wall: L2 - 0.5", json_number(out, "L2", NULL) - 0.5, 1e-9);
}

/* Each malformed attribute fails, in the library and in the program, with a
 * message naming the file and the attribute. */
static void malformed(void)
{
    struct {
        const char *name;
        fixture_options options;
        const char *message;
    } cases[] = {
        {"centre-three-numbers.h5", {.write_wellbore = 1, .wellbore = {0, 0, 0}, .wellbore_values = 3},
         "attribute " PPCZ_RESULTS_WELLBORE " of /mesh is not 2 numbers"},
        {"centre-nan.h5", {.write_wellbore = 1, .wellbore = {NAN, 0}},
         "attribute " PPCZ_RESULTS_WELLBORE " of /mesh is (nan, 0), not a position in metres"},
        {"radius-two-numbers.h5", {.write_wellbore = 1, .write_wellbore_radius = 1,
                                   .wellbore_radius = {0.05, 0.05}, .wellbore_radius_values = 2},
         "attribute " PPCZ_RESULTS_WELLBORE_RADIUS " of /mesh is not 1 number"},
        {"radius-negative.h5", {.write_wellbore = 1, .write_wellbore_radius = 1,
                                .wellbore_radius = {-0.01}},
         "attribute " PPCZ_RESULTS_WELLBORE_RADIUS " of /mesh is -0.01, not a radius in metres"},
        {"radius-infinite.h5", {.write_wellbore = 1, .write_wellbore_radius = 1,
                                .wellbore_radius = {INFINITY}},
         "attribute " PPCZ_RESULTS_WELLBORE_RADIUS " of /mesh is inf, not a radius in metres"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char path[700], command[2048], out[8192];
        ppcz_post_wellbore wellbore;
        cases[k].options.write_frames = 1;
        cases[k].options.frame_count = 1;
        cases[k].options.frames = &frame;
        write_result(cases[k].name, &cases[k].options, path, sizeof path);
        CHECK_MSG(locate(path, NULL, &wellbore) == PPCZ_ERR_INPUT, cases[k].name);
        printf("%s\n", ppcz_error_message());
        CHECK_MSG(strstr(ppcz_error_message(), path) != NULL, "the message names the file");
        CHECK_MSG(strstr(ppcz_error_message(), cases[k].message) != NULL, cases[k].message);
        /* --wellbore does not excuse a malformed file */
        snprintf(command, sizeof command, "%s %s --wellbore 0,0 2>&1", program, path);
        CHECK_MSG(run_capture(command, out, sizeof out) == 1, cases[k].name);
        CHECK_MSG(strstr(out, cases[k].message) != NULL, cases[k].message);
    }
}

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0); /* keep our lines in order with the children's */
    snprintf(program, sizeof program, "%s", argv[0]);
    char *tests = strstr(program, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t08-wellbore-source"); return 1; }
    snprintf(data, sizeof data, "%.*stests/post/t08-data", (int)(tests - program), program);
    strcpy(tests, "bin/ppcz-post");
    char command[1200];
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s", data, data);
    if (run_shell(command) != 0 || draw_fracture() != 0) { puts("cannot set up the fixture"); return 1; }
    from_the_file();
    malformed();
    guessed();
    joined_wall();
    fixture_frame_free(&frame);
    fixture_grid_free(&grid);
    return test_summary();
}
