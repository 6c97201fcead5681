/* Sobol', its scrambles and zerotwo: first points derived by hand from the
 * Joe-Kuo direction numbers, elementary intervals of 2^m prefixes, the
 * nesting of the Owen scrambles, extremes, seeds. */
#include "check.h"

#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "sequence/owen.h"   /* smpi_sobol_fill_isa, smpi_sobol_owen_cache_isa */


/*
 * By hand from new-joe-kuo-6.21201 (v_k = m_k / 2^k):
 *   dim 1: van der Corput, v = 1/2, 1/4, 1/8.
 *   dim 2: "2 1 0 1": s = 1, m_1 = 1; v_k = v_{k-1} ^ v_{k-1}/2:
 *          v_1 = .1, v_2 = .11, v_3 = .101 (binary).
 *   dim 3: "3 2 1 1 3": s = 2, a = 1, m = 1, 3; v_3 = v_2 ^ v_1 ^ v_1/4:
 *          v_1 = .1, v_2 = .11, v_3 = .11 ^ .1 ^ .001 = .011.
 * Point i XORs v_k over the set bits k-1 of i.
 */
static void first_points_by_hand(void **state)
{
    (void)state;
    static const double want[8][3] = {
        { 0, 0, 0 }, { 0.5, 0.5, 0.5 }, { 0.25, 0.75, 0.75 }, { 0.75, 0.25, 0.25 },
        { 0.125, 0.625, 0.375 }, { 0.625, 0.125, 0.875 }, { 0.375, 0.375, 0.625 },
        { 0.875, 0.875, 0.125 },
    };
    smp_sampler *s = make_sampler("sobol", 3, 0, SMP_SCRAMBLE_NONE, 1);
    double buf[24];
    assert_int_equal(smp_sampler_fill(s, 0, 8, buf), SMP_OK);
    for (unsigned i = 0; i < 8; i++)
        for (unsigned j = 0; j < 3; j++) {
            assert_double_eq(buf[i * 3 + j], want[i][j]);
            assert_double_eq(smp_sampler_value(s, i, j), want[i][j]);
        }
    smp_sampler_free(s);
    uint64_t col[SMP_SOBOL_COLUMNS];
    assert_int_equal(smp_sobol_matrix(0, col), SMP_OK);
    for (unsigned k = 0; k < 64; k++)
        assert_true(col[k] == UINT64_C(1) << (63 - k));
    assert_int_equal(smp_sobol_matrix(SMP_SOBOL_MAX_DIMS, col), SMP_EINVAL);
}

/* The last line of the file: "21201 18 131059 1 1 7 11 15 7 37 239 337 ...". */
static void last_dimension(void **state)
{
    (void)state;
    static const uint64_t m[8] = { 1, 1, 7, 11, 15, 7, 37, 239 };
    uint64_t col[SMP_SOBOL_COLUMNS];
    assert_int_equal(smp_sobol_matrix(21200, col), SMP_OK);
    for (unsigned k = 0; k < 8; k++)
        assert_true(col[k] == m[k] << (63 - k));
    /* point 4 = bit 2: v_3 = 7/8; point 12 = bits 2, 3: 7/8 ^ 11/16 = .1110 ^ .1011 */
    assert_double_eq(smp_sobol_sample(col, 4), 0.875);
    assert_double_eq(smp_sobol_sample(col, 12), 0.3125);
    smp_sampler *s = make_sampler("sobol", SMP_SOBOL_MAX_DIMS, 0, SMP_SCRAMBLE_NONE, 1);
    assert_double_eq(smp_sampler_value(s, 12, 21200), 0.3125);
    assert_unit(smp_sampler_value(s, UINT64_MAX, 21200));
    smp_sampler_free(s);
}

/* Every 1-D interval of width 2^-m holds one of the n = 2^m values. */
static void assert_strata(const double *x, unsigned stride, unsigned m)
{
    uint64_t n = UINT64_C(1) << m;
    char *hit = calloc(n, 1);
    for (uint64_t i = 0; i < n; i++) {
        uint64_t cell = (uint64_t)(x[i * stride] * (double)n);
        assert_int_equal(hit[cell], 0);
        hit[cell] = 1;
    }
    free(hit);
}

