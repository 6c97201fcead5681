/* Radical inverses, primes, Halton, Hammersley and the Zaremba folding,
 * against values computed independently here (integer digit reversal,
 * long-double sums, hand tables). */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* b^k as an integer (small k). */
static uint64_t ipow(uint64_t b, unsigned k)
{
    uint64_t p = 1;
    while (k--)
        p *= b;
    return p;
}

/* The digits of i (< b^k) reversed as an integer: Phi_b(i) = rev / b^k. */
static uint64_t reverse_digits(unsigned b, uint64_t i, unsigned k)
{
    uint64_t rev = 0;
    for (unsigned j = 0; j < k; j++, i /= b)
        rev = rev * b + i % b;
    return rev;
}

/* The seed's table for base 2: 0, 1/2, 1/4, 3/4, 1/8, 5/8, 3/8, 7/8. */
static void base2_table(void **state)
{
    (void)state;
    static const double want[8] = { 0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875 };
    for (unsigned i = 0; i < 8; i++)
        assert_double_eq(smp_radical_inverse(2, i), want[i]);
    /* base 3: 1 -> 1/3, 2 -> 2/3, 3 = 10_3 -> 1/9, 5 = 12_3 -> 0.21_3 = 7/9 */
    assert_double_eq(smp_radical_inverse(3, 1), 1.0 / 3);
    assert_double_eq(smp_radical_inverse(3, 2), 2.0 / 3);
    assert_double_eq(smp_radical_inverse(3, 3), 1.0 / 9);
    assert_double_eq(smp_radical_inverse(3, 5), 7.0 / 9);
    /* base 5: 7 = 12_5 -> 0.21_5 = 11/25; 24 = 44_5 -> 24/25 */
    assert_double_eq(smp_radical_inverse(5, 7), 11.0 / 25);
    assert_double_eq(smp_radical_inverse(5, 24), 24.0 / 25);
}

/* Below b^J (< 2^53) the value is rev / b^k rounded once: exactly the
 * quotient of the two exact doubles. */
static void small_indices_round_once(void **state)
{
    (void)state;
    static const unsigned bases[] = { 2, 3, 5, 7, 11, 13, 7919, 8161 };
    for (size_t t = 0; t < sizeof bases / sizeof bases[0]; t++) {
        unsigned b = bases[t];
        unsigned k = b < 100 ? 6 : 2;
        uint64_t bk = ipow(b, k);
        for (uint64_t i = 0; i < bk; i += 1 + bk / 5000) {
            double want = (double)reverse_digits(b, i, k) / (double)bk;
            assert_double_eq(smp_radical_inverse(b, i), want);
        }
    }
}

/* Independent long-double reference: digits summed from the deepest.  Its
 * own error (~1e-19) can exceed a near-midpoint value's distance to the
 * midpoint, so comparisons with it allow one ulp (2.3e-16 relative); the
 * exact cases below are correctly rounded rationals. */
static long double ri_reference(unsigned b, uint64_t i)
{
    unsigned d[70], n = 0;
    for (; i; i /= b)
        d[n++] = (unsigned)(i % b);
    long double v = 0;
    while (n--)
        v = (v + d[n]) / b;
    return v;
}

