/* main.c: the ppcz-run command line.
 *
 *   ppcz-run DECK.inp [-o RESULTS.h5] [--quiet] [--uel PLUGIN.so] [--ordering metis|amd]
 *            [--reuse-factorization on|off]
 *
 * Exit status: 0 done, 1 bad input (no result file left behind), 2 not
 * converged (the result file holds every frame up to the last good one and
 * its status attribute says "not converged"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis.h" /* the time report: ppcz-run is part of the driver module */
#include "ppcz_driver.h"
#include "ppcz_error.h"

/* OpenMP threads that wait at a barrier spin for some 10 ms by default: on a
 * machine whose other cores are busy the assembly then loses a time slice at
 * every colour (the demo deck at 2 threads took 16-44 s, not 7-10 s).
 * Waiting passively costs microseconds a colour.  libgomp reads
 * OMP_WAIT_POLICY only as it loads, before main (a pre-initializer's setenv
 * came too late), so the program starts itself once more with it set; a
 * user's setting is kept. */
static void wait_passively_by_default(char **argv)
{
    if (getenv("OMP_WAIT_POLICY"))
        return;
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv); /* returns only on failure: go on as we are */
}

static void usage(FILE *to)
{
    fprintf(to, "usage: ppcz-run DECK.inp [-o RESULTS.h5] [--quiet] [--uel PLUGIN.so] "
                "[--ordering metis|amd]\n"
                "       [--reuse-factorization on|off]\n"
                "exit status: 0 done, 1 bad input, 2 not converged\n");
}

static char *default_output(const char *deck)
{
    const char *dot = strrchr(deck, '.'), *slash = strrchr(deck, '/');
    size_t stem = dot && (!slash || dot > slash) ? (size_t)(dot - deck) : strlen(deck);
    char *out = malloc(stem + 4);
    if (out) {
        memcpy(out, deck, stem);
        strcpy(out + stem, ".h5");
    }
    return out;
}

static void print_mass_balance(const ppcz_analysis *analysis)
{
    ppcz_volumes v;
    ppcz_analysis_volumes(analysis, &v);
    fprintf(stderr, "mass balance (m^3): injected %.6e = fracture %.6e + bulk storage %.6e + "
            "drained %.6e + leaked to far field %.6e (leak-off from the fracture %.6e); "
            "relative error %.3e\n", v.injected, v.fracture, v.bulk_storage, v.drained,
            v.far_field, v.leakoff, ppcz_volumes_balance_error(&v));
    fprintf(stderr, "newton iterations %d (%d with the attempts cut back or repeated for UTOL), "
            "cutbacks %d (%d by the convergence-rate check), UTOL repeats %d\n",
            ppcz_analysis_newton_iterations(analysis), analysis->attempt_iterations,
            ppcz_analysis_cutbacks(analysis), analysis->slow_attempts, analysis->utol_repeats);
    char line[512];
    ppcz_analysis_solver_report(analysis, line, sizeof line);
    fprintf(stderr, "%s\n", line);
    analysis_time_report(analysis, line, sizeof line);
    fprintf(stderr, "%s\n", line);
}

int main(int argc, char **argv)
{
    wait_passively_by_default(argv);
    ppcz_run_options options;
    ppcz_run_options_default(&options);
    const char *deck = NULL, *output = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) {
            output = argv[++i];
        } else if (strcmp(argv[i], "--quiet") == 0) {
            options.quiet = 1;
        } else if (strcmp(argv[i], "--uel") == 0 && i + 1 < argc) {
            options.uel_plugin = argv[++i];
        } else if (strcmp(argv[i], "--ordering") == 0 && i + 1 < argc) {
            const char *o = argv[++i];
            if (strcmp(o, "metis") == 0)
                options.ordering = PPCZ_ORDERING_METIS;
            else if (strcmp(o, "amd") == 0)
                options.ordering = PPCZ_ORDERING_AMD;
            else {
                usage(stderr);
                return 1;
            }
        } else if (strcmp(argv[i], "--reuse-factorization") == 0 && i + 1 < argc) {
            const char *o = argv[++i];
            if (strcmp(o, "on") != 0 && strcmp(o, "off") != 0) {
                usage(stderr);
                return 1;
            }
            options.reuse_factorization = strcmp(o, "on") == 0;
        } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (argv[i][0] != '-' && !deck) {
            deck = argv[i];
        } else {
            fprintf(stderr, "ppcz-run: unknown argument %s\n", argv[i]);
            usage(stderr);
            return 1;
        }
    }
    if (!deck) {
        usage(stderr);
        return 1;
    }
    char *output_owned = output ? NULL : default_output(deck);
    options.output_path = output ? output : output_owned;
    ppcz_model *model = NULL;
    ppcz_analysis *analysis = NULL;
    int status = ppcz_model_read(deck, &model);
    if (status == 0)
        status = ppcz_analysis_create(model, &options, &analysis);
    if (status == 0)
        status = ppcz_analysis_run(analysis);
    int exit_code = 0;
    if (status < 0) {
        fprintf(stderr, "ppcz-run: %s\n", ppcz_error_message());
        exit_code = status == PPCZ_ERR_NUMERIC ? 2 : 1;
    }
    if (analysis && (status == 0 || status == PPCZ_ERR_NUMERIC) && !options.quiet)
        print_mass_balance(analysis);
    if (exit_code == 2 && !options.quiet)
        fprintf(stderr, "ppcz-run: not converged; %s holds the frames up to the last good "
                "increment\n", options.output_path);
    ppcz_analysis_destroy(analysis);
    ppcz_model_destroy(model);
    free(output_owned);
    return exit_code;
}
