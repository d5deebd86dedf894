/* t30-petsc-decks: ppcz-run --solver petsc (MUMPS LU) on one process and
 * under mpirun on 2 and 3 ranks, against --solver umfpack, on the
 * verification decks (patch, Terzaghi, Mandel, Sneddon, KGD M and K coarse
 * and short, the hand-written consolidation deck) and the demo specimen: the
 * same exit status and frames, every field within 1e-8 of UMFPACK's relative
 * to its largest value (not every deck on 3 ranks, and Terzaghi and the
 * consolidation deck, hundreds of increments, on one process only: see
 * `written` and main).  Those tests check UMFPACK's answers against the
 * closed forms; this one that PETSc's, on any number of ranks, are the same.
 * And bad input on 3 ranks ends as on one; a run stopped on 2 ranks goes on
 * on 3 to UMFPACK's answer.  The block preconditioner of
 * docs/distributed.md gives UMFPACK's answer to Newton's tolerance on one
 * process and 2 ranks, with the u block's near-null space as PETSc holds it;
 * a deck's warnings come once on 2 ranks.  Skipped, with a message, in a
 * build without PETSc; the ranks, without mpirun. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>

#include "kgd_case.h"
#include "results_compare.h"
#include "test_decks.h"
#include "test_report.h"

#ifdef PPCZ_HAVE_PETSC
#ifndef PPCZ_TEST_BIN
#define PPCZ_TEST_BIN "build/tests/driver"
#endif
#ifndef PPCZ_PREP_PATH
#define PPCZ_PREP_PATH "build/bin/ppcz-prep"
#endif

/* The decks the verification tests write, the test that writes each (run
 * here into this test's folder), and the most ranks each runs on besides one
 * process (2: on 2; 3: on 2 and 3).  Each Newton iteration on several ranks
 * costs a few collectives, which an oversubscribed machine makes slow: the
 * decks of hundreds of increments (Terzaghi) run on one process only. */
static const struct {
    const char *deck, *writer;
    int ranks;
} written[] = {
    {"patch-cpe4.inp", "t04-patch", 3}, {"patch-cpe4p.inp", "t04-patch", 3},
    {"patch-flow.inp", "t04-patch", 3}, {"terzaghi.inp", "t06-terzaghi", 0},
    {"mandel.inp", "t07-mandel", 2},    {"sneddon-32.inp", "t09-sneddon", 3},
};

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int written_deck(const char *name, const char *writer, char *deck, size_t size)
{
    snprintf(deck, size, "%s", test_path(name));
    if (!exists(deck)) {
        char folder[512], command[2048];
        snprintf(folder, sizeof folder, "%s", test_path(""));
        snprintf(command, sizeof command, "PPCZ_TEST_DIR=%s %s/%s >/dev/null 2>&1", folder,
                 PPCZ_TEST_BIN, writer);
        if (system(command) == -1)
            return -1;
    }
    return exists(deck) ? 0 : -1;
}

/* A coarse, short KGD of the regime: its deck (kgd_run writes it; the run
 * in process is UMFPACK's, not compared). */
static int kgd_deck(int regime, char *deck, size_t size)
{
    kgd_case c = regime == KGD_VISCOSITY ? kgd_viscosity_case(2.0) : kgd_toughness_case(2.0);
    c.duration = 20;
    snprintf(deck, size, "%s",
             test_path(regime == KGD_VISCOSITY ? "kgd-m-coarse.inp" : "kgd-k-coarse.inp"));
    kgd_result r;
    return kgd_run(&c, deck, &r) == 0 || exists(deck) ? 0 : -1;
}

/* The demo to 0.05 s of injection: past its breakdown (0.036 s) and into the
 * growth of its wings, 63 of its 169 increments, so that the comparisons on
 * 1 and 2 ranks fit make check. */
static int demo_deck(char *deck, size_t size)
{
    snprintf(deck, size, "%s", test_path("demo.inp"));
    char command[1024];
    snprintf(command, sizeof command,
             "%s decks/demo.ini --set injection.duration_s=0.05 -o %s >/dev/null 2>&1",
             PPCZ_PREP_PATH, deck);
    return system(command) == 0 && exists(deck) ? 0 : -1;
}

