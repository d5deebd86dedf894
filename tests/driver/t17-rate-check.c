/* t17-rate-check: the convergence-rate check gives up the Newton attempts
 * that would not converge and lets the slow ones that would go on.  The
 * sequences are real: the largest residual over its flux at each iteration
 * of increments of decks/validation.ini at its own mesh (band + 10-dof,
 * zeta 1e-3 s, reuse on), traced by PPCZ_TRACE_NEWTON=1.  The tolerance is
 * 5e-3 of the flux, so the excess is the ratio over 5e-3. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "test_report.h"

enum { MAX_ITERATIONS = 16, CHECK_FROM = 8, LONGEST = 16 };
static const double TOLERANCE = 5e-3;

/* attempts that reached 16 iterations without converging (one diverged at 13) */
static const double failed[][LONGEST] = {
    {7.5, 19, 5.3, 2.7, 4.7, 2.3, 12, 6.2, 3.6, 1.7, 7.3, 1.7, 1.5, 2.8, 1, 3.3},
    {45, 31, 8.7, 4.9, 5.8, 3.7, 7.4, 2.4, 8.5, 3.5, 1.9, 0.99, 1.9, 0.84, 1, 1.1},
    {28, 6.8, 15, 6.8, 5, 3.3, 5, 2.2, 3.5, 2.6, 2.6, 1.7, 2.9, 1.2, 1.5, 1.1},
    {9.7, 12, 3, 3.3, 1.9, 4.1, 1.6, 1.5, 32, 16, 8.3, 16, 4.1, 17, 7.4, 3.1},
    {9, 2.2, 2.1, 7.2, 4.6, 2.9, 2.1, 14, 5.1, 1.8, 1.9, 1.4, 11, 4.8, 2.5, 1.7},
    {58, 8.8, 1.8, 3.1, 1.9, 1.6, 1.8, 1.4, 2.1, 1.1, 1.7, 1.1, 2, 1.1, 1.6, 1},
    {43, 14, 14, 2.4, 15, 3.3, 1.8, 12, 4.7, 2, 14, 7, 3.9},
    {6.1, 0.13, 0.13, 0.063, 2.5, 0.98, 0.39, 0.024, 3, 1.5, 0.62, 0.023, 0.19, 0.097, 0.056,
     0.3},
    {41, 55, 79, 35, 750, 75, 27, 1800, 200, 31, 20, 1.9e4, 1.8e4, 8500, 380, 3.9e4},
};

/* attempts of 6 or more iterations that converged; the last entry is below
 * the tolerance.  The two that spike after iteration 7 are given up. */
static const double converged[][LONGEST] = {
    {19, 25, 6.2, 0.97, 0.024, 0.00042},
    {34, 3.9, 0.068, 0.014, 0.027, 0.007, 0.00026, 1.1e-06},
    {20, 7.6, 3.9, 2.4, 3.6, 2.3, 0.034, 0.00096, 1.6e-05},
    {28, 5.5, 0.41, 0.011, 0.0018, 2.5e-06},
    {10, 4.2, 0.47, 0.029, 0.002, 3.7e-05},
    {1.4, 0.21, 0.031, 0.022, 0.0019, 5.2e-06},
};
static const double converged_after_spike[][LONGEST] = {
    {5.6, 1.6, 0.064, 0.49, 0.19, 0.041, 0.018, 0.14, 0.067, 0.034, 0.0008, 8.4e-06},
    {37, 7.3, 0.15, 3.2, 2, 1.3, 0.0097, 3.5, 0.66, 0.079, 0.011, 0.0067, 9.6e-05},
};

/* the iteration at which the check gives the attempt up, 0 if never */
static int given_up_at(const double *ratios, int check_from)
{
    double last = INFINITY;
    for (int it = 1; it <= LONGEST && ratios[it - 1] > 0; it++) {
        double excess = ratios[it - 1] / TOLERANCE;
        if (ppcz_newton_converging_too_slowly(check_from, MAX_ITERATIONS, it, excess, last))
            return it;
        last = excess;
    }
    return 0;
}

/* Six settings of an environment variable (NULL: unset) and the option each
 * must give. */
static double read_rate_check_from(const ppcz_run_options *o) { return o->rate_check_from; }
static double read_slow_cutback(const ppcz_run_options *o) { return o->slow_cutback; }

static void check_environment(const char *name, const char *const values[6],
                              const double expected[6],
                              double (*read)(const ppcz_run_options *))
{
    for (int k = 0; k < 6; k++) {
        if (values[k])
            setenv(name, values[k], 1);
        else
            unsetenv(name);
        ppcz_run_options options;
        ppcz_run_options_default(&options);
        char what[96];
        snprintf(what, sizeof what, "%s=%s read", name, values[k] ? values[k] : "(unset)");
        CHECK_MSG(read(&options) == expected[k], what);
    }
    unsetenv(name);
}

int main(void)
{
    int saved = 0;
    for (size_t k = 0; k < sizeof failed / sizeof failed[0]; k++) {
        int at = given_up_at(failed[k], CHECK_FROM);
        printf("failed attempt %zu: given up at iteration %d\n", k, at);
        CHECK_MSG(at >= CHECK_FROM && at <= CHECK_FROM + 1, "failed attempt given up at 8 or 9");
        CHECK_MSG(given_up_at(failed[k], 0) == 0, "no check when it is off");
        int length = 0;
        while (length < LONGEST && failed[k][length] > 0)
            length++;
        saved += at ? length - at : 0;
    }
    printf("the check saves %d of the failed attempts' iterations\n", saved);
    CHECK(saved >= 50);
    for (size_t k = 0; k < sizeof converged / sizeof converged[0]; k++)
        CHECK_MSG(given_up_at(converged[k], CHECK_FROM) == 0, "a converging attempt kept");
    for (size_t k = 0; k < 2; k++)
        CHECK_MSG(given_up_at(converged_after_spike[k], CHECK_FROM) == CHECK_FROM,
                  "an attempt whose residual rose 8- and 360-fold at iteration 8 given up there");
    /* the rule itself: quadratic convergence goes on; a residual at a linear
     * rate of 0.5 with 2^10 to go at iteration 8 would need 18 iterations */
    CHECK(!ppcz_newton_converging_too_slowly(8, 16, 10, 100, 1e4));
    CHECK(ppcz_newton_converging_too_slowly(8, 16, 8, 1024, 2048));
    CHECK(!ppcz_newton_converging_too_slowly(8, 16, 8, 64, 128));
    CHECK(!ppcz_newton_converging_too_slowly(8, 16, 7, 1e6, 1e5));
    CHECK(ppcz_newton_converging_too_slowly(8, 16, 8, 1e6, 1e5));
    CHECK(!ppcz_newton_converging_too_slowly(8, 16, 12, 0.9, 1e5));
    /* PPCZ_RATE_CHECK_FROM: a number moves the check, 0 turns it off, anything
     * else is marked (-1) for ppcz_analysis_create to report */
    const char *from[] = {NULL, "12", "0", "eight", "-3", "8x"};
    check_environment("PPCZ_RATE_CHECK_FROM", from, (double[]){8, 12, 0, -1, -1, -1},
                      read_rate_check_from);
    /* PPCZ_SLOW_CUTBACK: a factor strictly between 0 and 1, else marked -1 */
    const char *factors[] = {NULL, "0.5", "1", "0", "half", "0.5x"};
    check_environment("PPCZ_SLOW_CUTBACK", factors, (double[]){0.25, 0.5, -1, -1, -1, -1},
                      read_slow_cutback);
    return test_summary();
}