static void large_indices_in_range(void **state)
{
    (void)state;
    static const unsigned bases[] = { 2, 3, 5, 7, 251, 7919, 8161, 65521, 65535 };
    static const uint64_t idx[] = {
        UINT64_C(1) << 32, (UINT64_C(1) << 32) - 1, (UINT64_C(1) << 32) + 1,
        UINT64_C(1) << 52, (UINT64_C(1) << 53) + 12345, UINT64_C(0x123456789abcdef0),
        UINT64_MAX - 1, UINT64_MAX,
    };
    for (size_t t = 0; t < sizeof bases / sizeof bases[0]; t++)
        for (size_t j = 0; j < sizeof idx / sizeof idx[0]; j++) {
            double v = smp_radical_inverse(bases[t], idx[j]);
            assert_unit(v);
            long double ref = ri_reference(bases[t], idx[j]);
            if (ref < SMP_ONE_MINUS_EPSILON)
                assert_rel(v, (double)ref, 2.3e-16);
        }
    /* random 64-bit indices in every base up to 300 and some large ones */
    uint64_t x = 0x9e3779b97f4a7c15u;
    for (unsigned t = 0; t < 3000; t++) {
        x = x * 6364136223846793005u + 1442695040888963407u;
        unsigned b = t < 2000 ? 2 + t % 299 : smp_prime(t % 1024);
        uint64_t i = x >> (t % 64);
        double v = smp_radical_inverse(b, i);
        assert_unit(v);
        assert_rel(v, (double)ri_reference(b, i), 2.3e-16);
    }
    /* base 2 exactly: 2^63 -> 2^-64, 2^52 -> 2^-53, all ones -> just below 1 */
    assert_double_eq(smp_radical_inverse(2, UINT64_C(1) << 63), 0x1p-64);
    assert_double_eq(smp_radical_inverse(2, UINT64_C(1) << 52), 0x1p-53);
    assert_double_eq(smp_radical_inverse(2, UINT64_MAX), SMP_ONE_MINUS_EPSILON);
    assert_int_equal(smp_radical_inverse_digits(2), 64);
    assert_int_equal(smp_radical_inverse_digits(3), 41);   /* 3^40 < 2^64 <= 3^41 */
    assert_int_equal(smp_radical_inverse_digits(65535), 5);
    assert_int_equal(smp_radical_inverse_digits(1), 0);
}

/* Correctly rounded by exact rational arithmetic (Python fractions,
 * float(Fraction)): the library must give these bits, also where the tail
 * is nonzero (indices beyond b^J). */
static void exact_rounding(void **state)
{
    (void)state;
    static const struct { unsigned b; uint64_t i; double v; } cases[] = {
        { 31, UINT64_C(1079769902724594), 0x1.61dde957910c1p-2 },
        { 2963, UINT64_C(111675257), 0x1.db51862f86fb5p-1 },
        { 47, UINT64_C(746110511412122), 0x1.a73d5a0cdbf61p-1 },
        { 3, UINT64_C(18446744073709551615), 0x1.4357cd4b25591p-2 },
        { 3, UINT64_C(9223372036854788153), 0x1.9e648cf1592cap-1 },
        { 7919, UINT64_C(18446744073709551614), 0x1.01d699dbafac2p-1 },
        { 8161, UINT64_C(18446744073709551615), 0x1.0b54eccd10011p-1 },
        { 5, UINT64_C(4503599627370499), 0x1.fecb6c582b28cp-1 },
        { 2, UINT64_C(18446744073709551614), 0x1p-1 },
        { 13, UINT64_C(10000000000000000000), 0x1.a2b799e769bf4p-1 },
    };
    smp_sampler *h = NULL;
    struct smp_params p;
    smp_params_default(&p);
    p.dims = 1024;
    assert_int_equal(smp_sampler_create("halton", &p, &h), SMP_OK);
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        assert_double_eq(smp_radical_inverse(cases[t].b, cases[t].i), cases[t].v);
        unsigned j = 0;
        while (smp_prime(j) != cases[t].b)
            j++;
        assert_double_eq(smp_sampler_value(h, cases[t].i, j), cases[t].v);
    }
    smp_sampler_free(h);
}

/* An exact rational reference: Phi_b(i) = rev / b^n for the n digits of i,
 * numerator and denominator as 128-bit integers in two words (below 2^81:
 * b^n <= b * 2^64), the quotient's bits by long division and rounded to
 * nearest, ties to even, then held below 1 as the library does. */
struct u128 { uint64_t hi, lo; };

