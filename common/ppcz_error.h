/* ppcz_error.h: the one error convention of the ppcz programs.
 *
 * A function that can fail returns int: 0 on success, a negative PPCZ_ERR_* on
 * failure, after recording one message that names the entity at fault
 * ("deck.inp:812: *ELASTIC needs 2 values, got 1").  Callers propagate with
 * PPCZ_CALL (or, in a function with a cleanup exit, PPCZ_CALL_GOTO and
 * PPCZ_CHECK_GOTO); the program's main prints ppcz_error_message() and exits non-zero.
 * Each library's own convention (gmsh ierr, METIS_OK, HDF5 negative ids,
 * UMFPACK status) is translated into this one at a single place. */
#ifndef PPCZ_ERROR_H
#define PPCZ_ERROR_H

enum ppcz_status {
    PPCZ_OK = 0,
    PPCZ_ERR_INPUT = -1,    /* malformed or inconsistent user input */
    PPCZ_ERR_NOMEM = -2,    /* allocation failed */
    PPCZ_ERR_IO = -3,       /* a file could not be read or written */
    PPCZ_ERR_NUMERIC = -4,  /* a numerical failure: singular, not converged */
    PPCZ_ERR_LIBRARY = -5,  /* a dependency reported an error */
    PPCZ_ERR_INTERNAL = -6  /* a broken invariant: a bug */
};

/* Record a failure and return status.  The first message recorded since the
 * last ppcz_error_clear() is kept: it is closest to the cause. */
int ppcz_error_set(int status, const char *source_file, int source_line,
                   const char *format, ...) __attribute__((format(printf, 4, 5)));
const char *ppcz_error_message(void);
int ppcz_error_status(void);
void ppcz_error_clear(void);

#define PPCZ_FAIL(status, ...) ppcz_error_set((status), __FILE__, __LINE__, __VA_ARGS__)
#define PPCZ_CHECK(cond, status, ...) \
    do { if (!(cond)) return PPCZ_FAIL((status), __VA_ARGS__); } while (0)
#define PPCZ_CALL(expr) \
    do { int ppcz_call_status_ = (expr); if (ppcz_call_status_ < 0) return ppcz_call_status_; } while (0)

/* The same for a function that owns memory: it declares `int status = 0;`,
 * has one cleanup exit labelled `done:` that frees what it holds (and, when
 * status < 0, what it was building), and returns status from there. */
#define PPCZ_CHECK_GOTO(cond, code, ...) \
    do { if (!(cond)) { status = PPCZ_FAIL((code), __VA_ARGS__); goto done; } } while (0)
#define PPCZ_CALL_GOTO(expr) \
    do { status = (expr); if (status < 0) goto done; } while (0)

#endif
