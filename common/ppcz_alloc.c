/* ppcz_alloc.c: allocation with a failure hook for tests (see ppcz_alloc.h). */
#include "ppcz_alloc.h"

#include <stdlib.h>

static _Thread_local long alloc_fail_at = -1; /* index of the first failing call */
static _Thread_local long alloc_calls;

static int alloc_refused(void)
{
    long index = alloc_calls++;
    return alloc_fail_at >= 0 && index >= alloc_fail_at;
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
    alloc_calls = 0;
}

long ppcz_alloc_count(void) { return alloc_calls; }