static struct u128 u128_mul_add(struct u128 a, uint64_t m /* < 2^32 */, uint64_t add)
{
    uint64_t l0 = (a.lo & 0xffffffffu) * m + (add & 0xffffffffu);
    uint64_t l1 = (a.lo >> 32) * m + (l0 >> 32) + (add >> 32);
    struct u128 r = { a.hi * m + (l1 >> 32), (l1 << 32) | (l0 & 0xffffffffu) };
    return r;
}

static int u128_ge(struct u128 a, struct u128 b)
{
    return a.hi != b.hi ? a.hi > b.hi : a.lo >= b.lo;
}

static struct u128 u128_sub(struct u128 a, struct u128 b)
{
    struct u128 r = { a.hi - b.hi - (a.lo < b.lo), a.lo - b.lo };
    return r;
}

static struct u128 u128_twice(struct u128 a)
{
    struct u128 r = { (a.hi << 1) | (a.lo >> 63), a.lo << 1 };
    return r;
}

static double exact_radical_inverse(unsigned b, uint64_t i)
{
    struct u128 num = { 0, 0 }, den = { 0, 1 };
    for (; i; i /= b) {
        num = u128_mul_add(num, b, i % b);
        den = u128_mul_add(den, b, 0);
    }
    if (!num.hi && !num.lo)
        return 0.0;
    /* bits of num / den < 1: bit k has weight 2^-k */
    uint64_t mant = 0;
    int k = 0, first = 0, got = 0;
    while (got < 53) {
        num = u128_twice(num);
        k++;
        unsigned bit = u128_ge(num, den);
        if (bit)
            num = u128_sub(num, den);
        if (bit && !first)
            first = k;
        if (first) {
            mant = mant << 1 | bit;
            got++;
        }
    }
    num = u128_twice(num);
    unsigned round = u128_ge(num, den);
    if (round)
        num = u128_sub(num, den);
    int sticky = num.hi || num.lo;
    if (round && (sticky || (mant & 1)))
        mant++;   /* 2^53 at most: still exact as a double */
    double v = ldexp((double)mant, -(first + 52));
    return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
}

/* The pure function's every bit against the exact reference: every base to
 * 1024 and the largest bases (the largest prime below 2^16 among them, and
 * the powers of two and bases where b^J * b passes 2^64), at indices near
 * 0, 2^31 (where its digit loop changes), b^k for every k (b^J - 1, b^J and
 * b^J + 1 among them: where the tail starts), 2^53 and 2^64, and at random
 * (about 400 indices a base, 420 000 in all).  Every bit is exact except
 * where the first J digits of i are zero (below). */
