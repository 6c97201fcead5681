/* sampgen --optimize lloyd end to end: -q changes only stderr (the same
 * points either way), and the report line's minimum distance after is the
 * brute-force toroidal minimum distance of the points written. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char out[600], err[600], dir[512];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    return 0;
}

static void quiet_same_points(void **state)
{
    (void)state;
    for (int k = 0; k < 2; k++) {
        const char *m = k ? "random-cd:200" : "lloyd:4";
        assert_int_equal(run_tool(out, err, "sampgen -s random -n 300 --optimize %s -q > '%s/a'", m, dir), 0);
        assert_int_equal(run_tool(out, err, "sampgen -s random -n 300 --optimize %s > '%s/b'", m, dir), 0);
        assert_int_equal(run_tool(out, err, "cmp -s '%s/a' '%s/b'", dir, dir), 0);
    }
}

static void report_min_distance(void **state)
{
    (void)state;
    enum { N = 300 };
    char b[600];
    snprintf(b, sizeof b, "%s/b", dir);
    assert_int_equal(run_tool(out, err, "sampgen -s random -n %d --optimize lloyd:6 -o '%s'", N, b), 0);
    size_t len;
    char *e = slurp(err, &len), *t = slurp(b, &len);
    assert_non_null(e);
    assert_non_null(t);
    unsigned it;
    double before, after, e0, e1;
    if (sscanf(e, "sampgen: lloyd %u iterations: min distance %lf -> %lf, energy %lf -> %lf", &it,
               &before, &after, &e0, &e1) != 5)
        fail_msg("report line: %s", e);
    assert_int_equal(it, 6);
    assert_true(e1 < e0);
    static double x[2 * N];
    char *p = t;
    for (int i = 0; i < 2 * N; i++)
        x[i] = strtod(p, &p);
    double m = INFINITY;
    for (int i = 0; i < N; i++)
        for (int j = 0; j < i; j++) {
            double s = 0;
            for (int q = 0; q < 2; q++) {
                double d = fabs(x[2 * i + q] - x[2 * j + q]);
                d = fmin(d, 1 - d);
                s += d * d;
            }
            m = fmin(m, s);
        }
    /* printed to 3 significant digits */
    assert_close(after, sqrt(m), 0.006 * sqrt(m));
    /* relaxation spreads the closest pair of a uniform set */
    assert_true(after > 2 * before);
    free(e);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(quiet_same_points),
        cmocka_unit_test(report_min_distance),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
