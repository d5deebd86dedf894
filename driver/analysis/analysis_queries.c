/* analysis_queries.c: what a running or finished analysis can be asked: time,
 * step and increment, nodal values, bulk stresses, cohesive state, counters
 * and the linear-solver and wall-time reports. */
#include "analysis_private.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ppcz_clock.h"
#include "ppcz_error.h"
#include "ppcz_uel.h"

double ppcz_analysis_time(const ppcz_analysis *a) { return a->time; }
double ppcz_analysis_step_time(const ppcz_analysis *a) { return a->step_time; }
int ppcz_analysis_step(const ppcz_analysis *a) { return a->step; }
int ppcz_analysis_increment(const ppcz_analysis *a) { return a->increment; }
int ppcz_analysis_newton_iterations(const ppcz_analysis *a) { return a->newton_iterations; }
int ppcz_analysis_cutbacks(const ppcz_analysis *a) { return a->cutbacks; }
int ppcz_analysis_dof_count(const ppcz_analysis *a) { return a->dof_count; }

void ppcz_analysis_newton_report(const ppcz_analysis *a, char *line, int size)
{
    snprintf(line, (size_t)size,
             "newton iterations %d (%d with the attempts cut back or repeated for UTOL), "
             "cutbacks %d (%d by the convergence-rate check), UTOL repeats %d",
             a->newton_iterations, a->attempt_iterations, a->cutbacks, a->slow_attempts,
             a->utol_repeats);
}

double ppcz_analysis_node_value(const ppcz_analysis *a, int node, int dof)
{
    if (node < 0 || node >= a->model->node_count || (dof != 1 && dof != 2 && dof != 8))
        return NAN;
    int g = a->node_dof[3 * node + (dof == 8 ? 2 : dof - 1)];
    return g >= 0 ? a->x_start[g] : NAN;
}

/* The material a bulk kernel uses: CPS4's plane-stress lambda. */
static void bulk_material(const ppcz_analysis *a, const ppcz_element *e, ppcz_bulk_material *mat)
{
    *mat = a->materials[e->material];
    if (e->kind == PPCZ_CPS4)
        ppcz_bulk_plane_stress(&a->materials[e->material], mat);
}

/* The corners and dof values of a bulk element row and its Gauss points;
 * *stride 3 for CPE4P (u v p a node), 2 for CPE4. */
static int bulk_points(const ppcz_analysis *a, int row, double u[12], int *stride,
                       ppcz_quad4_point points[4])
{
    const ppcz_model *m = a->model;
    PPCZ_CHECK(row >= 0 && row < m->element_count && m->elements[row].kind != PPCZ_USER,
               PPCZ_ERR_INPUT, "no bulk element row %d", row);
    const ppcz_element *e = &m->elements[row];
    double xy[8];
    *stride = e->kind == PPCZ_CPE4P ? 3 : 2;
    int start = a->element_dof_start[row];
    for (int k = 0; k < 4; k++) {
        xy[2 * k] = m->coords[2 * e->nodes[k]];
        xy[2 * k + 1] = m->coords[2 * e->nodes[k] + 1];
    }
    for (int k = 0; k < 4 * *stride; k++)
        u[k] = a->x_start[a->element_dofs[start + k]];
    PPCZ_CHECK(ppcz_quad4_points(xy, points) >= 0, PPCZ_ERR_INPUT, "element %d: degenerate", e->id);
    if (e->kind == PPCZ_CPE4R) /* one point: the centre's values at every point */
        for (int q = 0; q < 4; q++)
            ppcz_quad4_centre(xy, &points[q]);
    return 0;
}

/* Effective stress at one point; plane stress (CPS4) has no s33. */
static void point_stress(const ppcz_bulk_material *mat, const ppcz_element *e,
                         const ppcz_quad4_point *point, const double *u, int stride,
                         double stress[4])
{
    ppcz_bulk_effective_stress(mat, e->initial_stress, point, u, stride, stress);
    if (e->kind == PPCZ_CPS4)
        stress[2] = 0;
}

int ppcz_analysis_bulk_stress(const ppcz_analysis *a, int row, int point, double stress[4])
{
    PPCZ_CHECK(point >= 0 && point <= 3, PPCZ_ERR_INPUT, "no bulk element row %d point %d", row,
               point);
    double u[12];
    int stride;
    ppcz_quad4_point points[4];
    PPCZ_CALL(bulk_points(a, row, u, &stride, points));
    const ppcz_element *e = &a->model->elements[row];
    ppcz_bulk_material mat;
    bulk_material(a, e, &mat);
    point_stress(&mat, e, &points[point], u, stride, stress);
    return 0;
}