/* ppcz-run with these arguments, after "mpirun ... -n ranks" when ranks > 0;
 * the exit code, stderr into message.  Open MPI keeps allocations to the
 * end of the process, which LeakSanitizer (make ASAN=1) reports as leaks
 * inside libmpi and its unloaded components: the runs on PETSc are checked
 * for every ASan and UBSan error but leaks (the UMFPACK runs, here and in
 * every other test, cover the driver's own). */
static int run(int ranks, const char *arguments, char *message, size_t size)
{
    char launcher[512] = "ASAN_OPTIONS=detect_leaks=0 ";
    /* CI runs as root; more ranks than cores is fine for a test */
    if (ranks > 0)
        snprintf(launcher, sizeof launcher,
                 "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 "
                 "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n %d ",
                 ranks);
    return test_run_launched(launcher, arguments, message, size);
}

static int have_mpirun(void)
{
    return system("mpirun --version >/dev/null 2>&1") == 0;
}

/* UMFPACK's results against PETSc's on one process and, when mpirun is
 * there, on 2 up to most_ranks ranks. */
static void compare_solvers(const char *label, const char *deck, int most_ranks)
{
    char umfpack[512], petsc[512], arguments[2048], message[4096];
    snprintf(umfpack, sizeof umfpack, "%s", test_path("t30-umfpack.h5"));
    snprintf(petsc, sizeof petsc, "%s", test_path("t30-petsc.h5"));
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --solver umfpack", deck, umfpack);
    int a = test_run_program(arguments, message, sizeof message);
    for (int ranks = 0; ranks <= most_ranks; ranks += ranks == 0 ? 2 : 1) {
        snprintf(arguments, sizeof arguments, "%s -o %s --quiet --solver petsc", deck, petsc);
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        int b = run(ranks, arguments, message, sizeof message);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        char name[256];
        snprintf(name, sizeof name, "%s, %s: the same exit status (%d, %d)", label,
                 ranks ? (ranks == 2 ? "2 ranks" : "3 ranks") : "one process", a, b);
        if (a != b || (a != 0 && a != 2))
            printf("%s: %s\n", name, message);
        CHECK_MSG(a == b && (a == 0 || a == 2), name);
        results_difference d;
        CHECK_MSG(results_compare(umfpack, petsc, &d) == 0, "both results files read");
        if (d.mismatch[0])
            printf("%s: %s\n", label, d.mismatch);
        CHECK_MSG(!d.mismatch[0] && d.frames > 1, "the same frames and history rows");
        snprintf(name, sizeof name,
                 "%s: petsc+MUMPS %s (%.1f s) against umfpack, %d frames, worst at %s", label,
                 ranks ? (ranks == 2 ? "on 2 ranks" : "on 3 ranks") : "on one process",
                 (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec),
                 d.frames, d.where);
        test_error_bound(name, d.worst, 1e-8);
        remove(petsc);
    }
}

/* A run stopped on 2 ranks goes on on 3: SIGTERM to the ranks (mpirun's
 * children; mpirun itself, signalled, may kill them before they checkpoint)
 * once the first checkpoint is there, then --restart on 3 ranks; the end
 * state and the whole history must be UMFPACK's on one process. */
