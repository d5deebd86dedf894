/* deck_private.h: inside driver/deck/ only: the deck reader's parts: logical lines ("cards") of an
 * Abaqus-style input file, and the keyword handlers that fill a model. */
#ifndef PPCZ_DECK_H
#define PPCZ_DECK_H

#include <stdio.h>

#include "deck.h"
#include "model/model.h"

#define DECK_MAX_PARAMS 16
#define DECK_MAX_FIELDS 256
#define DECK_INCLUDE_DEPTH 8

typedef struct ppcz_deck_card {
    int is_keyword;
    char keyword[64];                     /* upper case, single spaces: "SOLID SECTION" */
    int param_count;
    char param_name[DECK_MAX_PARAMS][64]; /* upper case */
    char param_value[DECK_MAX_PARAMS][256]; /* as written, trimmed ("" when none) */
    int field_count;
    char *fields[DECK_MAX_FIELDS];        /* trimmed, pointing into the card's text */
    char text[8192];
    ppcz_source where;
} ppcz_deck_card;

typedef struct ppcz_deck_file {
    FILE *stream;
    const char *name;   /* owned by the model's file table */
    int line;
} ppcz_deck_file;

typedef struct ppcz_deck_lines {
    ppcz_deck_file stack[DECK_INCLUDE_DEPTH];
    int depth;
    ppcz_model *model;
    char pending[2][8192]; /* physical lines read ahead or put back (a stack) */
    ppcz_source pending_where[2];
    int pending_count;
} ppcz_deck_lines;

int ppcz_deck_lines_open(ppcz_deck_lines *lines, ppcz_model *model, const char *path);
void ppcz_deck_lines_close(ppcz_deck_lines *lines);
/* Next card: 1 got one, 0 end of input, negative on error.  *INCLUDE is
 * followed here and never returned. */
int ppcz_deck_lines_next(ppcz_deck_lines *lines, ppcz_deck_card *card);
/* Put a card back so that the next call returns it again. */
void ppcz_deck_lines_unread(ppcz_deck_lines *lines, const ppcz_deck_card *card);

/* Parameter lookup: value or NULL when absent ("" for a bare flag). */
const char *ppcz_deck_param(const ppcz_deck_card *card, const char *name);
/* Field parsers that fail with a message naming file:line and the keyword. */
int ppcz_deck_field_double(const ppcz_deck_card *card, const char *keyword, int index, double *value);
int ppcz_deck_field_int(const ppcz_deck_card *card, const char *keyword, int index, int *value);
int ppcz_deck_field_is_blank(const ppcz_deck_card *card, int index);
int ppcz_deck_param_double(const ppcz_deck_card *card, const char *name, double *value);
int ppcz_deck_param_int(const ppcz_deck_card *card, const char *name, int *value);
void ppcz_deck_upper(char *text);
int ppcz_deck_copy_name(char *dest, const char *src, const ppcz_deck_card *card, const char *what);

/* Keyword handlers (deck_reader.c: model data; deck_steps.c: history data). */
int ppcz_deck_read_model(ppcz_deck_lines *lines, ppcz_model *model);
int ppcz_deck_read_step(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
/* *BOUNDARY, *CFLOW, *CLOAD, *DLOAD data into a step's load list. */
int ppcz_deck_read_loads(ppcz_deck_lines *lines, ppcz_model *model, ppcz_step *step, ppcz_deck_card *card);
/* Model-data keywords of deck_materials.c. */
int ppcz_deck_read_material(ppcz_model *model, ppcz_deck_card *card);
int ppcz_deck_read_material_keyword(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
int ppcz_deck_read_solid_section(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
int ppcz_deck_read_initial(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
int ppcz_deck_read_amplitude(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
int ppcz_deck_read_equation(ppcz_deck_lines *lines, ppcz_model *model, ppcz_deck_card *card);
/* Keywords both readers skip with a warning. */
int ppcz_deck_is_harmless(const char *keyword);
/* Read data cards until the next keyword, calling handle on each. */
int ppcz_deck_each_data(ppcz_deck_lines *lines, ppcz_deck_card *card,
                   int (*handle)(const ppcz_deck_card *card, void *context), void *context);

#endif
