/* t10-error-paths: every allocation of the preprocessor's stages fails in
 * turn (the counter hook of ppcz_alloc.h).  Each failure is reported as
 * PPCZ_ERR_NOMEM, frees what the stage held (as many blocks held before
 * and after) and hands back nothing: no mesh, no packing, no model,
 * and no deck file, finished or temporary.  gmsh refusing an option is an
 * error naming the option. */
#include "prep_test_util.h"
#define PPCZ_TESTING /* white-box: the preprocessor's internal calls */
#include "prep_internal.h"
#include "ppcz_alloc.h"

#include <dirent.h>
#include <gmshc.h>
#include <unistd.h>

#define DECK PPCZ_TEST_DIR "t10.inp"

/* Blocks the program holds: the link wraps malloc, calloc, realloc and free
 * (module.mk), so every block the preprocessor allocates or frees is
 * counted, and none that a library (gmsh, METIS, the C library) keeps. */
void *__real_malloc(size_t size);
void *__real_calloc(size_t count, size_t size);
void *__real_realloc(void *pointer, size_t size);
void __real_free(void *pointer);
void *__wrap_malloc(size_t size);
void *__wrap_calloc(size_t count, size_t size);
void *__wrap_realloc(void *pointer, size_t size);
void __wrap_free(void *pointer);

static long live_blocks;
void *__wrap_malloc(size_t size)
{
    void *p = __real_malloc(size);
    live_blocks += p != NULL;
    return p;
}
void *__wrap_calloc(size_t count, size_t size)
{
    void *p = __real_calloc(count, size);
    live_blocks += p != NULL;
    return p;
}
void *__wrap_realloc(void *pointer, size_t size)
{
    void *p = __real_realloc(pointer, size);
    live_blocks += !pointer && p;
    return p;
}
void __wrap_free(void *pointer)
{
    live_blocks -= pointer != NULL;
    __real_free(pointer);
}

struct stages {
    struct ppcz_prep_scene scene;
    struct ppcz_prep_packing *packing;
    struct ppcz_prep_mesh *mesh;
    struct ppcz_prep_model *model;
    /* what the stage under test made */
    struct ppcz_prep_packing *new_packing;
    struct ppcz_prep_mesh *new_mesh;
    struct ppcz_prep_model *new_model;
};

/* A deck file or a temporary one of it in the test folder. */
static int deck_files(void)
{
    int found = access(DECK, F_OK) == 0;
    DIR *dir = opendir(PPCZ_TEST_DIR);
    for (struct dirent *e = dir ? readdir(dir) : NULL; e; e = readdir(dir))
        found += strncmp(e->d_name, "t10.inp.tmp.", 12) == 0;
    if (dir)
        closedir(dir);
    return found;
}

static int pack(struct stages *t) { return ppcz_prep_packing_create(&t->scene, &t->new_packing); }
static int mesh(struct stages *t)
{
    return ppcz_prep_structured_mesh(&t->scene, t->packing, &t->new_mesh);
}
static int insert(struct stages *t)
{
    return ppcz_prep_insert_cohesive(&t->scene, t->mesh, &t->new_model);
}
static int renumber(struct stages *t) { return ppcz_prep_renumber(t->model); }
static int deck(struct stages *t)
{
    struct ppcz_prep_deck_info info = {.scene_path = "t10.ini", .packing = t->packing, .mesh = t->mesh};
    return ppcz_prep_write_deck(&t->scene, t->model, &info, DECK);
}

/* Free what the stage made; returns how many things there were. */
static int release(struct stages *t)
{
    int made = (t->new_packing != NULL) + (t->new_mesh != NULL) + (t->new_model != NULL) +
               deck_files();
    ppcz_prep_packing_destroy(t->new_packing);
    ppcz_prep_mesh_destroy(t->new_mesh);
    ppcz_prep_model_destroy(t->new_model);
    t->new_packing = NULL;
    t->new_mesh = NULL;
    t->new_model = NULL;
    unlink(DECK);
    return made;
}

