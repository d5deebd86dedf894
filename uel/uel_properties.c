/* uel_properties.c: PROPS and JPROPS of the PPCZ element, read and checked
 * once per call, so the kernels can trust every value they get. */
#include <math.h>
#include <stdio.h>

#include "uel_private.h"

static int reject(char *why, size_t why_size, const char *format, int index, double value)
{
    snprintf(why, why_size, format, index, value);
    return UEL_FATAL;
}

/* NPROPS and the ranges of the values, before any is used. */
static int check_props(const double *props, int nprops, char *why, size_t why_size)
{
    if (nprops < PPCZ_PROP_MIN_COUNT || nprops > PPCZ_PROP_MAX_COUNT) {
        snprintf(why, why_size, "NPROPS = %d: the PPCZ element takes 14 to 16 properties",
                 nprops);
        return UEL_FATAL;
    }
    if (!uel_all_finite(props, nprops)) /* then find which, to name it */
        for (int i = 0; i < nprops; i++)
            if (!isfinite(props[i]))
                return reject(why, why_size, "PROPS(%d) = %g is not a finite number", i + 1,
                              props[i]);

    /* Properties that must be strictly positive, and those that may be zero. */
    static const int positive[] = {PPCZ_PROP_KN, PPCZ_PROP_KS, PPCZ_PROP_TN0, PPCZ_PROP_TS0,
                                   PPCZ_PROP_GIC, PPCZ_PROP_GIIC, PPCZ_PROP_BK_ETA,
                                   PPCZ_PROP_MU, PPCZ_PROP_N_POWER, PPCZ_PROP_THICK};
    static const int non_negative[] = {PPCZ_PROP_CT, PPCZ_PROP_CB, PPCZ_PROP_GAP0,
                                       PPCZ_PROP_ZETA};
    for (size_t k = 0; k < sizeof positive / sizeof positive[0]; k++)
        if (!(props[positive[k]] > 0))
            return reject(why, why_size, "PROPS(%d) = %g must be positive", positive[k] + 1,
                          props[positive[k]]);
    for (size_t k = 0; k < sizeof non_negative / sizeof non_negative[0]; k++)
        if (props[non_negative[k]] < 0)
            return reject(why, why_size, "PROPS(%d) = %g must not be negative",
                          non_negative[k] + 1, props[non_negative[k]]);
    return UEL_OK;
}

/* A linear softening branch exists only if the elastic energy at initiation
 * is below the fracture energy: otherwise the law snaps back. */
static int check_softening(const struct uel_material *m, char *why, size_t why_size)
{
    double mode1_elastic = m->normal_strength * m->normal_strength / (2 * m->normal_stiffness);
    double mode2_elastic = m->shear_strength * m->shear_strength / (2 * m->shear_stiffness);
    if (mode1_elastic >= m->mode1_energy)
        return reject(why, why_size,
                      "PROPS(%d): GIc = %g J/m^2 is below tn0^2/(2 Kn): the softening "
                      "snaps back; raise Kn or GIc", PPCZ_PROP_GIC + 1, m->mode1_energy);
    if (mode2_elastic >= m->mode2_energy)
        return reject(why, why_size,
                      "PROPS(%d): GIIc = %g J/m^2 is below ts0^2/(2 Ks): the softening "
                      "snaps back; raise Ks or GIIc", PPCZ_PROP_GIIC + 1, m->mode2_energy);
    return UEL_OK;
}

/* JPROPS(1) integration scheme and JPROPS(2) conductance rule, each optional.
 * The defaults are the scheme KGD verifies (Gauss points, the element's mean
 * opening as the flow width; docs/accuracy.md); nodal points and a width per
 * point must be asked for. */
static int read_jprops(const int *jprops, int njprop, struct uel_material *m, char *why,
                       size_t why_size)
{
    m->integration = PPCZ_INTEGRATION_GAUSS;
    if (njprop > 0 && jprops) {
        int scheme = jprops[PPCZ_JPROP_INTEGRATION];
        if (scheme == PPCZ_INTEGRATION_NODAL)
            m->integration = PPCZ_INTEGRATION_NODAL;
        else if (scheme != PPCZ_INTEGRATION_DEFAULT && scheme != PPCZ_INTEGRATION_GAUSS)
            return reject(why, why_size,
                          "JPROPS(%d) = %g: integration must be 0 (default), 1 (Gauss) "
                          "or 2 (nodal)", PPCZ_JPROP_INTEGRATION + 1, (double)scheme);
    }
    m->conductance = PPCZ_CONDUCTANCE_ELEMENT;
    if (njprop > PPCZ_JPROP_CONDUCTANCE && jprops) {
        int rule = jprops[PPCZ_JPROP_CONDUCTANCE];
        if (rule == PPCZ_CONDUCTANCE_POINT)
            m->conductance = PPCZ_CONDUCTANCE_POINT;
        else if (rule != PPCZ_CONDUCTANCE_DEFAULT && rule != PPCZ_CONDUCTANCE_ELEMENT)
            return reject(why, why_size,
                          "JPROPS(%d) = %g: conductance must be 0 (default), 1 (per point) "
                          "or 2 (element opening)", PPCZ_JPROP_CONDUCTANCE + 1, (double)rule);
    }
    return UEL_OK;
}

int uel_read_material(const double *props, int nprops, const int *jprops, int njprop,
                      struct uel_material *m, char *why, size_t why_size)
{
    if (check_props(props, nprops, why, why_size) != UEL_OK)
        return UEL_FATAL;
    m->normal_stiffness = props[PPCZ_PROP_KN];
    m->shear_stiffness = props[PPCZ_PROP_KS];
    m->normal_strength = props[PPCZ_PROP_TN0];
    m->shear_strength = props[PPCZ_PROP_TS0];
    m->mode1_energy = props[PPCZ_PROP_GIC];
    m->mode2_energy = props[PPCZ_PROP_GIIC];
    m->bk_exponent = props[PPCZ_PROP_BK_ETA];
    m->viscosity = props[PPCZ_PROP_MU];
    m->power_index = props[PPCZ_PROP_N_POWER];
    m->leakoff_top = props[PPCZ_PROP_CT];
    m->leakoff_bottom = props[PPCZ_PROP_CB];
    m->initial_gap = props[PPCZ_PROP_GAP0];
    m->viscous_time = props[PPCZ_PROP_ZETA];
    m->thickness = props[PPCZ_PROP_THICK];
    m->formation_pressure = nprops > PPCZ_PROP_P_FAR ? props[PPCZ_PROP_P_FAR] : 0.0;
    m->max_damage = nprops > PPCZ_PROP_DMAX ? props[PPCZ_PROP_DMAX] : 1.0;
    if (!(m->max_damage > 0 && m->max_damage <= 1))
        return reject(why, why_size, "PROPS(%d) = Dmax = %g must lie in (0, 1]",
                      PPCZ_PROP_DMAX + 1, m->max_damage);
    if (check_softening(m, why, why_size) != UEL_OK)
        return UEL_FATAL;
    return read_jprops(jprops, njprop, m, why, why_size);
}
