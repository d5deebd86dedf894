/* test_report.h: plain-assert style checks that count instead of aborting, and
 * print one closing "N passed, N failed" line (scripts/run-tests reads it).
 * A verification check prints the error it measured next to its bound. */
#ifndef TEST_REPORT_H
#define TEST_REPORT_H

#include <stdio.h>

void test_check(int ok, const char *file, int line, const char *what);
/* Passes when |error| <= bound; prints "name: error E (bound B)" either way. */
void test_error_bound(const char *name, double error, double bound);
int test_summary(void); /* prints the closing line; returns the exit status */

#define CHECK(cond) test_check(!!(cond), __FILE__, __LINE__, #cond)
#define CHECK_MSG(cond, what) test_check(!!(cond), __FILE__, __LINE__, (what))

#endif
