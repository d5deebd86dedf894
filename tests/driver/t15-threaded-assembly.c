/* t15-threaded-assembly: the element loop on 1 and 2 threads.  On an
 * injection into 14-dof PPCZ elements in a CPE4P bulk: the colouring is a
 * partition with no dof shared inside a colour; the residual and Jacobian at
 * a damaged trial state are bitwise the same at 1 and 2 threads; a whole run
 * is too; failures inside the parallel loop report as a serial loop would
 * (the lowest failing element, its message, the smallest PNEWDT); and
 * ppcz-run takes its thread count from PPCZ_THREADS. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "ppcz_error.h"
#include "ppcz_uel.h"
#include "test_decks.h"
#include "test_report.h"

static const char *write_deck(const char *name, double normal_stiffness)
{
    static double xs[64], ys[64];
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 16, .bulk_type = "CPE4P", .coupled = 1};
    c.nx = test_graded_lines(0.25, 16, 1.3, 12.0, xs, 64);
    c.ny = test_graded_lines(0.25, 0, 1.2, 12.0, ys, 64);
    const char *deck = test_path(name);
    FILE *f = fopen(deck, "w");
    test_write_crack_mesh(f, &c);
    test_write_coupled_injection(f, normal_stiffness, 1.0, 0.25, 0, NULL);
    fclose(f);
    return deck;
}

/* Read and run the deck in process with this many assembly threads; with
 * all_shared, every colour is shared among them, not only the large ones. */
static int run(const char *deck, const char *threads, int all_shared, ppcz_model **model,
               ppcz_analysis **analysis)
{
    setenv("PPCZ_THREADS", threads, 1);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    *analysis = NULL;
    ppcz_error_clear();
    int status = ppcz_deck_read(deck, model);
    if (status == 0)
        status = ppcz_analysis_create(*model, &options, analysis);
    if (status == 0 && all_shared)
        (*analysis)->shared_colours = (*analysis)->colour_count;
    if (status == 0)
        status = ppcz_analysis_run(*analysis);
    if (status < 0)
        printf("run at %s threads: %s\n", threads, ppcz_error_message());
    return status;
}

/* Every element in exactly one colour, and no dof twice in one colour. */
static int colouring_is_valid(const ppcz_analysis *a)
{
    int count = a->model->element_count, valid = a->colour_start[a->colour_count] == count;
    int *seen = calloc((size_t)count + 1, sizeof *seen);
    int *owner = malloc(sizeof *owner * ((size_t)a->dof_count + 1));
    for (int c = 0; valid && c < a->colour_count; c++) {
        for (int g = 0; g < a->dof_count; g++)
            owner[g] = -1;
        for (int k = a->colour_start[c]; k < a->colour_start[c + 1]; k++) {
            int e = a->colour_elements[k];
            valid &= seen[e]++ == 0;
            for (int q = a->element_dof_start[e]; q < a->element_dof_start[e + 1]; q++) {
                int g = a->element_dofs[q];
                valid &= owner[g] < 0 || owner[g] == e;
                owner[g] = e;
            }
        }
    }
    free(seen);
    free(owner);
    return valid;
}

static int assemble(ppcz_analysis *a, int threads, int shared_colours, double *pnewdt)
{
    a->shared_colours = shared_colours;
    ppcz_assembly_context context = {.procedure = PPCZ_PROCEDURE_CONSOLIDATION,
                                .lflag_procedure = 65, .dt = a->last_dt, .want_matrix = 1};
    a->threads = threads;
    ppcz_error_clear();
    return ppcz_assembly_evaluate(a, &context, pnewdt);
}

/* The residual and Jacobian at a trial state one more increment on. */
static void check_same_system(ppcz_analysis *a)
{
    for (int g = 0; g < a->dof_count; g++)
        a->x[g] = a->x_start[g] + a->last_change[g];
    size_t n = (size_t)a->dof_count, nnz = (size_t)a->pattern.nnz;
    double *internal = malloc(sizeof(double) * n), *values = malloc(sizeof(double) * nnz);
    double serial_pnewdt, pnewdt;
    int shared = a->shared_colours;
    CHECK(assemble(a, 1, shared, &serial_pnewdt) == 0);
    memcpy(internal, a->internal, sizeof(double) * n);
    memcpy(values, a->values, sizeof(double) * nnz);
    double size = 0;
    for (size_t q = 0; q < nnz; q++)
        size = fmax(size, fabs(values[q]));
    CHECK(size > 0);
    int same = 1;
    for (int repeat = 0; repeat < 20; repeat++) { /* a race shows in some of them */
        CHECK(assemble(a, 2, repeat % 2 ? shared : a->colour_count, &pnewdt) == 0);
        same &= memcmp(internal, a->internal, sizeof(double) * n) == 0;
        same &= memcmp(values, a->values, sizeof(double) * nnz) == 0;
        same &= pnewdt == serial_pnewdt;
    }
    printf("%d dofs, %d nonzeros, %d colours (%d shared): residual and Jacobian at 2 threads, "
           "with those or all colours shared, %s those at 1\n", a->dof_count, a->pattern.nnz,
           a->colour_count, shared, same ? "bitwise equal" : "DIFFER from");
    a->shared_colours = shared;
    CHECK_MSG(same, "the same residual, Jacobian and PNEWDT at 1 and 2 threads");
    free(internal);
    free(values);
}

