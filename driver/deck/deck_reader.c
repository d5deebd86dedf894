/* deck_reader.c: the model-data keywords of a deck that build the mesh
 * (*NODE, *ELEMENT, *NSET, *ELSET, *USER ELEMENT, *UEL PROPERTY), and the
 * keyword dispatch of the model data.  Materials, sections, initial
 * conditions, amplitudes and equations are read by deck_materials.c, history
 * data (*STEP ... *END STEP) by deck_steps.c. */
#include "deck_private.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ppcz_error.h"

#define WHERE(card) (card)->where.file, (card)->where.line

/* Keywords that change nothing the driver computes: skipped with a warning,
 * together with their data lines.  Listed in docs/driver.md. */
static const char *const harmless_keywords[] = {
    "PREPRINT", "RESTART", "MONITOR", "PRINT", "FILE FORMAT", "NODE PRINT", "EL PRINT",
    "NODE FILE", "EL FILE", "ENERGY PRINT", "ENERGY FILE", "CONTACT PRINT", "DENSITY",
    "DIAGNOSTICS", "SECTION PRINT", "FILE OUTPUT", "CONTACT OUTPUT", "ENERGY OUTPUT",
    "INTEGRATED OUTPUT", "RADIATION OUTPUT", NULL};

int ppcz_deck_is_harmless(const char *keyword)
{
    for (int i = 0; harmless_keywords[i]; i++)
        if (strcmp(keyword, harmless_keywords[i]) == 0)
            return 1;
    return 0;
}

static int skip_data(const ppcz_deck_card *card, void *context)
{
    (void)card;
    (void)context;
    return 0;
}

/* --- sets --- */

static int find_or_add_set(ppcz_set **sets, int *count, int *capacity, const char *name,
                           const ppcz_deck_card *card, ppcz_set **set)
{
    char upper[PPCZ_NAME_MAX];
    PPCZ_CALL(ppcz_deck_copy_name(upper, name, card, "set name"));
    for (int i = 0; i < *count; i++) {
        if (strcmp((*sets)[i].name, upper) == 0) {
            *set = &(*sets)[i];
            return 0;
        }
    }
    PPCZ_CALL(ppcz_model_grow((void **)sets, capacity, *count + 1, sizeof **sets));
    *set = &(*sets)[(*count)++];
    memcpy((*set)->name, upper, sizeof upper);
    (*set)->where = card->where;
    return 0;
}

static int set_add(ppcz_set *set, int id)
{
    PPCZ_CALL(PPCZ_MODEL_GROW(set->ids, set->capacity, set->count + 1));
    set->ids[set->count++] = id;
    return 0;
}

typedef struct set_context {
    ppcz_model *model;
    ppcz_set *set;
    int generate, is_node;
} set_context;

static int set_data(const ppcz_deck_card *card, void *context)
{
    set_context *c = context;
    const char *keyword = c->is_node ? "NSET" : "ELSET";
    if (c->generate) {
        int first, last, step = 1;
        PPCZ_CALL(ppcz_deck_field_int(card, keyword, 0, &first));
        PPCZ_CALL(ppcz_deck_field_int(card, keyword, 1, &last));
        if (!ppcz_deck_field_is_blank(card, 2))
            PPCZ_CALL(ppcz_deck_field_int(card, keyword, 2, &step));
        if (step <= 0 || last < first)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *%s, GENERATE: bad range %d, %d, %d",
                             WHERE(card), keyword, first, last, step);
        for (int id = first; id <= last; id += step)
            PPCZ_CALL(set_add(c->set, id));
        return 0;
    }
    for (int i = 0; i < card->field_count; i++) {
        if (card->fields[i][0] == '\0')
            continue;
        char *end;
        long id = strtol(card->fields[i], &end, 10);
        if (*end == '\0') {
            PPCZ_CALL(set_add(c->set, (int)id));
            continue;
        }
        /* a set name inside a set definition: copy its labels */
        const ppcz_set *other = c->is_node ? ppcz_model_nset(c->model, card->fields[i])
                                           : ppcz_model_elset(c->model, card->fields[i]);
        if (!other || other == c->set)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *%s: '%s' is neither a label nor a "
                             "defined set", WHERE(card), keyword, card->fields[i]);
        int n = other->count;
        for (int k = 0; k < n; k++)
            PPCZ_CALL(set_add(c->set, other->ids[k]));
    }
    return 0;
}

