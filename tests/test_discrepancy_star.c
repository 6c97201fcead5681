/* Star and extreme discrepancy against brute force written here (every
 * critical box enumerated and counted), closed forms, and the bounds. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"
#include "common/star_cost.h"

/* sup over anchored boxes: every upper corner with coordinates from the
 * points' and 1, both the open and the closed box, counted point by point. */
static double brute_star(const double *x, size_t n, unsigned d)
{
    size_t m = n + 1, total = 1;
    for (unsigned k = 0; k < d; k++)
        total *= m;
    double best = 0, q[8];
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
        best = fmax(best, fmax(vol - (double)open / n, (double)closed / n - vol));
    }
    return best;
}

/* Unanchored boxes: both corners from the coordinates, 0 and 1. */
static double brute_extreme(const double *x, size_t n, unsigned d)
{
    size_t m = n + 2, total = 1;
    for (unsigned k = 0; k < 2 * d; k++)
        total *= m;
    double best = 0;
    for (size_t c = 0; c < total; c++) {
        size_t r = c;
        double lo[2], hi[2], vol = 1;
        int ok = 1;
        for (unsigned k = 0; k < d; k++) {
            size_t a = r % m, b = (r / m) % m;
            r /= m * m;
            lo[k] = a == n ? 0.0 : a == n + 1 ? 1.0 : x[a * d + k];
            hi[k] = b == n ? 0.0 : b == n + 1 ? 1.0 : x[b * d + k];
            ok &= hi[k] >= lo[k];
            vol *= hi[k] - lo[k];
        }
        if (!ok) continue;
        size_t open = 0, closed = 0;
        for (size_t i = 0; i < n; i++) {
            int o = 1, cl = 1;
            for (unsigned k = 0; k < d; k++) {
                double t = x[i * d + k];
                o &= t > lo[k] && t < hi[k];
                cl &= t >= lo[k] && t <= hi[k];
            }
            open += (size_t)o;
            closed += (size_t)cl;
        }
        best = fmax(best, fmax(vol - (double)open / n, (double)closed / n - vol));
    }
    return best;
}

static double radical(unsigned base, size_t i)
{
    double r = 0, f = 1.0 / base;
    for (; i; i /= base, f /= base)
        r += f * (double)(i % base);
    return r;
}

/* kind 0: random; 1: on a coarse grid (ties, zeros and ones); 2: Hammersley. */
static void make_set(double *x, size_t n, unsigned d, int kind)
{
    static const unsigned primes[] = {2, 3, 5, 7, 11};
    for (size_t i = 0; i < n; i++)
        for (unsigned k = 0; k < d; k++)
            x[i * d + k] = kind == 0 ? rand() / (RAND_MAX + 1.0)
                         : kind == 1 ? (rand() % 5) / 4.0
                         : k == 0 ? (double)i / n : radical(primes[k - 1], i);
}