static void exact_reference_everywhere(void **state)
{
    (void)state;
    unsigned bases[1100], nb = 0;
    for (unsigned b = 2; b <= 1024; b++)
        bases[nb++] = b;
    static const unsigned more[] = { 1031, 2039, 2048, 4093, 4096, 7132, 7919, 8161, 8192, 8884,
                                     16381, 32749, 32768, 46337, 46349, 65519, 65521, 65535 };
    for (size_t t = 0; t < sizeof more / sizeof more[0]; t++)
        bases[nb++] = more[t];
    bases[nb++] = smp_prime(smp_prime_count() - 1);
    uint64_t x = 0x2545f4914f6cdd1du;
    unsigned tail_only = 0, misrounded = 0, max_ulps = 0;
    for (unsigned t = 0; t < nb; t++) {
        unsigned b = bases[t];
        uint64_t idx[400];
        unsigned n = 0;
        static const uint64_t fixed[] = {
            0, 1, 2, 3, (UINT64_C(1) << 31) - 1, UINT64_C(1) << 31, (UINT64_C(1) << 31) + 1,
            (UINT64_C(1) << 53) - 1, UINT64_C(1) << 53, (UINT64_C(1) << 53) + 1,
            UINT64_MAX - 2, UINT64_MAX - 1, UINT64_MAX,
        };
        for (size_t j = 0; j < sizeof fixed / sizeof fixed[0]; j++)
            idx[n++] = fixed[j];
        for (uint64_t p = b; ; p *= b) {
            idx[n++] = p - 1;
            idx[n++] = p;
            idx[n++] = p + 1;
            if (p > UINT64_MAX / b)
                break;
        }
        while (n < 400) {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            uint64_t w = x * 0x2545f4914f6cdd1du;
            idx[n] = w >> (n % 64);
            n++;
        }
        /* b^J, the largest power of b <= 2^53 */
        uint64_t bj = 1;
        while (bj <= (UINT64_C(1) << 53) / b)
            bj *= b;
        for (unsigned j = 0; j < n; j++) {
            double want = exact_radical_inverse(b, idx[j]), got = smp_radical_inverse(b, idx[j]);
            if (idx[j] && idx[j] % bj == 0) {
                /* the first J digits zero (the head sum 0), the value below
                 * b^-J: the tail's products round twice (radix.h); measured
                 * within two ulps of the exact value, never more */
                unsigned ulps = 0;
                for (double w = want; w != got && ulps < 9; ulps++)
                    w = nextafter(w, got);
                if (ulps > max_ulps)
                    max_ulps = ulps;
                tail_only++;
                misrounded += got != want;
                continue;
            }
            if (got != want)
                print_error("base %u index %llu: %a, exact %a\n", b, (unsigned long long)idx[j],
                            got, want);
            assert_double_eq(got, want);
        }
    }
    /* the tail-only values are misrounded a third of the time: the reason
     * they are not held to exactness (their bits are kept as they were) */
    print_message("tail-only values: %u, misrounded %u, at most %u ulps off\n", tail_only,
                  misrounded, max_ulps);
    assert_true(tail_only > 0 && misrounded < tail_only);
    assert_true(max_ulps <= 2);
}

static int is_prime(unsigned n)
{
    for (unsigned d = 2; d * d <= n; d++)
        if (n % d == 0)
            return 0;
    return n >= 2;
}

static void primes_are_the_first_primes(void **state)
{
    (void)state;
    assert_true(smp_prime_count() >= 1000);
    unsigned k = 0;
    for (unsigned n = 2; k < smp_prime_count(); n++)
        if (is_prime(n))
            assert_int_equal(smp_prime(k++), n);
    assert_int_equal(smp_prime(999), 7919);   /* the 1000th prime */
    assert_int_equal(smp_prime(smp_prime_count()), 0);
}

/* Identity permutations give the plain inverse; complementing every digit
 * (d -> b-1-d) of all D positions gives 1 - b^-D - Phi_b(i). */
static void digit_permutations(void **state)
{
    (void)state;
    static const unsigned bases[] = { 2, 3, 7, 31 };
    for (size_t t = 0; t < 4; t++) {
        unsigned b = bases[t], D = smp_radical_inverse_digits(b);
        uint16_t *id = malloc((size_t)D * b * 2), *cp = malloc((size_t)D * b * 2);
        for (unsigned k = 0; k < D * b; k++) {
            id[k] = (uint16_t)(k % b);
            cp[k] = (uint16_t)(b - 1 - k % b);
        }
        for (uint64_t i = 0; i < 3000; i += 7) {
            double plain = smp_radical_inverse(b, i);
            assert_double_eq(smp_scrambled_radical_inverse(b, i, id), plain);
            assert_close(smp_scrambled_radical_inverse(b, i, cp), 1.0 - plain, 2e-16);
        }
        free(id);
        free(cp);
    }
    /* a drawn permutation holds every digit once; another stream differs */
    uint16_t p[97], q[97];
    smp_digit_permutation(97, 5, 0, p);
    smp_digit_permutation(97, 5, 1, q);
    int seen[97] = { 0 }, same = 1;
    for (unsigned k = 0; k < 97; k++) {
        seen[p[k]]++;
        same &= p[k] == q[k];
    }
    for (unsigned k = 0; k < 97; k++)
        assert_int_equal(seen[k], 1);
    assert_false(same);
}

