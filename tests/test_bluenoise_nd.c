/* poisson, bridson and bestcandidate in 3 to 8 dimensions (nd_disk.c).
 * Truth: the minimum distance by brute force over every pair (toroidal
 * per-axis images on the torus), the count asked for, the same bits for
 * the same seed, d = 9 refused, a grid past its limit refused before any
 * work; bestcandidate against Mitchell's rule written out here with the
 * test's own generator (the mean nearest distance of the late points over
 * seeds), which a sampler drawing k instead of k i candidates misses by far.
 * Maximality is not claimed in N-D (nd_disk.c says why), so not tested. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"

static double pair_d2(const double *a, const double *b, unsigned d, int torus)
{
    double s = 0;
    for (unsigned k = 0; k < d; k++) {
        double t = fabs(a[k] - b[k]);
        if (torus)
            t = fmin(t, 1 - t);
        s += t * t;
    }
    return s;
}

static double *make(const char *name, unsigned d, uint64_t n, double r, int torus, uint64_t seed,
                    uint64_t *count, int *rc)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = d;
    p.n = n;
    p.radius = r;
    p.torus = torus;
    p.seed = seed;
    smp_sampler *s;
    *rc = smp_sampler_create(name, &p, &s);
    if (*rc != SMP_OK)
        return NULL;
    *count = smp_sampler_count(s);
    double *pts = malloc(*count * d * sizeof *pts);
    assert_non_null(pts);
    for (uint64_t i = 0; i < *count; i++)
        for (unsigned k = 0; k < d; k++)
            pts[i * d + k] = smp_sampler_value(s, i, k);
    smp_sampler_free(s);
    return pts;
}

static double min_pair(const double *pts, uint64_t n, unsigned d, int torus)
{
    double m = 1e300;
    for (uint64_t i = 0; i < n; i++)
        for (uint64_t j = i + 1; j < n; j++)
            m = fmin(m, pair_d2(pts + i * d, pts + j * d, d, torus));
    return sqrt(m);
}

/* Every pair at least 2r apart, every coordinate in [0,1), d = 3..8, both
 * samplers, square and torus, with a radius and with one derived from N. */
static void test_min_distance(void **state)
{
    (void)state;
    static const char *names[] = { "poisson", "bridson" };
    for (unsigned d = 3; d <= 8; d++)
        for (int f = 0; f < 2; f++)
            for (int torus = 0; torus < 2; torus++) {
                uint64_t count;
                int rc;
                /* a radius: as many as fit (n = 0) */
                /* about 10^3 points: N V_d r^d = 0.1 */
                static const double radius[9] = { 0, 0, 0, 0.029, 0.067, 0.114, 0.16, 0.197, 0.23 };
                double r = radius[d];
                double *pts = make(names[f], d, 0, r, torus, 7 + d, &count, &rc);
                assert_int_equal(rc, SMP_OK);
                assert_true(count > 50);
                for (uint64_t i = 0; i < count * d; i++)
                    assert_unit(pts[i]);
                double m = min_pair(pts, count, d, torus);
                if (!(m >= 2 * r))
                    fail_msg("%s d=%u torus=%d: min distance %.17g < 2r = %.17g", names[f], d, torus,
                             m, 2 * r);
                free(pts);
                /* derived from N: exactly N points, the distance is 2r of
                 * whatever radius was settled on, so only "positive and
                 * not absurdly small" here, against the N-ball bound */
                pts = make(names[f], d, 300, 0, torus, 3, &count, &rc);
                assert_int_equal(rc, SMP_OK);
                assert_int_equal(count, 300);
                m = min_pair(pts, count, d, torus);
                assert_true(m > 0.3 * pow(1.0 / 300, 1.0 / d));
                free(pts);
            }
}

/* Bridson grows the whole cube and fills it far denser than dart throwing
 * stopped at N: a maximal-ish set at r has at least the points of a
 * covering by balls of radius 2r (each point of the cube within 2r of a
 * point when maximal; with K tries, nearly so).  Checked: the count is at
 * least half the covering bound 1 / (V_d (2r)^d) in 3-D. */
static void test_bridson_dense(void **state)
{
    (void)state;
    uint64_t count;
    int rc;
    double r = 0.03;
    double *pts = make("bridson", 3, 0, r, 1, 11, &count, &rc);
    assert_int_equal(rc, SMP_OK);
    double cover = 1 / (4.18879020478639098 * pow(2 * r, 3));
    assert_true((double)count > 0.5 * cover);
    free(pts);
}