/* A non-finite state in the last user element: PNEWDT 0.25 whoever met it. */
static void check_cutback(ppcz_analysis *a)
{
    int last = a->model->element_count - 1;
    while (a->model->elements[last].kind != PPCZ_USER)
        last--;
    a->x[a->element_dofs[a->element_dof_start[last]]] = NAN;
    for (int threads = 1; threads <= 2; threads++) {
        double pnewdt = 0;
        CHECK(assemble(a, threads, a->colour_count, &pnewdt) == 0);
        printf("a NaN in element %d at %d threads: PNEWDT %g\n", a->model->elements[last].id,
               threads, pnewdt);
        CHECK(pnewdt == PPCZ_UEL_CUTBACK);
    }
}

static void invert(ppcz_element *e)
{
    int node = e->nodes[1];
    e->nodes[1] = e->nodes[3];
    e->nodes[3] = node;
}

/* Two inverted quads, the lower row in a later colour than the other: the
 * lower row reports, as in serial, though its colour runs second. */
static void check_lowest_failure(ppcz_analysis *a)
{
    int later = -1, earlier = -1;
    for (int k = a->colour_start[1]; a->colour_count > 1 && k < a->colour_start[2]; k++)
        if (a->model->elements[a->colour_elements[k]].kind != PPCZ_USER) {
            later = a->colour_elements[k];
            break;
        }
    for (int k = a->colour_start[0]; later >= 0 && k < a->colour_start[1]; k++)
        if (a->colour_elements[k] > later &&
            a->model->elements[a->colour_elements[k]].kind != PPCZ_USER) {
            earlier = a->colour_elements[k];
            break;
        }
    CHECK_MSG(later >= 0 && earlier >= 0, "a bulk element of colour 1 below one of colour 0");
    if (later < 0 || earlier < 0)
        return;
    invert(&a->model->elements[later]);
    invert(&a->model->elements[earlier]);
    char expected[128];
    snprintf(expected, sizeof expected, "element %d: kernel failed", a->model->elements[later].id);
    for (int threads = 1; threads <= 2; threads++) {
        double pnewdt;
        int status = assemble(a, threads, a->colour_count, &pnewdt);
        printf("elements %d (colour 1) and %d (colour 0) inverted, %d threads: %s\n",
               a->model->elements[later].id, a->model->elements[earlier].id, threads,
               ppcz_error_message());
        CHECK(status == PPCZ_ERR_INTERNAL);
        CHECK(strstr(ppcz_error_message(), expected) != NULL);
    }
    ppcz_error_clear();
}

int main(void)
{
    const char *deck = write_deck("threaded.inp", 1e12);
    ppcz_model *model[2];
    ppcz_analysis *analysis[2];
    CHECK(run(deck, "1", 0, &model[0], &analysis[0]) == 0);
    CHECK(run(deck, "2", 1, &model[1], &analysis[1]) == 0);
    if (!analysis[0] || !analysis[1])
        return test_summary();
    ppcz_analysis *a = analysis[0], *b = analysis[1];
    CHECK(a->threads == 1 && b->threads == 2);
    CHECK(a->colour_count == b->colour_count && a->colour_count > 2);
    CHECK(a->shared_colours > 0 && a->shared_colours < a->colour_count);
    CHECK(colouring_is_valid(a));
    double opening, damage, damage_max = 0;
    for (int e = 0; e < a->model->element_count; e++)
        if (ppcz_analysis_cohesive_state(a, e, &opening, &damage) == 0)
            damage_max = fmax(damage_max, damage);
    printf("whole run: %d increments, %d Newton iterations, %d cutbacks; largest damage %.3f\n",
           a->total_increments, a->newton_iterations, a->cutbacks, damage_max);
    CHECK(damage_max > 0);
    CHECK(a->total_increments == b->total_increments &&
          a->newton_iterations == b->newton_iterations && a->cutbacks == b->cutbacks);
    int svars = a->svars_start_index[a->model->element_count];
    CHECK_MSG(memcmp(a->x_start, b->x_start, sizeof(double) * (size_t)a->dof_count) == 0 &&
              memcmp(a->svars_start, b->svars_start, sizeof(double) * (size_t)svars) == 0,
              "the whole run ends in bitwise the same state at 1 and 2 threads");
    check_same_system(a);
    check_cutback(a);
    check_lowest_failure(a);
    for (int k = 0; k < 2; k++) {
        ppcz_analysis_destroy(analysis[k]);
        ppcz_model_destroy(model[k]);
    }

    /* an element rejecting its properties: the first element's message */
    char message[2][1024];
    deck = write_deck("threaded-bad.inp", -1e12);
    for (int k = 0; k < 2; k++) {
        CHECK(run(deck, k ? "2" : "1", k, &model[k], &analysis[k]) == PPCZ_ERR_INPUT);
        snprintf(message[k], sizeof message[k], "%s", ppcz_error_message());
        ppcz_analysis_destroy(analysis[k]);
        ppcz_model_destroy(model[k]);
    }
    CHECK(strcmp(message[0], message[1]) == 0);
    CHECK(strstr(message[1], "user element 3000000 rejected") != NULL);
    CHECK(strstr(message[1], "PROPS(1)") != NULL);

    /* the program: PPCZ_THREADS and the wall-time line */
    char arguments[1024], log[16384];
    snprintf(arguments, sizeof arguments, "%s -o %s", write_deck("threaded.inp", 1e12),
             test_path("threaded.h5"));
    setenv("PPCZ_THREADS", "2", 1);
    CHECK(test_run_program(arguments, log, sizeof log) == 0);
    CHECK(strstr(log, "wall time: ") != NULL && strstr(log, "assembly threads 2,") != NULL);
    setenv("PPCZ_THREADS", "two", 1);
    CHECK(test_run_program(arguments, log, sizeof log) == 1);
    printf("PPCZ_THREADS=two: %s", log);
    CHECK(strstr(log, "PPCZ_THREADS=two: not a thread count") != NULL);
    unsetenv("PPCZ_THREADS");
    return test_summary();
}
