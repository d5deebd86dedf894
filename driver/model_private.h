/* model_private.h: helpers shared by the files that build a model. */
#ifndef PPCZ_MODEL_PRIVATE_H
#define PPCZ_MODEL_PRIVATE_H

#include "deck.h"
#include "ppcz_driver.h"

/* Grow *array (of *capacity items of item_size) to hold at least needed items;
 * new items are zeroed. */
int model_grow(void **array, int *capacity, int needed, size_t item_size);
#define MODEL_GROW(array, capacity, needed) \
    model_grow((void **)&(array), &(capacity), (needed), sizeof *(array))

/* Initial-condition types (ppcz_initial.type). */
enum { INITIAL_PORE_PRESSURE = 1, INITIAL_RATIO = 2, INITIAL_STRESS = 3,
       INITIAL_STRESS_GEOSTATIC = 4 };

/* Signed area of a quad (shoelace) and the smallest Jacobian determinant at
 * its corners: both must be positive for a valid (counter-clockwise) element. */
double model_quad_min_jacobian(const double *coords, const int *nodes);

#endif
