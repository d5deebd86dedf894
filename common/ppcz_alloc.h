/* ppcz_alloc.h: the allocator of the programs' libraries, with a test hook.
 *
 * ppcz_malloc, ppcz_calloc and ppcz_realloc behave as malloc, calloc and
 * realloc (memory they return goes back with free).  A test can make the
 * n-th allocation from now fail, so that every out-of-memory path runs, as
 * CSparse's coverage tests do:
 *
 *     ppcz_alloc_fail_after(3);   // the 4th allocation from here returns NULL
 *     ...
 *     ppcz_alloc_fail_after(-1);  // back to normal
 *
 * The counter is per thread; ppcz_alloc_count() tells how many allocations
 * were made since the last ppcz_alloc_fail_after(), so a test can walk
 * every failure point of a call: run it once to count, then fail each. */
#ifndef PPCZ_ALLOC_H
#define PPCZ_ALLOC_H

#include <stddef.h>

void *ppcz_malloc(size_t size);
void *ppcz_calloc(size_t count, size_t size);
void *ppcz_realloc(void *pointer, size_t size);
/* n >= 0: allocations 0..n-1 from now succeed, the n-th and later fail
 * (NULL) until the next call; n < 0: none fails. */
void ppcz_alloc_fail_after(long n);
/* n >= 0: only the n-th allocation from now fails, the later ones succeed
 * again, so that a result used without its NULL check crashes instead of
 * being hidden by the next failure; n < 0: none fails. */
void ppcz_alloc_fail_only(long n);
long ppcz_alloc_count(void);

#endif