static void test_determinism(void **state)
{
    (void)state;
    static const char *names[] = { "poisson", "bridson", "bestcandidate" };
    for (int f = 0; f < 3; f++)
        for (unsigned d = 3; d <= 8; d += 5) {
            uint64_t c1, c2, c3;
            int rc;
            double *a = make(names[f], d, 120, 0, 1, 5, &c1, &rc);
            assert_int_equal(rc, SMP_OK);
            double *b = make(names[f], d, 120, 0, 1, 5, &c2, &rc);
            double *c = make(names[f], d, 120, 0, 1, 6, &c3, &rc);
            assert_int_equal(c1, c2);
            assert_memory_equal(a, b, c1 * d * sizeof *a);
            assert_memory_not_equal(a, c, c1 * d * sizeof *a);
            free(a);
            free(b);
            free(c);
        }
}

static void test_refused(void **state)
{
    (void)state;
    static const char *names[] = { "poisson", "bridson", "bestcandidate" };
    for (int f = 0; f < 3; f++) {
        uint64_t count;
        int rc;
        assert_null(make(names[f], 9, 100, 0, 1, 1, &count, &rc));
        assert_int_equal(rc, SMP_ERANGE);
    }
    /* a grid past 1024 cells a side: the limit error, before any work */
    uint64_t count;
    int rc;
    assert_null(make("poisson", 3, 0, 1e-4, 0, 1, &count, &rc));
    assert_int_equal(rc, SMP_ERANGE);
    assert_null(make("bridson", 4, 0, 1e-4, 1, 1, &count, &rc));
    assert_int_equal(rc, SMP_ERANGE);
}

/* ---- bestcandidate against Mitchell's rule written out ----------------- */

static uint64_t sm_state;

static double sm_unit(void)
{
    uint64_t z = (sm_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}

/* The nearest distance of point i to points 0..i-1, averaged over the
 * points n/2..n-1. */
static double late_mean(const double *pts, uint64_t n, unsigned d)
{
    double s = 0;
    for (uint64_t i = n / 2; i < n; i++) {
        double m = 1e300;
        for (uint64_t j = 0; j < i; j++)
            m = fmin(m, pair_d2(pts + i * d, pts + j * d, d, 1));
        s += sqrt(m);
    }
    return s / (double)(n - n / 2);
}

static double brute_mitchell(uint64_t n, unsigned d, uint64_t k, double *pts)
{
    double x[8];
    for (uint64_t i = 0; i < n; i++) {
        double best = -1;
        for (uint64_t c = 0; c < (i ? k * i : 1); c++) {
            for (unsigned q = 0; q < d; q++)
                x[q] = sm_unit();
            double m = 1e300;
            for (uint64_t j = 0; j < i; j++)
                m = fmin(m, pair_d2(x, pts + j * d, d, 1));
            if (m > best) {
                best = m;
                for (unsigned q = 0; q < d; q++)
                    pts[i * d + q] = x[q];
            }
        }
    }
    return late_mean(pts, n, d);
}

static void test_bestcandidate(void **state)
{
    (void)state;
    enum { N = 80, SEEDS = 24 };
    for (unsigned d = 3; d <= 5; d += 2) {
        double lib = 0, ref = 0, few = 0, *buf = malloc(N * d * sizeof *buf);
        sm_state = 12345 + d;
        for (int s = 0; s < SEEDS; s++) {
            uint64_t count;
            int rc;
            double *pts = make("bestcandidate", d, N, 0, 0, (uint64_t)s, &count, &rc);
            assert_int_equal(rc, SMP_OK);
            assert_int_equal(count, N);
            lib += late_mean(pts, N, d) / SEEDS;
            free(pts);
            ref += brute_mitchell(N, d, 10, buf) / SEEDS;
            /* k (not k i) candidates per point: the sampler this must
             * tell apart */
            sm_state += 99;
            double x[8];
            for (uint64_t i = 0; i < N; i++) {
                double best = -1;
                for (int c = 0; c < 10; c++) {
                    for (unsigned q = 0; q < d; q++)
                        x[q] = sm_unit();
                    double m = 1e300;
                    for (uint64_t j = 0; j < i; j++)
                        m = fmin(m, pair_d2(x, buf + j * d, d, 1));
                    if (m > best) {
                        best = m;
                        for (unsigned q = 0; q < d; q++)
                            buf[i * d + q] = x[q];
                    }
                }
            }
            few += late_mean(buf, N, d) / SEEDS;
        }
        free(buf);
        /* the mean over 24 x 40 points: a relative spread of about 1% */
        if (fabs(lib - ref) > 0.04 * ref)
            fail_msg("d=%u: library %.5f, Mitchell's rule %.5f", d, lib, ref);
        assert_true(fabs(few - ref) > 0.08 * ref);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_min_distance),
        cmocka_unit_test(test_bridson_dense),
        cmocka_unit_test(test_determinism),
        cmocka_unit_test(test_refused),
        cmocka_unit_test(test_bestcandidate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