static int read_set(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card, int is_node)
{
    const char *name = ppcz_deck_param(card, is_node ? "NSET" : "ELSET");
    if (!name || !name[0])
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *%s needs %s=", WHERE(card),
                         card->keyword, is_node ? "NSET" : "ELSET");
    set_context c = {.model = model, .is_node = is_node,
                     .generate = ppcz_deck_param(card, "GENERATE") != NULL};
    if (is_node)
        PPCZ_CALL(find_or_add_set(&model->nsets, &model->nset_count, &model->nset_capacity,
                                  name, card, &c.set));
    else
        PPCZ_CALL(find_or_add_set(&model->elsets, &model->elset_count,
                                  &model->elset_capacity, name, card, &c.set));
    return ppcz_deck_each_data(lines, card, set_data, &c);
}

/* --- nodes and elements --- */

typedef struct node_context {
    ppcz_model *model;
    ppcz_set *set;
} node_context;

static int node_data(const ppcz_deck_card *card, void *context)
{
    node_context *c = context;
    ppcz_model *m = c->model;
    int id;
    double x, y;
    PPCZ_CALL(ppcz_deck_field_int(card, "NODE", 0, &id));
    PPCZ_CALL(ppcz_deck_field_double(card, "NODE", 1, &x));
    PPCZ_CALL(ppcz_deck_field_double(card, "NODE", 2, &y));
    if (card->field_count > 4)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *NODE %d: %d coordinates; this is a 2D "
                         "driver", WHERE(card), id, card->field_count - 1);
    PPCZ_CALL(PPCZ_MODEL_GROW(m->node_ids, m->node_capacity, m->node_count + 1));
    int capacity = m->node_capacity / 2;
    (void)capacity;
    double *coords = realloc(m->coords, sizeof *coords * 2 * (size_t)m->node_capacity);
    if (!coords)
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory reading nodes");
    m->coords = coords;
    m->node_ids[m->node_count] = id;
    m->coords[2 * m->node_count] = x;
    m->coords[2 * m->node_count + 1] = y;
    m->node_count++;
    if (c->set)
        PPCZ_CALL(set_add(c->set, id));
    return 0;
}

static int read_node(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    node_context c = {.model = model};
    const char *nset = ppcz_deck_param(card, "NSET");
    if (nset)
        PPCZ_CALL(find_or_add_set(&model->nsets, &model->nset_count, &model->nset_capacity,
                                  nset, card, &c.set));
    if (ppcz_deck_param(card, "INPUT"))
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *NODE, INPUT= is not supported; use "
                         "*INCLUDE", WHERE(card));
    return ppcz_deck_each_data(lines, card, node_data, &c);
}

typedef struct element_context {
    ppcz_model *model;
    int kind, user_type, node_count, elset;
    ppcz_set *set;
    const char *type;
} element_context;

static int element_data(const ppcz_deck_card *card, void *context)
{
    element_context *c = context;
    ppcz_model *m = c->model;
    int id;
    PPCZ_CALL(ppcz_deck_field_int(card, "ELEMENT", 0, &id));
    int given = card->field_count - 1;
    if (given != c->node_count)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *ELEMENT %d of type %s needs %d nodes, got "
                         "%d", WHERE(card), id, c->type, c->node_count, given);
    PPCZ_CALL(PPCZ_MODEL_GROW(m->elements, m->element_capacity, m->element_count + 1));
    ppcz_element *e = &m->elements[m->element_count++];
    e->id = id;
    e->kind = c->kind;
    e->user_type = c->user_type;
    e->node_count = c->node_count;
    e->elset = c->elset;
    e->material = -1;
    e->property = -1;
    e->thickness = 1.0;
    e->where = card->where;
    for (int i = 0; i < c->node_count; i++)
        PPCZ_CALL(ppcz_deck_field_int(card, "ELEMENT", i + 1, &e->node_ids[i]));
    if (c->set)
        PPCZ_CALL(set_add(c->set, id));
    return 0;
}

