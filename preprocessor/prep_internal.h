/* prep_internal.h: helpers shared inside the preprocessor, not part of its API. */
#ifndef PPCZ_PREP_INTERNAL_H
#define PPCZ_PREP_INTERNAL_H

#include "ppcz_prep.h"
#include <stdint.h>
#include <stdio.h>

/* A small, portable, seedable generator (xoshiro256**, seeded by splitmix64):
 * the same seed gives the same specimen on every machine. */
struct ppcz_prep_random { uint64_t s[4]; };
void ppcz_prep_random_seed(struct ppcz_prep_random *r, uint64_t seed);
double ppcz_prep_random_uniform(struct ppcz_prep_random *r); /* [0, 1) */

/* Diameter sampler of one size class: number-weighted, inverted table. */
#define PPCZ_PREP_SAMPLER_POINTS 257
struct ppcz_prep_diameter_sampler {
    double diameter[PPCZ_PREP_SAMPLER_POINTS];
    double cumulative[PPCZ_PREP_SAMPLER_POINTS]; /* number share below diameter[i], 0..1 */
};
void ppcz_prep_sampler_init(struct ppcz_prep_diameter_sampler *sampler,
                            const struct ppcz_prep_scene *scene, int size_class);
double ppcz_prep_sampler_draw(const struct ppcz_prep_diameter_sampler *sampler,
                              struct ppcz_prep_random *r);

/* Set one gmsh option (gmsh must be initialized): 0, or PPCZ_ERR_LIBRARY
 * naming the option when gmsh refuses it. */
int ppcz_prep_gmsh_set_option(const char *name, double value);
/* Let gmsh read path in a child process first (gmsh_probe.c): 0, or
 * PPCZ_ERR_INPUT naming the file when gmsh crashed on it. */
int ppcz_prep_gmsh_probe(const char *path);

/* The structured mesh's round wellbore (wellbore_ring.c): the grid cells in a
 * box around the hole become a ring of quads ending on the circle; *mesh (the
 * grid of lines gx, gy, phases marked) is replaced. */
int ppcz_prep_wellbore_ring(const struct ppcz_prep_scene *scene,
                            const struct ppcz_prep_packing *packing, const double *gx, int nx,
                            const double *gy, int ny, struct ppcz_prep_mesh **mesh);

/* A PROPS value as the decks write it, then end (deck.c). */
void ppcz_prep_write_property(FILE *f, double value, const char *end);
/* The native deck (deck_native.c): whether the scene has a native form
 * (PPCZ_ERR_INPUT naming the key if not), and one element set's *COHESIVE
 * SECTION, *SECTION CONTROLS, material and initial gap from its PROPS. */
int ppcz_prep_native_check(const struct ppcz_prep_scene *scene);
void ppcz_prep_write_native_section(FILE *f, const char *elset,
                                    const double props[PPCZ_PROP_MAX_COUNT]);

#endif
