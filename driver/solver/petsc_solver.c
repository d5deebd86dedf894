/* petsc_solver.c: the "petsc" backend of solver.h: the Newton system as a
 * PETSc AIJ matrix (sequential on one rank, MPIAIJ on several) solved by a
 * KSP, by default no iterations and an LU factorization by MUMPS.  Every
 * KSP and PC option of the command line (-ksp_type, -pc_type,
 * -pc_factor_mat_solver_type, -pc_fieldsplit_*, -ksp_view, ...) is applied
 * over that default, so the solve is tuned as any PETSc code's.
 *
 * Each rank holds the CSC values of the whole pattern (the analysis' state is
 * replicated, driver/parallel/parallel.h) and puts its own block of rows into
 * the matrix, preallocated exactly from the pattern; the solution is
 * scattered back to every rank whole.  PETSc's error codes are translated
 * into the project's at ppcz_parallel_petsc_failure only.
 *
 * With -pc_type fieldsplit the rows are named "u" (displacements) and "p"
 * (pressures); the rows of a node's (ux, uy) pair stay on one rank, so the u
 * block has block size 2 and, unless -ppcz_near_null_space false, carries
 * the rigid-body modes of the nodes' coordinates (two translations and the
 * in-plane rotation) as the near-null space its multigrid (-fieldsplit_u_pc_type
 * gamg, hypre) coarsens with.
 *
 * With --reuse-factorization on, Newton's next systems are first tried by
 * GMRES on the current matrix, right-preconditioned by the last set-up (the
 * factored matrix's KSP applied as a PCSHELL), as the UMFPACK backend does:
 * each field's rows weighted by 1 / |b_field| (force and flow rows lie many
 * orders apart), at most REUSE_ITERATIONS iterations to Newton's forcing
 * term, a new factorization when GMRES gives up or took more than half of
 * them.  Its KSP has the options prefix ppcz_reuse_ (-ppcz_reuse_ksp_monitor). */
#include "solver_private.h"

#ifdef PPCZ_HAVE_PETSC

#include <math.h>
#include <petscksp.h>
#include <stdlib.h>
#include <string.h>

#include "parallel/parallel.h"
#include "ppcz_alloc.h"
#include "ppcz_clock.h"
#include "ppcz_error.h"

/* A PETSc call at the boundary, in a function with a `done:` exit. */
#define PETSC_CALL_GOTO(expr, what)                                                                \
    do {                                                                                           \
        PetscErrorCode petsc_code_ = (expr);                                                       \
        if (petsc_code_) {                                                                         \
            status = ppcz_parallel_petsc_failure(petsc_code_, what);                               \
            goto done;                                                                             \
        }                                                                                          \
    } while (0)

typedef struct petsc_state {
    const ppcz_sparse_pattern *pattern;
    PetscInt first_row, rows; /* this rank's block of rows */
    PetscInt *row_start;      /* [rows + 1]: its rows in compressed form */
    PetscInt *column;         /* their global columns, sorted in a row */
    int *position;            /* each one's position in the CSC values */
    PetscScalar *row_values;
    /* Identity rows (a fixed dof's: every off-diagonal value zero) have
     * their columns eliminated too, which leaves a symmetric matrix
     * symmetric (GAMG's smoothed aggregation needs it); b_i -= a_ig b_g /
     * a_gg for each eliminated a_ig of this rank's rows. */
    char *identity;           /* [n] */
    int eliminated;           /* entries in the three below */
    PetscInt *eliminated_row; /* this rank's row, 0-based in its block */
    int *eliminated_column;
    double *eliminated_factor; /* a_ig / a_gg */
    Mat matrix;
    KSP ksp;
    Vec b, x, x_all;
    VecScatter to_all;
    char *pair_second; /* [n] 1 at the uy row of a node's (ux, uy) pair */
    int *row_node;     /* [n] the node of a displacement row, or -1 */
    int u_paired;      /* every displacement row is in a pair */
    PetscBool near_null_space; /* -ppcz_near_null_space */
    int block_checked; /* the u block's near-null space read back after the first set-up */
    ppcz_solver_stats stats;
    char method[192]; /* "PETSc preonly/lu mumps", and for fieldsplit what the u block has */
    /* the reuse (--reuse-factorization on) */
    int reuse, factored, refactor_next;
    const char *row_field; /* [n] 0 displacement, 1 pressure; NULL: one field */
    Mat current;           /* this system's matrix, rows weighted */
    KSP reuse_ksp;         /* GMRES on it, preconditioned by ksp's set-up */
    Vec weight, scratch;   /* the row weights; the shell's work vector */
} petsc_state;