/* Zaremba, from the seed: Phi_b(n) = sum_i ((a_i + i - 1) mod b) b^-i,
 * summed here in long double over 80 positions (truncation below 2^-64). */
static long double folded_reference(unsigned b, uint64_t n)
{
    long double v = 0, w = 1.0L / b;
    for (unsigned i = 1; i <= 80; i++, w /= b) {
        unsigned a = (unsigned)(n % b);
        n /= b;
        v += (long double)((a + i - 1) % b) * w;
    }
    return v;
}

static void folded_radical_inverse(void **state)
{
    (void)state;
    /* by hand: Phi_2(0) = 0.010101..._2 = 1/3; Phi_3(0) = 0.012012..._3 = 5/26 */
    assert_close(smp_folded_radical_inverse(2, 0), 1.0 / 3, 1e-16);
    assert_close(smp_folded_radical_inverse(3, 0), 5.0 / 26, 1e-16);
    static const unsigned bases[] = { 2, 3, 5, 13, 7919 };
    static const uint64_t idx[] = { 0, 1, 2, 7, 100, 12345, UINT64_C(1) << 32,
                                    UINT64_C(1) << 52, UINT64_MAX - 1, UINT64_MAX };
    for (size_t t = 0; t < 5; t++)
        for (size_t j = 0; j < sizeof idx / sizeof idx[0]; j++) {
            double v = smp_folded_radical_inverse(bases[t], idx[j]);
            assert_unit(v);
            assert_close(v, (double)folded_reference(bases[t], idx[j]), 3e-16);
        }
}

/* Owen in base 5: the root permutation maps digit 1 of Phi(0) and Phi(1)
 * (0 and 1) to an ordered pair of distinct digits, each of the 20 equally
 * likely over seeds (20000 seeds: 1000 each, sd 31). */
static void owen_base_b_is_uniform(void **state)
{
    (void)state;
    unsigned count[25] = { 0 };
    for (uint64_t seed = 0; seed < 20000; seed++) {
        unsigned a = (unsigned)(smp_owen_radical_inverse(5, 0, seed) * 5);
        unsigned b = (unsigned)(smp_owen_radical_inverse(5, 1, seed) * 5);
        assert_true(a != b);
        count[a * 5 + b]++;
    }
    for (unsigned c = 0; c < 25; c++)
        if (c / 5 != c % 5)
            assert_true(count[c] > 850 && count[c] < 1150);
}


static void halton_and_hammersley_first_points(void **state)
{
    (void)state;
    smp_sampler *h = make_sampler("halton", 3, 0, SMP_SCRAMBLE_NONE, 1);
    /* point 5 = 101_2 = 12_3 = 10_5: (5/8, 7/9, 1/25) */
    assert_double_eq(smp_sampler_value(h, 5, 0), 0.625);
    assert_double_eq(smp_sampler_value(h, 5, 1), 7.0 / 9);
    assert_double_eq(smp_sampler_value(h, 5, 2), 1.0 / 25);
    assert_double_eq(smp_sampler_value(h, 1, 2), 0.2);
    smp_sampler_free(h);
    smp_sampler *m = make_sampler("hammersley", 3, 4, SMP_SCRAMBLE_NONE, 1);
    double buf[12];
    assert_int_equal(smp_sampler_fill(m, 0, 4, buf), SMP_OK);
    static const double want[12] = { 0.125, 0, 0, 0.375, 0.5, 1.0 / 3,
                                     0.625, 0.25, 2.0 / 3, 0.875, 0.75, 1.0 / 9 };
    for (unsigned k = 0; k < 12; k++)
        assert_double_eq(buf[k], want[k]);
    assert_int_equal(smp_sampler_fill(m, 0, 5, buf), SMP_ERANGE);
    assert_unit(smp_sampler_value(m, UINT64_MAX, 0));   /* past the set: still below 1 */
    smp_sampler_free(m);
    /* the folded forms: Hammersley-Zaremba's second coordinate is Phi_2 folded */
    smp_sampler *z = make_sampler("hammersley-zaremba", 2, 4, SMP_SCRAMBLE_NONE, 1);
    assert_close(smp_sampler_value(z, 0, 1), 1.0 / 3, 1e-16);
    smp_sampler_free(z);
}