static int read_element(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    const char *type = ppcz_deck_param(card, "TYPE");
    if (!type || !type[0])
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *ELEMENT needs TYPE=", WHERE(card));
    char upper[PPCZ_NAME_MAX];
    PPCZ_CALL(ppcz_deck_copy_name(upper, type, card, "element type"));
    element_context c = {.model = model, .user_type = -1, .elset = -1, .type = type};
    if (strcmp(upper, "CPE4") == 0) {
        c.kind = PPCZ_CPE4;
        c.node_count = 4;
    } else if (strcmp(upper, "CPE4P") == 0) {
        c.kind = PPCZ_CPE4P;
        c.node_count = 4;
    } else {
        for (int i = 0; i < model->user_type_count; i++)
            if (strcmp(model->user_types[i].type, upper) == 0)
                c.user_type = i;
        if (c.user_type < 0)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: element type %s is neither CPE4, "
                             "CPE4P nor a *USER ELEMENT defined above", WHERE(card), type);
        c.kind = PPCZ_USER;
        c.node_count = model->user_types[c.user_type].nodes;
    }
    const char *elset = ppcz_deck_param(card, "ELSET");
    if (elset) {
        PPCZ_CALL(find_or_add_set(&model->elsets, &model->elset_count,
                                  &model->elset_capacity, elset, card, &c.set));
        c.elset = (int)(c.set - model->elsets);
    }
    return ppcz_deck_each_data(lines, card, element_data, &c);
}

/* --- user elements --- */

static int param_positive_int(const ppcz_deck_card *card, const char *name, int fallback,
                              int *value)
{
    if (!ppcz_deck_param(card, name)) {
        if (fallback < 0)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT needs %s=", WHERE(card),
                             name);
        *value = fallback;
        return 0;
    }
    PPCZ_CALL(ppcz_deck_param_int(card, name, value));
    if (*value < 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT: %s=%d is negative",
                         WHERE(card), name, *value);
    return 0;
}

static int read_user_element(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    PPCZ_CALL(PPCZ_MODEL_GROW(model->user_types, model->user_type_capacity,
                         model->user_type_count + 1));
    ppcz_user_type *t = &model->user_types[model->user_type_count];
    memset(t, 0, sizeof *t);
    t->where = card->where;
    const char *type = ppcz_deck_param(card, "TYPE");
    if (!type || !type[0])
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT needs TYPE=", WHERE(card));
    PPCZ_CALL(ppcz_deck_copy_name(t->type, type, card, "user element type"));
    if (strcmp(t->type, "CPE4") == 0 || strcmp(t->type, "CPE4P") == 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT TYPE=%s is a built-in name",
                         WHERE(card), t->type);
    PPCZ_CALL(param_positive_int(card, "NODES", -1, &t->nodes));
    PPCZ_CALL(param_positive_int(card, "COORDINATES", 2, &t->coordinates));
    PPCZ_CALL(param_positive_int(card, "PROPERTIES", 0, &t->properties));
    PPCZ_CALL(param_positive_int(card, "I PROPERTIES", 0, &t->integer_properties));
    PPCZ_CALL(param_positive_int(card, "VARIABLES", 1, &t->variables));
    t->unsymmetric = ppcz_deck_param(card, "UNSYMM") != NULL;
    if (t->nodes < 1 || t->nodes > PPCZ_MAX_ELEMENT_NODES)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT: NODES=%d (1 to %d here)",
                         WHERE(card), t->nodes, PPCZ_MAX_ELEMENT_NODES);
    if (t->coordinates != 2)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT: COORDINATES=%d; this is a "
                         "2D driver", WHERE(card), t->coordinates);
    /* Active dofs: the first line for node 1; then "position, dofs" lines that
     * hold from that node on. */
    int lines_read = 0;
    for (;;) {
        int got = ppcz_deck_lines_next(lines, card);
        if (got < 0)
            return got;
        if (got == 0 || card->is_keyword) {
            if (got)
                ppcz_deck_lines_unread(lines, card);
            break;
        }
        int first = 0, start_node = 1;
        if (lines_read > 0) {
            PPCZ_CALL(ppcz_deck_field_int(card, "USER ELEMENT", 0, &start_node));
            first = 1;
            if (start_node < 1 || start_node > t->nodes)
                return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT: node position %d "
                                 "outside 1..%d", WHERE(card), start_node, t->nodes);
        }
        int dofs[8], n = 0;
        for (int i = first; i < card->field_count; i++) {
            int dof;
            PPCZ_CALL(ppcz_deck_field_int(card, "USER ELEMENT", i, &dof));
            if (dof != 1 && dof != 2 && dof != 8)
                return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT: dof %d; this driver "
                                 "knows 1, 2 (displacement) and 8 (pressure)", WHERE(card),
                                 dof);
            if (n == 8)
                return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: too many dofs", WHERE(card));
            dofs[n++] = dof;
        }
        for (int node = start_node - 1; node < t->nodes; node++) {
            memcpy(t->node_dofs[node], dofs, sizeof dofs);
            t->node_dof_count[node] = n;
        }
        lines_read++;
    }
    if (lines_read == 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT %s has no active-dof line",
                         t->where.file, t->where.line, t->type);
    t->dof_count = 0;
    for (int node = 0; node < t->nodes; node++)
        t->dof_count += t->node_dof_count[node];
    if (t->dof_count > PPCZ_MAX_ELEMENT_DOFS)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *USER ELEMENT %s has %d dofs (at most %d)",
                         t->where.file, t->where.line, t->type, t->dof_count,
                         PPCZ_MAX_ELEMENT_DOFS);
    model->user_type_count++;
    return 0;
}

