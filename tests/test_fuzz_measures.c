/* A deterministic sweep over every measure discrep offers, on tiny sets: n
 * = 1..8 (and 0, refused), d = 1..64, coordinates random, duplicated, and
 * on the boundary (0, 1 - 2^-53, exact dyadics).  Each result must be in its
 * documented range, the star search must stay between its bounds and equal
 * a brute force where one is cheap, and nothing may crash or take long
 * (the star searches answer a callback that stops them after a fixed
 * number of reports; run under SANITIZE=1 for memory errors).  The harness
 * that would have found the stack overflow of the star cover at d = 30. */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

enum { MAX_N = 8, MAX_D = 64 };

/* A small deterministic generator (xorshift64*), so that the sweep is the
 * same everywhere and independent of libc's rand(). */
static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static uint64_t next_u64(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return rng_state * 0x2545f4914f6cdd1du;
}

/* The boundary values a coordinate is drawn from in the special sets. */
static const double edge[] = {0.0, 0x1.fffffffffffffp-1, 0.5, 0.25, 0.75, 0.125, 0x1p-53,
                              0.375};

/* kind 0: random; 1: boundary values only; 2: one point repeated; 3:
 * random with every other point a copy of the previous one; 4: random
 * with some coordinates replaced by boundary values. */
static void make_set(double *x, size_t n, unsigned d, int kind)
{
    for (size_t i = 0; i < n; i++)
        for (unsigned k = 0; k < d; k++) {
            double r = (double)(next_u64() >> 11) * 0x1p-53;
            double e = edge[next_u64() % (sizeof edge / sizeof edge[0])];
            double *v = &x[i * d + k];
            switch (kind) {
            case 0: *v = r; break;
            case 1: *v = e; break;
            case 2: *v = i ? x[k] : r; break;
            case 3: *v = i % 2 ? x[(i - 1) * d + k] : r; break;
            default: *v = next_u64() % 3 == 0 ? e : r; break;
            }
        }
}

/* D* by every critical corner (a point's coordinate or 1 on each axis),
 * counted point by point; only where (n + 1)^d is small. */
static double brute_star(const double *x, size_t n, unsigned d)
{
    size_t m = n + 1, total = 1;
    for (unsigned k = 0; k < d; k++)
        total *= m;
    double best = 0, q[MAX_D];
    for (size_t c = 0; c < total; c++) {
        size_t r = c;
        double vol = 1;
        for (unsigned k = 0; k < d; k++, r /= m) {
            size_t id = r % m;
            q[k] = id == n ? 1.0 : x[id * d + k];
            vol *= q[k];
        }
        size_t open = 0, closed = 0;
        for (size_t i = 0; i < n; i++) {
            int o = 1, cl = 1;
            for (unsigned k = 0; k < d; k++) {
                o &= x[i * d + k] < q[k];
                cl &= x[i * d + k] <= q[k];
            }
            open += (size_t)o;
            closed += (size_t)cl;
        }
        best = fmax(best, fmax(vol - (double)open / (double)n, (double)closed / (double)n - vol));
    }
    return best;
}

static int brute_is_cheap(size_t n, unsigned d)
{
    double c = 1;
    for (unsigned k = 0; k < d; k++)
        c *= (double)(n + 1);
    return c * (double)n * d <= 2e5;
}

struct stopper { unsigned long k, calls; };

static int stop_after(void *ctx, double fraction)
{
    struct stopper *s = ctx;
    assert_true(fraction >= 0 && fraction <= 1);
    return ++s->calls >= s->k;
}

static void check_star(const double *x, size_t n, unsigned d, int deep_cover)
{
    double ref = brute_is_cheap(n, d) ? brute_star(x, n, d) : -1, v, lo, up;
    struct stopper st = {6, 0};   /* a few reports: the sweep stays short */
    struct smp_progress pr = {stop_after, &st};
    int rc = smp_star_discrepancy(x, n, d, &pr, &v);
    assert_true(rc == SMP_OK || rc == SMP_ERANGE);
    assert_true(v >= 0 && v <= 1);
    if (rc == SMP_OK && ref >= 0)
        assert_close(v, ref, 1e-15);
    if (rc == SMP_OK && ref < 0)
        ref = v;                    /* exact: the bounds below must bracket it */
    if (rc == SMP_ERANGE && ref < 0)
        ref = -1;
    assert_int_equal(smp_star_lower(x, n, d, 50, 3, &lo), SMP_OK);
    assert_true(lo >= 0 && lo <= 1);
    st.calls = 0;
    rc = smp_star_upper(x, n, d, 0.25, lo, &pr, &up);
    assert_true(rc == SMP_OK || rc == SMP_ERANGE);
    assert_true(up >= lo && up <= 1);
    if (ref >= 0) {
        assert_true(lo <= ref + 1e-15);
        assert_true(ref <= up);
        if (rc == SMP_OK)
            assert_true(up <= ref + 0.25 + 1e-12);
    }
    if (deep_cover) {   /* a fine cover: chains of ~d / delta boxes */
        struct stopper deep = {3000, 0};
        struct smp_progress dp = {stop_after, &deep};
        rc = smp_star_upper(x, n, d, 1.0 / 512, 0, &dp, &up);
        assert_true(rc == SMP_OK || rc == SMP_ERANGE);
        assert_true(up <= 1 && (ref < 0 || ref <= up));
    }
    st.calls = 0;
    rc = smp_star_bounds(x, n, d, 0.1, 40, 9, &pr, &lo, &up);
    assert_true(rc == SMP_OK || rc == SMP_ERANGE);
    assert_true(0 <= lo && lo <= up && up <= 1);
    if (ref >= 0)
        assert_true(lo <= ref + 1e-15 && ref <= up);
}