static int cmp_dbl(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* ---- Double-double brute force for d = 2 --------------------------------- */
/* An unevaluated sum hi + lo; the exact operations are Dekker's and
 * Knuth's (fma gives a product's rounding error exactly). */
struct dd { double hi, lo; };

static struct dd dd_two_sum(double a, double b)
{
    double s = a + b, bb = s - a, e = (a - (s - bb)) + (b - bb);
    return (struct dd){s, e};
}

/* a b - k / n to about 2^-100 relative: a b exact as hi + lo, k / n as its
 * quotient and the exact remainder k - q n over n. */
static struct dd dd_local(double a, double b, double k, double n, int open)
{
    double ph = a * b, pl = fma(a, b, -ph);
    double qh = k / n, ql = fma(-qh, n, k) / n;
    if (!open) {   /* k / n - a b */
        ph = -ph;
        pl = -pl;
        qh = -qh;
        ql = -ql;
    }
    struct dd h = dd_two_sum(ph, -qh);
    h.lo += pl - ql;
    return dd_two_sum(h.hi, h.lo);
}

static int dd_less(struct dd a, struct dd b)
{
    return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}

/* D* of a 2-D set over every critical corner (x_i or 1) x (y_j or 1), the
 * counts kept per y value as x grows: O(N^2), each value in double-double,
 * rounded once at the end. */
static double brute_star2_dd(const double *x, size_t n)
{
    double *xs = malloc((n + 1) * sizeof *xs), *ys = malloc((n + 1) * sizeof *ys);
    size_t *rank = malloc(n * sizeof *rank), *hlt = malloc((n + 1) * sizeof *hlt),
           *hle = malloc((n + 1) * sizeof *hle);
    assert_non_null(xs && ys && rank && hlt && hle);
    for (size_t i = 0; i < n; i++) {
        xs[i] = x[2 * i];
        ys[i] = x[2 * i + 1];
    }
    xs[n] = ys[n] = 1.0;
    qsort(xs, n + 1, sizeof *xs, cmp_dbl);
    qsort(ys, n + 1, sizeof *ys, cmp_dbl);
    size_t u = 0;   /* distinct y values */
    for (size_t i = 0; i <= n; i++)
        if (u == 0 || ys[i] != ys[u - 1])
            ys[u++] = ys[i];
    for (size_t i = 0; i < n; i++) {   /* y_i = ys[rank[i]], by linear search */
        rank[i] = 0;
        while (ys[rank[i]] != x[2 * i + 1])
            rank[i]++;
    }
    struct dd best = {0, 0};
    for (size_t ia = 0; ia <= n; ia++) {
        double a = xs[ia];
        if (ia > 0 && a == xs[ia - 1])
            continue;
        for (size_t j = 0; j < u; j++)
            hlt[j] = hle[j] = 0;
        for (size_t i = 0; i < n; i++) {
            hlt[rank[i]] += x[2 * i] < a;
            hle[rank[i]] += x[2 * i] <= a;
        }
        size_t below = 0, upto = 0;   /* #{x < a, y < ys[j]}, #{x <= a, y <= ys[j]} */
        for (size_t j = 0; j < u; j++) {
            upto += hle[j];
            struct dd o = dd_local(a, ys[j], (double)below, (double)n, 1);
            struct dd c = dd_local(a, ys[j], (double)upto, (double)n, 0);
            if (dd_less(best, o))
                best = o;
            if (dd_less(best, c))
                best = c;
            below += hlt[j];
        }
    }
    free(xs);
    free(ys);
    free(rank);
    free(hlt);
    free(hle);
    return best.hi + best.lo;
}

/* The 2-D value is the correctly rounded D* of the doubles given (within
 * half an ulp of the double-double brute force): Halton (2, 3) at N = 700
 * was 60 ulp off, the sweep's rounded lines N w b t - count. */
static void two_dimensional_is_correctly_rounded(void **state)
{
    (void)state;
    static double x[2 * 700];
    static const size_t sizes[] = {700, 300, 128, 57};
    for (int s = 0; s < 4; s++) {
        size_t n = sizes[s];
        for (size_t i = 0; i < n; i++) {
            x[2 * i] = radical(2, i);
            x[2 * i + 1] = radical(3, i);
        }
        double v, ref = brute_star2_dd(x, n);
        assert_int_equal(smp_star_discrepancy(x, n, 2, NULL, &v), SMP_OK);
        print_message("halton n = %zu: %.17g vs %.17g (%.0f ulp)\n", n, v, ref,
                      fabs(v - ref) / (nextafter(ref, 2) - ref));
        assert_double_eq(v, ref);
    }
}

static void exact_equals_brute_force(void **state)
{
    (void)state;
    static const size_t max_n[] = {0, 40, 30, 14, 8};
    double x[160];
    srand(17);
    for (int trial = 0; trial < 800; trial++) {
        unsigned d = 1 + (unsigned)trial % 4;
        size_t n = 1 + (size_t)rand() % max_n[d];
        make_set(x, n, d, trial / 4 % 3);
        double v;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        assert_close(v, brute_star(x, n, d), 1e-14);
    }
}

/* Scrambled Sobol' and Halton sets (Owen, random seeds), d = 1..4, and their
 * prefixes: the structured sets whose boxes tie and nest the most. */
static void low_discrepancy_sets_equal_brute_force(void **state)
{
    (void)state;
    static const size_t max_n[] = {0, 64, 48, 20, 11};
    static const char *const names[] = {"sobol", "halton"};
    double x[4 * 64];
    for (int trial = 0; trial < 48; trial++) {
        unsigned d = 1 + (unsigned)trial % 4;
        size_t n = max_n[d] - (size_t)(trial / 8) % 5;
        struct smp_sampler *sm = make_sampler(names[trial / 4 % 2], d, n, SMP_SCRAMBLE_OWEN,
                                              (uint64_t)trial + 1);
        assert_int_equal(smp_sampler_fill(sm, 0, n, x), SMP_OK);
        smp_sampler_free(sm);
        double v;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        assert_close(v, brute_star(x, n, d), 1e-14);
    }
}

/* d = 1: D* = 1/(2N) + max |x_(i) - (2i - 1)/(2N)| (Niederreiter 1992, Thm 2.6);
 * the centred grid reaches the minimum 1/(2N). */
/* d = 5, 6 on small sets (the brute force costs (N+1)^d N d), and
 * mid-sized 3-D and 4-D sets, where the cell decomposition goes deep. */
static void higher_dimensions_equal_brute_force(void **state)
{
    (void)state;
    static double x[6 * 60];
    srand(41);
    for (int trial = 0; trial < 24; trial++) {
        unsigned d = 5 + (unsigned)trial % 2;
        size_t n = 1 + (size_t)rand() % (d == 5 ? 9 : 6);
        make_set(x, n, d, trial / 2 % 2);
        double v;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        assert_close(v, brute_star(x, n, d), 1e-14);
    }
    for (int trial = 0; trial < 6; trial++) {
        unsigned d = 3 + (unsigned)trial % 2;
        size_t n = d == 3 ? 60 : 22;
        make_set(x, n, d, trial / 2 % 3);
        double v;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        assert_close(v, brute_star(x, n, d), 1e-14);
    }
}

static void one_dimensional_closed_form(void **state)
{
    (void)state;
    double x[1000];
    for (size_t i = 0; i < 1000; i++)
        x[i] = (2.0 * (double)i + 1) / 2000.0;
    double v;
    assert_int_equal(smp_star_discrepancy(x, 1000, 1, NULL, &v), SMP_OK);
    assert_close(v, 1.0 / 2000, 1e-16);
    for (size_t i = 0; i < 1000; i++)
        x[i] = (double)i / 1000;             /* the left ends: 1/N */
    assert_int_equal(smp_star_discrepancy(x, 1000, 1, NULL, &v), SMP_OK);
    assert_close(v, 1.0 / 1000, 1e-16);
}

/* A large 2-D set against the O(N^2)-corner count written here, sampled:
 * every value the brute force finds is at most the exact one, and the exact
 * one equals the brute force over all corners for a mid-sized set. */
static void two_dimensional_mid_size(void **state)
{
    (void)state;
    static double x[2 * 150];
    srand(3);
    make_set(x, 150, 2, 0);
    double v;
    assert_int_equal(smp_star_discrepancy(x, 150, 2, NULL, &v), SMP_OK);
    assert_close(v, brute_star(x, 150, 2), 1e-14);
    make_set(x, 128, 2, 2);
    assert_int_equal(smp_star_discrepancy(x, 128, 2, NULL, &v), SMP_OK);
    assert_close(v, brute_star(x, 128, 2), 1e-14);
}

/* d = 2..6: lower <= exact <= upper <= exact + delta on random, gridded
 * and Hammersley sets, for a coarse and a fine delta (the cover grows like
 * delta^-d: finer in low dimension). */
static void bounds_bracket_the_exact_value(void **state)
{
    (void)state;
    static double x[6 * 120];
    static const size_t max_n[] = {0, 0, 120, 80, 40, 20, 12};
    static const double fine[] = {0, 0, 0.02, 0.04, 0.08, 0.15, 0.25};
    srand(23);
    for (int trial = 0; trial < 60; trial++) {
        unsigned d = 2 + (unsigned)trial % 5;
        size_t n = 1 + (size_t)rand() % max_n[d];
        make_set(x, n, d, trial / 5 % 3);
        double v, lo, hi;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        for (int k = 0; k < 2; k++) {
            double delta = k ? fine[d] : 0.4;
            assert_int_equal(smp_star_bounds(x, n, d, delta, 300, (uint64_t)trial, NULL, &lo, &hi),
                             SMP_OK);
            assert_true(lo <= v);
            assert_true(v <= hi);
            assert_true(hi <= v + delta + 1e-12);
            assert_true(lo > 0);
        }
    }
}

/* The bracket closes as delta falls: upper - exact <= delta at every delta,
 * and the summed gap over the sets falls with it (d = 2..4, Hammersley and
 * random sets of 30 points; delta = 0.01 in d = 2 only). */
static void bounds_shrink_with_delta(void **state)
{
    (void)state;
    static double x[4 * 30];
    static const double deltas[] = {0.4, 0.2, 0.1, 0.01};
    double gap[4] = {0};
    srand(5);
    for (int trial = 0; trial < 6; trial++) {
        unsigned d = 2 + (unsigned)trial % 3;
        make_set(x, 30, d, trial < 3 ? 2 : 0);
        double v, lo, hi;
        assert_int_equal(smp_star_discrepancy(x, 30, d, NULL, &v), SMP_OK);
        assert_int_equal(smp_star_lower(x, 30, d, 2000, 9, &lo), SMP_OK);
        assert_true(lo <= v);
        for (int k = 0; k < 4; k++) {
            if (d > 2 && k == 3)
                continue;
            assert_int_equal(smp_star_upper(x, 30, d, deltas[k], 0, NULL, &hi), SMP_OK);
            assert_true(v <= hi && hi <= v + deltas[k] + 1e-12);
            gap[k] += hi - lo;
        }
    }
    assert_true(gap[1] < gap[0] && gap[2] < gap[1]);
}

/* Threshold accepting finds the exact value on most small sets (GWW report
 * it "frequently"): here at least 3 of 4, never above it. */
static void threshold_accepting_finds_the_maximum(void **state)
{
    (void)state;
    static double x[4 * 16];
    int hits = 0, trials = 40;
    srand(13);
    for (int trial = 0; trial < trials; trial++) {
        unsigned d = 2 + (unsigned)trial % 3;
        size_t n = 4 + (size_t)rand() % 12;
        make_set(x, n, d, trial % 2 ? 0 : 2);
        double v, lo;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        assert_int_equal(smp_star_lower(x, n, d, 3000, (uint64_t)trial, &lo), SMP_OK);
        assert_true(lo <= v);
        hits += lo >= v - 1e-14;
    }
    print_message("threshold accepting: %d of %d exact\n", hits, trials);
    assert_true(4 * hits >= 3 * trials);
}

static int stop_at_once(void *ctx, double fraction)
{
    (void)ctx;
    (void)fraction;
    return 1;
}

/* A progress callback that says stop stops the exact search and the cover. */
static void progress_stops_the_work(void **state)
{
    (void)state;
    static double x[5 * 300];
    struct smp_progress stop = {stop_at_once, NULL};
    double v;
    srand(2);
    for (unsigned d = 3; d <= 5; d++) {
        make_set(x, 300, d, 0);
        assert_int_equal(smp_star_discrepancy(x, 300, d, &stop, &v), SMP_ERANGE);
    }
    assert_int_equal(smp_star_upper(x, 300, 5, 0.01, 0, &stop, &v), SMP_ERANGE);
    assert_int_equal(smp_star_upper(x, 10, 5, 0.0, 0, NULL, &v), SMP_EINVAL);
    assert_int_equal(smp_star_lower(x, 10, 5, 0, 1, &v), SMP_EINVAL);
}


/* Says stop at its k-th call and counts every call, so that a test can see
 * that the work stopped there (no call after the k-th). */
struct stop_after { unsigned long k, calls; };

static int stop_after_k(void *ctx, double fraction)
{
    struct stop_after *s = ctx;
    assert_true(fraction >= 0 && fraction <= 1);
    return ++s->calls >= s->k;
}

/* d = 30..60 with a fine delta: the cover's chains are some d / delta boxes
 * long, which a recursion took 50,000 frames deep (SIGSEGV on an 8 MiB
 * stack).  Stopped after k reports (the full cover is out of reach), it
 * returns SMP_ERANGE with an upper bound: >= the exact value, <= 1. */
static void upper_in_high_dimensions(void **state)
{
    (void)state;
    static double x[8 * 60];
    static const unsigned dims[] = {30, 40, 56, 60};
    srand(41);
    for (int t = 0; t < 4; t++) {
        unsigned d = dims[t];
        size_t n = t == 0 ? 4 : 8;
        make_set(x, n, d, 0);
        double v, up;
        assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
        struct stop_after st = {3000, 0};
        struct smp_progress pr = {stop_after_k, &st};
        int rc = smp_star_upper(x, n, d, 1.0 / 512, 0, &pr, &up);
        assert_int_equal(rc, SMP_ERANGE);
        assert_int_equal(st.calls, st.k);
        assert_true(v <= up && up <= 1);
    }
}

/* Every phase answers to the progress callback: stopped at its k-th call
 * (k = 1, 2, 3, 5, 8, ...), the exact search, the cover and both bounds
 * return at once (no further call), with what they promise: the exact
 * search a value <= D* (the best box seen), the cover an upper bound >=
 * D*, the bounds a bracket; D* from the brute force. */
static void every_phase_stops_at_once(void **state)
{
    (void)state;
    static double x[70 * 6];
    srand(43);
    for (int trial = 0; trial < 24; trial++) {
        unsigned d = trial < 18 ? 2 + (unsigned)trial % 4 : 66 + (unsigned)trial % 2;
        size_t n = d >= 66 ? 3 : d == 2 ? 40 : d == 3 ? 20 : d == 4 ? 10 : 6;
        make_set(x, n, d, d >= 66 ? trial % 2 : trial % 3);   /* Hammersley: d <= 6 */
        double ref = d <= 5 ? brute_star(x, n, d) : -1, v;
        if (d >= 66)
            assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &ref), SMP_OK);
        for (unsigned long k = 1; k < 400; k += k / 2 + 1) {
            struct stop_after st = {k, 0};
            struct smp_progress pr = {stop_after_k, &st};
            int rc = smp_star_discrepancy(x, n, d, &pr, &v);
            assert_true(rc == SMP_OK || rc == SMP_ERANGE);
            if (!(rc == SMP_OK ? st.calls < k : st.calls == k)) print_message("d=%u n=%zu k=%lu calls=%lu rc=%d\n", d, n, k, st.calls, rc);
            assert_true(rc == SMP_OK ? st.calls < k : st.calls == k);
            if (rc == SMP_OK)
                assert_close(v, ref, 1e-14);
            else
                assert_true(v <= ref + 1e-14);
            if (d >= 66)
                continue;
            double lo, up;
            st.calls = 0;
            double delta = d <= 3 ? 0.05 : 0.2;   /* the cover grows like delta^-d */
            rc = smp_star_upper(x, n, d, delta, 0, &pr, &up);
            assert_true(rc == SMP_OK || rc == SMP_ERANGE);
            assert_true(rc == SMP_OK ? st.calls < k : st.calls == k);
            assert_true(ref <= up && up <= 1);
            if (rc == SMP_OK)
                assert_true(up <= ref + delta + 1e-12);
            st.calls = 0;
            rc = smp_star_bounds(x, n, d, delta, 200, 7, &pr, &lo, &up);
            assert_true(rc == SMP_OK || rc == SMP_ERANGE);
            assert_true(st.calls <= k);
            assert_true(lo <= ref && ref <= up && up <= 1);
        }
    }
}