/* Dimension 999 is base 7919, the 1000th prime. */
static void halton_at_1000_dims(void **state)
{
    (void)state;
    smp_sampler *h = make_sampler("halton", 1000, 0, SMP_SCRAMBLE_NONE, 1);
    assert_double_eq(smp_sampler_value(h, 1, 999), 1.0 / 7919);
    assert_double_eq(smp_sampler_value(h, 7919, 999), 1.0 / (7919.0 * 7919.0));
    smp_sampler_free(h);
    h = make_sampler("halton", 1000, 0, SMP_SCRAMBLE_XOR, 3);
    double *buf = malloc(100 * 1000 * sizeof *buf);
    assert_int_equal(smp_sampler_fill(h, UINT64_C(1) << 40, 100, buf), SMP_OK);
    for (unsigned k = 0; k < 100 * 1000; k += 997)
        assert_double_eq(buf[k], smp_sampler_value(h, (UINT64_C(1) << 40) + k / 1000, k % 1000));
    free(buf);
    smp_sampler_free(h);
}

/* Random access at large indices (digit groups and 31-bit chunks) against
 * the long-double reference, in bases 2 .. 8161. */
static void halton_random_access(void **state)
{
    (void)state;
    smp_sampler *h = make_sampler("halton", 1024, 0, SMP_SCRAMBLE_NONE, 1);
    uint64_t x = 0x243f6a8885a308d3u;
    for (unsigned t = 0; t < 20000; t++) {
        x = x * 6364136223846793005u + 1442695040888963407u;
        unsigned j = t % 60 < 50 ? t % 60 : (unsigned)(x >> 54);
        uint64_t i = x >> (t % 64);
        double v = smp_sampler_value(h, i, j);
        assert_unit(v);
        long double ref = ri_reference(smp_prime(j), i);
        if (ref < SMP_ONE_MINUS_EPSILON)
            assert_rel(v, (double)ref, 2.3e-16);
    }
    smp_sampler_free(h);
}

/* Every interval [m/b^k, (m+1)/b^k) holds exactly one of the first b^k points. */
static void assert_stratified(const double *v, unsigned stride, unsigned b, unsigned k)
{
    uint64_t n = ipow(b, k);
    char *hit = calloc(n, 1);
    for (uint64_t i = 0; i < n; i++) {
        uint64_t cell = (uint64_t)(v[i * stride] * (double)n);
        assert_true(cell < n);
        assert_int_equal(hit[cell], 0);
        hit[cell] = 1;
    }
    free(hit);
}

static void scrambles_keep_stratification(void **state)
{
    (void)state;
    enum { DIMS = 6, N = 3125 };        /* bases 2 3 5 7 11 13 */
    static const unsigned kmax[DIMS] = { 11, 7, 5, 4, 3, 3 };
    double *buf = malloc(N * DIMS * sizeof *buf);
    for (int s = SMP_SCRAMBLE_XOR; s <= SMP_SCRAMBLE_OWEN; s++) {
        smp_sampler *h = make_sampler("halton", DIMS, 0, (enum smp_scramble)s, 42);
        assert_int_equal(smp_sampler_fill(h, 0, N, buf), SMP_OK);
        for (unsigned j = 0; j < DIMS; j++)
            for (unsigned k = 1; k <= kmax[j]; k++)
                if (ipow(smp_prime(j), k) <= N)
                    assert_stratified(buf + j, DIMS, smp_prime(j), k);
        smp_sampler_free(h);
    }
    free(buf);
}

