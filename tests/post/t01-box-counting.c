/* t01-box-counting: the box-counting dimension on shapes whose dimension is
 * known, with the default box-size range of ppcz-post: a straight trace (1), a
 * Koch curve (log 4 / log 3), a filled square (2); exact counts on small cases;
 * and, printed, the time for 100,000 segments. */
#include "ppcz_post.h"
#include "test_report.h"

#include <math.h>
#include <stdlib.h>
#include <time.h>

static const double PI = 3.14159265358979323846;

static ppcz_post_segment *segments;
static long count, capacity;

static void add(double ax, double ay, double bx, double by)
{
    if (count == capacity) {
        capacity = capacity ? 2 * capacity : 1024;
        segments = realloc(segments, (size_t)capacity * sizeof *segments);
        if (!segments) { puts("no memory"); exit(1); }
    }
    segments[count++] = (ppcz_post_segment){{ax, ay}, {bx, by}};
}

/* A straight line split into `pieces` equal segments, as a row of elements. */
static void add_line(double ax, double ay, double bx, double by, int pieces)
{
    for (int k = 0; k < pieces; k++)
        add(ax + (bx - ax) * k / pieces, ay + (by - ay) * k / pieces,
            ax + (bx - ax) * (k + 1) / pieces, ay + (by - ay) * (k + 1) / pieces);
}

static void koch(double ax, double ay, double bx, double by, int level)
{
    if (level == 0) { add(ax, ay, bx, by); return; }
    double dx = (bx - ax) / 3, dy = (by - ay) / 3;
    double px = ax + dx, py = ay + dy, qx = ax + 2 * dx, qy = ay + 2 * dy;
    /* apex: the middle third turned by +60 degrees */
    double tx = px + dx * 0.5 - dy * sqrt(3) / 2, ty = py + dy * 0.5 + dx * sqrt(3) / 2;
    koch(ax, ay, px, py, level - 1);
    koch(px, py, tx, ty, level - 1);
    koch(tx, ty, qx, qy, level - 1);
    koch(qx, qy, bx, by, level - 1);
}

static double dimension_default_range(const char *name, double *r_squared)
{
    ppcz_post_box_range range;
    ppcz_post_box_counting result;
    CHECK(ppcz_post_box_range_default(segments, count, &range) == 0);
    CHECK(ppcz_post_box_counting_dimension(segments, count, &range, &result) == 0);
    printf("%s: %ld segments, boxes %.3g..%.3g m (%d sizes), D = %.4f, R^2 = %.5f\n", name, count,
           range.min_box, range.max_box, range.box_sizes, result.dimension, result.r_squared);
    *r_squared = result.r_squared;
    return result.dimension;
}

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(void)
{
    double r2, dimension;

    /* Exact counts.  A unit horizontal segment from the grid corner covers 4
     * boxes of 0.25 (its end on a grid line claims no fifth box); a diagonal
     * one through the corners of the grid covers 4 + 3 (one neighbour at each
     * interior corner); a square's outline of side 1 covers 12 boxes of 0.25. */
    long boxes;
    count = 0;
    add(0, 0, 1, 0);
    CHECK(ppcz_post_box_count(segments, count, 0.25, &boxes) == 0 && boxes == 4);
    count = 0;
    add(0, 0, 1, 1);
    CHECK(ppcz_post_box_count(segments, count, 0.25, &boxes) == 0 && boxes == 7);
    count = 0;
    add(0, 0, 1, 0); add(1, 0, 1, 1); add(1, 1, 0, 1); add(0, 1, 0, 0);
    CHECK(ppcz_post_box_count(segments, count, 0.25, &boxes) == 0 && boxes == 12);
    CHECK(ppcz_post_box_count(segments, count, 0.0, &boxes) < 0);
    CHECK(ppcz_post_box_count(segments, 0, 0.1, &boxes) == 0 && boxes == 0);
    /* Anchored at (0, 0), a segment from x = 0.1 to 1.1 meets columns 0..4. */
    count = 0;
    add(0.1, 0, 1.1, 0);
    double corner[2] = {0, 0}, inside[2] = {0.5, 0};
    CHECK(ppcz_post_box_count_anchored(segments, count, 0.25, corner, &boxes) == 0 && boxes == 5);
    CHECK(ppcz_post_box_count(segments, count, 0.25, &boxes) == 0 && boxes == 4);
    CHECK(ppcz_post_box_count_anchored(segments, count, 0.25, inside, &boxes) < 0);
    count = 0;
    add(0, 0, 1, 0); add(1, 0, 1, 1); add(1, 1, 0, 1); add(0, 1, 0, 0);
    /* 0.3 does not divide 1: ceil(1/0.3) = 4 columns, so 4 + 4 + 2 + 2 = 12. */
    CHECK(ppcz_post_box_count(segments, count, 0.3, &boxes) == 0 && boxes == 12);

    /* A straight trace at 30 degrees, as 1000 elements. */
    count = 0;
    add_line(0.1, 0.2, 0.1 + cos(PI / 6), 0.2 + sin(PI / 6), 1000);
    dimension = dimension_default_range("straight trace", &r2);
    test_error_bound("D of a straight trace - 1", dimension - 1.0, 0.03);
    CHECK(r2 > 0.999);

    /* The Koch curve at level 7 (16384 segments). */
    count = 0;
    koch(0, 0, 1, 0, 7);
    dimension = dimension_default_range("Koch curve", &r2);
    test_error_bound("D of the Koch curve - log 4/log 3", dimension - log(4) / log(3), 0.03);
    CHECK(r2 > 0.995);

    /* A filled unit square: 512 hatch lines, each of 512 pieces. */
    count = 0;
    for (int row = 0; row < 512; row++) {
        double y = (row + 0.5) / 512;
        add_line(0, y, 1, y, 512);
    }
    dimension = dimension_default_range("filled square", &r2);
    test_error_bound("D of a filled square - 2", dimension - 2.0, 0.03);
    CHECK(r2 > 0.999);

    /* 100,000 segments of a tortuous trace: time the whole default fit. */
    count = 0;
    srand(7);
    double x = 0, y = 0, angle = 0;
    for (long s = 0; s < 100000; s++) {
        angle += ((double)rand() / RAND_MAX - 0.5) * 0.6;
        double nx = x + 0.01 * cos(angle), ny = y + 0.01 * sin(angle);
        add(x, y, nx, ny);
        x = nx, y = ny;
    }
    double start = seconds();
    dimension = dimension_default_range("tortuous trace, 100k segments", &r2);
    double elapsed = seconds() - start;
    /* printed, not asserted: speed is a benchmark, and this machine is shared */
    printf("box counting of 100000 segments: %.3f s\n", elapsed);
    CHECK(dimension >= 1.0 && dimension < 2.0);

    free(segments);
    return test_summary();
}