static void extreme_equals_brute_force(void **state)
{
    (void)state;
    double x[40];
    srand(29);
    for (int trial = 0; trial < 150; trial++) {
        unsigned d = 1 + (unsigned)trial % 2;
        size_t n = 1 + (size_t)rand() % (d == 1 ? 20 : 8);
        make_set(x, n, d, trial / 2 % 3);
        double v;
        assert_int_equal(smp_extreme_discrepancy(x, n, d, &v), SMP_OK);
        assert_close(v, brute_extreme(x, n, d), 1e-14);
    }
    double v;
    assert_int_equal(smp_extreme_discrepancy(x, 2, 3, &v), SMP_ENOTSUP);
}

/* n copies of one point: the extreme discrepancy is 1 (a box shrunk onto
 * the point), never above it; the sum j/N - i/N + 1/N rounded past 1 for
 * 30 copies before (found by test_stress_discrepancy). */
static void extreme_of_duplicates_is_at_most_one(void **state)
{
    (void)state;
    static const double at[] = { 0.0, 0.3, 0.5, 0x1.fffffffffffffp-1 };
    double x[2 * 40];
    for (size_t t = 0; t < 4; t++)
        for (unsigned d = 1; d <= 2; d++) {
            for (int k = 0; k < 80; k++)
                x[k] = at[t];
            for (size_t n = 1; n <= 40; n++) {
                double v;
                assert_int_equal(smp_extreme_discrepancy(x, n, d, &v), SMP_OK);
                assert_true(v <= 1.0);
                assert_close(v, 1.0, 2.3e-16);
            }
        }
}

