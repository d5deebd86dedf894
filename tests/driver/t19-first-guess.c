/* t19-first-guess: where a Newton attempt starts.  After an increment the
 * next attempt continues it at the new rate (Abaqus' linear extrapolation);
 * after an attempt that converged but changed a pore pressure by more than
 * UTOL, the repeat starts from that attempt scaled to its shorter dt;
 * EXTRAPOLATION=NO starts from the increment's start. */
#include <math.h>
#include <string.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "test_report.h"

enum { DOFS = 3 };

static double largest_difference(const double *x, const double *y)
{
    double d = 0;
    for (int g = 0; g < DOFS; g++)
        d = fmax(d, fabs(x[g] - y[g]));
    return d;
}

int main(void)
{
    double x[DOFS], x_start[DOFS] = {1.0, -2.0, 6.5e7};
    double last_change[DOFS] = {1e-4, 2e-4, 3e6};
    double repeat_change[DOFS] = {-5e-5, 4e-4, 2.5e7}; /* a front reached dof 2 */
    ppcz_analysis a;
    memset(&a, 0, sizeof a);
    a.dof_count = DOFS;
    a.x = x;
    a.x_start = x_start;
    a.last_change = last_change;
    a.repeat_change = repeat_change;
    ppcz_step step;
    memset(&step, 0, sizeof step);
    step.extrapolate = 1;

    /* an increment after one of 0.01 s: the same rate for 0.005 s */
    a.last_dt = 0.01;
    ppcz_newton_first_guess(&a, &step, 0.005);
    double expected[DOFS];
    for (int g = 0; g < DOFS; g++)
        expected[g] = x_start[g] + 0.5 * last_change[g];
    test_error_bound("extrapolated guess", largest_difference(x, expected), 1e-9);

    /* a repeat of an attempt of 0.008 s at 0.006 s: 3/4 of that attempt, and
     * nothing of the last increment */
    a.repeat_dt = 0.008;
    ppcz_newton_first_guess(&a, &step, 0.006);
    for (int g = 0; g < DOFS; g++)
        expected[g] = x_start[g] + 0.75 * repeat_change[g];
    test_error_bound("repeat guess", largest_difference(x, expected), 1e-9);
    CHECK_MSG(fabs(x[2] - x_start[2] - 0.75 * 2.5e7) < 1e-6 * 2.5e7,
              "the front's jump carried into the repeat");

    /* EXTRAPOLATION=NO: the start, repeat or not */
    step.extrapolate = 0;
    ppcz_newton_first_guess(&a, &step, 0.006);
    test_error_bound("no extrapolation: repeat starts at x_start", largest_difference(x, x_start),
                     0);
    a.repeat_dt = 0;
    ppcz_newton_first_guess(&a, &step, 0.006);
    test_error_bound("no extrapolation: increment starts at x_start",
                     largest_difference(x, x_start), 0);

    /* the first increment of a step has nothing to continue */
    step.extrapolate = 1;
    a.last_dt = 0;
    ppcz_newton_first_guess(&a, &step, 0.006);
    test_error_bound("first increment starts at x_start", largest_difference(x, x_start), 0);
    return test_summary();
}
