/* Radical inverses in base b and their digit scramblings (PBRT 7.4.1-7.4.2):
 * plain, digit-permuted, folded (Zaremba) and Owen-scrambled.  Every variant
 * sums the same D digit positions with the head/tail split of radix.h, so the
 * rounding is the same for all and the Halton odometer reproduces it bit for
 * bit. */
#include "core/bits.h"
#include "core/hash.h"
#include "sequence/radix.h"

enum { MAX_BASE = 65535 };

unsigned smp_radical_inverse_digits(unsigned base)
{
    if (base < 2 || base > MAX_BASE)
        return 0;
    /* the least D with b^D >= 2^64: every 64-bit index has at most D digits */
    unsigned d = 1;
    for (uint64_t p = base; p <= UINT64_MAX / base; p *= base)
        d++;
    return d + 1;   /* b^d <= 2^64 - 1 < b^(d+1) */
}

void smpi_radix_init(struct smpi_radix *r, unsigned base)
{
    r->base = base;
    r->digits = smp_radical_inverse_digits(base);
    uint64_t bj = 1;
    r->head = 0;
    /* bj <= 2^53 / b, not bj * b <= 2^53: the product can pass 2^64 and
     * wrap (base 8192 looped for ever, 7132 and 8884 got a wrong J) */
    while (bj <= (UINT64_C(1) << 53) / base) {
        bj *= base;
        r->head++;
    }
    r->head_scale = (double)bj;
    r->inv_head_scale = 1.0 / r->head_scale;
    smpi_veltkamp_split(r->head_scale, &r->hs_hi, &r->hs_lo);
    uint64_t w = 1;
    for (unsigned k = r->digits; k > r->head; k--) {
        r->weight[k - 1] = w;
        w *= base;
    }
    r->tail_scale = (double)w;
    r->inv_tail_scale = 1.0 / r->tail_scale;
    w = 1;
    for (unsigned k = r->head; k >= 1; k--) {
        r->weight[k - 1] = w;
        w *= base;
    }
    /* a < 2^31: k = 31 + ceil(log2 b), M = floor(2^k / b) + 1 < 2^32 */
    r->chunk_digits = 0;
    for (r->chunk = 1; r->chunk * base < (UINT64_C(1) << 31); r->chunk *= base)
        r->chunk_digits++;
    unsigned w2 = 0;
    while ((UINT64_C(1) << w2) < base)
        w2++;
    r->recip_shift = 31 + w2;
    r->recip = (UINT64_C(1) << r->recip_shift) / base + 1;
}

void smpi_radix_digits(const struct smpi_radix *r, uint64_t i, unsigned *d)
{
    unsigned k = 0;
    while (k < r->digits) {
        /* one 64-bit division a chunk, multiplications within it */
        uint64_t a = i < r->chunk ? i : i % r->chunk;
        i = i < r->chunk ? 0 : i / r->chunk;
        for (unsigned j = 0; j < r->chunk_digits && k < r->digits; j++, k++) {
            uint64_t q = (a * r->recip) >> r->recip_shift;
            d[k] = (unsigned)(a - q * r->base);
            a = q;
        }
        if (i == 0)
            break;
    }
    while (k < r->digits)
        d[k++] = 0;
}

static double radix_sum(const struct smpi_radix *r, const unsigned *d)
{
    uint64_t head = 0, tail = 0;
    for (unsigned k = 1; k <= r->digits; k++)
        smpi_radix_add(r, k, d[k - 1], &head, &tail);
    return smpi_radix_value(r, head, tail);
}

double smpi_radix_plain(const struct smpi_radix *r, uint64_t i)
{
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smpi_radix_digits(r, i, d);
    return radix_sum(r, d);
}

double smpi_radix_permuted(const struct smpi_radix *r, uint64_t i, const uint16_t *perm)
{
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smpi_radix_digits(r, i, d);
    for (unsigned k = 0; k < r->digits; k++)
        d[k] = perm[(size_t)k * r->base + d[k]];
    return radix_sum(r, d);
}

double smpi_radix_folded(const struct smpi_radix *r, uint64_t i)
{
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smpi_radix_digits(r, i, d);
    /* Zaremba's folding: digit k becomes (a_k + k - 1) mod b */
    for (unsigned k = 0; k < r->digits; k++)
        d[k] = (unsigned)((d[k] + k) % r->base);
    return radix_sum(r, d);
}

double smpi_radix_owen(const struct smpi_radix *r, uint64_t i, uint64_t seed)
{
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smpi_radix_digits(r, i, d);
    /* digit k's permutation is chosen by the node (k, digits 1..k-1), and
     * digits 1..k-1 of Phi_b(i) are i mod b^(k-1): a hash of that prefix
     * (kept while zero digits leave it unchanged), then one of k */
    uint64_t low = 0, pw = 1, prefix_key = smpi_mix64(seed ^ smpi_mix64(0));
    for (unsigned k = 1; k <= r->digits; k++) {
        unsigned dk = d[k - 1];
        uint64_t key = smpi_mix64(prefix_key + k * 0x9e3779b97f4a7c15u);
        d[k - 1] = smpi_hashed_digit_permute(dk, r->base, key);
        if (dk) {
            low += dk * pw;
            prefix_key = smpi_mix64(seed ^ smpi_mix64(low));
        }
        pw *= r->base;
    }
    return radix_sum(r, d);
}