int ppcz_analysis_bulk_fields(const ppcz_analysis *a, int row, ppcz_results_bulk_fields *f)
{
    double u[12];
    int stride;
    ppcz_quad4_point points[4];
    PPCZ_CALL(bulk_points(a, row, u, &stride, points));
    const ppcz_element *e = &a->model->elements[row];
    ppcz_bulk_material plane;
    bulk_material(a, e, &plane);
    const ppcz_bulk_material *mat = &plane;
    for (int q = 0; q < 4; q++) {
        point_stress(mat, e, &points[q], u, stride, f->stress[q]);
        ppcz_bulk_strain(&points[q], u, stride, f->strain[q]);
        double p = 0;
        f->flux[q][0] = f->flux[q][1] = NAN;
        if (stride == 3)
            ppcz_cpe4p_point_flow(mat, &points[q], u,
                                  a->loads.fluid_weight ? &a->loads.fluid_weight[2 * row] : NULL,
                                  &p, f->flux[q]);
        /* total stress: s' - alpha p I (tension +, p compression +) */
        for (int k = 0; k < 4; k++)
            f->total[q][k] = f->stress[q][k] - (k < 3 ? mat->biot * p : 0.0);
    }
    return 0;
}

int ppcz_analysis_cohesive_state(const ppcz_analysis *a, int row, double *opening,
                                 double *damage)
{
    const ppcz_model *m = a->model;
    PPCZ_CHECK(row >= 0 && row < m->element_count && m->elements[row].kind == PPCZ_USER,
               PPCZ_ERR_INPUT, "no user element row %d", row);
    const double *sv = &a->svars_start[a->svars_start_index[row]];
    int count = a->svars_start_index[row + 1] - a->svars_start_index[row];
    PPCZ_CHECK(count >= PPCZ_SVARS_COUNT, PPCZ_ERR_INPUT,
               "user element %d has %d state variables (8 needed)", m->elements[row].id, count);
    const int k = PPCZ_SVARS_PER_POINT;
    *damage = 0.5 * (sv[PPCZ_SVAR_DAMAGE] + sv[k + PPCZ_SVAR_DAMAGE]);
    *opening = 0.5 * (sv[PPCZ_SVAR_OPENING] + sv[k + PPCZ_SVAR_OPENING]);
    return 0;
}

void ppcz_analysis_solver_report(const ppcz_analysis *a, char *line, int size)
{
    ppcz_solver_stats st;
    ppcz_solver_statistics(a->solver, &st);
    if (strcmp(st.backend, "petsc") == 0) {
        snprintf(line, (size_t)size,
                 "linear solver: %d dofs, %d nonzeros, %s on %d rank%s, %d "
                 "set-ups (factorizations) %.2f s, %d solves (%d iterations, %d failed) %.2f s",
                 a->dof_count, a->pattern.nnz, st.ordering, st.ranks, st.ranks == 1 ? "" : "s",
                 st.factorizations, st.numeric_seconds, st.krylov_solves, st.krylov_iterations,
                 st.krylov_failures, st.solve_seconds);
        if (a->options.reuse_factorization) {
            size_t used = strlen(line);
            snprintf(line + used, (size_t)size - used,
                     "; reuse on: %d GMRES solves (%d iterations, %d given up), %.2f s",
                     st.reuse_solves, st.reuse_iterations, st.reuse_failures, st.reuse_seconds);
        }
        return;
    }
    snprintf(line, (size_t)size, "linear solver: %d dofs, %d nonzeros, %s ordering, %d "
             "factorizations, LU nonzeros %.3g (fill %.1f), symbolic %.2f s, numeric %.2f s, "
             "solve %.2f s; reuse %s: %d GMRES solves (%d iterations, %d given up), %.2f s, "
             "preconditioner %s (%d copies, %.2f s, last %.0f %% of it on two threads)",
             a->dof_count, a->pattern.nnz, st.ordering, st.factorizations,
             st.lu_nonzeros, st.lu_nonzeros / (a->pattern.nnz > 0 ? a->pattern.nnz : 1),
             st.symbolic_seconds, st.numeric_seconds, st.solve_seconds,
             a->options.reuse_factorization ? "on" : "off", st.krylov_solves,
             st.krylov_iterations, st.krylov_failures, st.krylov_seconds,
             st.preconditioner,
             st.copies, st.copy_seconds, 100 * st.copy_parallel_share);
}

void ppcz_analysis_time_report(const ppcz_analysis *a, char *line, int size)
{
    ppcz_solver_stats st;
    ppcz_solver_statistics(a->solver, &st);
    double total = ppcz_clock_seconds() - a->wall_start;
    double factorization = st.symbolic_seconds + st.numeric_seconds + st.copy_seconds;
    double solve = st.solve_seconds + st.krylov_seconds + st.reuse_seconds;
    double other = total - a->assembly_seconds - factorization - solve;
    double percent = total > 0 ? 100 / total : 0;
    snprintf(
        line, (size_t)size,
        "wall time: %.2f s = assembly %.2f s (%.1f %%) + factorization "
        "%.2f s (%.1f %%) + solve %.2f s (%.1f %%) + other %.2f s (%.1f %%); assembly threads %d, "
        "element colours %d (%d shared)",
        total, a->assembly_seconds, a->assembly_seconds * percent, factorization,
        factorization * percent, solve, solve * percent, other, other * percent, a->threads,
        a->colour_count, a->shared_colours);
    if (a->wall_earlier > 0) { /* after a restart the report is of this run alone */
        size_t used = strlen(line);
        snprintf(line + used, (size_t)size - used, "; this run only, %.2f s before the "
                 "restart", a->wall_earlier);
    }
}