/* Run the stage to count its allocations, then make each one fail. */
static void walk(const char *name, int (*stage)(struct stages *), struct stages *t)
{
    ppcz_error_clear();
    ppcz_alloc_fail_after(-1);
    int rc = stage(t); /* once before counting: first-use caches of the C library */
    release(t);
    ppcz_alloc_fail_after(-1);
    rc |= stage(t);
    long count = ppcz_alloc_count();
    release(t);
    char what[160];
    snprintf(what, sizeof what, "%s: succeeds and allocates", name);
    CHECK_MSG(rc == 0 && count > 0, what);
    int reported = 1, freed = 1, nothing_left = 1;
    for (long n = 0; n < count; n++) {
        ppcz_error_clear();
        long before = live_blocks;
        ppcz_alloc_fail_after(n);
        int status = stage(t);
        ppcz_alloc_fail_after(-1);
        int made = release(t);
        long after = live_blocks;
        if (status != PPCZ_ERR_NOMEM) {
            printf("  %s, allocation %ld of %ld failing: status %d (%s)\n", name, n + 1, count,
                   status, ppcz_error_message());
            reported = 0;
        }
        if (after != before) {
            printf("  %s, allocation %ld of %ld failing: %ld blocks not freed\n", name, n + 1,
                   count, after - before);
            freed = 0;
        }
        if (made) {
            printf("  %s, allocation %ld of %ld failing: handed back a result\n", name, n + 1, count);
            nothing_left = 0;
        }
    }
    printf("     %s: %ld allocations, each made to fail once\n", name, count);
    snprintf(what, sizeof what, "%s: every failure is PPCZ_ERR_NOMEM", name);
    CHECK_MSG(reported, what);
    snprintf(what, sizeof what, "%s: every failure frees what it held", name);
    CHECK_MSG(freed, what);
    snprintf(what, sizeof what, "%s: every failure hands back nothing", name);
    CHECK_MSG(nothing_left, what);
}

static void check_gmsh_option(void)
{
    int ierr = 0;
    gmshInitialize(0, NULL, 0, &ierr);
    gmshOptionSetNumber("General.Verbosity", 0, &ierr);
    ppcz_error_clear();
    CHECK(ppcz_prep_gmsh_set_option("Mesh.Algorithm", 6) == 0);
    CHECK(ppcz_prep_gmsh_set_option("Mesh.NoSuchOption", 1) == PPCZ_ERR_LIBRARY);
    CHECK(strstr(ppcz_error_message(), "Mesh.NoSuchOption"));
    printf("     refused option: %s\n", ppcz_error_message());
    gmshFinalize(&ierr);
}

int main(void)
{
    static struct stages t;
    struct ppcz_prep_scene *s = &t.scene;
    ppcz_prep_scene_defaults(s);
    s->width = s->height = 0.1;
    s->wellbore_diameter = 0.02;
    s->mesh_size = 0.005;
    s->class_count = 1;
    s->class_min[0] = 0.005;
    s->class_max[0] = 0.01;
    s->fraction = 0.2;
    printf("     scene: 0.1 m square, 20 mm wellbore, 20 %% gravel of 5-10 mm, 5 mm mesh\n");
    CHECK(ppcz_prep_packing_create(s, &t.packing) == 0);
    CHECK(t.packing && ppcz_prep_structured_mesh(s, t.packing, &t.mesh) == 0);
    CHECK(t.mesh && ppcz_prep_insert_cohesive(s, t.mesh, &t.model) == 0);
    if (!t.model) {
        printf("  the stages failed: %s\n", ppcz_error_message());
        return test_summary();
    }
    walk("packing", pack, &t);
    walk("structured mesh", mesh, &t);
    walk("cohesive insertion", insert, &t);
    walk("renumbering", renumber, &t);
    walk("deck", deck, &t);
    /* the 10-dof form has no void-ratio node sets */
    s->element_form = 10;
    walk("deck, 10-dof form", deck, &t);
    s->element_form = 14;

    /* A deck that fails leaves the one already at the path as it was. */
    CHECK(write_text(DECK, "an older deck\n") == 0);
    ppcz_error_clear();
    ppcz_alloc_fail_after(2);
    CHECK(deck(&t) == PPCZ_ERR_NOMEM);
    ppcz_alloc_fail_after(-1);
    printf("     deck failing: %s\n", ppcz_error_message());
    char *kept = read_text(DECK, NULL);
    CHECK(kept && strcmp(kept, "an older deck\n") == 0);
    free(kept);
    unlink(DECK);

    check_gmsh_option();
    ppcz_prep_model_destroy(t.model);
    ppcz_prep_mesh_destroy(t.mesh);
    ppcz_prep_packing_destroy(t.packing);
    return test_summary();
}
