/* deck_native.c: the cohesive elements written with Abaqus's own keywords
 * (`ppcz-prep --deck-format native`): COH2D4P elements, and for each element
 * set a *COHESIVE SECTION with its material (*ELASTIC, TYPE=TRACTION, *DAMAGE
 * INITIATION, *DAMAGE EVOLUTION, *DAMAGE STABILIZATION, *GAP FLOW, *FLUID
 * LEAKOFF), *SECTION CONTROLS and *INITIAL CONDITIONS, TYPE=INITIAL GAP that
 * ppcz-run maps back onto the same PROPS (docs/driver.md), so Abaqus runs the
 * model without a user subroutine and ppcz-run runs it to the numbers of the
 * *USER ELEMENT deck.  Constitutive thickness 1: the stiffnesses are Kn, Ks. */
#include "prep_internal.h"
#include "ppcz_error.h"
#include "ppcz_uel.h"

int ppcz_prep_native_check(const struct ppcz_prep_scene *s)
{
    PPCZ_CHECK(s->element_form == 14, PPCZ_ERR_INPUT,
               "%s: --deck-format native needs cohesive.element_form = 14 (COH2D4P carries pore "
               "pressure at its corners, so the bulk is CPE4P); this scene has %d",
               s->path, s->element_form);
    PPCZ_CHECK(s->integration == 0 && s->conductance == 0, PPCZ_ERR_INPUT,
               "%s: --deck-format native: cohesive.integration = nodal and cohesive.conductance "
               "= point have no Abaqus keyword (ppcz-run runs COH2D4P with the element's "
               "defaults, gauss and element); use the user-element deck",
               s->path);
    return 0;
}

/* Values through the user-element deck's own format, so both decks hold the
 * same numbers to the last digit. */
static void values(FILE *f, const double *v, int count)
{
    for (int i = 0; i < count; i++)
        ppcz_prep_write_property(f, v[i], i == count - 1 ? "\n" : ", ");
}

void ppcz_prep_write_native_section(FILE *f, const char *elset, const double p[PPCZ_PROP_MAX_COUNT])
{
    fprintf(f,
            "*COHESIVE SECTION, ELSET=%s, MATERIAL=%s, RESPONSE=TRACTION SEPARATION, "
            "CONTROLS=%s\n1., ",
            elset, elset, elset);
    values(f, &p[PPCZ_PROP_THICK], 1);
    fprintf(f, "*SECTION CONTROLS, NAME=%s, ELEMENT DELETION=NO, MAX DEGRADATION=", elset);
    values(f, &p[PPCZ_PROP_DMAX], 1);
    fprintf(f, "*MATERIAL, NAME=%s\n*ELASTIC, TYPE=TRACTION\n", elset);
    values(f, (double[]){p[PPCZ_PROP_KN], p[PPCZ_PROP_KS], p[PPCZ_PROP_KS]}, 3);
    fputs("*DAMAGE INITIATION, CRITERION=QUADS\n", f);
    values(f, (double[]){p[PPCZ_PROP_TN0], p[PPCZ_PROP_TS0], p[PPCZ_PROP_TS0]}, 3);
    fputs("*DAMAGE EVOLUTION, TYPE=ENERGY, MIXED MODE BEHAVIOR=BK, POWER=", f);
    values(f, &p[PPCZ_PROP_BK_ETA], 1);
    values(f, (double[]){p[PPCZ_PROP_GIC], p[PPCZ_PROP_GIIC], p[PPCZ_PROP_GIIC]}, 3);
    if (p[PPCZ_PROP_ZETA] > 0) {
        fputs("*DAMAGE STABILIZATION\n", f);
        values(f, &p[PPCZ_PROP_ZETA], 1);
    }
    int newtonian = p[PPCZ_PROP_N_POWER] == 1.0;
    fprintf(f, "*GAP FLOW, TYPE=%s\n", newtonian ? "NEWTONIAN" : "POWER LAW");
    values(f, &p[PPCZ_PROP_MU], newtonian ? 1 : 2); /* K and n' follow each other */
    if (p[PPCZ_PROP_CT] > 0 || p[PPCZ_PROP_CB] > 0) {
        fputs("*FLUID LEAKOFF\n", f);
        values(f, &p[PPCZ_PROP_CT], 2);
    }
    fprintf(f, "*INITIAL CONDITIONS, TYPE=INITIAL GAP\n%s, ", elset);
    values(f, &p[PPCZ_PROP_GAP0], 1);
}
