/* t22-allocation-failures: every allocation the driver makes to create, run
 * and destroy an analysis fails in turn (the counter hook of ppcz_alloc.h,
 * as CSparse's coverage tests swap in an allocator that fails on demand).
 * The model: a line of 14-dof PPCZ elements in a CPE4P bulk, injected over
 * a few increments, with a frame and a checkpoint written after each; then
 * the same run with factorization reuse on (GMRES on earlier factors and
 * their single-precision copy).  Each failure is PPCZ_ERR_NOMEM with an
 * "out of memory" message (a run whose failing allocation is never reached
 * succeeds instead), nothing crashes, destroy after it is clean, and no
 * results file is left presenting itself as complete, nor a temporary file.
 * Under ASAN=1, LeakSanitizer reports what any failure leaks. */
#include <hdf5.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"
#include "test_decks.h"
#include "test_report.h"

/* 708 dofs: about the smallest model on which the reuse's budget (a share
 * of a factorization's flops) allows GMRES solves, 5 of them in 4 increments. */
static const char *write_deck(void)
{
    static double xs[64], ys[64];
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 8, .bulk_type = "CPE4P", .coupled = 1};
    c.nx = test_graded_lines(0.25, 8, 1.3, 6.0, xs, 64);
    c.ny = test_graded_lines(0.25, 0, 1.3, 6.0, ys, 64);
    const char *deck = test_path("t22.inp");
    FILE *f = fopen(deck, "w");
    if (!f)
        return NULL;
    test_write_crack_mesh(f, &c);
    test_write_coupled_injection(f, 1e12, 0.05, 0.02, 1, NULL);
    fclose(f);
    return deck;
}

/* The files a run writes, each removed before the next run. */
typedef struct run_files {
    char results[256], xdmf[256], checkpoint[256];
    char results_tmp[264], xdmf_tmp[264], checkpoint_tmp[264];
} run_files;

static void name_files(run_files *files)
{
    snprintf(files->results, sizeof files->results, "%s", test_path("t22.h5"));
    snprintf(files->xdmf, sizeof files->xdmf, "%s", test_path("t22.xdmf"));
    snprintf(files->checkpoint, sizeof files->checkpoint, "%s", test_path("t22.restart.h5"));
    snprintf(files->results_tmp, sizeof files->results_tmp, "%s.tmp", files->results);
    snprintf(files->xdmf_tmp, sizeof files->xdmf_tmp, "%s.tmp", files->xdmf);
    snprintf(files->checkpoint_tmp, sizeof files->checkpoint_tmp, "%s.tmp", files->checkpoint);
}

static void remove_files(const run_files *files)
{
    remove(files->results);
    remove(files->xdmf);
    remove(files->checkpoint);
    remove(files->results_tmp);
    remove(files->xdmf_tmp);
    remove(files->checkpoint_tmp);
}

static int exists(const char *path)
{
    return access(path, F_OK) == 0;
}

/* The status attribute of a results file: "" when there is no file, "?"
 * when it has none that can be read. */
static void results_status(const char *path, char status[33])
{
    strcpy(status, "");
    if (!exists(path))
        return;
    strcpy(status, "?");
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return;
    hid_t attribute = H5Aexists(file, "status") > 0 ? H5Aopen(file, "status", H5P_DEFAULT) : -1;
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 32);
    char text[33] = {0};
    if (attribute >= 0 && H5Aread(attribute, type, text) >= 0)
        snprintf(status, 33, "%s", text);
    H5Tclose(type);
    if (attribute >= 0)
        H5Aclose(attribute);
    H5Fclose(file);
}

/* Create, run and destroy an analysis of the model; returns the status of
 * create or run.  report: NULL, or the solver's line of a run that ends. */
static int run_once(ppcz_model *model, const ppcz_run_options *options, char report[512])
{
    ppcz_analysis *analysis = NULL;
    int status = ppcz_analysis_create(model, options, &analysis);
    if (status == 0)
        status = ppcz_analysis_run(analysis);
    if (report && analysis)
        ppcz_analysis_solver_report(analysis, report, 512);
    ppcz_analysis_destroy(analysis);
    return status;
}

typedef struct walk_result {
    long points;      /* allocations made to fail */
    int wrong_status; /* failures not reported as PPCZ_ERR_NOMEM "out of memory" */
    int complete;     /* failures that left a results file marked complete */
    int leftovers;    /* failures that left a temporary file, or an XDMF without its file */
    int recovered;    /* failures of an optional allocation the run went on without */
} walk_result;

