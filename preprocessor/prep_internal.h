/* prep_internal.h: helpers shared inside the preprocessor, not part of its API. */
#ifndef PREP_INTERNAL_H
#define PREP_INTERNAL_H

#include "ppcz_prep.h"
#include <stdint.h>

/* A small, portable, seedable generator (xoshiro256**, seeded by splitmix64):
 * the same seed gives the same specimen on every machine. */
struct prep_random { uint64_t s[4]; };
void prep_random_seed(struct prep_random *r, uint64_t seed);
double prep_random_uniform(struct prep_random *r); /* [0, 1) */

/* Diameter sampler of one size class: number-weighted, inverted table. */
#define PREP_SAMPLER_POINTS 257
struct prep_diameter_sampler {
    double diameter[PREP_SAMPLER_POINTS];
    double cumulative[PREP_SAMPLER_POINTS]; /* number share below diameter[i], 0..1 */
};
void prep_sampler_init(struct prep_diameter_sampler *sampler, const struct ppcz_scene *scene,
                       int size_class);
double prep_sampler_draw(const struct prep_diameter_sampler *sampler, struct prep_random *r);

/* Seconds on a monotonic clock. */
double prep_seconds(void);

#endif
