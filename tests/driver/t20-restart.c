/* t20-restart: a run stopped after an increment and continued from its
 * checkpoint ends as if it had never stopped.  With exact solves: the same
 * bits of the solution, the state variables, the volumes, the counters and
 * the whole history, stopped once inside the injection and once inside the
 * shut-in that follows it (a step boundary in between).  With factorization
 * reuse: the same end state to Newton's tolerance.  A missing checkpoint,
 * one of another deck and a file that is not one are refused with a clear
 * error, and the results file is kept; a deck whose later step changed goes
 * on, and so do files from before the vented volume.  ppcz-run stops on
 * SIGTERM with exit
 * status 3 and goes on with --restart. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "ppcz_error.h"
#include "results_compare.h"
#include "test_decks.h"
#include "test_report.h"

/* The coupled injection of t16, then a shut-in. */
static const char *write_deck(const char *name, double injection, double shut_in)
{
    static double xs[96], ys[96];
    test_crack c = {.xs = xs, .ys = ys, .path_cells = 40, .bulk_type = "CPE4P", .coupled = 1};
    c.nx = test_graded_lines(0.1, 40, 1.15, 12.0, xs, 96);
    c.ny = test_graded_lines(0.1, 0, 1.12, 12.0, ys, 96);
    char path[512];
    snprintf(path, sizeof path, "%s", test_path(name));
    FILE *f = fopen(path, "w");
    test_write_crack_mesh(f, &c);
    test_write_coupled_injection(f, 1e12, injection, 0.25, 3, NULL);
    fprintf(f, "*STEP, NAME=shut-in, INC=1000\n*SOILS, CONSOLIDATION, UTOL=1e7\n"
               "0.05, %g, 1e-8, 0.25\n*CFLOW, OP=NEW\n*END STEP\n", shut_in);
    fclose(f);
    return test_path(name);
}

typedef struct stop_plan { int at[4]; int next; } stop_plan; /* at: 0-ended */

/* on_increment: ask for a stop once the planned increment is reached */
static void stop_at(const ppcz_analysis *a, void *user)
{
    stop_plan *plan = user;
    if (plan->at[plan->next] > 0 && a->total_increments == plan->at[plan->next]) {
        plan->next++;
        ppcz_request_stop();
    }
}

typedef struct run_case {
    ppcz_model *model;
    ppcz_analysis *analysis;
    int status;
} run_case;

/* A run of deck into h5 (checkpoint h5.restart) through test_run; on_increment
 * gets user after each increment when given. */
static run_case run_with(const char *deck, const char *h5, int reuse, int restart,
                         void (*on_increment)(const ppcz_analysis *, void *), void *user)
{
    static char checkpoint[600];
    snprintf(checkpoint, sizeof checkpoint, "%s.restart", h5);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    options.quiet = 1;
    options.reuse_factorization = reuse;
    options.output_path = h5;
    options.checkpoint_path = checkpoint;
    options.restart = restart;
    options.on_increment = on_increment;
    options.user = user;
    run_case r;
    r.status = test_run(deck, &options, &r.model, &r.analysis);
    return r;
}

static run_case run(const char *deck, const char *h5, int reuse, int restart, stop_plan *plan)
{
    return run_with(deck, h5, reuse, restart, plan ? stop_at : NULL, plan);
}

/* on_increment: the first increment of step 2 */
static void note_step_two(const ppcz_analysis *a, void *user)
{
    int *first = user;
    if (a->step == 2 && *first == 0)
        *first = a->total_increments;
}

static void finish(run_case *r)
{
    ppcz_analysis_destroy(r->analysis);
    ppcz_model_destroy(r->model);
    r->analysis = NULL;
    r->model = NULL;
}

/* /history/name of a results file, malloc'd; *count rows. */
static double *history(const char *h5, const char *name, int *count)
{
    *count = 0;
    hid_t file = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
    char path[128];
    snprintf(path, sizeof path, "/history/%s", name);
    hid_t set = file < 0 ? -1 : H5Dopen2(file, path, H5P_DEFAULT);
    double *values = NULL;
    if (set >= 0) {
        hid_t space = H5Dget_space(set);
        hsize_t dims[1] = {0};
        H5Sget_simple_extent_dims(space, dims, NULL);
        H5Sclose(space);
        values = malloc(sizeof(double) * (dims[0] + 1));
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
        *count = (int)dims[0];
        H5Dclose(set);
    }
    if (file >= 0)
        H5Fclose(file);
    return values;
}

