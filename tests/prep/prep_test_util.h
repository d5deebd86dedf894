/* prep_test_util.h: small helpers shared by the preprocessor tests. */
#ifndef PREP_TEST_UTIL_H
#define PREP_TEST_UTIL_H

#include "ppcz_prep.h"
#include "ppcz_error.h"
#include "test_report.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The program under test: the one of this build (ASAN=1 or not). */
#ifndef PPCZ_PREP_BIN
#define PPCZ_PREP_BIN "build/bin/ppcz-prep"
#endif

/* Where the tests write their scratch files (this build's test folder). */
#ifndef PPCZ_TEST_DIR
#define PPCZ_TEST_DIR "build/tests/prep/"
#endif

/* gmsh 4.8.4 leaks a little inside its mesher and parser; LeakSanitizer
 * (ASAN=1) reads this hook, so those leaks, not ours, are suppressed. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libgmsh.so\n"; }

/* Write text to path; returns 0 on success. */
static inline int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}

/* Read a whole file into a malloc'ed string (NULL if missing); *size its length. */
static inline char *read_text(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)n + 1);
    if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        text = NULL;
    }
    if (text)
        text[n] = '\0';
    fclose(f);
    if (size)
        *size = (size_t)n;
    return text;
}

/* A scene with no gravel, no wellbore, a structured mesh of n x n quads on a
 * square of side 1, global insertion, injection at the centre point. */
static inline void small_scene(struct ppcz_prep_scene *s, int n)
{
    ppcz_prep_scene_defaults(s);
    s->width = s->height = 1.0;
    s->mesh_size = 1.0 / n;
    s->insertion = PPCZ_INSERT_GLOBAL;
    s->injection_location = PPCZ_INJECT_POINT;
    s->injection_x = s->injection_y = 0;
}

#endif
