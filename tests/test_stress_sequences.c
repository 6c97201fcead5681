/* Stress tests of the random-access samplers at the top of their index range
 * (issue #8): every registry sequence near 2^32, 2^52, 2^63 and 2^64 - 1,
 * every accepted randomization with seed 0 and seed 2^64 - 1; the documented
 * SMP_ERANGE at and just past each limit; nets and strata of aligned blocks
 * up there; radical inverses and Hammersley's first coordinate against exact
 * integer arithmetic; Sobol' in all 21201 dimensions and Halton in 1000.
 * The existing tests (test_seq_*.c, test_strat_*.c) cover the low indices. */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

typedef unsigned __int128 u128;

static const uint64_t seeds[] = { 0, UINT64_MAX };
#define NSEEDS (sizeof seeds / sizeof seeds[0])

/* The indices asked about, clipped to each sampler's limit by the caller. */
static const uint64_t far_indices[] = {
    (UINT64_C(1) << 32) - 1, UINT64_C(1) << 32, (UINT64_C(1) << 32) + 1,
    (UINT64_C(1) << 52) - 1, UINT64_C(1) << 52, (UINT64_C(1) << 53) + 1,
    (UINT64_C(1) << 63) - 1, UINT64_C(1) << 63, UINT64_MAX - 1, UINT64_MAX,
};

/* fill() over [i - 3, i + 3] where that lies below the limit, refused with
 * SMP_ERANGE where it reaches the limit; value() equal to fill() inside. */
static void check_around(const smp_sampler *s, unsigned d, uint64_t i)
{
    uint64_t count = smp_sampler_count(s);
    double buf[7 * 4];
    uint64_t st = i >= 3 ? i - 3 : 0;
    int rc = smp_sampler_fill(s, st, 7, buf);
    if (st >= count || count - st < 7) {
        assert_int_equal(rc, SMP_ERANGE);
        return;
    }
    assert_int_equal(rc, SMP_OK);
    for (unsigned k = 0; k < 7 * d; k++) {
        assert_unit(buf[k]);
        assert_double_eq(buf[k], smp_sampler_value(s, st + k / d, k % d));
    }
}

/* At the limit: the last index is served, the limit itself and any range
 * reaching past it are refused (never wrapped); creation refuses N and d
 * past theirs. */
static void check_limit(const smp_sampler *s, const struct smp_sampler_info *in, unsigned d)
{
    uint64_t count = smp_sampler_count(s);
    double buf[2 * 4];
    assert_true(count == in->max_n);
    assert_int_equal(smp_sampler_fill(s, count - 1, 1, buf), SMP_OK);
    for (unsigned k = 0; k < d; k++)
        assert_unit(buf[k]);
    assert_int_equal(smp_sampler_fill(s, count, 1, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, count - 1, 2, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, UINT64_MAX, 1, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, 1, UINT64_MAX, buf), SMP_ERANGE);
}

static void check_creation_limits(const struct smp_sampler_info *in)
{
    struct smp_params p;
    smp_sampler *s;
    smp_params_default(&p);
    p.dims = in->max_dims + 1;
    p.n = 16;
    assert_int_equal(smp_sampler_create(in->name, &p, &s), SMP_ERANGE);
    assert_null(s);
    if (in->needs_n && in->max_n < UINT64_MAX) {
        p.dims = 1;
        p.n = in->max_n + 1;
        assert_int_equal(smp_sampler_create(in->name, &p, &s), SMP_ERANGE);
        assert_null(s);
    }
}

static void every_sequence_at_the_top_of_its_range(void **state)
{
    (void)state;
    for (size_t f = 0; f < smp_sampler_list_count(); f++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(f);
        if (in->kind != SMP_KIND_SEQUENCE)
            continue;
        check_creation_limits(in);
        unsigned d = in->max_dims < 4 ? in->max_dims : 4;
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;
            for (size_t k = 0; k < NSEEDS; k++) {
                smp_sampler *s = make_sampler(in->name, d, in->needs_n ? in->max_n : 0, sc, seeds[k]);
                for (size_t t = 0; t < sizeof far_indices / sizeof far_indices[0]; t++)
                    check_around(s, d, far_indices[t]);
                check_limit(s, in, d);
                smp_sampler_free(s);
            }
        }
    }
}