static int same_history(const char *a, const char *b)
{
    static const char *const names[] = {"time", "injection_pressure", "injected_volume",
                                        "fracture_volume", "leakoff_volume",
                                        "newton_iterations", "cutbacks", "vented_volume"};
    int same = 1;
    for (int i = 0; i < 8; i++) {
        int na, nb;
        double *va = history(a, names[i], &na), *vb = history(b, names[i], &nb);
        int equal = va && vb && na == nb && na > 0 &&
                    memcmp(va, vb, sizeof(double) * (size_t)na) == 0;
        if (!equal)
            printf("history %s: %d rows against %d, %s\n", names[i], na, nb,
                   va && vb && na == nb ? "different values" : "different lengths");
        same &= equal;
        free(va);
        free(vb);
    }
    return same;
}

static int file_exists(const char *path) { return access(path, F_OK) == 0; }

static void check_exact_restart(const char *deck)
{
    char ref[512], stop[512], checkpoint[600], text[64];
    snprintf(ref, sizeof ref, "%s", test_path("restart-reference.h5"));
    snprintf(stop, sizeof stop, "%s", test_path("restart-stopped.h5"));
    snprintf(checkpoint, sizeof checkpoint, "%s.restart", stop);
    int shut_in_first = 0;
    run_case a = run_with(deck, ref, 0, 0, note_step_two, &shut_in_first);
    CHECK(a.status == 0);
    if (a.status != 0 || !a.analysis)
        return;
    const ppcz_analysis *ra = a.analysis;
    printf("uninterrupted: %d increments (the shut-in from %d on), %d Newton iterations, %d "
           "cutbacks, t = %g\n", ra->total_increments, shut_in_first, ra->newton_iterations,
           ra->cutbacks, ra->time);
    /* stop in the injection, at its end, and after the shut-in's first increment */
    stop_plan plan = {{shut_in_first / 2, shut_in_first - 1, shut_in_first, 0}, 0};
    CHECK(plan.at[0] >= 2 && plan.at[1] > plan.at[0] && plan.at[2] < ra->total_increments);
    run_case b = run(deck, stop, 0, 0, &plan);
    results_status(stop, text);
    printf("stopped: status %d at increment %d (step %d, time %g), file \"%s\", checkpoint %s\n",
           b.status, b.analysis ? b.analysis->total_increments : -1,
           b.analysis ? b.analysis->step : -1, b.analysis ? b.analysis->time : NAN, text,
           file_exists(checkpoint) ? "written" : "MISSING");
    CHECK(b.status == PPCZ_RUN_STOPPED && strcmp(text, "stopped") == 0);
    CHECK(b.analysis && b.analysis->total_increments == plan.at[0] && b.analysis->step == 1);
    CHECK(file_exists(checkpoint));
    finish(&b);
    for (int k = 1; k <= 2; k++) {
        run_case c = run(deck, stop, 0, 1, &plan);
        printf("restart %d: status %d at increment %d (step %d, step time %g)\n", k, c.status,
               c.analysis ? c.analysis->total_increments : -1, c.analysis ? c.analysis->step : -1,
               c.analysis ? c.analysis->step_time : NAN);
        CHECK(c.status == PPCZ_RUN_STOPPED && c.analysis && c.analysis->step == k &&
              c.analysis->total_increments == plan.at[k]);
        finish(&c);
    }
    run_case d = run(deck, stop, 0, 1, &plan);
    CHECK(d.status == 0);
    results_status(stop, text);
    if (d.status == 0 && d.analysis) {
        const ppcz_analysis *rd = d.analysis;
        int nsv = ra->svars_start_index[ra->model->element_count];
        int same_x = rd->dof_count == ra->dof_count &&
                     memcmp(rd->x_start, ra->x_start, sizeof(double) * (size_t)ra->dof_count) == 0;
        int same_svars = memcmp(rd->svars_start, ra->svars_start, sizeof(double) * (size_t)nsv) == 0;
        ppcz_volumes va, vd;
        ppcz_analysis_volumes(ra, &va);
        ppcz_analysis_volumes(rd, &vd);
        int same_volumes = memcmp(&va, &vd, sizeof va) == 0;
        int same_counts = rd->total_increments == ra->total_increments &&
                          rd->newton_iterations == ra->newton_iterations &&
                          rd->cutbacks == ra->cutbacks && rd->utol_repeats == ra->utol_repeats &&
                          rd->attempt_iterations == ra->attempt_iterations;
        printf("stopped three times and continued: %d increments, %d iterations; solution %s, "
               "state variables %s, volumes %s, counters %s; file \"%s\"\n",
               rd->total_increments, rd->newton_iterations, same_x ? "same bits" : "DIFFERENT",
               same_svars ? "same bits" : "DIFFERENT", same_volumes ? "same" : "DIFFERENT",
               same_counts ? "same" : "DIFFERENT", text);
        CHECK_MSG(same_x && same_svars, "the continued run ends in the same bits");
        CHECK_MSG(same_volumes && same_counts, "and with the same volumes and counters");
        CHECK_MSG(nsv > 0 && ra->model->step_count == 2, "the deck has PPCZ state and two steps");
        test_error_bound("mass balance of the continued run (relative)",
                         ppcz_volumes_balance_error(&vd), 1e-12);
    }
    finish(&d);
    CHECK(strcmp(text, "complete") == 0);
    CHECK_MSG(same_history(ref, stop), "the history of the continued run is the uninterrupted one");
    CHECK_MSG(!file_exists(checkpoint), "a completed run removes its checkpoint");
    finish(&a);
}