static void restart_on_other_ranks(const char *deck)
{
    char reference[512], result[512], arguments[2048], message[4096], command[4096], text[64];
    snprintf(reference, sizeof reference, "%s", test_path("t30-restart-umfpack.h5"));
    snprintf(result, sizeof result, "%s", test_path("t30-restart.h5"));
    remove(result); /* and what an earlier run left */
    remove(test_path("t30-restart.restart.h5"));
    remove(test_path("t30-restart.part.h5"));
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --solver umfpack", deck, reference);
    CHECK_MSG(test_run_program(arguments, message, sizeof message) == 0, "the serial reference");
    snprintf(command, sizeof command,
             "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
             "mpirun --oversubscribe -n 2 %s %s -o %s --quiet --solver petsc --checkpoint 1000 "
             "2>/dev/null & pid=$!; for i in $(seq 1 1200); do [ -f %s.restart.h5 ] && break; "
             "sleep 0.05; done; for c in /proc/[0-9]*; do [ \"$(cut -d' ' -f4 $c/stat 2>/dev/null)\" = $pid ] && "
             "kill -TERM ${c#/proc/}; done; wait $pid",
             PPCZ_RUN_PATH, deck, result, test_path("t30-restart"));
    CHECK(system(command) != -1);
    results_status(result, text);
    printf("2 ranks, SIGTERM after the first checkpoint: results file \"%s\"\n", text);
    CHECK_MSG(!strcmp(text, "stopped"), "stopped on 2 ranks with a checkpoint");
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --solver petsc --restart", deck, result);
    int code = run(3, arguments, message, sizeof message);
    results_status(result, text);
    printf("--restart on 3 ranks: exit %d, results file \"%s\"\n", code, text);
    CHECK_MSG(code == 0 && !strcmp(text, "complete"), "went on to the end on 3 ranks");
    results_difference d;
    CHECK(results_compare_end(reference, result, &d) == 0 && !d.mismatch[0]);
    if (d.mismatch[0])
        printf("restart: %s\n", d.mismatch);
    char name[256];
    snprintf(name, sizeof name, "stopped on 2 ranks, continued on 3, against umfpack: the last "
             "frame and the whole history, worst at %s", d.where);
    test_error_bound(name, d.worst, 1e-8);
}

/* The block preconditioner docs/distributed.md keeps (FGMRES on the
 * diagonally scaled system, full Schur factorization, GAMG on u with the
 * rigid-body near-null space, BoomerAMG on p). */
#define FIELDSPLIT_OPTIONS                                                                          \
    "-ksp_type fgmres -ksp_rtol 1e-10 -ksp_max_it 200 -ksp_diagonal_scale "                          \
    "-ksp_diagonal_scale_fix -pc_type fieldsplit -pc_fieldsplit_type schur "                        \
    "-pc_fieldsplit_schur_fact_type full -pc_fieldsplit_schur_precondition selfp "                  \
    "-fieldsplit_u_ksp_type preonly -fieldsplit_u_pc_type gamg -fieldsplit_p_ksp_type preonly "     \
    "-fieldsplit_p_pc_type hypre"

/* Whether the method line of a run's stderr says the u block has block size
 * 2 and a near-null space of `vectors` vectors (read back from PETSc's
 * matrix of the block after the first set-up, petsc_solver.c). */
static int reports_u_block(const char *log, int vectors)
{
    char expected[128];
    snprintf(expected, sizeof expected, "(u block: block size 2, near-null space of %d vectors)",
             vectors);
    return strstr(log, expected) != NULL;
}

/* An iterative configuration's results against UMFPACK's: the same frames
 * and history rows (with state_only, not the solver's effort columns), every
 * field within Newton's tolerance (1e-6 of its largest value, the bound t16
 * holds reused factorizations to). */
static void within_newton_tolerance(const char *umfpack, const char *petsc, int state_only,
                                    const char *label, const char *what, const char *where)
{
    results_difference d;
    int read = state_only ? results_compare_state(umfpack, petsc, &d)
                          : results_compare(umfpack, petsc, &d);
    CHECK_MSG(read == 0, "both results files read");
    if (d.mismatch[0])
        printf("%s: %s\n", label, d.mismatch);
    CHECK_MSG(!d.mismatch[0] && d.frames > 1, "the same frames and history rows");
    char name[512];
    snprintf(name, sizeof name, "%s: %s %s against umfpack, %d frames, worst at %s", label, what,
             where, d.frames, d.where);
    test_error_bound(name, d.worst, 1e-6);
}

/* The block preconditioner on one process and 2 ranks against UMFPACK: the
 * same exit status and frames, every field within Newton's tolerance (1e-6
 * of its largest value, the bound t16 holds reused factorizations to); the
 * u block has the three rigid-body modes, and none with
 * -ppcz_near_null_space false (so the read-back can tell). */