/* Samplers documented to read i >= N as i mod N do so up to 2^64 - 1. */
static void stratified_indices_past_n_are_mod_n(void **state)
{
    (void)state;
    static const char *const names[] = { "grid", "jitter", "nrooks", "cmj", "hexjitter" };
    static const uint64_t ns[] = { 7, 1000, UINT64_C(1) << 32, (UINT64_C(1) << 40) - 3 };
    for (size_t f = 0; f < sizeof names / sizeof names[0]; f++)
        for (size_t t = 0; t < sizeof ns / sizeof ns[0]; t++) {
            uint64_t n = ns[t] < smp_sampler_find(names[f])->max_n ? ns[t] : smp_sampler_find(names[f])->max_n;
            smp_sampler *s = make_sampler(names[f], 2, n, 0, UINT64_MAX);
            static const uint64_t idx[] = { UINT64_MAX, UINT64_MAX - 1, UINT64_C(1) << 63,
                                            (UINT64_C(1) << 52) + 5 };
            for (size_t k = 0; k < sizeof idx / sizeof idx[0]; k++)
                for (unsigned j = 0; j < 2; j++)
                    assert_double_eq(smp_sampler_value(s, idx[k], j), smp_sampler_value(s, idx[k] % n, j));
            smp_sampler_free(s);
        }
}

/* ---- Nets of aligned blocks near the top -------------------------------- */

/* n values x[i*stride] in [0,1): one in each [k/n, (k+1)/n).  For n not a
 * power of two a value k/n is rounded, possibly below k/n: slack (2^-40 of
 * a stratum) puts it back; an exact value that close below (k+1)/n would
 * need 40 bits of digits b - 1 in a row. */
static void assert_strata_slack(const double *x, unsigned stride, uint64_t n, double slack)
{
    char *hit = calloc(n, 1);
    for (uint64_t i = 0; i < n; i++) {
        assert_unit(x[i * stride]);
        uint64_t cell = (uint64_t)(x[i * stride] * (double)n + slack);
        if (cell >= n || hit[cell])
            fail_msg("value %.17g: stratum %llu of %llu hit twice", x[i * stride],
                     (unsigned long long)cell, (unsigned long long)n);
        hit[cell] = 1;
    }
    free(hit);
}

static void assert_strata(const double *x, unsigned stride, uint64_t n)
{
    assert_strata_slack(x, stride, n, 0.0);   /* powers of two: exact */
}

/* Points start .. start + 2^m - 1 of the first d dimensions, by value() (the
 * last block reaches 2^64 - 1, which fill() rightly refuses). */
static void read_block(const smp_sampler *s, uint64_t start, unsigned m, unsigned d, double *out)
{
    for (uint64_t k = 0; k < (UINT64_C(1) << m); k++)
        for (unsigned j = 0; j < d; j++)
            out[k * d + j] = smp_sampler_value(s, start + k, j);
}

enum { NET_M = 10, NET_N = 1 << NET_M };

static const uint64_t net_starts[] = {
    (UINT64_C(1) << 32) - NET_N, UINT64_C(1) << 32, UINT64_C(1) << 52,
    (UINT64_C(1) << 52) + (UINT64_C(77) << NET_M), UINT64_C(1) << 63,
    (UINT64_C(1) << 62) - NET_N, UINT64_MAX - NET_N + 1,
};
#define NSTARTS (sizeof net_starts / sizeof net_starts[0])

/* Sobol': every randomization but shift keeps dimensions (0, 1) of every
 * aligned block of 2^m points a (0,m,2)-net, and every dimension of it a
 * (0,m,1)-net; shift keeps the 1-D strata (the block is a lattice k/2^m plus
 * a constant, and the shift is an exact 64-bit addition). */