/* Files written before the vented volume existed: a checkpoint without its
 * attribute and a results file without its history column go on, with
 * nothing vented before the restart. */
static void check_older_files(const char *deck)
{
    char stop[512], checkpoint[600];
    snprintf(stop, sizeof stop, "%s", test_path("restart-older.h5"));
    snprintf(checkpoint, sizeof checkpoint, "%s.restart", stop);
    stop_plan plan = {{3, 0}, 0};
    run_case b = run(deck, stop, 0, 0, &plan);
    CHECK(b.status == PPCZ_RUN_STOPPED);
    finish(&b);
    hid_t file = H5Fopen(checkpoint, H5F_ACC_RDWR, H5P_DEFAULT);
    herr_t removed = file < 0 ? -1 : H5Adelete(file, "vented_volume");
    if (file >= 0)
        H5Fclose(file);
    file = H5Fopen(stop, H5F_ACC_RDWR, H5P_DEFAULT);
    herr_t unlinked = file < 0 ? -1 : H5Ldelete(file, "/history/vented_volume", H5P_DEFAULT);
    if (file >= 0)
        H5Fclose(file);
    CHECK_MSG(removed >= 0 && unlinked >= 0, "the vented volume taken out of both files");
    run_case c = run(deck, stop, 0, 1, NULL);
    int rows = 0, time_rows = 0, zeros = 1;
    double *vented = history(stop, "vented_volume", &rows);
    free(history(stop, "time", &time_rows));
    for (int i = 0; vented && i < rows; i++)
        zeros &= vented[i] == 0;
    printf("older files continued: status %d, vented_volume %d rows of %d, %s\n", c.status, rows,
           time_rows, zeros ? "all zero" : "NOT ZERO");
    CHECK(c.status == 0 && vented && rows == time_rows && rows > 3 && zeros);
    free(vented);
    finish(&c);
}

