/* t21-divergence: a Newton attempt's progress is judged against the fluxes
 * of its first iteration.  The first sequence is real: the attempt of
 * increment 909 of decks/validation.ini (full model, 14-dof form, 57.74 s of
 * injection), traced by PPCZ_TRACE_NEWTON=1.  Its residuals grew 1e4-fold
 * while the trial state's internal forces inflated the fluxes with them;
 * judged against those, the residual looked smaller at iteration 3, the
 * attempt went on, and at iteration 8 UMFPACK ran out of memory factoring a
 * matrix of 1e31 entries.  The second is a converging attempt of the same
 * run (increment 906) whose force residual rose 150-fold at iteration 3. */
#include <math.h>
#include <stdio.h>

#define PPCZ_TESTING /* white-box: the analysis state */
#include "analysis/analysis_private.h"
#include "test_report.h"

typedef struct traced_iteration {
    double force_residual, force_flux, flow_residual, flow_flux;
} traced_iteration;

static const traced_iteration diverging[] = {
    {1.060e+05, 3.419e+04, 1.387e-07, 5.259e-09},
    {1.201e+09, 3.942e+04, 2.158e+04, 1.177e-03},
    {3.050e+09, 3.532e+05, 9.504e+05, 1.525e-01},
};

static const traced_iteration converging[] = {
    {9.872e+04, 3.415e+04, 2.627e-07, 5.234e-09}, {8.109e+02, 3.415e+04, 5.748e-08, 5.235e-09},
    {1.263e+05, 3.415e+04, 1.169e-08, 5.235e-09}, {2.487e+04, 3.415e+04, 2.933e-09, 5.235e-09},
    {1.550e+01, 3.415e+04, 1.565e-09, 5.235e-09}, {1.274e-02, 3.415e+04, 1.317e-11, 5.235e-09},
    {5.059e-05, 3.415e+04, 9.928e-15, 5.235e-09},
};

static ppcz_newton_verdict judge(ppcz_newton_progress *p, int it, const traced_iteration *t)
{
    return ppcz_newton_progress_judge(p, it, (double[2]){t->force_residual, t->flow_residual},
                                 (double[2]){t->force_flux, t->flow_flux});
}

/* the worst ratio of iteration it over its own fluxes, as judged before */
static double current_ratio(const traced_iteration *t)
{
    return fmax(t->force_residual / t->force_flux, t->flow_residual / t->flow_flux);
}

int main(void)
{
    ppcz_newton_progress p;
    ppcz_newton_progress_start(&p);
    CHECK(judge(&p, 1, &diverging[0]) == PPCZ_NEWTON_GOES_ON);
    CHECK(judge(&p, 2, &diverging[1]) == PPCZ_NEWTON_GOES_ON);
    double at2 = p.worst;
    ppcz_newton_verdict third = judge(&p, 3, &diverging[2]);
    printf("increment 909, iteration 3: worst ratio %.3g after %.3g against the first fluxes; "
           "%.3g after %.3g against its own\n", p.worst, at2, current_ratio(&diverging[2]),
           current_ratio(&diverging[1]));
    CHECK_MSG(current_ratio(&diverging[2]) < current_ratio(&diverging[1]),
              "the trace shows what fooled the old judgement");
    CHECK_MSG(third == PPCZ_NEWTON_STEPS_BACK, "the grown residual is stepped back at iteration 3");

    ppcz_newton_progress_start(&p);
    int verdicts_on = 0;
    for (int it = 1; it <= (int)(sizeof converging / sizeof converging[0]); it++)
        verdicts_on += judge(&p, it, &converging[it - 1]) == PPCZ_NEWTON_GOES_ON;
    CHECK_MSG(verdicts_on == 7, "the converging attempt goes on at every iteration");

    /* the rule: a worse residual is stepped back twice; the third time it
     * counts as a growth, and two growths in a row diverge */
    const double ratios[] = {1, 0.5, 2, 4, 8, 16, 32, 64};
    const ppcz_newton_verdict expected[] = {PPCZ_NEWTON_GOES_ON,    PPCZ_NEWTON_GOES_ON,    PPCZ_NEWTON_STEPS_BACK,
                                       PPCZ_NEWTON_STEPS_BACK, PPCZ_NEWTON_GOES_ON,    PPCZ_NEWTON_STEPS_BACK,
                                       PPCZ_NEWTON_STEPS_BACK, PPCZ_NEWTON_DIVERGES};
    ppcz_newton_progress_start(&p);
    for (int it = 1; it <= 8; it++) {
        ppcz_newton_verdict v = ppcz_newton_progress_judge(&p, it, (double[2]){ratios[it - 1], 0},
                                                 (double[2]){1, 1});
        char what[64];
        snprintf(what, sizeof what, "growing sequence, iteration %d", it);
        CHECK_MSG(v == expected[it - 1], what);
    }
    /* a field without flux at the first iteration takes its first flux */
    ppcz_newton_progress_start(&p);
    ppcz_newton_progress_judge(&p, 1, (double[2]){1, 0}, (double[2]){2, 0});
    ppcz_newton_progress_judge(&p, 2, (double[2]){1, 3}, (double[2]){2, 1e-3});
    CHECK(p.reference[0] == 2 && p.reference[1] == 1e-3);
    CHECK(fabs(p.worst - 3000) < 1e-9);
    return test_summary();
}