static void sobol_blocks_near_the_top_are_nets(void **state)
{
    (void)state;
    enum { D = 6 };
    double *buf = malloc(NET_N * D * sizeof *buf);
    for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++)
        for (size_t k = 0; k < NSEEDS; k++) {
            if (!(smp_sampler_find("sobol")->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;   /* baker: lattices only */
            smp_sampler *s = make_sampler("sobol", D, 0, sc, seeds[k]);
            for (size_t t = 0; t < NSTARTS; t++) {
                read_block(s, net_starts[t], NET_M, D, buf);
                if (sc != SMP_SCRAMBLE_SHIFT)
                    assert_net(buf, buf + 1, D, NET_M);
                for (unsigned j = 0; j < D; j++)
                    assert_strata(buf + j, D, NET_N);
            }
            smp_sampler_free(s);
        }
    free(buf);
}

/* zerotwo with N = 2^m: every aligned block of 2^m indices, also far past N
 * (documented: value() reads the block i / 2^m), is a net in every pair. */
static void zerotwo_blocks_near_the_top_are_nets(void **state)
{
    (void)state;
    enum { D = 4 };
    double *buf = malloc(NET_N * D * sizeof *buf);
    for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
        if (!(smp_sampler_find("zerotwo")->scrambles & SMP_SCRAMBLE_BIT(sc)))
            continue;
        for (size_t k = 0; k < NSEEDS; k++) {
            smp_sampler *s = make_sampler("zerotwo", D, NET_N, sc, seeds[k]);
            for (size_t t = 0; t < NSTARTS; t++) {
                read_block(s, net_starts[t], NET_M, D, buf);
                assert_net(buf, buf + 1, D, NET_M);
                assert_net(buf + 2, buf + 3, D, NET_M);
            }
            smp_sampler_free(s);
        }
    }
    free(buf);
}

/* pmj02 (index < 2^32): the last aligned blocks below the limit are nets in
 * every pair (pair p >= 1 shuffles with flips hashed from the bits above,
 * which maps an aligned block onto an aligned block). */
static void pmj02_last_blocks_are_nets(void **state)
{
    (void)state;
    enum { D = 4 };
    double *buf = malloc(NET_N * D * sizeof *buf);
    static const uint64_t starts[] = { (UINT64_C(1) << 32) - NET_N, (UINT64_C(1) << 31),
                                       (UINT64_C(1) << 32) - 5 * NET_N };
    for (size_t k = 0; k < NSEEDS; k++) {
        smp_sampler *s = make_sampler("pmj02", D, 0, 0, seeds[k]);
        for (size_t t = 0; t < sizeof starts / sizeof starts[0]; t++) {
            assert_int_equal(smp_sampler_fill(s, starts[t], NET_N, buf), SMP_OK);
            assert_net(buf, buf + 1, D, NET_M);
            assert_net(buf + 2, buf + 3, D, NET_M);
        }
        smp_sampler_free(s);
    }
    free(buf);
}

/* ---- Radical inverses against exact integers ----------------------------- */

/* The D digits of i in base b, mapped digit k -> map(a_k, k, b), read as the
 * integer rev = sum map(a_k) b^(D-k): Phi = rev / b^D exactly. */
static u128 reversed_integer(unsigned b, uint64_t i, unsigned D, int folded, u128 *bD)
{
    u128 rev = 0, p = 1;
    for (unsigned k = 1; k <= D; k++) {
        unsigned a = (unsigned)(i % b);
        i /= b;
        if (folded)
            a = (a + k - 1) % b;
        rev = rev * b + a;
        p *= b;
    }
    *bD = p;
    return rev;
}

/* |v - rev / bD| in units of the ulp of v, exactly: v = M 2^-e with M an
 * integer, so the error is (M bD - rev 2^e) / (bD 2^e) and an ulp is 2^-e
 * (M in [2^52, 2^53)).  Needs bD < 2^74 (M bD < 2^127). */