/* GMRES's budget on the last factorization: MUMPS's solve costs a small
 * share of its factorization at the specimens' sizes, as UMFPACK's does. */
#define REUSE_ITERATIONS 40

static void petsc_destroy(void *state)
{
    petsc_state *s = state;
    if (!s)
        return;
    KSPDestroy(&s->reuse_ksp);
    MatDestroy(&s->current);
    VecDestroy(&s->weight);
    VecDestroy(&s->scratch);
    VecScatterDestroy(&s->to_all);
    VecDestroy(&s->x_all);
    VecDestroy(&s->x);
    VecDestroy(&s->b);
    KSPDestroy(&s->ksp);
    MatDestroy(&s->matrix);
    free(s->row_start);
    free(s->column);
    free(s->position);
    free(s->row_values);
    free(s->identity);
    free(s->eliminated_row);
    free(s->eliminated_column);
    free(s->eliminated_factor);
    free(s->pair_second);
    free(s->row_node);
    free(s);
}

/* Which rows are a node's (ux, uy) pair, from the nodes' dofs (each row's
 * first node); without them, no pair. */
static int find_pairs(petsc_state *s, const ppcz_solver_options *o)
{
    int n = s->pattern->n;
    s->pair_second = ppcz_calloc((size_t)n + 1, 1);
    s->row_node = ppcz_malloc(((size_t)n + 1) * sizeof *s->row_node);
    PPCZ_CHECK(s->pair_second && s->row_node, PPCZ_ERR_NOMEM,
               "out of memory for the PETSc matrix rows");
    for (int g = 0; g < n; g++)
        s->row_node[g] = -1;
    if (!o->node_dof || !o->row_field)
        return 0;
    char *paired = ppcz_calloc((size_t)n + 1, 1);
    PPCZ_CHECK(paired, PPCZ_ERR_NOMEM, "out of memory for the PETSc matrix rows");
    for (int node = 0; node < o->node_count; node++) {
        int x = o->node_dof[3 * node], y = o->node_dof[3 * node + 1];
        if (x >= 0 && y == x + 1 && !paired[x] && !paired[y]) {
            paired[x] = paired[y] = 1;
            s->pair_second[y] = 1;
            s->row_node[x] = s->row_node[y] = node;
        }
    }
    s->u_paired = 1;
    for (int g = 0; g < n; g++)
        if (!o->row_field[g] && !paired[g])
            s->u_paired = 0;
    free(paired);
    return 0;
}

/* This rank's block of rows: PETSc's even split, each boundary moved on
 * past the uy row of a pair (the same on every rank). */
static void split_rows(petsc_state *s)
{
    int n = s->pattern->n, size = ppcz_parallel_size(), rank = ppcz_parallel_rank();
    int bounds[2];
    for (int k = 0; k < 2; k++) {
        int r = rank + k;
        int start = r >= size ? n : r * (n / size) + (r < n % size ? r : n % size);
        while (start < n && s->pair_second[start])
            start++;
        bounds[k] = start;
    }
    s->first_row = bounds[0];
    s->rows = bounds[1] - bounds[0];
}