typedef struct property_context {
    double values[512];
    int count;
} property_context;

static int property_data(const ppcz_deck_card *card, void *context)
{
    property_context *c = context;
    for (int i = 0; i < card->field_count; i++) {
        if (card->fields[i][0] == '\0' && i == card->field_count - 1)
            continue;
        if (c->count == 512)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *UEL PROPERTY: more than 512 values",
                             WHERE(card));
        if (ppcz_deck_field_is_blank(card, i))
            c->values[c->count++] = 0.0; /* Abaqus reads a blank field as zero */
        else
            PPCZ_CALL(ppcz_deck_field_double(card, "UEL PROPERTY", i, &c->values[c->count++]));
    }
    return 0;
}

static int read_uel_property(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    const char *elset = ppcz_deck_param(card, "ELSET");
    if (!elset || !elset[0])
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *UEL PROPERTY needs ELSET=", WHERE(card));
    PPCZ_CALL(PPCZ_MODEL_GROW(model->user_properties, model->user_property_capacity,
                         model->user_property_count + 1));
    ppcz_user_property *p = &model->user_properties[model->user_property_count++];
    p->where = card->where;
    PPCZ_CALL(ppcz_deck_copy_name(p->elset, elset, card, "element set"));
    property_context *c = calloc(1, sizeof *c);
    if (!c)
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory");
    int status = ppcz_deck_each_data(lines, card, property_data, c);
    if (status == 0) {
        /* The split into reals and integers needs the element type: kept whole
         * here and split in ppcz_model_resolve. */
        p->props = malloc(sizeof *p->props * (size_t)(c->count + 1));
        if (!p->props)
            status = PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory");
        else
            memcpy(p->props, c->values, sizeof *p->props * (size_t)c->count);
        p->nprops = c->count;
    }
    free(c);
    return status;
}

/* --- generation: *NGEN and *ELGEN --- */

static int node_index_of(const ppcz_model *m, int id)
{
    for (int i = m->node_count - 1; i >= 0; i--) /* hand decks: a linear search is enough */
        if (m->node_ids[i] == id)
            return i;
    return -1;
}

static int add_node(ppcz_model *m, int id, double x, double y)
{
    PPCZ_CALL(PPCZ_MODEL_GROW(m->node_ids, m->node_capacity, m->node_count + 1));
    double *coords = realloc(m->coords, sizeof *coords * 2 * (size_t)m->node_capacity);
    if (!coords)
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory generating nodes");
    m->coords = coords;
    m->node_ids[m->node_count] = id;
    m->coords[2 * m->node_count] = x;
    m->coords[2 * m->node_count + 1] = y;
    m->node_count++;
    return 0;
}

/* *NGEN: first, last[, increment]: nodes spaced evenly on the line between two
 * defined nodes (the straight-line form; curved forms are not supported). */
static int ngen_data(const ppcz_deck_card *card, void *context)
{
    node_context *c = context;
    ppcz_model *m = c->model;
    int first, last, step = 1;
    PPCZ_CALL(ppcz_deck_field_int(card, "NGEN", 0, &first));
    PPCZ_CALL(ppcz_deck_field_int(card, "NGEN", 1, &last));
    if (!ppcz_deck_field_is_blank(card, 2))
        PPCZ_CALL(ppcz_deck_field_int(card, "NGEN", 2, &step));
    if (card->field_count > 3 && !ppcz_deck_field_is_blank(card, 3))
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *NGEN: only straight lines (3 fields)",
                         WHERE(card));
    if (step <= 0 || last <= first || (last - first) % step != 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *NGEN: %d to %d by %d is not a whole number "
                         "of steps", WHERE(card), first, last, step);
    int a = node_index_of(m, first), b = node_index_of(m, last);
    if (a < 0 || b < 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *NGEN: node %d must be defined first",
                         WHERE(card), a < 0 ? first : last);
    double xa = m->coords[2 * a], ya = m->coords[2 * a + 1];
    double xb = m->coords[2 * b], yb = m->coords[2 * b + 1];
    int count = (last - first) / step;
    for (int k = 1; k < count; k++) {
        double t = (double)k / count;
        PPCZ_CALL(add_node(m, first + k * step, xa + t * (xb - xa), ya + t * (yb - ya)));
    }
    if (c->set)
        for (int id = first; id <= last; id += step)
            PPCZ_CALL(set_add(c->set, id));
    return 0;
}

