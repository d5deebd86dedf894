/* uel_error.c: where a fatal input error of the element goes.  In ppcz-run
 * (and any C host) it is kept for ppcz_uel_last_error(); built with
 * -DPPCZ_ABAQUS it is written to the Abaqus message file and the analysis
 * stops through XIT, the way Abaqus user subroutines end an analysis. */
#include <stdio.h>
#include <string.h>

#include "uel_private.h"

static _Thread_local int last_status;
static _Thread_local char last_message[320];

#ifdef PPCZ_ABAQUS
/* Abaqus utility routines (Fortran ABI; string lengths passed by value). */
extern void stdb_abqerr_(const int *lop, const char *string, const int *intv,
                         const double *realv, const char *charv, int string_length,
                         int charv_length);
extern void xit_(void);
#endif

void uel_record_error(int jelem, const char *why)
{
    last_status = UEL_FATAL;
    snprintf(last_message, sizeof last_message, "PPCZ element %d: %s", jelem, why);
#ifdef PPCZ_ABAQUS
    const int error_and_stop = -3;
    const int none_int[1] = {0};
    const double none_real[1] = {0};
    const char none_char[8] = "        ";
    stdb_abqerr_(&error_and_stop, last_message, none_int, none_real, none_char,
                 (int)strlen(last_message), 8);
    xit_();
#endif
}

int ppcz_uel_last_error(const char **message)
{
    if (message)
        *message = last_status ? last_message : "";
    return last_status;
}

void ppcz_uel_clear_error(void)
{
    last_status = 0;
    last_message[0] = '\0';
}