static void nets_under_every_scramble(void **state)
{
    (void)state;
    enum { M = 12, N = 1 << M };
    double *buf = malloc(2 * N * sizeof *buf);
    for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++) {
        if (s == SMP_SCRAMBLE_SHIFT)
            continue;   /* a shift mod 1 is not a digital scramble: no net */
        if (!(smp_sampler_find("sobol")->scrambles & SMP_SCRAMBLE_BIT(s)))
            continue;   /* baker: lattices only */
        smp_sampler *smp = make_sampler("sobol", 2, 0, (enum smp_scramble)s, 11);
        for (unsigned m = 1; m <= M; m++) {
            /* the first 2^m points, and the aligned block after them */
            assert_int_equal(smp_sampler_fill(smp, 0, UINT64_C(1) << m, buf), SMP_OK);
            assert_net(buf, buf + 1, 2, m);
            assert_int_equal(smp_sampler_fill(smp, UINT64_C(1) << m, UINT64_C(1) << m, buf), SMP_OK);
            assert_net(buf, buf + 1, 2, m);
        }
        smp_sampler_free(smp);
    }
    free(buf);
}

/* n = 2^m points of two coordinates form a (t,m,2)-net: every box of
 * 2^-a by 2^-(m-t-a) holds exactly 2^t. */
static void assert_tnet(const double *x, const double *y, unsigned stride, unsigned m, unsigned t)
{
    uint64_t n = UINT64_C(1) << m, cells = n >> t;
    unsigned *count = malloc(cells * sizeof *count);
    for (unsigned a = 0; a <= m - t; a++) {
        memset(count, 0, cells * sizeof *count);
        for (uint64_t i = 0; i < n; i++) {
            uint64_t cx = (uint64_t)(x[i * stride] * (double)(UINT64_C(1) << a));
            uint64_t cy = (uint64_t)(y[i * stride] * (double)(UINT64_C(1) << (m - t - a)));
            count[cx << (m - t - a) | cy]++;
        }
        for (uint64_t c = 0; c < cells; c++)
            assert_int_equal(count[c], 1u << t);
    }
    free(count);
}

/* Sobol' (1967): dimensions of primitive polynomials of degrees s_j, s_k
 * project to a (t,2)-sequence with t = (s_j - 1) + (s_k - 1); the degrees
 * of dimensions 0..7 are 1 (x, van der Corput) and, from the file's lines
 * d = 2..8, 1 2 3 3 4 4 5.  Owen scrambling keeps every such net. */
static void pairs_are_nets(void **state)
{
    (void)state;
    enum { M = 12, N = 1 << M, D = 8 };
    static const unsigned degree[D] = { 1, 1, 2, 3, 3, 4, 4, 5 };
    double *buf = malloc(N * D * sizeof *buf);
    for (int s = SMP_SCRAMBLE_NONE; s <= SMP_SCRAMBLE_OWEN; s += SMP_SCRAMBLE_OWEN) {
        smp_sampler *smp = make_sampler("sobol", D, 0, (enum smp_scramble)s, 21);
        assert_int_equal(smp_sampler_fill(smp, 0, N, buf), SMP_OK);
        for (unsigned j = 0; j < D; j++)
            for (unsigned k = j + 1; k < D; k++)
                assert_tnet(buf + j, buf + k, D, M, degree[j] - 1 + degree[k] - 1);
        smp_sampler_free(smp);
    }
    free(buf);
}

/* Every dimension alone is a (0,1)-sequence; spot-check dimensions at both
 * ends of the table, scrambled by Owen and fastowen too. */