static void fieldsplit_against_umfpack(const char *label, const char *deck, int ranks)
{
    static char log[1 << 20]; /* the whole stderr: progress lines, then the method */
    char umfpack[512], petsc[512], arguments[2048];
    snprintf(umfpack, sizeof umfpack, "%s", test_path("t30-fs-umfpack.h5"));
    snprintf(petsc, sizeof petsc, "%s", test_path("t30-fs-petsc.h5"));
    snprintf(arguments, sizeof arguments, "%s -o %s --quiet --solver umfpack", deck, umfpack);
    int a = test_run_program(arguments, log, sizeof log);
    for (int r = 0; r <= ranks; r += 2) {
        snprintf(arguments, sizeof arguments, "%s -o %s --solver petsc " FIELDSPLIT_OPTIONS, deck,
                 petsc);
        int b = run(r, arguments, log, sizeof log);
        const char *where = r ? "2 ranks" : "one process";
        char name[256];
        snprintf(name, sizeof name, "%s, fieldsplit on %s: exit 0 as umfpack (%d, %d)", label,
                 where, a, b);
        CHECK_MSG(a == 0 && b == 0, name);
        snprintf(name, sizeof name, "%s, fieldsplit on %s: u block of block size 2 with the "
                 "3 rigid-body modes", label, where);
        CHECK_MSG(reports_u_block(log, 3), name);
        const char *line = strstr(log, "linear solver:");
        if (line)
            printf("%s, %s: %.*s\n", label, where, (int)strcspn(line, "\n"), line);
        within_newton_tolerance(umfpack, petsc, 0, label, "fieldsplit", where);
        remove(petsc);
    }
    snprintf(arguments, sizeof arguments,
             "%s -o %s --solver petsc " FIELDSPLIT_OPTIONS " -ppcz_near_null_space false", deck,
             petsc);
    int b = run(0, arguments, log, sizeof log);
    CHECK_MSG(b == 0 && reports_u_block(log, 0),
              "-ppcz_near_null_space false: the u block has no near-null space");
    remove(petsc);
}

/* --reuse-factorization on with --solver petsc, on one process and 2 ranks,
 * against UMFPACK without it: the same exit status and frames, every field
 * within Newton's tolerance (1e-6, as above; the Newton iterations may
 * differ, as GMRES's do with the ranks' rounding); GMRES on the last
 * factorization solved some systems, so there were fewer set-ups than
 * UMFPACK's factorizations.  On a deck whose increments the reuse leaves
 * alone: where Newton's slower convergence on an old factorization sets off
 * the rate check's cutbacks (the demo), the path and so the fields move by
 * more than that (docs/distributed.md). */
static void reuse_against_umfpack(const char *label, const char *deck, int ranks)
{
    static char log[1 << 20];
    char umfpack[512], petsc[512], arguments[2048];
    snprintf(umfpack, sizeof umfpack, "%s", test_path("t30-reuse-umfpack.h5"));
    snprintf(petsc, sizeof petsc, "%s", test_path("t30-reuse-petsc.h5"));
    snprintf(arguments, sizeof arguments, "%s -o %s --solver umfpack", deck, umfpack);
    int a = test_run_program(arguments, log, sizeof log);
    int factorizations = -1;
    const char *line = strstr(log, "linear solver:");
    const char *count = line ? strstr(line, "ordering, ") : NULL;
    if (count)
        factorizations = atoi(count + strlen("ordering, "));
    for (int r = 0; r <= ranks; r += 2) {
        snprintf(arguments, sizeof arguments, "%s -o %s --solver petsc --reuse-factorization on",
                 deck, petsc);
        int b = run(r, arguments, log, sizeof log);
        const char *where = r ? "2 ranks" : "one process";
        char name[256];
        snprintf(name, sizeof name, "%s, petsc reuse on %s: exit 0 as umfpack (%d, %d)", label,
                 where, a, b);
        CHECK_MSG(a == 0 && b == 0, name);
        int set_ups = -1, reused = -1;
        line = strstr(log, "linear solver:");
        const char *rank_part = line ? strstr(line, "rank") : NULL;
        const char *reuse_part = line ? strstr(line, "reuse on: ") : NULL;
        if (rank_part && strchr(rank_part, ','))
            set_ups = atoi(strchr(rank_part, ',') + 1);
        if (reuse_part)
            reused = atoi(reuse_part + strlen("reuse on: "));
        if (line)
            printf("%s, %s: %.*s\n", label, where, (int)strcspn(line, "\n"), line);
        snprintf(name, sizeof name, "%s, petsc reuse on %s: %d systems by GMRES on the last "
                 "factorization, %d set-ups against umfpack's %d factorizations", label, where,
                 reused, set_ups, factorizations);
        CHECK_MSG(reused > 0 && set_ups > 0 && set_ups < factorizations, name);
        within_newton_tolerance(umfpack, petsc, 1, label, "petsc reuse on", where);
        remove(petsc);
    }
    remove(umfpack);
}

