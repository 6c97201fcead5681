/* Radical inverses in base b and their digit scramblings (PBRT 7.4.1-7.4.2):
 * plain, digit-permuted, folded (Zaremba) and Owen-scrambled.  Every variant
 * sums the same D digit positions with the head/tail split of radix.h, so the
 * rounding is the same for all and the Halton odometer reproduces it bit for
 * bit. */
#include "hash.h"
#include "radix.h"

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

void smp_radix_init(struct smp_radix *r, unsigned base)
{
    r->base = base;
    r->digits = smp_radical_inverse_digits(base);
    uint64_t bj = 1;
    r->head = 0;
    while (bj * base <= (UINT64_C(1) << 53)) {
        bj *= base;
        r->head++;
    }
    r->head_scale = (double)bj;
    double c = 134217729.0 * r->head_scale;
    r->hs_hi = c - (c - r->head_scale);
    r->hs_lo = r->head_scale - r->hs_hi;
    uint64_t w = 1;
    for (unsigned k = r->digits; k > r->head; k--) {
        r->weight[k - 1] = w;
        w *= base;
    }
    r->tail_scale = (double)w;
    w = 1;
    for (unsigned k = r->head; k >= 1; k--) {
        r->weight[k - 1] = w;
        w *= base;
    }
}

/* The digits of i, least significant first: d[k-1] is digit k of Phi_b(i). */
static void index_digits(const struct smp_radix *r, uint64_t i, unsigned *d)
{
    for (unsigned k = 0; k < r->digits; k++) {
        d[k] = (unsigned)(i % r->base);
        i /= r->base;
    }
}

static double radix_sum(const struct smp_radix *r, const unsigned *d)
{
    uint64_t head = 0, tail = 0;
    for (unsigned k = 1; k <= r->digits; k++)
        smp_radix_add(r, k, d[k - 1], &head, &tail);
    return smp_radix_value(r, head, tail);
}

double smp_radical_inverse(unsigned base, uint64_t i)
{
    if (base == 2) {
        /* the mirrored bits are the 64-bit fraction: head 53 bits, tail 11 */
        uint64_t rev = smp_reverse_bits64(i);
        /* what smp_radix_value computes for base 2: the remainder is 0 */
        double v = (double)(rev >> 11) * 0x1p-53 + (double)(rev & 0x7ff) * 0x1p-64;
        return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    }
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smp_radix r;
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smp_radix_init(&r, base);
    index_digits(&r, i, d);
    return radix_sum(&r, d);
}

double smp_scrambled_radical_inverse(unsigned base, uint64_t i, const uint16_t *perm)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smp_radix r;
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smp_radix_init(&r, base);
    index_digits(&r, i, d);
    for (unsigned k = 0; k < r.digits; k++)
        d[k] = perm[(size_t)k * base + d[k]];
    return radix_sum(&r, d);
}

double smp_folded_radical_inverse(unsigned base, uint64_t i)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smp_radix r;
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smp_radix_init(&r, base);
    index_digits(&r, i, d);
    /* Zaremba's folding: digit k becomes (a_k + k - 1) mod b */
    for (unsigned k = 0; k < r.digits; k++)
        d[k] = (unsigned)((d[k] + k) % base);
    return radix_sum(&r, d);
}

static unsigned bit_width(unsigned v)
{
    unsigned w = 0;
    while (v >> w)
        w++;
    return w;
}

unsigned smp_hashed_digit_permute(unsigned d, unsigned base, uint64_t key)
{
    /* a bijection of w-bit integers (xor, odd multiply, xorshift) iterated
     * until it lands below base: cycle walking keeps it a bijection of 0..b-1 */
    unsigned w = bit_width(base - 1), mask = (1u << w) - 1;
    unsigned mul = (unsigned)(key >> 32) | 1u, half = (w + 1) / 2;
    do {
        d = (d ^ (unsigned)key) & mask;
        d = (d * mul) & mask;
        d ^= d >> half;
        d = (d * 0x2c1b3c6du) & mask;
        d = (d ^ (unsigned)(key >> 16)) & mask;
    } while (d >= base);
    return d;
}

double smp_owen_radical_inverse(unsigned base, uint64_t i, uint64_t seed)
{
    if (base < 2 || base > MAX_BASE)
        return 0.0;
    struct smp_radix r;
    unsigned d[SMP_RADIX_MAX_DIGITS];
    smp_radix_init(&r, base);
    index_digits(&r, i, d);
    /* digit k's permutation is chosen by the node (k, digits 1..k-1), and
     * digits 1..k-1 of Phi_b(i) are i mod b^(k-1) */
    uint64_t low = 0, pw = 1;
    for (unsigned k = 1; k <= r.digits; k++) {
        unsigned dk = d[k - 1];
        d[k - 1] = smp_hashed_digit_permute(dk, base, smp_hash3(seed, k, low));
        low += dk * pw;
        pw *= base;
    }
    return radix_sum(&r, d);
}

void smp_digit_permutation(unsigned base, uint64_t seed, uint64_t stream, uint16_t *perm)
{
    struct smp_pcg32 g;
    smp_pcg32_seed(&g, seed, stream);
    for (unsigned k = 0; k < base; k++)
        perm[k] = (uint16_t)k;
    for (unsigned k = base - 1; k >= 1; k--) {
        uint64_t bits = (uint64_t)smp_pcg32_next(&g) << 32 | smp_pcg32_next(&g);
        unsigned j = (unsigned)smp_bounded(bits, k + 1);
        uint16_t t = perm[k];
        perm[k] = perm[j];
        perm[j] = t;
    }
}