/* This rank's rows of the CSC pattern, in compressed rows. */
static int own_rows(petsc_state *s)
{
    const ppcz_sparse_pattern *p = s->pattern;
    PetscInt first = s->first_row, last = s->first_row + s->rows;
    s->row_start = ppcz_calloc((size_t)s->rows + 1, sizeof *s->row_start);
    PPCZ_CHECK(s->row_start, PPCZ_ERR_NOMEM, "out of memory for the PETSc matrix rows");
    for (int q = 0; q < p->nnz; q++)
        if (p->row[q] >= first && p->row[q] < last)
            s->row_start[p->row[q] - first + 1]++;
    for (PetscInt i = 0; i < s->rows; i++)
        s->row_start[i + 1] += s->row_start[i];
    size_t count = (size_t)s->row_start[s->rows] + 1;
    s->column = ppcz_malloc(count * sizeof *s->column);
    s->position = ppcz_malloc(count * sizeof *s->position);
    s->row_values = ppcz_malloc(count * sizeof *s->row_values);
    s->identity = ppcz_malloc((size_t)p->n + 1);
    s->eliminated_row = ppcz_malloc(count * sizeof *s->eliminated_row);
    s->eliminated_column = ppcz_malloc(count * sizeof *s->eliminated_column);
    s->eliminated_factor = ppcz_malloc(count * sizeof *s->eliminated_factor);
    PetscInt *next = ppcz_malloc(((size_t)s->rows + 1) * sizeof *next);
    if (!s->column || !s->position || !s->row_values || !next || !s->identity ||
        !s->eliminated_row || !s->eliminated_column || !s->eliminated_factor) {
        free(next);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory for the PETSc matrix rows");
    }
    memcpy(next, s->row_start, (size_t)s->rows * sizeof *next);
    for (int j = 0; j < p->n; j++) /* columns in order: each row's come sorted */
        for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
            if (p->row[q] >= first && p->row[q] < last) {
                PetscInt k = next[p->row[q] - first]++;
                s->column[k] = j;
                s->position[k] = q;
            }
    free(next);
    return 0;
}

/* The matrix, preallocated exactly: per row, columns inside and outside
 * this rank's block. */
