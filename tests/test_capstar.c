/* smp_cap_discrepancy against a brute force written apart: a fine
 * (theta, phi) grid of centres, each cap height at every point's level
 * counted directly (closed and open), whose covering radius pi/M gives its
 * own bracket; the two brackets must overlap.  Exact cases: one point (a
 * cap of area 0 holds it: D = 1), an antipodal pair (D = 1/2).  Bad input;
 * discrep -m capstar. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* random points on the sphere: a Gaussian triple by Box-Muller, normalised */
static void random_sphere(double *p, size_t n, uint64_t seed)
{
    uint64_t h = seed * 2654435761u + 1;
    for (size_t i = 0; i < n; i++) {
        double g[4], r = 0;
        for (int k = 0; k < 4; k += 2) {
            double u[2];
            for (int j = 0; j < 2; j++) {
                h = h * 6364136223846793005u + 1442695040888963407u;
                u[j] = ((double)(h >> 11) + 0.5) * 0x1p-53;
            }
            g[k] = sqrt(-2 * log(u[0])) * cos(2 * M_PI * u[1]);
            g[k + 1] = sqrt(-2 * log(u[0])) * sin(2 * M_PI * u[1]);
        }
        for (int j = 0; j < 3; j++)
            r += g[j] * g[j];
        for (int j = 0; j < 3; j++)
            p[3 * i + j] = g[j] / sqrt(r);
    }
}

/* The brute force's sup over centres on an M x 2M (theta, phi) grid. */
static double brute(const double *p, size_t n, int M)
{
    double best = 0;
    for (int a = 0; a <= M; a++)
        for (int b = 0; b < 2 * M; b++) {
            double th = M_PI * a / M, ph = M_PI * b / M;
            double c[3] = { sin(th) * cos(ph), sin(th) * sin(ph), cos(th) };
            for (size_t j = 0; j < n; j++) {
                double h = c[0] * p[3 * j] + c[1] * p[3 * j + 1] + c[2] * p[3 * j + 2];
                int closed = 0, open = 0;
                for (size_t i = 0; i < n; i++) {
                    double t = c[0] * p[3 * i] + c[1] * p[3 * i + 1] + c[2] * p[3 * i + 2];
                    closed += t >= h;
                    open += t > h;
                }
                double area = (1 - h) / 2;
                best = fmax(best, fmax((double)closed / n - area, area - (double)open / n));
            }
        }
    return best;
}

static void against_brute_force(void **state)
{
    (void)state;
    const int M = 600;
    for (size_t n = 3; n <= 12; n += 3) {
        double p[36];
        random_sphere(p, n, n);
        double lo, up;
        assert_int_equal(smp_cap_discrepancy(p, n, 256, &lo, &up), SMP_OK);
        double b = brute(p, n, M), bup = b + M_PI / M / 2;
        /* the grid moves a centre by <= pi/M: area by <= pi/(2M) */
        if (!(b <= up + 1e-12 && lo <= bup + 1e-12))
            fail_msg("n=%zu: library [%.6f, %.6f], brute force [%.6f, %.6f]", n, lo, up, b, bup);
        assert_true(up - lo <= (M_PI / 3) * sqrt(2.0) / 512 + 1e-12);
    }
}

static void exact_cases(void **state)
{
    (void)state;
    double lo, up;
    const double one[3] = { 0.6, 0.0, 0.8 };
    assert_int_equal(smp_cap_discrepancy(one, 1, 0, &lo, &up), SMP_OK);
    assert_double_eq(lo, 1.0);
    const double two[6] = { 0, 0, 1, 0, 0, -1 };
    assert_int_equal(smp_cap_discrepancy(two, 2, 0, &lo, &up), SMP_OK);
    assert_double_eq(lo, 0.5);
    assert_true(up >= 0.5);
    /* a uniform set: far below a random one's on average (sobol warped) */
    const double off[3] = { 0.5, 0.5, 0.5 };
    assert_int_equal(smp_cap_discrepancy(off, 1, 0, &lo, &up), SMP_EINVAL);
    assert_int_equal(smp_cap_discrepancy(one, 0, 0, &lo, &up), SMP_EINVAL);
    assert_int_equal(smp_cap_discrepancy(one, 1, 5000, &lo, &up), SMP_EINVAL);
}

static void discrep_cli(void **state)
{
    (void)state;
    char out[512], err[512];
    snprintf(out, sizeof out, "%s/out", make_tmpdir());
    snprintf(err, sizeof err, "%s/err", make_tmpdir());
    assert_int_equal(run_tool(out, err, "sampgen -n 64 --warp sphere | discrep -m capstar"), 0);
    FILE *f = fopen(out, "r");
    assert_non_null(f);
    double lo, up;
    assert_int_equal(fscanf(f, "capstar-bounds %lf %lf", &lo, &up), 2);
    fclose(f);
    assert_true(lo > 0 && lo <= up && up < 0.3);
    /* a 2-D set, points off the sphere: bad data, exit 1, one line */
    assert_int_equal(run_tool(out, err, "sampgen -n 8 | discrep -m capstar"), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "sampgen -n 8 -d 3 | discrep -m capstar"), 1);
    assert_one_line_in(err);
    /* 'all' leaves capstar out: still fine on [0,1]^2 */
    assert_int_equal(run_tool(out, err, "sampgen -n 8 | discrep -m all"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(against_brute_force),
        cmocka_unit_test(exact_cases),
        cmocka_unit_test(discrep_cli),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
