/* bench_kgd: the run-time-against-error table of the project: the KGD
 * viscosity-dominated case at several cell sizes, with cells per half-length,
 * wall seconds, dofs, peak memory, Newton iterations and the errors of
 * half-length, wellbore opening, net pressure and mass balance.  `make
 * bench`; not part of check.  Each case runs in a child process, so that its
 * peak resident memory is its own (a process's high-water mark only rises).
 * Without arguments: the M-vertex at 2, 1, 0.5, 0.25 m and the K-vertex at 2,
 * 1.5, 1, 0.5 m.  Arguments: cell sizes in metres; "K" first for the
 * toughness-dominated case.  Each row also goes to the CSV $KGD_BENCH_CSV
 * (default build/bench/kgd-bench.csv, started anew by each run), which
 * scripts/kgd-orders reads for the observed orders and the picture.
 * PPCZ_REUSE_FACTORIZATION=1 (ppcz-run's variable) runs the cases with
 * factorization reuse; the CSV's reuse column says which. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "kgd_case.h"
#include "test_decks.h"

static FILE *csv;

/* ppcz_run_options_default reads the same variable */
static const char *reuse_state(void)
{
    const char *reuse = getenv("PPCZ_REUSE_FACTORIZATION");
    return reuse && strcmp(reuse, "1") == 0 ? "on" : "off";
}

/* kgd_run in a child; its result comes back through a pipe, its peak memory
 * (MB) from wait4.  status -1 when the child died or sent nothing. */
static void run_apart(const kgd_case *c, const char *deck, kgd_result *r, double *peak_mb)
{
    *r = (kgd_result){.status = -1};
    *peak_mb = 0;
    int fd[2];
    if (pipe(fd) != 0) {
        perror("kgd-bench: pipe");
        return;
    }
    fflush(NULL);
    pid_t child = fork();
    if (child < 0) {
        perror("kgd-bench: fork");
        close(fd[0]);
        close(fd[1]);
        return;
    }
    if (child == 0) {
        close(fd[0]);
        kgd_result mine;
        kgd_run(c, deck, &mine);
        ssize_t sent = write(fd[1], &mine, sizeof mine);
        _exit(sent == (ssize_t)sizeof mine ? 0 : 1);
    }
    close(fd[1]);
    kgd_result got;
    ssize_t read_bytes = read(fd[0], &got, sizeof got);
    close(fd[0]);
    int status;
    struct rusage usage;
    if (wait4(child, &status, 0, &usage) == child && WIFEXITED(status) &&
        WEXITSTATUS(status) == 0 && read_bytes == (ssize_t)sizeof got) {
        *r = got;
        *peak_mb = (double)usage.ru_maxrss / 1024; /* kilobytes on Linux */
    }
}

static void table(int toughness, const double *cells, int count)
{
    printf("KGD %s-dominated (docs/verification), Gauss points, element-opening "
           "conductance, dtmax = cell x 1 s/m; OpenBLAS 1 thread, METIS + UMFPACK, "
           "factorization reuse %s\n", toughness ? "toughness" : "viscosity", reuse_state());
    printf("%8s %10s %9s %8s %8s %8s %9s %8s %8s %8s %10s %9s\n", "cell_m", "cells/l", "seconds",
           "dofs", "peak_MB", "newton", "cutbacks", "err_l", "err_w0", "err_p0", "mass_bal", "status");
    fflush(stdout);
    for (int i = 0; i < count; i++) {
        kgd_case c = toughness ? kgd_toughness_case(cells[i]) : kgd_viscosity_case(cells[i]);
        if (!toughness)
            c.gap = KGD_M_GAP;
        kgd_result r;
        double peak_mb;
        char name[64];
        snprintf(name, sizeof name, "bench-kgd-%c-%g.inp", toughness ? 'K' : 'M', cells[i]);
        run_apart(&c, test_path(name), &r, &peak_mb);
        printf("%8.3g %10.1f %9.1f %8d %8.1f %8d %9d %+8.2f%% %+7.2f%% %+7.2f%% %10.2e %9s\n",
               cells[i], r.length_ref / cells[i], r.seconds, r.dofs, peak_mb, r.iterations,
               r.cutbacks,
               100 * (r.length / r.length_ref - 1), 100 * (r.opening / r.opening_ref - 1),
               100 * (r.pressure / r.pressure_ref - 1), r.balance_error,
               r.status == 0 ? "done" : "failed");
        fflush(stdout);
        if (csv) {
            fprintf(csv, "%c,%g,%.1f,%.1f,%d,%.1f,%d,%d,%+.2f,%+.2f,%+.2f,%.2e,%s,%s\n",
                    toughness ? 'K' : 'M', cells[i], r.length_ref / cells[i], r.seconds, r.dofs,
                    peak_mb, r.iterations, r.cutbacks,
                    100 * (r.length / r.length_ref - 1), 100 * (r.opening / r.opening_ref - 1),
                    100 * (r.pressure / r.pressure_ref - 1), r.balance_error,
                    r.status == 0 ? "done" : "failed", reuse_state());
            fflush(csv);
        }
    }
}

int main(int argc, char **argv)
{
    const char *path = getenv("KGD_BENCH_CSV") ? getenv("KGD_BENCH_CSV") : "build/bench/kgd-bench.csv";
    csv = fopen(path, "w");
    if (!csv)
        fprintf(stderr, "kgd-bench: cannot write %s: the table is printed only\n", path);
    else
        fputs("vertex,cell_m,cells_per_l,seconds,dofs,peak_MB,newton,cutbacks,err_l_pct,err_w0_pct,"
              "err_p0_pct,mass_balance,status,reuse\n", csv);
    if (argc == 1) { /* make bench: both vertices */
        const double m_cells[4] = {2.0, 1.0, 0.5, 0.25}, k_cells[4] = {2.0, 1.5, 1.0, 0.5};
        table(0, m_cells, 4);
        table(1, k_cells, 4);
        if (csv)
            fclose(csv);
        return 0;
    }
    int first = 1, toughness = 0;
    if (strcmp(argv[1], "K") == 0) {
        toughness = 1;
        first = 2;
    }
    double cells[16];
    int count = 0;
    for (int i = first; i < argc && count < 16; i++)
        cells[count++] = atof(argv[i]);
    table(toughness, cells, count);
    if (csv)
        fclose(csv);
    return 0;
}
