/* results_compare.h: two results files of one deck compared frame by frame:
 * the same frames (step, increment, time to 1e-8 relative) and history rows, and the largest
 * difference of every field, relative to that field's largest magnitude in
 * the reference (U, POR, PF, OPENING, SDEG each frame; the history's columns
 * but the wall time). */
#ifndef PPCZ_RESULTS_COMPARE_H
#define PPCZ_RESULTS_COMPARE_H

#include <stddef.h>

typedef struct results_difference {
    int frames;         /* compared */
    double worst;       /* largest relative difference */
    char where[128];    /* of it: "frame 12 POR" */
    char mismatch[256]; /* "" or why the files are not comparable */
} results_difference;

/* 0 when both files were read (d->mismatch says if they differ in layout,
 * time or count), -1 when one could not be. */
int results_compare(const char *reference, const char *other, results_difference *d);

/* The same without the history's newton_iterations and cutbacks: the
 * solver's work, which an iterative solve may change while the state stays
 * within Newton's tolerance. */
int results_compare_state(const char *reference, const char *other, results_difference *d);

/* The same for a run that stopped and went on: a stop writes a frame of its
 * last state, so only the last frames (and the whole history) compare. */
int results_compare_end(const char *reference, const char *other, results_difference *d);

/* The largest magnitude in a results file's dataset (e.g. "/frames/000003/U"),
 * over the first `columns` columns of each row (0: all); NaN if it cannot be read. */
double results_largest(const char *path, const char *dataset, int columns);

/* The root attribute "status" of a results file into text (64 bytes); "" if
 * the file or the attribute cannot be read. */
void results_status(const char *path, char *text);

#endif