/* n copies of the origin: the closed box [0,0] holds all of them in volume
 * 0, D* = 1 exactly.  The 2-D solve (d = 2, 3) added 1/N per point and
 * reached 1 + 2^-51 at 21 copies before (found by test_stress_discrepancy). */
static void star_of_duplicates_is_exactly_one(void **state)
{
    (void)state;
    double x[3 * 100] = { 0 };
    for (unsigned d = 1; d <= 3; d++)
        for (size_t n = 1; n <= 100; n++) {
            double v;
            assert_int_equal(smp_star_discrepancy(x, n, d, NULL, &v), SMP_OK);
            assert_double_eq(v, 1.0);
        }
}

/* discrep's run-time model goes through its fitted points: the measured
 * seconds of smp_discrepancy(3)'s table (N = 3000 at d = 3: 3.85 s, ...;
 * the model's N counts two more points) and grows with N. */
static void star_cost_model_fits_its_table(void **state)
{
    (void)state;
    static const struct { unsigned d; size_t n; double t; } fit[] = {
        {3, 3000, 3.85}, {4, 1000, 8.55}, {5, 300, 1.69}, {6, 300, 9.72}, {7, 100, 0.43}, {8, 100, 1.13}};
    for (size_t k = 0; k < sizeof fit / sizeof *fit; k++)
        assert_rel(star_cost_seconds(fit[k].n - 2, fit[k].d), fit[k].t, 1e-12);
    for (unsigned d = 1; d <= 12; d++)
        for (size_t n = 10; n < 100000; n *= 10)
            assert_true(star_cost_seconds(n, d) < star_cost_seconds(2 * n, d));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_equals_brute_force),
        cmocka_unit_test(higher_dimensions_equal_brute_force),
        cmocka_unit_test(low_discrepancy_sets_equal_brute_force),
        cmocka_unit_test(one_dimensional_closed_form),
        cmocka_unit_test(two_dimensional_mid_size),
        cmocka_unit_test(two_dimensional_is_correctly_rounded),
        cmocka_unit_test(bounds_bracket_the_exact_value),
        cmocka_unit_test(bounds_shrink_with_delta),
        cmocka_unit_test(threshold_accepting_finds_the_maximum),
        cmocka_unit_test(progress_stops_the_work),
        cmocka_unit_test(upper_in_high_dimensions),
        cmocka_unit_test(every_phase_stops_at_once),
        cmocka_unit_test(extreme_equals_brute_force),
        cmocka_unit_test(extreme_of_duplicates_is_at_most_one),
        cmocka_unit_test(star_of_duplicates_is_exactly_one),
        cmocka_unit_test(star_cost_model_fits_its_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