/* Shift: (shifted - plain) mod 1 is one constant per dimension. */
static void shift_is_a_rotation(void **state)
{
    (void)state;
    smp_sampler *a = make_sampler("halton", 3, 0, SMP_SCRAMBLE_NONE, 9);
    smp_sampler *b = make_sampler("halton", 3, 0, SMP_SCRAMBLE_SHIFT, 9);
    for (unsigned j = 0; j < 3; j++) {
        double c = smp_sampler_value(b, 0, j) - smp_sampler_value(a, 0, j);
        assert_true(c > 0.0 && c < 1.0);
        for (uint64_t i = 1; i < 500; i++) {
            double d = smp_sampler_value(b, i, j) - smp_sampler_value(a, i, j);
            if (d < 0)
                d += 1.0;
            assert_close(d, c, 1e-15);
            assert_unit(smp_sampler_value(b, i, j));
        }
    }
    smp_sampler_free(a);
    smp_sampler_free(b);
}

static const char *const families[] = { "vdc", "halton", "halton-zaremba", "hammersley",
                                        "hammersley-zaremba" };

/* Every family and scramble: values in [0,1) at the extremes, the batch path
 * equal to random access across digit carries, seeds reproducible. */
static void extremes_fill_and_seeds(void **state)
{
    (void)state;
    static const uint64_t starts[] = { 0, (UINT64_C(1) << 32) - 50, (UINT64_C(1) << 52) - 50,
                                       UINT64_MAX - 101 };
    double buf[100 * 4];
    for (size_t f = 0; f < 5; f++) {
        const struct smp_sampler_info *in = smp_sampler_find(families[f]);
        unsigned dims = in->max_dims < 4 ? in->max_dims : 4;
        for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(s)))
                continue;
            uint64_t n = in->needs_n ? in->max_n : 0;
            smp_sampler *a = make_sampler(families[f], dims, n, (enum smp_scramble)s, 7);
            smp_sampler *b = make_sampler(families[f], dims, n, (enum smp_scramble)s, 7);
            for (size_t t = 0; t < 4; t++) {
                uint64_t st = in->needs_n && starts[t] > n - 100 ? n - 100 : starts[t];
                assert_int_equal(smp_sampler_fill(a, st, 100, buf), SMP_OK);
                for (unsigned k = 0; k < 100 * dims; k++) {
                    assert_unit(buf[k]);
                    assert_double_eq(buf[k], smp_sampler_value(b, st + k / dims, k % dims));
                }
            }
            smp_sampler_free(a);
            smp_sampler_free(b);
        }
    }
}

static void different_seeds_differ(void **state)
{
    (void)state;
    for (int s = SMP_SCRAMBLE_SHIFT; s <= SMP_SCRAMBLE_OWEN; s++) {
        smp_sampler *a = make_sampler("halton", 4, 0, (enum smp_scramble)s, 1);
        smp_sampler *b = make_sampler("halton", 4, 0, (enum smp_scramble)s, 2);
        unsigned differ = 0;
        for (uint64_t i = 0; i < 64; i++)
            for (unsigned j = 0; j < 4; j++)
                differ += smp_sampler_value(a, i, j) != smp_sampler_value(b, i, j);
        assert_true(differ > 200);
        smp_sampler_free(a);
        smp_sampler_free(b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(base2_table),
        cmocka_unit_test(small_indices_round_once),
        cmocka_unit_test(large_indices_in_range),
        cmocka_unit_test(exact_rounding),
        cmocka_unit_test(exact_reference_everywhere),
        cmocka_unit_test(primes_are_the_first_primes),
        cmocka_unit_test(digit_permutations),
        cmocka_unit_test(folded_radical_inverse),
        cmocka_unit_test(owen_base_b_is_uniform),
        cmocka_unit_test(halton_and_hammersley_first_points),
        cmocka_unit_test(halton_at_1000_dims),
        cmocka_unit_test(halton_random_access),
        cmocka_unit_test(scrambles_keep_stratification),
        cmocka_unit_test(shift_is_a_rotation),
        cmocka_unit_test(extremes_fill_and_seeds),
        cmocka_unit_test(different_seeds_differ),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