/*
 * The pure function without a prepared radix: the same head and tail sums as
 * smpi_radix_plain (the digits reversed by Horner's rule, as in pbrt's
 * RadicalInverse, but as integers) and the same constants b^J, 1/b^J, its
 * split and 1/b^(D-J), so the same value bit for bit, at the cost of the
 * digits alone.  Below b^J (every index below 2^53 / b at least) the tail is
 * zero and the value is rev / b^n for the n digits of i: the same quotient
 * as head / b^J = rev b^(J-n) / b^J, two exact doubles divided once.
 *
 * Digits of a < 2^31 by reciprocal multiplication (Granlund and Montgomery
 * 1994): q = (a M) >> s, s = 31 + ceil(log2 b), M = floor(2^s / b) + 1,
 * exact there; above 2^31 by 64-bit division.
 */
struct ri_digits {
    uint64_t base, recip;
    unsigned shift;
};

static inline uint64_t ri_next_digit(const struct ri_digits *dv, uint64_t *a)
{
    uint64_t q = *a < (UINT64_C(1) << 31) ? (*a * dv->recip) >> dv->shift : *a / dv->base;
    uint64_t d = *a - q * dv->base;
    *a = q;
    return d;
}

double smp_radical_inverse(unsigned base, uint64_t i)
{
    if (base == 2) {
        /* what smpi_radix_value computes for base 2 (b^J = 2^53: products
         * by powers of two are exact and the remainder is 0) */
        uint64_t rev = smpi_reverse64(i);
        double v = (double)(int64_t)(rev >> 11) * 0x1p-53 + (double)(int64_t)(rev & 0x7ff) * 0x1p-64;
        return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    }
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct ri_digits dv = { base, 0, 31 + smpi_top_bit64(2 * (uint64_t)base - 1) };
    dv.recip = (UINT64_C(1) << dv.shift) / base + 1;
    uint64_t rev = 0, pw = 1;
    if (i < (UINT64_C(1) << 31)) {
        /* at most ceil(31 / log2 b) digits: b^n < b 2^31 < 2^53, no tail */
        for (uint64_t a = i; a;) {
            uint64_t q = (a * dv.recip) >> dv.shift;
            rev = rev * base + (a - q * base);
            pw *= base;
            a = q;
        }
        double v = (double)(int64_t)rev / (double)(int64_t)pw;
        return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    }
    /* pw = b^n <= 2^53 after n digits; one more digit fits while pw <= limit */
    const uint64_t limit = (UINT64_C(1) << 53) / base;
    while (i && pw <= limit) {
        rev = rev * base + ri_next_digit(&dv, &i);
        pw *= base;
    }
    double hs = (double)(int64_t)pw;
    if (!i) {
        double v = (double)(int64_t)rev / hs;
        return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    }
    /* i >= b^J: pw = b^J, rev is the head; the tail's D - J positions are
     * the digits of UINT64_MAX / b^J (D is the digit count of UINT64_MAX) */
    uint64_t tail = 0, ts = 1;
    for (uint64_t m = UINT64_MAX / pw; m; m /= base, ts *= base)
        tail = tail * base + ri_next_digit(&dv, &i);
    double hs_hi, hs_lo;
    smpi_veltkamp_split(hs, &hs_hi, &hs_lo);
    return smpi_radix_value_scaled(rev, tail, hs, 1.0 / hs, hs_hi, hs_lo, 1.0 / (double)ts);
}

double smp_scrambled_radical_inverse(unsigned base, uint64_t i, const uint16_t *perm)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smpi_radix r;
    smpi_radix_init(&r, base);
    return smpi_radix_permuted(&r, i, perm);
}

double smp_folded_radical_inverse(unsigned base, uint64_t i)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smpi_radix r;
    smpi_radix_init(&r, base);
    return smpi_radix_folded(&r, i);
}

static unsigned bit_width(unsigned v)
{
    unsigned w = 0;
    while (v >> w)
        w++;
    return w;
}

/* Larger bases: a 4-round balanced Feistel network (Luby-Rackoff) on the
 * digit's bit width rounded up to even, round functions hashed from key,
 * iterated until below base (cycle walking keeps it a bijection of 0..b-1).
 * Pseudo-random: not uniform over all b! orders. */
static unsigned feistel_permute(unsigned d, unsigned base, uint64_t key)
{
    unsigned w = bit_width(base - 1), half = (w + 1) / 2, mask = (1u << half) - 1;
    do {
        unsigned left = d >> half, right = d & mask;
        for (unsigned round = 0; round < 4; round++) {
            unsigned f = (unsigned)smpi_mix64(key + round * 0x9e3779b97f4a7c15u + right) & mask;
            unsigned t = right;
            right = left ^ f;
            left = t;
        }
        d = left << half | right;
    } while (d >= base);
    return d;
}

unsigned smpi_hashed_digit_permute(unsigned d, unsigned base, uint64_t key)
{
    return base <= 64 ? smpi_shuffled_small_permute(d, base, key) : feistel_permute(d, base, key);
}

double smp_owen_radical_inverse(unsigned base, uint64_t i, uint64_t seed)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smpi_radix r;
    smpi_radix_init(&r, base);
    return smpi_radix_owen(&r, i, seed);
}

void smp_digit_permutation(unsigned base, uint64_t seed, uint64_t stream, uint16_t *perm)
{
    struct smpi_pcg32 g;
    smpi_pcg32_seed(&g, seed, stream);
    for (unsigned k = 0; k < base; k++)
        perm[k] = (uint16_t)k;
    for (unsigned k = base - 1; k >= 1; k--) {
        uint64_t bits = smpi_pcg32_next64(&g);
        unsigned j = (unsigned)smpi_bounded(bits, k + 1);
        uint16_t t = perm[k];
        perm[k] = perm[j];
        perm[j] = t;
    }
}