static int read_ngen(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    node_context c = {.model = model};
    const char *nset = ppcz_deck_param(card, "NSET");
    if (nset)
        PPCZ_CALL(find_or_add_set(&model->nsets, &model->nset_count, &model->nset_capacity,
                                  nset, card, &c.set));
    return ppcz_deck_each_data(lines, card, ngen_data, &c);
}

typedef struct elgen_context {
    ppcz_model *model;
    ppcz_set *set;
} elgen_context;

/* *ELGEN: master, n1, node step 1, element step 1[, n2, node step 2, element step 2]. */
static int elgen_data(const ppcz_deck_card *card, void *context)
{
    elgen_context *c = context;
    ppcz_model *m = c->model;
    int v[7] = {0, 1, 1, 1, 1, 0, 0};
    for (int i = 0; i < 7 && i < card->field_count; i++)
        if (!ppcz_deck_field_is_blank(card, i))
            PPCZ_CALL(ppcz_deck_field_int(card, "ELGEN", i, &v[i]));
    if (card->field_count > 7)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *ELGEN: at most 7 fields in 2D (got %d)",
                         WHERE(card), card->field_count);
    int master = -1;
    for (int i = 0; i < m->element_count; i++)
        if (m->elements[i].id == v[0])
            master = i;
    if (master < 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *ELGEN: master element %d must be defined "
                         "first", WHERE(card), v[0]);
    if (v[1] < 1 || v[4] < 1)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *ELGEN: element counts must be positive",
                         WHERE(card));
    for (int j = 0; j < v[4]; j++)
        for (int i = 0; i < v[1]; i++) {
            int id = v[0] + i * v[3] + j * v[6];
            if (i || j) {
                PPCZ_CALL(PPCZ_MODEL_GROW(m->elements, m->element_capacity, m->element_count + 1));
                ppcz_element *e = &m->elements[m->element_count++];
                *e = m->elements[master];
                e->id = id;
                e->where = card->where;
                for (int k = 0; k < e->node_count; k++)
                    e->node_ids[k] += i * v[2] + j * v[5];
                if (e->elset >= 0)
                    PPCZ_CALL(set_add(&m->elsets[e->elset], id));
            }
            if (c->set)
                PPCZ_CALL(set_add(c->set, id));
        }
    return 0;
}

static int read_elgen(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card)
{
    elgen_context c = {.model = model};
    const char *elset = ppcz_deck_param(card, "ELSET");
    if (elset)
        PPCZ_CALL(find_or_add_set(&model->elsets, &model->elset_count,
                                  &model->elset_capacity, elset, card, &c.set));
    return ppcz_deck_each_data(lines, card, elgen_data, &c);
}

/* *PARAMETER data lines: `name = number`. */
static int parameter_data(const ppcz_deck_card *card, void *context)
{
    ppcz_model *model = context;
    if (card->field_count != 1)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *PARAMETER takes one name = value a line",
                         WHERE(card));
    const char *text = card->fields[0];
    const char *equals = strchr(text, '=');
    if (!equals)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *PARAMETER line '%.40s' is not name = value",
                         WHERE(card), text);
    const char *start = text, *end = equals;
    while (*start == ' ' || *start == '\t')
        start++;
    while (end > start && (end[-1] == ' ' || end[-1] == '\t'))
        end--;
    int length = (int)(end - start);
    if (length <= 0 || length >= PPCZ_NAME_MAX)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *PARAMETER needs a name of 1-%d characters",
                         WHERE(card), PPCZ_NAME_MAX - 1);
    char *tail;
    double value = strtod(equals + 1, &tail);
    while (*tail == ' ' || *tail == '\t')
        tail++;
    if (tail == equals + 1 || *tail != '\0' || !isfinite(value))
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *PARAMETER %.*s: '%s' is not a finite number "
                         "(ppcz-run reads numbers, not expressions)", WHERE(card), length,
                         start, equals + 1);
    PPCZ_CALL(PPCZ_MODEL_GROW(model->parameters, model->parameter_capacity,
                         model->parameter_count + 1));
    ppcz_parameter *p = &model->parameters[model->parameter_count];
    for (int i = 0; i < model->parameter_count; i++)
        if ((int)strlen(model->parameters[i].name) == length &&
            strncmp(model->parameters[i].name, start, (size_t)length) == 0)
            return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: *PARAMETER %.*s is defined twice (first "
                             "at line %d)", WHERE(card), length, start,
                             model->parameters[i].where.line);
    memcpy(p->name, start, (size_t)length);
    p->name[length] = '\0';
    p->value = value;
    p->where = card->where;
    model->parameter_count++;
    return 0;
}