static void check_reuse_restart(const char *deck)
{
    char ref[512], stop[512];
    snprintf(ref, sizeof ref, "%s", test_path("restart-reuse-reference.h5"));
    snprintf(stop, sizeof stop, "%s", test_path("restart-reuse.h5"));
    run_case a = run(deck, ref, 1, 0, NULL);
    CHECK(a.status == 0);
    if (a.status != 0)
        return;
    stop_plan plan = {{a.analysis->total_increments / 2, 0, 0}, 0};
    run_case b = run(deck, stop, 1, 0, &plan);
    CHECK(b.status == PPCZ_RUN_STOPPED);
    finish(&b);
    run_case c = run(deck, stop, 1, 1, NULL);
    CHECK(c.status == 0);
    if (c.status == 0) {
        const ppcz_analysis *ra = a.analysis, *rc = c.analysis;
        double range[2] = {0, 0}, difference[2] = {0, 0};
        for (int g = 0; g < ra->dof_count; g++) {
            int k = ra->dof_field[g];
            range[k] = fmax(range[k], fabs(ra->x_start[g]));
            difference[k] = fmax(difference[k], fabs(ra->x_start[g] - rc->x_start[g]));
        }
        printf("with reuse, stopped at increment %d and continued: %d increments against %d\n",
               plan.at[0], rc->total_increments, ra->total_increments);
        test_error_bound("reuse: end displacements continued against uninterrupted (max, "
                         "relative)", difference[0] / range[0], 1e-6);
        test_error_bound("reuse: end pressures continued against uninterrupted (max, relative)",
                         difference[1] / range[1], 1e-6);
        ppcz_volumes v;
        ppcz_analysis_volumes(rc, &v);
        test_error_bound("reuse: mass balance of the continued run (relative)",
                         ppcz_volumes_balance_error(&v), 1e-6);
    }
    finish(&c);
    finish(&a);
}

static void check_refusals(const char *deck, const char *other_deck, const char *longer_deck)
{
    char h5[512], checkpoint[600], text[64];
    snprintf(h5, sizeof h5, "%s", test_path("restart-refused.h5"));
    snprintf(checkpoint, sizeof checkpoint, "%s.restart", h5);
    remove(checkpoint);
    run_case r = run(deck, h5, 0, 1, NULL);
    printf("no checkpoint: %s\n", ppcz_error_message());
    CHECK(r.status == PPCZ_ERR_INPUT && strstr(ppcz_error_message(), checkpoint));
    finish(&r);

    stop_plan plan = {{3, 0, 0}, 0};
    r = run(deck, h5, 0, 0, &plan);
    CHECK(r.status == PPCZ_RUN_STOPPED && file_exists(checkpoint));
    finish(&r);
    r = run(other_deck, h5, 0, 1, NULL);
    printf("another deck: %s\n", ppcz_error_message());
    CHECK(r.status == PPCZ_ERR_INPUT && strstr(ppcz_error_message(), "another model"));
    finish(&r);
    results_status(h5, text);
    CHECK_MSG(file_exists(h5) && strcmp(text, "stopped") == 0,
              "a refused restart leaves the results as they were");

    /* a later step changed: allowed (the fingerprint covers the steps up to
     * the checkpoint's own) */
    r = run(longer_deck, h5, 0, 1, NULL);
    results_status(h5, text);
    printf("a longer shut-in after the checkpoint: status %d, time %g, file \"%s\"\n",
           r.status, r.analysis ? r.analysis->time : NAN, text);
    CHECK(r.status == 0 && r.analysis && fabs(r.analysis->time - 1.7) < 1e-12 &&
          strcmp(text, "complete") == 0);
    finish(&r);

    test_write_file(checkpoint, "not an HDF5 file\n");
    r = run(deck, h5, 0, 1, NULL);
    printf("not a checkpoint: %s\n", ppcz_error_message());
    CHECK(r.status == PPCZ_ERR_INPUT && strstr(ppcz_error_message(), checkpoint) &&
          strstr(ppcz_error_message(), "not a ppcz checkpoint"));
    finish(&r);
    CHECK(file_exists(h5));
}

/* Start ppcz-run with a checkpoint every 0.2 s, wait until the first is
 * written and 0.3 s more, and kill it with SIGKILL.  1 if it was killed. */
static int kill_after_checkpoint(const char *deck, const char *h5)
{
    char checkpoint[600];
    snprintf(checkpoint, sizeof checkpoint, "%.*s.restart.h5", (int)(strlen(h5) - 3), h5);
    remove(checkpoint);
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stderr))
            _exit(127);
        execl(PPCZ_RUN_PATH, PPCZ_RUN_PATH, deck, "-o", h5, "--quiet", "--checkpoint", "0.2",
              (char *)NULL);
        _exit(127);
    }
    if (pid < 0)
        return 0;
    for (int waited = 0; waited < 2400 && !file_exists(checkpoint); waited++)
        usleep(50000); /* up to 2 minutes, for slow (sanitizer) builds */
    usleep(300000);
    kill(pid, SIGKILL);
    int status;
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