static PetscErrorCode create_matrix(petsc_state *s)
{
    PetscInt n = s->pattern->n, *inside, *outside;
    PetscCall(PetscCalloc2(s->rows + 1, &inside, s->rows + 1, &outside));
    for (PetscInt i = 0; i < s->rows; i++)
        for (PetscInt k = s->row_start[i]; k < s->row_start[i + 1]; k++) {
            PetscInt j = s->column[k];
            if (j >= s->first_row && j < s->first_row + s->rows)
                inside[i]++;
            else
                outside[i]++;
        }
    PetscCall(MatCreate(PETSC_COMM_WORLD, &s->matrix));
    PetscCall(MatSetSizes(s->matrix, s->rows, s->rows, n, n));
    PetscCall(MatSetType(s->matrix, MATAIJ));
    PetscCall(MatSeqAIJSetPreallocation(s->matrix, 0, inside));
    PetscCall(MatMPIAIJSetPreallocation(s->matrix, 0, inside, 0, outside));
    PetscCall(MatSetOption(s->matrix, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
    PetscCall(PetscFree2(inside, outside));
    PetscCall(MatCreateVecs(s->matrix, &s->x, &s->b));
    PetscCall(VecScatterCreateToAll(s->x, &s->to_all, &s->x_all));
    return 0;
}

/* The default, MUMPS LU without iterations, under the command line's
 * options. */
static PetscErrorCode create_ksp(petsc_state *s)
{
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_WORLD, &s->ksp));
    PetscCall(KSPSetType(s->ksp, KSPPREONLY));
    PetscCall(KSPGetPC(s->ksp, &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    PetscCall(KSPSetFromOptions(s->ksp));
    s->near_null_space = PETSC_TRUE;
    PetscOptionsBegin(PETSC_COMM_WORLD, "ppcz_", "ppcz-run's linear solve", NULL);
    PetscCall(PetscOptionsBool("-near_null_space",
                               "rigid-body near-null space on the u block of -pc_type fieldsplit",
                               NULL, s->near_null_space, &s->near_null_space, NULL));
    PetscOptionsEnd();
    KSPType ksp_type;
    PCType pc_type;
    PetscCall(KSPGetType(s->ksp, &ksp_type));
    PetscCall(PCGetType(pc, &pc_type));
    MatSolverType factor = NULL;
    PetscBool lu;
    PetscCall(PetscObjectTypeCompareAny((PetscObject)pc, &lu, PCLU, PCCHOLESKY, ""));
    if (lu)
        PetscCall(PCFactorGetMatSolverType(pc, &factor));
    snprintf(s->method, sizeof s->method, "PETSc %s/%s%s%s", ksp_type, pc_type, factor ? " " : "",
             factor ? factor : "");
    return 0;
}

/* The rigid-body modes of the displacement rows of field (block size 2),
 * composed on it for PCFIELDSPLIT to put on the u block's matrix. */
static PetscErrorCode attach_rigid_body(petsc_state *s, IS field, const double *coordinates)
{
    PetscInt count;
    const PetscInt *rows;
    Vec where;
    PetscScalar *xy;
    MatNullSpace modes;
    PetscCall(ISGetLocalSize(field, &count));
    PetscCall(ISGetIndices(field, &rows));
    PetscCall(VecCreateMPI(PETSC_COMM_WORLD, count, PETSC_DETERMINE, &where));
    PetscCall(VecSetBlockSize(where, 2));
    PetscCall(VecGetArray(where, &xy));
    for (PetscInt i = 0; i < count; i++) /* the x and the y row of a pair: the node's x, y */
        xy[i] = coordinates[2 * s->row_node[rows[i]] + (s->pair_second[rows[i]] ? 1 : 0)];
    PetscCall(VecRestoreArray(where, &xy));
    PetscCall(ISRestoreIndices(field, &rows));
    PetscCall(MatNullSpaceCreateRigidBody(where, &modes));
    PetscCall(PetscObjectCompose((PetscObject)field, "nearnullspace", (PetscObject)modes));
    PetscCall(MatNullSpaceDestroy(&modes));
    PetscCall(VecDestroy(&where));
    return 0;
}

/* For -pc_type fieldsplit: the two fields by name, "u" (displacements) and
 * "p" (pressures) of this rank's rows, so that -fieldsplit_u_* and
 * -fieldsplit_p_* options reach them; u in blocks of 2 and with its
 * rigid-body modes when its rows are (ux, uy) pairs of known nodes. */
static PetscErrorCode name_fields(petsc_state *s, const char *row_field,
                                  const double *coordinates)
{
    PC pc;
    PetscBool split;
    PetscCall(KSPGetPC(s->ksp, &pc));
    PetscCall(PetscObjectTypeCompare((PetscObject)pc, PCFIELDSPLIT, &split));
    if (!split || !row_field)
        return 0;
    PetscInt *rows[2], count[2] = {0, 0};
    PetscCall(PetscMalloc2(s->rows + 1, &rows[0], s->rows + 1, &rows[1]));
    for (PetscInt i = 0; i < s->rows; i++) {
        int k = row_field[s->first_row + i] ? 1 : 0;
        rows[k][count[k]++] = s->first_row + i;
    }
    const char *names[2] = {"u", "p"};
    for (int k = 0; k < 2; k++) {
        IS field;
        PetscCall(ISCreateGeneral(PETSC_COMM_WORLD, count[k], rows[k], PETSC_COPY_VALUES, &field));
        if (k == 0 && s->u_paired) {
            PetscCall(ISSetBlockSize(field, 2));
            if (s->near_null_space && coordinates)
                PetscCall(attach_rigid_body(s, field, coordinates));
        }
        PetscCall(PCFieldSplitSetIS(pc, names[k], field));
        PetscCall(ISDestroy(&field));
    }
    PetscCall(PetscFree2(rows[0], rows[1]));
    return 0;
}

/* The reuse's preconditioner: the last set-up applied to in / weight (it
 * approximates A^-1, and the GMRES operator is W A). */
static PetscErrorCode apply_last_set_up(PC pc, Vec in, Vec out)
{
    petsc_state *s;
    PetscCall(PCShellGetContext(pc, &s));
    PetscCall(VecPointwiseDivide(s->scratch, in, s->weight));
    PetscCall(KSPSolve(s->ksp, s->scratch, out));
    return 0;
}

static PetscErrorCode create_reuse(petsc_state *s)
{
    PC pc;
    PetscCall(MatDuplicate(s->matrix, MAT_DO_NOT_COPY_VALUES, &s->current));
    PetscCall(MatCreateVecs(s->matrix, NULL, &s->weight));
    PetscCall(VecDuplicate(s->weight, &s->scratch));
    PetscCall(KSPCreate(PETSC_COMM_WORLD, &s->reuse_ksp));
    PetscCall(KSPSetOptionsPrefix(s->reuse_ksp, "ppcz_reuse_"));
    /* an iterative set-up (-pc_type fieldsplit under -ksp_type fgmres) is no
     * fixed preconditioner: then the flexible variant */
    PetscBool direct;
    PetscCall(PetscObjectTypeCompare((PetscObject)s->ksp, KSPPREONLY, &direct));
    PetscCall(KSPSetType(s->reuse_ksp, direct ? KSPGMRES : KSPFGMRES));
    PetscCall(KSPGMRESSetRestart(s->reuse_ksp, REUSE_ITERATIONS)); /* FGMRES's too */
    PetscCall(KSPSetPCSide(s->reuse_ksp, PC_RIGHT)); /* the true residual's norm */
    PetscCall(KSPGetPC(s->reuse_ksp, &pc));
    PetscCall(PCSetType(pc, PCSHELL));
    PetscCall(PCShellSetContext(pc, s));
    PetscCall(PCShellSetApply(pc, apply_last_set_up));
    PetscCall(PCShellSetName(pc, "the last set-up"));
    PetscCall(KSPSetFromOptions(s->reuse_ksp));
    return 0;
}

static int petsc_create(const ppcz_sparse_pattern *pattern, const ppcz_solver_options *options,
                        void **out)
{
    *out = NULL;
    int status = 0;
    PPCZ_CHECK(ppcz_parallel_started(), PPCZ_ERR_INTERNAL,
               "the petsc solver before PETSc was started");
    petsc_state *s = ppcz_calloc(1, sizeof *s);
    PPCZ_CHECK_GOTO(s, PPCZ_ERR_NOMEM, "out of memory creating the solver");
    s->pattern = pattern;
    s->stats.backend = "petsc";
    s->stats.preconditioner = "none";
    PPCZ_CALL_GOTO(find_pairs(s, options));
    split_rows(s);
    PPCZ_CALL_GOTO(own_rows(s));
    PETSC_CALL_GOTO(create_matrix(s), "creating the matrix");
    PETSC_CALL_GOTO(create_ksp(s), "setting up the linear solver");
    PETSC_CALL_GOTO(name_fields(s, options->row_field, options->node_coordinates),
                    "naming the fields of -pc_type fieldsplit");
    s->stats.ordering = s->method;
    s->stats.ranks = ppcz_parallel_size();
    s->reuse = options->reuse_factorization;
    s->row_field = options->row_field;
    if (s->reuse) {
        PETSC_CALL_GOTO(create_reuse(s), "setting up the reuse of the factorization");
        s->stats.preconditioner = "the last set-up";
    }
done:
    if (status < 0)
        petsc_destroy(s);
    else
        *out = s;
    return status;
}

static int petsc_analyse(void *state, const double *values)
{
    (void)state, (void)values; /* the factorization's analysis comes with the first one */
    return 0;
}

/* What PCFIELDSPLIT made of the u block, read back from its matrix after
 * the first set-up and added to the method line: its block size and the
 * dimension of its near-null space (0: none). */
static PetscErrorCode describe_u_block(petsc_state *s, PC pc)
{
    PetscBool split;
    PetscCall(PetscObjectTypeCompare((PetscObject)pc, PCFIELDSPLIT, &split));
    if (!split)
        return 0;
    KSP *blocks;
    PetscInt count, bs, dimension = 0;
    Mat operator, preconditioner;
    MatNullSpace modes;
    PetscCall(PCFieldSplitGetSubKSP(pc, &count, &blocks));
    PetscCall(KSPGetOperators(blocks[0], &operator, &preconditioner));
    PetscCall(PetscFree(blocks));
    PetscCall(MatGetBlockSize(preconditioner, &bs));
    PetscCall(MatGetNearNullSpace(preconditioner, &modes));
    if (modes) {
        PetscBool constant;
        const Vec *vectors;
        PetscCall(MatNullSpaceGetVecs(modes, &constant, &dimension, &vectors));
        dimension += constant ? 1 : 0;
    }
    size_t used = strlen(s->method);
    snprintf(s->method + used, sizeof s->method - used,
             " (u block: block size %d, near-null space of %d vectors)", (int)bs,
             (int)dimension);
    return 0;
}

/* This rank's rows of the values, with the columns of identity rows
 * eliminated (every rank holds all the values, so each finds them all). */
static void take_values(petsc_state *s, const double *values)
{
    const ppcz_sparse_pattern *p = s->pattern;
    memset(s->identity, 1, (size_t)p->n);
    for (int j = 0; j < p->n; j++)
        for (int q = p->column_start[j]; q < p->column_start[j + 1]; q++)
            if (p->row[q] != j && values[q] != 0)
                s->identity[p->row[q]] = 0;
    for (int j = 0; j < p->n; j++)
        if (values[p->diagonal[j]] == 0)
            s->identity[j] = 0;
    s->eliminated = 0;
    for (PetscInt i = 0; i < s->rows; i++)
        for (PetscInt k = s->row_start[i]; k < s->row_start[i + 1]; k++) {
            int j = (int)s->column[k];
            double v = values[s->position[k]];
            if (j != s->first_row + i && s->identity[j] && v != 0) {
                s->eliminated_row[s->eliminated] = i;
                s->eliminated_column[s->eliminated] = j;
                s->eliminated_factor[s->eliminated++] = v / values[p->diagonal[j]];
                v = 0;
            }
            s->row_values[k] = v;
        }
}

/* This rank's rows of the values into matrix (s->matrix or s->current). */
static PetscErrorCode fill_matrix(petsc_state *s, Mat matrix, const double *values)
{
    take_values(s, values);
    for (PetscInt i = 0; i < s->rows; i++) {
        PetscInt row = s->first_row + i, start = s->row_start[i];
        PetscCall(MatSetValues(matrix, 1, &row, s->row_start[i + 1] - start, &s->column[start],
                               &s->row_values[start], INSERT_VALUES));
    }
    PetscCall(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
    return 0;
}

static PetscErrorCode fill_and_set_up(petsc_state *s, const double *values, PCFailedReason *why)
{
    PetscCall(fill_matrix(s, s->matrix, values));
    PetscCall(KSPSetOperators(s->ksp, s->matrix, s->matrix));
    PetscCall(KSPSetUp(s->ksp));
    PC pc;
    PetscCall(KSPGetPC(s->ksp, &pc));
    PetscCall(PCGetFailedReason(pc, why));
    if (!s->block_checked)
        PetscCall(describe_u_block(s, pc));
    s->block_checked = 1;
    return 0;
}

/* The matrix into PETSc and the preconditioner set up (for LU: factored). */
static int petsc_factor(void *state, const double *values)
{
    petsc_state *s = state;
    double started = ppcz_clock_seconds();
    PCFailedReason why = PC_NOERROR;
    PetscErrorCode code = fill_and_set_up(s, values, &why);
    s->stats.numeric_seconds += ppcz_clock_seconds() - started;
    if (code)
        return ppcz_parallel_petsc_failure(code, "setting up the preconditioner");
    s->factored = 0;
    s->refactor_next = 0;
    PPCZ_CHECK(why == PC_NOERROR, PPCZ_ERR_NUMERIC,
               "PETSc: the preconditioner failed (%s): the matrix is singular or too "
               "ill-conditioned",
               PCFailedReasons[why]);
    s->stats.factorizations++;
    s->factored = 1;
    return 0;
}

/* This rank's rows of b, less the eliminated columns' share. */
static PetscErrorCode fill_rhs(petsc_state *s, const double *b)
{
    PetscScalar *local;
    PetscCall(VecGetArray(s->b, &local));
    memcpy(local, b + s->first_row, (size_t)s->rows * sizeof *local);
    for (int k = 0; k < s->eliminated; k++)
        local[s->eliminated_row[k]] -= s->eliminated_factor[k] * b[s->eliminated_column[k]];
    PetscCall(VecRestoreArray(s->b, &local));
    return 0;
}

/* s->x whole on every rank. */
static PetscErrorCode gather(petsc_state *s, double *x)
{
    PetscCall(VecScatterBegin(s->to_all, s->x, s->x_all, INSERT_VALUES, SCATTER_FORWARD));
    PetscCall(VecScatterEnd(s->to_all, s->x, s->x_all, INSERT_VALUES, SCATTER_FORWARD));
    const PetscScalar *all;
    PetscCall(VecGetArrayRead(s->x_all, &all));
    memcpy(x, all, (size_t)s->pattern->n * sizeof *x);
    PetscCall(VecRestoreArrayRead(s->x_all, &all));
    return 0;
}

static PetscErrorCode solve_and_gather(petsc_state *s, const double *b, double *x,
                                       KSPConvergedReason *why)
{
    PetscCall(fill_rhs(s, b));
    PetscCall(KSPSolve(s->ksp, s->b, s->x));
    PetscCall(KSPGetConvergedReason(s->ksp, why));
    PetscInt its;
    PetscCall(KSPGetIterationNumber(s->ksp, &its));
    s->stats.krylov_iterations += (int)its;
    return gather(s, x);
}

/* GMRES on this system, weighted, with the last set-up as preconditioner;
 * *its < 0 when it gave up. */
static PetscErrorCode reuse_solve(petsc_state *s, const double *values, const double *b,
                                  double forcing, double *x, PetscInt *its)
{
    int n = s->pattern->n;
    double norm[2] = {0, 0}, field_weight[2];
    for (int i = 0; i < n; i++) /* b is whole on every rank: the same weights everywhere */
        norm[s->row_field && s->row_field[i] ? 1 : 0] += b[i] * b[i];
    for (int k = 0; k < 2; k++)
        field_weight[k] = norm[k] > 0 ? 1.0 / sqrt(norm[k]) : 1.0;
    PetscCall(fill_matrix(s, s->current, values));
    PetscScalar *w;
    PetscCall(VecGetArray(s->weight, &w));
    for (PetscInt i = 0; i < s->rows; i++)
        w[i] = field_weight[s->row_field && s->row_field[s->first_row + i] ? 1 : 0];
    PetscCall(VecRestoreArray(s->weight, &w));
    PetscCall(MatDiagonalScale(s->current, s->weight, NULL));
    PetscCall(fill_rhs(s, b));
    PetscCall(VecPointwiseMult(s->b, s->b, s->weight));
    PetscCall(KSPSetOperators(s->reuse_ksp, s->current, s->current));
    PetscCall(KSPSetTolerances(s->reuse_ksp, forcing, 0.0, PETSC_DEFAULT, REUSE_ITERATIONS));
    PetscCall(KSPSolve(s->reuse_ksp, s->b, s->x));
    KSPConvergedReason why;
    PetscCall(KSPGetConvergedReason(s->reuse_ksp, &why));
    PetscCall(KSPGetIterationNumber(s->reuse_ksp, its));
    if (why < 0) {
        *its = -*its - 1;
        return 0;
    }
    return gather(s, x);
}

/* Try GMRES on the last factorization: 1 solved, 0 not tried or gave up
 * (x untouched), negative an error. */
static int petsc_reuse(void *state, const double *values, const double *b, double forcing,
                       double *x)
{
    petsc_state *s = state;
    if (!s->reuse || !s->factored)
        return 0;
    if (s->refactor_next) {
        s->refactor_next = 0;
        return 0;
    }
    double started = ppcz_clock_seconds();
    PetscInt its = 0;
    PetscErrorCode code = reuse_solve(s, values, b, forcing, x, &its);
    s->stats.reuse_seconds += ppcz_clock_seconds() - started;
    if (code)
        return ppcz_parallel_petsc_failure(code, "solving on the last factorization");
    if (its < 0) {
        s->stats.reuse_failures++;
        s->stats.reuse_iterations += (int)(-its - 1);
        return 0;
    }
    s->stats.reuse_solves++;
    s->stats.reuse_iterations += (int)its;
    /* past half the budget the tangent has drifted: factor the next one */
    s->refactor_next = 2 * its > REUSE_ITERATIONS;
    return 1;
}

static int petsc_solve(void *state, const double *b, double *x)
{
    petsc_state *s = state;
    double started = ppcz_clock_seconds();
    KSPConvergedReason why = KSP_CONVERGED_ITERATING;
    PetscErrorCode code = solve_and_gather(s, b, x, &why);
    s->stats.solve_seconds += ppcz_clock_seconds() - started;
    if (code)
        return ppcz_parallel_petsc_failure(code, "solving");
    s->stats.krylov_solves++;
    if (why < 0) {
        s->stats.krylov_failures++;
        return PPCZ_FAIL(PPCZ_ERR_NUMERIC, "PETSc: the linear solve did not converge (%s)",
                         KSPConvergedReasons[why]);
    }
    return 0;
}

static void petsc_statistics(const void *state, ppcz_solver_stats *stats)
{
    const petsc_state *s = state;
    *stats = s->stats;
}

const ppcz_solver_backend ppcz_solver_petsc_backend = {
    .name = "petsc",
    .create = petsc_create,
    .analyse = petsc_analyse,
    .factor = petsc_factor,
    .solve = petsc_solve,
    .reuse = petsc_reuse,
    .statistics = petsc_statistics,
    .destroy = petsc_destroy,
};

#endif