static void check_l2(const double *x, size_t n, unsigned d)
{
    for (int kind = 0; kind < SMP_L2_KIND_COUNT; kind++) {
        double sq[3] = {0};
        unsigned flags;
        for (int algo = 0; algo < 3; algo++) {
            int rc = smp_l2_discrepancy((enum smp_l2_kind)kind, x, n, d,
                                        (enum smp_l2_algorithm)algo, NULL, &sq[algo], &flags);
            if (algo == SMP_L2_SWEEP && !smp_l2_sweep_applies((enum smp_l2_kind)kind, d)) {
                assert_int_equal(rc, SMP_EINVAL);
                sq[algo] = sq[SMP_L2_PAIRS];
                continue;
            }
            assert_int_equal(rc, SMP_OK);
            assert_true(sq[algo] >= 0 && isfinite(sq[algo]));
        }
        /* the two algorithms agree (1e-12 of D relative: of D^2 about twice) */
        double scale = fmax(sq[SMP_L2_PAIRS], 1e-300);
        assert_true(fabs(sq[SMP_L2_SWEEP] - sq[SMP_L2_PAIRS]) <= 1e-10 * scale + 1e-300);
        assert_true(fabs(sq[SMP_L2_AUTO] - sq[SMP_L2_PAIRS]) <= 1e-10 * scale + 1e-300);
        if (kind == SMP_L2_STAR || kind == SMP_L2_DIAPHONY)   /* in [0, 1] */
            assert_true(sq[SMP_L2_PAIRS] <= 1 + 1e-12);
    }
}

/* Nearest-neighbour distances against the O(n^2) pairs. */
static void check_geometric(const double *x, size_t n, unsigned d)
{
    for (int torus = 0; torus < 2; torus++) {
        double mn, mean, bmin = INFINITY, bsum = 0;
        if (n < 2) {
            assert_int_equal(smp_nn_stats(x, n, d, torus, &mn, &mean), SMP_EINVAL);
            continue;
        }
        assert_int_equal(smp_nn_stats(x, n, d, torus, &mn, &mean), SMP_OK);
        for (size_t i = 0; i < n; i++) {
            double near = INFINITY;
            for (size_t j = 0; j < n; j++) {
                if (j == i)
                    continue;
                double s = 0;
                for (unsigned k = 0; k < d; k++) {
                    double t = fabs(x[i * d + k] - x[j * d + k]);
                    if (torus && t > 0.5)
                        t = 1 - t;
                    s += t * t;
                }
                near = fmin(near, sqrt(s));
            }
            bmin = fmin(bmin, near);
            bsum += near;
        }
        assert_close(mn, bmin, 1e-12);
        assert_close(mean, bsum / (double)n, 1e-12);
        assert_true(mn >= 0 && mn <= mean + 1e-15 && mean <= sqrt((double)d) + 1e-12);
    }
}

static void check_extreme(const double *x, size_t n, unsigned d)
{
    double v, star;
    int rc = smp_extreme_discrepancy(x, n, d, &v);
    if (d > 2) {
        assert_int_equal(rc, SMP_ENOTSUP);
        return;
    }
    assert_int_equal(rc, SMP_OK);
    assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &star), SMP_OK);
    assert_true(v >= star - 1e-15 && v <= 1);   /* anchored boxes are boxes */
}

static void every_measure_on_tiny_sets(void **state)
{
    (void)state;
    static const unsigned dims[] = {1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 30, 32, 40, 48, 56, 60, 64};
    static double x[MAX_N * MAX_D];
    size_t sets = 0;
    for (size_t t = 0; t < sizeof dims / sizeof dims[0]; t++) {
        unsigned d = dims[t];
        for (size_t n = 1; n <= MAX_N; n++)
            for (int kind = 0; kind < 5; kind++) {
                make_set(x, n, d, kind);
                for (size_t i = 0; i < n * d; i++)
                    assert_true(x[i] >= 0 && x[i] < 1);
                check_star(x, n, d, d >= 30 && n == MAX_N && kind == 0);
                check_l2(x, n, d);
                check_geometric(x, n, d);
                check_extreme(x, n, d);
                sets++;
            }
    }
    print_message("%zu sets\n", sets);
}

/* n = 0 (and d = 0) is refused by every measure, never read. */
static void empty_sets_are_refused(void **state)
{
    (void)state;
    double x[1] = {0.5}, v, w;
    unsigned flags;
    assert_int_equal(smp_star_discrepancy(x, 0, 2, NULL, &v), SMP_EINVAL);
    assert_int_equal(smp_star_discrepancy(x, 1, 0, NULL, &v), SMP_EINVAL);
    assert_int_equal(smp_star_lower(x, 0, 2, 10, 1, &v), SMP_EINVAL);
    assert_int_equal(smp_star_upper(x, 0, 2, 0.1, 0, NULL, &v), SMP_EINVAL);
    assert_int_equal(smp_star_bounds(x, 0, 2, 0.1, 10, 1, NULL, &v, &w), SMP_EINVAL);
    assert_int_equal(smp_extreme_discrepancy(x, 0, 1, &v), SMP_EINVAL);
    for (int kind = 0; kind < SMP_L2_KIND_COUNT; kind++)
        assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)kind, x, 0, 2, SMP_L2_AUTO, NULL,
                                            &v, &flags), SMP_EINVAL);
    assert_int_equal(smp_nn_stats(x, 0, 2, 0, &v, &w), SMP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_measure_on_tiny_sets),
        cmocka_unit_test(empty_sets_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
