/* ppcz_alloc.c: allocation with a failure hook for tests (see ppcz_alloc.h). */
#include "ppcz_alloc.h"

#include <stdlib.h>

static _Thread_local long alloc_fail_at = -1; /* index of the first failing call */
static _Thread_local long alloc_calls;
static _Thread_local int alloc_fail_once; /* only the one at alloc_fail_at */

static int alloc_refused(void)
{
    long index = alloc_calls++;
    if (alloc_fail_at < 0)
        return 0;
    return alloc_fail_once ? index == alloc_fail_at : index >= alloc_fail_at;
}

void *ppcz_malloc(size_t size)
{
    return alloc_refused() ? NULL : malloc(size);
}

void *ppcz_calloc(size_t count, size_t size)
{
    return alloc_refused() ? NULL : calloc(count, size);
}

void *ppcz_realloc(void *pointer, size_t size)
{
    return alloc_refused() ? NULL : realloc(pointer, size);
}

void ppcz_alloc_fail_after(long n)
{
    alloc_fail_at = n;
    alloc_fail_once = 0;
    alloc_calls = 0;
}

void ppcz_alloc_fail_only(long n)
{
    alloc_fail_at = n;
    alloc_fail_once = 1;
    alloc_calls = 0;
}

long ppcz_alloc_count(void) { return alloc_calls; }
