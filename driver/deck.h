/* deck.h: private interface of the deck reader: logical lines ("cards") of an
 * Abaqus-style input file, and the keyword handlers that fill a model. */
#ifndef PPCZ_DECK_H
#define PPCZ_DECK_H

#include <stdio.h>

#include "ppcz_driver.h"

#define DECK_MAX_PARAMS 16
#define DECK_MAX_FIELDS 256
#define DECK_INCLUDE_DEPTH 8

typedef struct deck_card {
    int is_keyword;
    char keyword[64];                     /* upper case, single spaces: "SOLID SECTION" */
    int param_count;
    char param_name[DECK_MAX_PARAMS][64]; /* upper case */
    char param_value[DECK_MAX_PARAMS][256]; /* as written, trimmed ("" when none) */
    int field_count;
    char *fields[DECK_MAX_FIELDS];        /* trimmed, pointing into the card's text */
    char text[8192];
    ppcz_source where;
} deck_card;

typedef struct deck_file {
    FILE *stream;
    const char *name;   /* owned by the model's file table */
    int line;
} deck_file;

typedef struct deck_lines {
    deck_file stack[DECK_INCLUDE_DEPTH];
    int depth;
    ppcz_model *model;
    char pending[2][8192]; /* physical lines read ahead or put back (a stack) */
    ppcz_source pending_where[2];
    int pending_count;
} deck_lines;

int deck_lines_open(deck_lines *lines, ppcz_model *model, const char *path);
void deck_lines_close(deck_lines *lines);
/* Next card: 1 got one, 0 end of input, negative on error.  *INCLUDE is
 * followed here and never returned. */
int deck_lines_next(deck_lines *lines, deck_card *card);
/* Put a card back so that the next call returns it again. */
void deck_lines_unread(deck_lines *lines, const deck_card *card);

/* Parameter lookup: value or NULL when absent ("" for a bare flag). */
const char *deck_param(const deck_card *card, const char *name);
/* Field parsers that fail with a message naming file:line and the keyword. */
int deck_field_double(const deck_card *card, const char *keyword, int index, double *value);
int deck_field_int(const deck_card *card, const char *keyword, int index, int *value);
int deck_field_is_blank(const deck_card *card, int index);
int deck_param_double(const deck_card *card, const char *name, double *value);
int deck_param_int(const deck_card *card, const char *name, int *value);
void deck_upper(char *text);
int deck_copy_name(char *dest, const char *src, const deck_card *card, const char *what);

/* Keyword handlers (deck_reader.c: model data; deck_steps.c: history data). */
int deck_read_model(deck_lines *lines, ppcz_model *model);
int deck_read_step(deck_lines *lines, ppcz_model *model, deck_card *card);
/* *BOUNDARY, *CFLOW, *CLOAD, *DLOAD data into a step's load list. */
int deck_read_loads(deck_lines *lines, ppcz_model *model, ppcz_step *step, deck_card *card);
/* Model-data keywords of deck_materials.c. */
int deck_read_material(ppcz_model *model, deck_card *card);
int deck_read_material_keyword(deck_lines *lines, ppcz_model *model, deck_card *card);
int deck_read_solid_section(deck_lines *lines, ppcz_model *model, deck_card *card);
int deck_read_initial(deck_lines *lines, ppcz_model *model, deck_card *card);
int deck_read_amplitude(deck_lines *lines, ppcz_model *model, deck_card *card);
int deck_read_equation(deck_lines *lines, ppcz_model *model, deck_card *card);
/* Keywords both readers skip with a warning. */
int deck_is_harmless(const char *keyword);
/* Read data cards until the next keyword, calling handle on each. */
int deck_each_data(deck_lines *lines, deck_card *card,
                   int (*handle)(const deck_card *card, void *context), void *context);

#endif