/* Allocation n fails: what the run reports and leaves behind. */
static void fail_at(const char *name, ppcz_model *model, const ppcz_run_options *options,
                    const run_files *files, long n, int only, long count, walk_result *result)
{
    remove_files(files);
    ppcz_error_clear();
    if (only)
        ppcz_alloc_fail_only(n);
    else
        ppcz_alloc_fail_after(n);
    int status = run_once(model, options, NULL);
    int reached = ppcz_alloc_count() > n;
    ppcz_alloc_fail_after(-1);
    char written[33];
    results_status(files->results, written);
    /* with only this one failing, an optional allocation (a shrinking
     * realloc, the single-precision copy, the Krylov workspace) may be done
     * without: the run then goes on and completes */
    if (only && reached && status == 0) {
        result->recovered++;
        return;
    }
    if (!reached) {
        if (status != 0) {
            printf("  %s, no allocation failing: status %d (%s)\n", name, status,
                   ppcz_error_message());
            result->wrong_status++;
        }
        return;
    }
    if (status != PPCZ_ERR_NOMEM || !strstr(ppcz_error_message(), "out of memory")) {
        printf("  %s, allocation %ld of %ld failing: status %d (%s)\n", name, n + 1, count, status,
               ppcz_error_message());
        result->wrong_status++;
    }
    if (strcmp(written, "complete") == 0) {
        printf("  %s, allocation %ld of %ld failing: %s says complete\n", name, n + 1, count,
               files->results);
        result->complete++;
    }
    int results_gone = !exists(files->results);
    if (exists(files->results_tmp) || exists(files->xdmf_tmp) || exists(files->checkpoint_tmp) ||
        (results_gone && exists(files->xdmf))) {
        printf("  %s, allocation %ld of %ld failing: a temporary file or a lone XDMF left\n", name,
               n + 1, count);
        result->leftovers++;
    }
}

/* Run once to count the allocations, then make each one fail in turn (and,
 * last, none: n = count). */
static void walk(const char *name, ppcz_model *model, const ppcz_run_options *options,
                 const run_files *files)
{
    remove_files(files);
    ppcz_error_clear();
    ppcz_alloc_fail_after(-1);
    int status = run_once(model, options, NULL); /* first use of HDF5, OpenMP, libc */
    char report[512] = "";
    ppcz_alloc_fail_after(-1);
    status |= run_once(model, options, report);
    long count = ppcz_alloc_count();
    printf("     %s: %s\n", name, report);
    char written[33];
    results_status(files->results, written);
    char what[200];
    snprintf(what, sizeof what, "%s: runs, allocates and writes a complete file", name);
    if (status != 0)
        printf("  %s: %s\n", name, ppcz_error_message());
    CHECK_MSG(status == 0 && count > 0 && strcmp(written, "complete") == 0, what);
    if (status != 0)
        return;
    walk_result result = {0};
    /* the n-th and all later ones fail (what running out looks like), then
     * only the n-th (a pointer used without its check then crashes here) */
    for (int only = 0; only < 2; only++)
        for (long n = 0; n <= count; n++)
            fail_at(name, model, options, files, n, only, count, &result);
    result.points = count;
    printf("     %s: %ld allocations, each made to fail, with and without the later ones; "
           "%d failing alone were done without\n", name, result.points, result.recovered);
    snprintf(what, sizeof what, "%s: every failure is PPCZ_ERR_NOMEM, out of memory", name);
    CHECK_MSG(result.wrong_status == 0, what);
    snprintf(what, sizeof what, "%s: no failure leaves a results file marked complete", name);
    CHECK_MSG(result.complete == 0, what);
    snprintf(what, sizeof what, "%s: no failure leaves a temporary file or a lone XDMF", name);
    CHECK_MSG(result.leftovers == 0, what);
    remove_files(files);
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const char *deck = write_deck();
    ppcz_model *model = NULL;
    CHECK(deck && ppcz_deck_read(deck, &model) == 0);
    if (!model) {
        printf("  cannot read the deck: %s\n", ppcz_error_message());
        return test_summary();
    }
    int bulk = 0, user = 0;
    for (int i = 0; i < model->element_count; i++)
        *(model->elements[i].kind == PPCZ_USER ? &user : &bulk) += 1;
    printf("     model: %d nodes, %d CPE4P and %d PPCZ elements, %d increments at most\n",
           model->node_count, bulk, user, model->steps[0].max_increments);
    CHECK(bulk > 0 && user > 0);
    run_files files;
    name_files(&files);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    options.output_path = files.results;
    options.checkpoint_path = files.checkpoint;
    options.checkpoint_seconds = 1e-9; /* after every increment */
    walk("direct solves", model, &options, &files);
    options.reuse_factorization = 1;
    walk("factorization reuse", model, &options, &files);
    ppcz_model_destroy(model);
    return test_summary();
}