/* ppcz-run: SIGTERM after its first second (timeout(1) sends it; the deck
 * takes several seconds), then --restart to the end. */
static void check_program(const char *deck, double end_time)
{
    char stop[512], arguments[2048], message[8192], text[64], command[2048];
    snprintf(stop, sizeof stop, "%s", test_path("restart-program.h5"));
    snprintf(command, sizeof command, "timeout --preserve-status -s TERM 1 %s %s -o %s "
             "--quiet 2>/dev/null", PPCZ_RUN_PATH, deck, stop);
    int status = system(command);
    int code = status == -1 || !WIFEXITED(status) ? -1 : WEXITSTATUS(status);
    results_status(stop, text);
    int rows_stopped;
    free(history(stop, "time", &rows_stopped));
    printf("ppcz-run with SIGTERM after 1 s: exit status %d, file \"%s\", %d increments\n",
           code, text, rows_stopped);
    CHECK(code == 3 && strcmp(text, "stopped") == 0 && rows_stopped > 0);
    snprintf(arguments, sizeof arguments, "%s -o %s --restart", deck, stop);
    code = test_run_program(arguments, message, sizeof message);
    results_status(stop, text);
    int rows;
    double *time = history(stop, "time", &rows);
    int increasing = time != NULL && rows > rows_stopped;
    for (int i = 1; i < rows && increasing; i++)
        increasing = time[i] > time[i - 1];
    const char *balance = strstr(message, "relative error ");
    double error = balance ? atof(balance + strlen("relative error ")) : NAN;
    printf("ppcz-run --restart: exit status %d, file \"%s\", %d increments in all, times %s, "
           "ends at %g\n", code, text, rows, increasing ? "increasing" : "NOT increasing",
           time && rows > 0 ? time[rows - 1] : NAN);
    CHECK(code == 0 && strcmp(text, "complete") == 0 && strstr(message, "going on from"));
    CHECK(increasing && fabs(time[rows - 1] - end_time) < 1e-12 * end_time);
    test_error_bound("ppcz-run stopped and continued: mass balance (relative)", fabs(error),
                     1e-12);
    free(time);
    /* killed outright a little after its first periodic checkpoint: it goes
     * on from that one */
    int rows_whole = rows;
    int killed = kill_after_checkpoint(deck, stop);
    snprintf(arguments, sizeof arguments, "%s -o %s --restart", deck, stop);
    code = test_run_program(arguments, message, sizeof message);
    results_status(stop, text);
    time = history(stop, "time", &rows);
    printf("ppcz-run killed after a checkpoint (%s), --restart: exit status %d, file \"%s\", "
           "%d increments, ends at %g\n", killed ? "killed" : "NOT killed", code, text, rows,
           time && rows > 0 ? time[rows - 1] : NAN);
    CHECK(killed && code == 0 && strcmp(text, "complete") == 0);
    CHECK(time && rows == rows_whole && fabs(time[rows - 1] - end_time) < 1e-12 * end_time);
    free(time);
    snprintf(arguments, sizeof arguments, "%s -o %s --checkpoint -5", deck, stop);
    CHECK(test_run_program(arguments, message, sizeof message) == 1 &&
          strstr(message, "--checkpoint -5"));
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    setenv("PPCZ_THREADS", "1", 1);
    char deck[512], other[512], longer[512], long_deck[512];
    snprintf(deck, sizeof deck, "%s", write_deck("restart.inp", 1.0, 0.5));
    /* another injection time: the checkpoint of the first deck is not its own */
    snprintf(other, sizeof other, "%s", write_deck("restart-other.inp", 1.2, 0.5));
    snprintf(longer, sizeof longer, "%s", write_deck("restart-longer.inp", 1.0, 0.7));
    snprintf(long_deck, sizeof long_deck, "%s", write_deck("restart-long.inp", 1.0, 6.0));
    check_exact_restart(deck);
    check_reuse_restart(deck);
    check_older_files(deck);
    check_refusals(deck, other, longer);
    check_program(long_deck, 7.0);
    unsetenv("PPCZ_THREADS");
    return test_summary();
}