int ppcz_deck_read_model(ppcz_deck_lines *lines, ppcz_model *model)
{
    ppcz_deck_card *card = malloc(sizeof *card);
    if (!card)
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory");
    int status = 0;
    while (status == 0) {
        int got = ppcz_deck_lines_next(lines, card);
        if (got <= 0) {
            status = got;
            break;
        }
        if (!card->is_keyword) {
            status = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: data line '%.40s' without a keyword "
                               "that takes it", WHERE(card), card->text);
            break;
        }
        const char *k = card->keyword;
        if (strcmp(k, "HEADING") == 0)
            status = ppcz_deck_each_data(lines, card, skip_data, NULL);
        else if (strcmp(k, "PARAMETER") == 0)
            status = ppcz_deck_each_data(lines, card, parameter_data, model);
        else if (strcmp(k, "NODE") == 0)
            status = read_node(lines, model, card);
        else if (strcmp(k, "ELEMENT") == 0)
            status = read_element(lines, model, card);
        else if (strcmp(k, "NGEN") == 0)
            status = read_ngen(lines, model, card);
        else if (strcmp(k, "ELGEN") == 0)
            status = read_elgen(lines, model, card);
        else if (strcmp(k, "NSET") == 0)
            status = read_set(lines, model, card, 1);
        else if (strcmp(k, "ELSET") == 0)
            status = read_set(lines, model, card, 0);
        else if (strcmp(k, "USER ELEMENT") == 0)
            status = read_user_element(lines, model, card);
        else if (strcmp(k, "UEL PROPERTY") == 0)
            status = read_uel_property(lines, model, card);
        else if (strcmp(k, "MATERIAL") == 0)
            status = ppcz_deck_read_material(model, card);
        else if (strcmp(k, "ELASTIC") == 0 || strcmp(k, "PERMEABILITY") == 0 ||
                 strcmp(k, "POROUS BULK MODULI") == 0)
            status = ppcz_deck_read_material_keyword(lines, model, card);
        else if (strcmp(k, "SOLID SECTION") == 0)
            status = ppcz_deck_read_solid_section(lines, model, card);
        else if (strcmp(k, "INITIAL CONDITIONS") == 0)
            status = ppcz_deck_read_initial(lines, model, card);
        else if (strcmp(k, "AMPLITUDE") == 0)
            status = ppcz_deck_read_amplitude(lines, model, card);
        else if (strcmp(k, "EQUATION") == 0)
            status = ppcz_deck_read_equation(lines, model, card);
        else if (strcmp(k, "BOUNDARY") == 0)
            status = ppcz_deck_read_loads(lines, model, &model->base, card);
        else if (strcmp(k, "STEP") == 0)
            status = ppcz_deck_read_step(lines, model, card);
        else if (ppcz_deck_is_harmless(k)) {
            ppcz_model_warn(model, &card->where, "*%s has no effect in ppcz-run: skipped", k);
            status = ppcz_deck_each_data(lines, card, skip_data, NULL);
        } else
            status = PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: unknown keyword *%s", WHERE(card), k);
    }
    free(card);
    return status;
}

int ppcz_deck_read(const char *path, ppcz_model **model)
{
    *model = NULL;
    ppcz_model *m;
    PPCZ_CALL(ppcz_model_create(&m));
    ppcz_deck_lines *lines = malloc(sizeof *lines);
    if (!lines) {
        ppcz_model_destroy(m);
        return PPCZ_FAIL(PPCZ_ERR_NOMEM, "out of memory reading %s", path);
    }
    int status = ppcz_deck_lines_open(lines, m, path);
    if (status == 0)
        status = ppcz_deck_read_model(lines, m);
    ppcz_deck_lines_close(lines);
    free(lines);
    if (status == 0)
        status = ppcz_model_resolve(m);
    if (status < 0) {
        ppcz_model_destroy(m);
        return status;
    }
    *model = m;
    return 0;
}
