/* test_report.c: counting checks and the closing summary line. */
#include "test_report.h"

#include <math.h>

static int passed, failed;

void test_check(int ok, const char *file, int line, const char *what)
{
    if (ok) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s:%d: %s\n", file, line, what);
    }
}

void test_error_bound(const char *name, double error, double bound)
{
    int ok = isfinite(error) && fabs(error) <= bound;
    printf("%s %s: error %.3e (bound %.1e)\n", ok ? "ok  " : "FAIL", name, error, bound);
    if (ok) passed++; else failed++;
}

int test_summary(void)
{
    printf("%d passed, %d failed\n", passed, failed);
    fflush(stdout);
    return failed ? 1 : 0;
}