static void every_dimension_stratifies(void **state)
{
    (void)state;
    enum { M = 10, N = 1 << M };
    static const unsigned dims[] = { 1, 2, 3, 17, 100, 1000, 5000, 21000, 21199, 21200 };
    uint64_t col[SMP_SOBOL_COLUMNS];
    double *x = malloc(N * sizeof *x);
    for (size_t t = 0; t < sizeof dims / sizeof dims[0]; t++) {
        smp_sobol_matrix(dims[t], col);
        for (unsigned i = 0; i < N; i++)
            x[i] = smp_sobol_sample(col, i);
        assert_strata(x, 1, M);
        for (unsigned i = 0; i < N; i++)
            x[i] = smp_bits_to_unit(smp_owen_scramble64(smp_sobol_bits(col, i), dims[t]));
        assert_strata(x, 1, M);
        for (unsigned i = 0; i < N; i++)
            x[i] = smp_bits_to_unit(smp_fastowen_scramble64(smp_sobol_bits(col, i), dims[t]));
        assert_strata(x, 1, M);
    }
    free(x);
}

/* Nested scrambles: outputs share as many leading bits as inputs do, and the
 * first differing bit still differs (each node permutes its two halves). */
static void assert_nested(uint64_t (*f)(uint64_t, uint64_t), int width)
{
    uint64_t r = 0x243f6a8885a308d3u;
    for (int t = 0; t < 20000; t++) {
        r = r * 6364136223846793005u + 1442695040888963407u;
        uint64_t a = r, seed = r >> 17;
        unsigned k = (unsigned)(r >> 58) % (unsigned)width;   /* shared top bits */
        uint64_t flip = UINT64_C(1) << (63 - k);
        r = r * 6364136223846793005u + 1442695040888963407u;
        uint64_t below = flip - 1;
        uint64_t b = (a & ~below & ~flip) | ((a & flip) ^ flip) | (r & below);
        if (width == 32) {
            a &= ~UINT64_C(0) << 32;
            b &= ~UINT64_C(0) << 32;
        }
        uint64_t fa = f(a, seed), fb = f(b, seed), diff = fa ^ fb;
        assert_true(diff >> (63 - k) == 1);
    }
}

static uint64_t owen32_wide(uint64_t v, uint64_t seed)
{
    return (uint64_t)smp_owen_scramble32((uint32_t)(v >> 32), (uint32_t)seed) << 32;
}

static uint64_t fastowen32_wide(uint64_t v, uint64_t seed)
{
    return (uint64_t)smp_fastowen_scramble32((uint32_t)(v >> 32), (uint32_t)seed) << 32;
}

static void owen_scrambles_are_nested(void **state)
{
    (void)state;
    assert_nested(smp_owen_scramble64, 64);
    assert_nested(smp_fastowen_scramble64, 64);
    assert_nested(owen32_wide, 32);
    assert_nested(fastowen32_wide, 32);
    /* bit reversal, against a bit-by-bit loop */
    uint64_t v = 0x0123456789abcdefu, rev = 0;
    for (int k = 0; k < 64; k++)
        rev |= ((v >> k) & 1) << (63 - k);
    assert_true(smp_reverse_bits64(v) == rev);
    assert_true(smp_reverse_bits32(1u) == 0x80000000u);
}

/* SplitMix64's finalizer (Steele, Lea, Flood 2014), the documented coin hash. */
static uint64_t splitmix_final(uint64_t x)
{
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
    return x ^ (x >> 31);
}

/* smp_owen_scramble64 from its definition, one bit at a time: the node of
 * bit k (from the top, k = 0 .. 63) is the prefix of k bits; strip its
 * trailing zeros to q (|q| bits) and z zeros; the coin is bit 63 - |q| - z of
 * the hash of (q marked by a leading 1) ^ key, key = hash(seed + golden). */
static uint64_t owen_reference(uint64_t v, uint64_t seed)
{
    uint64_t key = splitmix_final(seed + 0x9e3779b97f4a7c15u), out = v;
    for (unsigned k = 0; k < 64; k++) {
        uint64_t prefix = k ? v >> (64 - k) : 0;
        unsigned len = k;
        while (len > 0 && !(prefix & 1)) {
            prefix >>= 1;
            len--;
        }
        unsigned z = k - len;
        uint64_t node = prefix | (UINT64_C(1) << len);
        uint64_t coin = (splitmix_final(node ^ key) >> (63 - len - z)) & 1;
        out ^= coin << (63 - k);
    }
    return out;
}