/* A deck's warnings on 2 ranks: each once (every rank reads the deck; rank
 * 0 prints), as many as on one process. */
static void warnings_once_on_ranks(void)
{
    char arguments[1024], message[4096];
    int lines[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        snprintf(arguments, sizeof arguments,
                 "tests/driver/decks/good-square.inp -o %s --quiet --solver petsc",
                 test_path("t30-warn.h5"));
        run(k ? 2 : 0, arguments, message, sizeof message);
        for (const char *m = message; (m = strstr(m, "ppcz-run: warning:")) != NULL; m++)
            lines[k]++;
        remove(test_path("t30-warn.h5"));
    }
    printf("warnings of good-square.inp: %d line(s) on one process, %d on 2 ranks\n", lines[0],
           lines[1]);
    CHECK_MSG(lines[0] > 0 && lines[1] == lines[0], "a deck's warnings once on 2 ranks");
}

/* Bad input on 3 ranks: exit 1 and the message once, from rank 0. */
static void bad_deck_on_ranks(void)
{
    char arguments[1024], message[4096];
    snprintf(arguments, sizeof arguments, "tests/driver/decks/bad-young-negative.inp -o %s",
             test_path("t30-bad.h5"));
    int status = run(3, arguments, message, sizeof message);
    int lines = 0;
    for (const char *m = message; (m = strstr(m, "ppcz-run:")) != NULL; m++)
        lines++;
    printf("bad deck on 3 ranks: exit %d, %d message line(s): %s", status, lines, message);
    CHECK_MSG(status == 1, "bad input on 3 ranks: exit 1");
    CHECK_MSG(lines == 1 && strstr(message, "bad-young-negative.inp:"),
              "bad input on 3 ranks: one message, naming the deck's file and line");
    CHECK_MSG(!exists(test_path("t30-bad.h5")), "no results file left");
}

#endif

int main(void)
{
#ifndef PPCZ_HAVE_PETSC
    printf("SKIPPED: this build has no PETSc (make PETSC=0, or pkg-config found no PETSc); "
           "nothing compared\n");
    return test_summary();
#else
    int mpi = have_mpirun();
    if (!mpi)
        printf("SKIPPED on 2 and 3 ranks: no mpirun on PATH (openmpi-bin)\n");
    char deck[512];
    for (size_t i = 0; i < sizeof written / sizeof *written; i++) {
        int ok = written_deck(written[i].deck, written[i].writer, deck, sizeof deck) == 0;
        CHECK_MSG(ok, written[i].deck);
        if (ok)
            compare_solvers(written[i].deck, deck, mpi ? written[i].ranks : 0);
    }
    compare_solvers("verify-consolidation.inp", "decks/verify-consolidation.inp", 0);
    fieldsplit_against_umfpack("verify-consolidation.inp", "decks/verify-consolidation.inp",
                               mpi ? 2 : 0);
    for (int regime = KGD_VISCOSITY; regime <= KGD_TOUGHNESS; regime++) {
        int ok = kgd_deck(regime, deck, sizeof deck) == 0;
        CHECK_MSG(ok, "KGD coarse deck written");
        if (ok)
            compare_solvers(regime == KGD_VISCOSITY ? "KGD M coarse" : "KGD K coarse", deck,
                            mpi ? (regime == KGD_VISCOSITY ? 3 : 2) : 0);
        if (ok && regime == KGD_VISCOSITY)
            reuse_against_umfpack("KGD M coarse", deck, mpi ? 2 : 0);
    }
    int ok = demo_deck(deck, sizeof deck) == 0;
    CHECK_MSG(ok, "demo deck generated by ppcz-prep");
    if (ok)
        compare_solvers("demo", deck, mpi ? 2 : 0);
    if (mpi) {
        bad_deck_on_ranks();
        warnings_once_on_ranks();
        if (kgd_deck(KGD_VISCOSITY, deck, sizeof deck) == 0)
            restart_on_other_ranks(deck);
    }
    return test_summary();
#endif
}
