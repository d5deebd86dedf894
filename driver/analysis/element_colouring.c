/* element_colouring.c: the element colours of the threaded assembly, computed
 * once.  Two elements of one colour share no degree of freedom, so the
 * threads of one colour scatter into disjoint rows and matrix entries and
 * need no atomics.  Greedy in element order: the colouring, and with it the
 * order in which each entry is summed, is the same whatever the thread
 * count, so results are too.  Greedy colours shrink: the last ones hold the
 * few elements around a shared node (the wellbore's injection node joins
 * dozens), too few to be worth a barrier each; from the first colour below
 * 64 elements on, one thread takes them all, still in colour order. */
#include "analysis_private.h"

#include <stdlib.h>

#include "ppcz_alloc.h"
#include "ppcz_error.h"

/* The elements that touch each dof (compressed rows, in element order). */
static int dof_elements_build(const ppcz_analysis *a, int **start_out, int **elements_out)
{
    int status = 0;
    const int count = a->model->element_count, dofs = a->dof_count;
    int *start = ppcz_calloc((size_t)dofs + 1, sizeof *start);
    int *elements = ppcz_malloc(sizeof *elements * ((size_t)a->element_dof_start[count] + 1));
    PPCZ_CHECK_GOTO(start && elements, PPCZ_ERR_NOMEM, "out of memory colouring %d elements",
                    count);
    for (int k = 0; k < a->element_dof_start[count]; k++)
        start[a->element_dofs[k] + 1]++;
    for (int g = 0; g < dofs; g++)
        start[g + 1] += start[g];
    for (int e = 0; e < count; e++)
        for (int k = a->element_dof_start[e]; k < a->element_dof_start[e + 1]; k++)
            elements[start[a->element_dofs[k]]++] = e;
    for (int g = dofs; g > 0; g--) /* back from ends to starts */
        start[g] = start[g - 1];
    start[0] = 0;
    *start_out = start;
    *elements_out = elements;
    start = elements = NULL; /* the caller's now */
done:
    free(start);
    free(elements);
    return status;
}

/* Colour of each element: the smallest not taken by an earlier neighbour. */
static int greedy_colours(const ppcz_analysis *a, const int *dof_start,
                          const int *dof_elements, int *colour, int *colour_count)
{
    const int count = a->model->element_count;
    int *taken_by = ppcz_malloc(sizeof *taken_by * ((size_t)count + 1)); /* stamp: element */
    PPCZ_CHECK(taken_by, PPCZ_ERR_NOMEM, "out of memory colouring %d elements", count);
    *colour_count = 0;
    for (int e = 0; e < count; e++) {
        colour[e] = -1;
        taken_by[e] = -1;
    }
    for (int e = 0; e < count; e++) {
        for (int k = a->element_dof_start[e]; k < a->element_dof_start[e + 1]; k++) {
            int g = a->element_dofs[k];
            for (int q = dof_start[g]; q < dof_start[g + 1]; q++)
                if (colour[dof_elements[q]] >= 0)
                    taken_by[colour[dof_elements[q]]] = e;
        }
        int c = 0;
        while (c < *colour_count && taken_by[c] == e)
            c++;
        colour[e] = c;
        if (c == *colour_count)
            (*colour_count)++;
    }
    free(taken_by);
    return 0;
}

int ppcz_element_colouring_build(ppcz_analysis *a)
{
    int status = 0;
    const int count = a->model->element_count;
    int *dof_start = NULL, *dof_elements = NULL;
    int *colour = ppcz_malloc(sizeof *colour * ((size_t)count + 1));
    PPCZ_CHECK_GOTO(colour, PPCZ_ERR_NOMEM, "out of memory colouring %d elements", count);
    PPCZ_CALL_GOTO(dof_elements_build(a, &dof_start, &dof_elements));
    PPCZ_CALL_GOTO(greedy_colours(a, dof_start, dof_elements, colour, &a->colour_count));
    a->colour_start = ppcz_calloc((size_t)a->colour_count + 2, sizeof *a->colour_start);
    a->colour_elements = ppcz_malloc(sizeof *a->colour_elements * ((size_t)count + 1));
    PPCZ_CHECK_GOTO(a->colour_start && a->colour_elements, PPCZ_ERR_NOMEM,
                    "out of memory colouring %d elements", count);
    /* elements by colour, in element order within each */
    for (int e = 0; e < count; e++)
        a->colour_start[colour[e] + 2]++;
    for (int c = 0; c < a->colour_count; c++)
        a->colour_start[c + 2] += a->colour_start[c + 1];
    for (int e = 0; e < count; e++)
        a->colour_elements[a->colour_start[colour[e] + 1]++] = e;
    a->shared_colours = 0;
    while (a->shared_colours < a->colour_count &&
           a->colour_start[a->shared_colours + 1] - a->colour_start[a->shared_colours] >= 64)
        a->shared_colours++;
done:
    free(dof_start);
    free(dof_elements);
    free(colour);
    if (status < 0)
        ppcz_element_colouring_free(a);
    return status;
}

void ppcz_element_colouring_free(ppcz_analysis *a)
{
    if (!a)
        return;
    free(a->colour_start);
    free(a->colour_elements);
    a->colour_start = a->colour_elements = NULL;
    a->colour_count = a->shared_colours = 0;
}