static void owen_matches_its_definition(void **state)
{
    (void)state;
    uint64_t r = 12345;
    for (int t = 0; t < 3000; t++) {
        r = r * 6364136223846793005u + 1442695040888963407u;
        uint64_t v = t < 1000 ? r : t < 2000 ? r & (~UINT64_C(0) << (t % 64)) : r >> (t % 64);
        assert_true(smp_owen_scramble64(v, (uint64_t)t) == owen_reference(v, (uint64_t)t));
    }
    assert_true(smp_owen_scramble64(0, 3) == owen_reference(0, 3));
    /* the 32-bit form is the top half of the 64-bit one (documented) */
    for (uint32_t v = 0; v < 4000000000u; v += 999983u)
        assert_true(smp_owen_scramble32(v, 77) == (uint32_t)(owen_reference((uint64_t)v << 32, 77) >> 32));
    assert_true(smp_owen_scramble64(UINT64_MAX, 3) == owen_reference(UINT64_MAX, 3));
}

/* Owen's coins are fair: over many seeds each of the first levels' bits of
 * scrambled 0 is set about half the time (4000 seeds: sd 32). */
static void owen_coins_are_fair(void **state)
{
    (void)state;
    unsigned ones[8] = { 0 };
    for (uint64_t seed = 0; seed < 4000; seed++) {
        uint64_t v = smp_owen_scramble64(UINT64_C(5) << 61, seed);
        for (int k = 0; k < 8; k++)
            ones[k] += (v >> (63 - k)) & 1;
    }
    for (int k = 0; k < 8; k++)
        assert_true(ones[k] > 1800 && ones[k] < 2200);
}

/* The Owen cache (17 levels for 1 or 2 dimensions, fewer for many dimensions
 * or a small N, 20 for 2 dimensions and N = 2^24) is only a cache: samplers
 * with the same seed agree in their common dimensions. */
static void owen_cache_is_transparent(void **state)
{
    (void)state;
    smp_sampler *few = make_sampler("sobol", 2, 0, SMP_SCRAMBLE_OWEN, 5);
    smp_sampler *many = make_sampler("sobol", 600, 0, SMP_SCRAMBLE_OWEN, 5);
    smp_sampler *small = make_sampler("sobol", 2, 100, SMP_SCRAMBLE_OWEN, 5);  /* n: a 7-level cache */
    smp_sampler *big = make_sampler("sobol", 2, UINT64_C(1) << 24, SMP_SCRAMBLE_OWEN, 5);  /* 20 levels */
    static const uint64_t idx[] = { 0, 1, 77, 65535, 65536, 123456789, UINT64_C(1) << 32,
                                    UINT64_C(1) << 52, UINT64_MAX - 1, UINT64_MAX };
    for (size_t t = 0; t < sizeof idx / sizeof idx[0]; t++)
        for (unsigned j = 0; j < 2; j++) {
            assert_double_eq(smp_sampler_value(few, idx[t], j), smp_sampler_value(many, idx[t], j));
            assert_double_eq(smp_sampler_value(few, idx[t], j), smp_sampler_value(small, idx[t], j));
            assert_double_eq(smp_sampler_value(few, idx[t], j), smp_sampler_value(big, idx[t], j));
        }
    for (uint64_t i = 0; i < 70000; i += 3) {
        assert_double_eq(smp_sampler_value(few, i, 1), smp_sampler_value(small, i, 1));
        assert_double_eq(smp_sampler_value(few, i, 1), smp_sampler_value(big, i, 1));
    }
    smp_sampler_free(few);
    smp_sampler_free(many);
    smp_sampler_free(small);
    smp_sampler_free(big);
}

/* Values in [0,1) at the extremes and fill == value across carries, for
 * every scramble; same seed same values, another seed other values. */