static double error_in_ulp(double v, u128 rev, u128 bD)
{
    if (v == 0.0)
        return rev == 0 ? 0.0 : 1e9;
    int e = 0;
    double f = frexp(v, &e);            /* v = f 2^e, f in [0.5, 1) */
    uint64_t M = (uint64_t)ldexp(f, 53);
    int sh = 53 - e;                    /* v = M 2^-sh */
    if (sh > 126 || sh < 0)
        return 1e9;
    u128 lhs = (u128)M * bD, rhs = rev << sh;
    long double diff = lhs >= rhs ? (long double)(lhs - rhs) : -(long double)(rhs - lhs);
    return (double)(diff / (long double)bD);
}

/* Phi_b (and the folded form) at the far indices in the bases below 2^10,
 * within half an ulp (and the documented negligible fraction) of the exact
 * D-digit sum; a value that would round to 1 is 1 - 2^-53. */
static void radical_inverse_exact_at_far_indices(void **state)
{
    (void)state;
    for (unsigned k = 0; smp_prime(k) < 1024; k++) {
        unsigned b = smp_prime(k), D = smp_radical_inverse_digits(b);
        for (size_t t = 0; t < sizeof far_indices / sizeof far_indices[0]; t++)
            for (int folded = 0; folded <= 1; folded++) {
                uint64_t i = far_indices[t];
                double v = folded ? smp_folded_radical_inverse(b, i) : smp_radical_inverse(b, i);
                assert_unit(v);
                u128 bD, rev = reversed_integer(b, i, D, folded, &bD);
                if (v == SMP_ONE_MINUS_EPSILON && rev > bD - bD / (UINT64_C(1) << 53))
                    continue;   /* rounds to 1: held below */
                double err = error_in_ulp(v, rev, bD);
                if (!(err <= 0.5 + 1e-9 && err >= -0.5 - 1e-9))
                    fail_msg("base %u index %llu folded %d: %.17g is %.6f ulp off", b,
                             (unsigned long long)i, folded, v, err);
            }
    }
}

/* Base 2 exactly: Phi_2(i) is the 64-bit reversal of i over 2^64, correctly
 * rounded (C's uint64 -> double conversion rounds to nearest even). */
static void van_der_corput_is_the_reversal_rounded(void **state)
{
    (void)state;
    smp_sampler *s = make_sampler("vdc", 1, 0, 0, 0);
    uint64_t x = 0x9e3779b97f4a7c15u;
    for (unsigned t = 0; t < 200000; t++) {
        x = x * 6364136223846793005u + 1442695040888963407u;
        uint64_t i = t < 10 ? far_indices[t] : x | (UINT64_C(1) << (32 + t % 32));
        uint64_t rev = smp_reverse_bits64(i);
        double ref = (double)rev * 0x1p-64;
        if (ref >= 1.0)
            ref = SMP_ONE_MINUS_EPSILON;
        assert_double_eq(smp_radical_inverse(2, i), ref);
        assert_double_eq(smp_sampler_value(s, i, 0), ref);
    }
    smp_sampler_free(s);
}

/* Hammersley's first coordinate (2i + 1) / 2N, one rounding, for N at its
 * limit 2^52 and just below, near the end of the set: checked exactly. */
static void hammersley_first_coordinate_at_the_limit(void **state)
{
    (void)state;
    static const uint64_t ns[] = { UINT64_C(1) << 52, (UINT64_C(1) << 52) - 1, 3 * (UINT64_C(1) << 40) + 1 };
    for (size_t t = 0; t < sizeof ns / sizeof ns[0]; t++) {
        uint64_t n = ns[t];
        smp_sampler *s = make_sampler("hammersley", 2, n, 0, 0);
        for (uint64_t i = n - 1000; i < n; i++) {
            double v = smp_sampler_value(s, i, 0);
            assert_unit(v);
            double err = error_in_ulp(v, (u128)(2 * i + 1), (u128)(2 * n));
            if (!(err <= 0.5 && err >= -0.5))
                fail_msg("N %llu i %llu: %.17g is %.6f ulp off", (unsigned long long)n,
                         (unsigned long long)i, v, err);
        }
        smp_sampler_free(s);
    }
}

/* ---- All dimensions ----------------------------------------------------- */

/* Sobol' in all 21201 dimensions: every 1-D projection of the first 2^9
 * points and of the aligned block at 2^52 is stratified, unscrambled; the
 * block at 2^63 + 2^6 .. under every randomization, seeds 0 and all-ones. */
