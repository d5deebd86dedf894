/* ppcz_error.c: the recorded-message side of the error convention. */
#include "ppcz_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static _Thread_local char error_message[1024];
static _Thread_local int error_status;

int ppcz_error_set(int status, const char *source_file, int source_line,
                   const char *format, ...)
{
    if (error_status != 0)
        return status; /* keep the first, innermost message */
    va_list args;
    va_start(args, format);
    int n = vsnprintf(error_message, sizeof error_message, format, args);
    va_end(args);
    /* The C source location helps developers, not users: only on request. */
    if (getenv("PPCZ_DEBUG") && n >= 0 && (size_t)n < sizeof error_message)
        snprintf(error_message + n, sizeof error_message - (size_t)n, " [%s:%d]",
                 source_file, source_line);
    error_status = status;
    return status;
}

const char *ppcz_error_message(void)
{
    return error_status ? error_message : "no error";
}

int ppcz_error_status(void) { return error_status; }

void ppcz_error_clear(void)
{
    error_status = 0;
    error_message[0] = '\0';
}