static void extremes_fill_and_seeds(void **state)
{
    (void)state;
    static const uint64_t starts[] = { 0, (UINT64_C(1) << 32) - 50, (UINT64_C(1) << 52) - 50,
                                       UINT64_MAX - 101 };
    double buf[100 * 4];
    for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++) {
        if (!(smp_sampler_find("sobol")->scrambles & SMP_SCRAMBLE_BIT(s)))
            continue;   /* baker: lattices only */
        smp_sampler *a = make_sampler("sobol", 4, 0, (enum smp_scramble)s, 3);
        smp_sampler *b = make_sampler("sobol", 4, 0, (enum smp_scramble)s, 3);
        smp_sampler *c = make_sampler("sobol", 4, 0, (enum smp_scramble)s, 4);
        unsigned differ = 0;
        for (size_t t = 0; t < 4; t++) {
            assert_int_equal(smp_sampler_fill(a, starts[t], 100, buf), SMP_OK);
            for (unsigned k = 0; k < 400; k++) {
                assert_unit(buf[k]);
                assert_double_eq(buf[k], smp_sampler_value(b, starts[t] + k / 4, k % 4));
                differ += buf[k] != smp_sampler_value(c, starts[t] + k / 4, k % 4);
            }
        }
        assert_unit(smp_sampler_value(a, UINT64_MAX, 0));
        if (s != SMP_SCRAMBLE_NONE)
            assert_true(differ > 1500);
        smp_sampler_free(a);
        smp_sampler_free(b);
        smp_sampler_free(c);
    }
}

/* zerotwo: each pair of dimensions, over its N = 2^m points (and, by random
 * access, the next aligned block), is a (0,m,2)-net; pairs differ. */
static void zerotwo_pairs_are_nets(void **state)
{
    (void)state;
    enum { M = 8, N = 1 << M, D = 6 };
    double buf[N * D];
    for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++) {
        if (!(smp_sampler_find("zerotwo")->scrambles & SMP_SCRAMBLE_BIT(s)))
            continue;
        smp_sampler *z = make_sampler("zerotwo", D, N, (enum smp_scramble)s, 8);
        for (unsigned k = 0; k < N * D; k++)
            buf[k] = smp_sampler_value(z, N + k / D, k % D);
        for (unsigned p = 0; p < D; p += 2)
            assert_net(buf + p, buf + p + 1, D, M);
        assert_int_equal(smp_sampler_fill(z, 0, N, buf), SMP_OK);
        for (unsigned p = 0; p < D; p += 2)
            assert_net(buf + p, buf + p + 1, D, M);
        unsigned same = 0;
        for (unsigned i = 0; i < N; i++)
            same += buf[i * D] == buf[i * D + 2];
        assert_true(same < N / 8);
        smp_sampler_free(z);
    }
}

/* The batch path (blocks of 2^L indices sharing their bits below the cache,
 * chunks, two lanes at a time) against random access, at odd starts and
 * lengths, across block boundaries where the bits below the cache are not
 * zero, for several cache depths (the n hint) and near 2^32, 2^52, 2^63. */
static void fill_matches_value_at_odd_starts(void **state)
{
    (void)state;
    static const uint64_t starts[] = { 0, 1, 12345, (UINT64_C(1) << 32) - 777,
                                       (UINT64_C(1) << 52) - 1001, (UINT64_C(1) << 63) + 5,
                                       UINT64_MAX - 1004 };
    static const uint64_t hints[] = { 0, 100, 3, UINT64_C(1) << 24 };   /* 17, 7, 2, 19 levels */
    static const uint64_t lengths[] = { 1003, 1, 2, 513 };
    enum { MAXN = 1003, D = 3 };
    double *buf = malloc(MAXN * D * sizeof *buf);
    assert_non_null(buf);
    for (int sc = SMP_SCRAMBLE_OWEN; sc <= SMP_SCRAMBLE_FASTOWEN; sc++)
        for (size_t h = 0; h < sizeof hints / sizeof hints[0]; h++) {
            smp_sampler *a = make_sampler("sobol", D, hints[h], (enum smp_scramble)sc, 77);
            for (size_t t = 0; t < sizeof starts / sizeof starts[0]; t++)
                for (size_t l = 0; l < sizeof lengths / sizeof lengths[0]; l++) {
                    uint64_t n = lengths[l];
                    assert_int_equal(smp_sampler_fill(a, starts[t], n, buf), SMP_OK);
                    for (uint64_t k = 0; k < n * D; k++)
                        assert_double_eq(buf[k], smp_sampler_value(a, starts[t] + k / D, (unsigned)(k % D)));
                }
            smp_sampler_free(a);
        }
    free(buf);
}