static void sobol_all_21201_dimensions(void **state)
{
    (void)state;
    enum { M = 9, N = 1 << M, MS = 6, NS = 1 << MS };
    const unsigned D = SMP_SOBOL_MAX_DIMS;
    double *x = malloc(N * sizeof *x);
    smp_sampler *s = make_sampler("sobol", D, 0, 0, 1);
    for (unsigned j = 0; j < D; j++)
        for (int b = 0; b < 2; b++) {
            uint64_t st = b ? UINT64_C(1) << 52 : 0;
            for (unsigned i = 0; i < N; i++)
                x[i] = smp_sampler_value(s, st + i, j);
            assert_strata(x, 1, N);
        }
    smp_sampler_free(s);
    free(x);
    double *buf = malloc((size_t)NS * D * sizeof *buf);
    for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++)
        for (size_t k = 0; k < NSEEDS; k++) {
            if (!(smp_sampler_find("sobol")->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;   /* baker: lattices only */
            s = make_sampler("sobol", D, 0, sc, seeds[k]);
            assert_int_equal(smp_sampler_fill(s, (UINT64_C(1) << 63) + NS, NS, buf), SMP_OK);
            for (unsigned j = 0; j < D; j++)
                assert_strata(buf + j, D, NS);
            smp_sampler_free(s);
        }
    free(buf);
}

/* Halton in 1000 dimensions: in dimension j (base b_j, up to 7919) the b_j
 * points from a multiple of b_j (near 2^52 and near 2^64) run through
 * every value of the first digit: one per stratum of width 1/b_j, plain and
 * under the digit scrambles (xor, owen), seeds 0 and all-ones; shift and
 * the folded form stay in [0,1). */
static void halton_1000_dimensions(void **state)
{
    (void)state;
    enum { D = 1000 };
    double *x = malloc(8000 * sizeof *x);
    static const char *const names[] = { "halton", "halton-zaremba" };
    for (size_t f = 0; f < 2; f++)
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (!(smp_sampler_find(names[f])->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;
            /* every dimension plain and xor; owen (slow) and shift sampled */
            unsigned step = sc == SMP_SCRAMBLE_OWEN ? 31 : sc == SMP_SCRAMBLE_SHIFT ? 10 : 1;
            for (size_t k = 0; k < (sc == SMP_SCRAMBLE_NONE ? 1 : NSEEDS); k++) {
                smp_sampler *s = make_sampler(names[f], D, 0, sc, seeds[k]);
                for (unsigned j = 0; j < D; j += step) {
                    uint64_t b = smp_prime(j);
                    uint64_t starts[2] = { (UINT64_C(1) << 52) / b * b, UINT64_MAX / b * b - b };
                    for (int t = 0; t < 2; t++) {
                        for (uint64_t i = 0; i < b; i++)
                            x[i] = smp_sampler_value(s, starts[t] + i, j);
                        if (sc == SMP_SCRAMBLE_SHIFT) {
                            for (uint64_t i = 0; i < b; i++)
                                assert_unit(x[i]);
                        } else {
                            assert_strata_slack(x, 1, b, 0x1p-40);
                        }
                    }
                }
                smp_sampler_free(s);
            }
        }
    free(x);
}

int main(int argc, char **argv)
{
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);   /* one test by name, for timing */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_sequence_at_the_top_of_its_range),
        cmocka_unit_test(stratified_indices_past_n_are_mod_n),
        cmocka_unit_test(sobol_blocks_near_the_top_are_nets),
        cmocka_unit_test(zerotwo_blocks_near_the_top_are_nets),
        cmocka_unit_test(pmj02_last_blocks_are_nets),
        cmocka_unit_test(radical_inverse_exact_at_far_indices),
        cmocka_unit_test(van_der_corput_is_the_reversal_rounded),
        cmocka_unit_test(hammersley_first_coordinate_at_the_limit),
        cmocka_unit_test(sobol_all_21201_dimensions),
        cmocka_unit_test(halton_1000_dimensions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