/* The sampler's seed of output dimension j, hashed as the library states it
 * (seq_sobol.c: SplitMix64 of the seed, dimension and "sobol" in turn). */
static uint64_t sobol_dim_seed(uint64_t seed, unsigned j)
{
    return splitmix_final(splitmix_final(splitmix_final(seed + 0x9e3779b97f4a7c15u) ^ j) +
                          0x736f626f6cu);
}

/* At large N the fill reads the cache (17, 18 and 20 levels here) and
 * hashes the runs below it, sixteen points at a time with AVX2 or one at a
 * time otherwise, and the cache itself is made four entries at a time or one
 * at a time: every combination, forced, against Owen's scramble by its
 * definition (owen_reference, one coin a bit) of the Sobol' bits, at starts
 * below 2^16 and near 2^20, 2^22, 2^24 and 2^32 (aligned or not to 16,
 * across blocks of 2^L), and against smp_sampler_value. */
static void large_n_fill_is_owen_by_definition(void **state)
{
    (void)state;
    static const uint64_t hints[] = { UINT64_C(1) << 20, UINT64_C(1) << 22, UINT64_C(1) << 24 };
    static const uint64_t starts[] = { 5, (UINT64_C(1) << 16) + 11,   /* below the cache's 2^L */
                                       (UINT64_C(1) << 20) - 700, (UINT64_C(1) << 22) + 3,
                                       (UINT64_C(1) << 24) - 701, (UINT64_C(3) << 22) + (UINT64_C(5) << 18) - 9,
                                       (UINT64_C(1) << 32) - 333, (UINT64_C(1) << 32) + (UINT64_C(1) << 20) + 16 };
    enum { N = 1403, D = 2, SEED = 77 };
    double *buf = malloc(N * D * sizeof *buf);
    assert_non_null(buf);
    uint64_t col[D][SMP_SOBOL_COLUMNS];
    for (unsigned j = 0; j < D; j++)
        assert_int_equal(smp_sobol_matrix(j, col[j]), SMP_OK);
    for (size_t h = 0; h < sizeof hints / sizeof hints[0]; h++) {
        smp_sampler *s = make_sampler("sobol", D, hints[h], SMP_SCRAMBLE_OWEN, SEED);
        for (int cache_isa = SMPI_SOBOL_ISA_BEST; cache_isa <= SMPI_SOBOL_ISA_BASE; cache_isa++) {
            assert_int_equal(smpi_sobol_owen_cache_isa(s, cache_isa), SMP_OK);
            for (int isa = SMPI_SOBOL_ISA_BEST; isa <= SMPI_SOBOL_ISA_BASE; isa++)
                for (size_t t = 0; t < sizeof starts / sizeof starts[0]; t++) {
                    smpi_sobol_fill_isa(s, starts[t], N, buf, isa);
                    for (uint64_t k = 0; k < (uint64_t)N * D; k++) {
                        uint64_t i = starts[t] + k / D;
                        unsigned j = (unsigned)(k % D);
                        uint64_t want = owen_reference(smp_sobol_bits(col[j], i), sobol_dim_seed(SEED, j));
                        assert_double_eq(buf[k], smp_bits_to_unit(want));
                        if (k % 7 == 0)
                            assert_double_eq(buf[k], smp_sampler_value(s, i, j));
                    }
                }
        }
        smp_sampler_free(s);
    }
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(first_points_by_hand),
        cmocka_unit_test(last_dimension),
        cmocka_unit_test(nets_under_every_scramble),
        cmocka_unit_test(pairs_are_nets),
        cmocka_unit_test(every_dimension_stratifies),
        cmocka_unit_test(owen_scrambles_are_nested),
        cmocka_unit_test(owen_matches_its_definition),
        cmocka_unit_test(owen_coins_are_fair),
        cmocka_unit_test(owen_cache_is_transparent),
        cmocka_unit_test(extremes_fill_and_seeds),
        cmocka_unit_test(fill_matches_value_at_odd_starts),
        cmocka_unit_test(large_n_fill_is_owen_by_definition),
        cmocka_unit_test(zerotwo_pairs_are_nets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
