/* Internal: how a radical inverse in base b is summed, shared by the pure
 * functions (lib/sequence/radical_inverse.c) and the Halton family's odometer.
 *
 * The D digit positions (D = smp_radical_inverse_digits(b)) split in a head,
 * positions 1 .. J with b^J <= 2^53, and a tail, positions J+1 .. D.  Both
 * are summed as exact integers, head = sum d_k b^(J-k) < 2^53 and
 * tail = sum d_k b^(D-k) < b^(D-J) <= b^2 2^11.  The value is head / b^J,
 * one correctly rounded division, when the tail is zero (every unscrambled
 * index below b^J, i.e. below 2^53 in base 2); otherwise an approximate
 * quotient plus (remainder + tail / b^(D-J)) / b^J, the remainder found
 * (almost always exactly) by a two-product: one final rounding, within half
 * an ulp and a tiny fraction more of the exact D-digit sum.  Except where the
 * head is zero (i a nonzero multiple of b^J, values below b^-J, e.g. i = b^k
 * for k >= J): the value is then tail * (1/b^(D-J)) * (1/b^J), rounded
 * twice with rounded reciprocals, within two ulps and misrounded a third of
 * the time (tests/test_seq_radical.c, exact_reference_everywhere).  Kept so:
 * its bits are the library's output. */
#ifndef SMP_RADIX_H
#define SMP_RADIX_H

#include <stdint.h>

#include "sampling.h"
#include "core/hash.h"

#define SMP_RADIX_MAX_DIGITS 64

struct smpi_radix {
    unsigned base;
    unsigned digits;            /* D */
    unsigned head;              /* J */
    double head_scale;          /* b^J */
    double tail_scale;          /* b^(D-J) */
    double hs_hi, hs_lo;        /* b^J split in two 26-bit halves (Veltkamp) */
    double inv_head_scale, inv_tail_scale;
    uint64_t weight[SMP_RADIX_MAX_DIGITS]; /* weight of position k at [k-1] */
    /* digits by reciprocal multiplication in chunks below 2^31 (Granlund and
     * Montgomery 1994): chunk = b^chunk_digits, q = (a * recip) >> recip_shift */
    unsigned chunk_digits, recip_shift;
    uint64_t chunk, recip;
};

/* base in 2 .. 65535. */
void smpi_radix_init(struct smpi_radix *r, unsigned base);

/* Veltkamp's split of a into hi + lo, each of at most 26 significant bits. */
static inline void smpi_veltkamp_split(double a, double *hi, double *lo)
{
    double c = 134217729.0 * a;
    *hi = c - (c - a);
    *lo = a - *hi;
}

/* head - q b^J for q close to head / b^J: Dekker's two-product (Veltkamp
 * splits; b^J's split once in hs_hi, hs_lo) gives q b^J = p + err exactly
 * with no fma, and head - p is exact (Sterbenz), so only the last
 * subtraction rounds, if at all.  The same on every IEEE platform (C11
 * mode: no contraction). */
static inline double smpi_radix_remainder(double head, double q, double hs, double hs_hi,
                                         double hs_lo)
{
    double q_hi, q_lo;
    smpi_veltkamp_split(q, &q_hi, &q_lo);
    double p = q * hs;
    double err = ((q_hi * hs_hi - p) + q_hi * hs_lo + q_lo * hs_hi) + q_lo * hs_lo;
    return (head - p) - err;
}

/* The value from the two sums (see above); scalars so loops keep them in
 * registers.  With a tail, q = head / b^J by the reciprocal, corrected by
 * (remainder + tail / b^(D-J)) / b^J: the correction's own rounding is far
 * below q's ulp.  hs = b^J, inv_hs = 1 / hs, (hs_hi, hs_lo) its split and
 * inv_ts = 1 / b^(D-J), as smpi_radix_init makes them: the pure
 * smp_radical_inverse makes the same constants for its base. */
static inline double smpi_radix_value_scaled(uint64_t head, uint64_t tail, double hs,
                                             double inv_hs, double hs_hi, double hs_lo,
                                             double inv_ts)
{
    double h = (double)(int64_t)head;   /* exact: head < 2^53 */
    double q;
    if (!tail) {
        q = h / hs;
    } else {
        q = h * inv_hs;
        double rem = smpi_radix_remainder(h, q, hs, hs_hi, hs_lo);
        q += (rem + (double)(int64_t)tail * inv_ts) * inv_hs;
    }
    return q < SMP_ONE_MINUS_EPSILON ? q : SMP_ONE_MINUS_EPSILON;
}

static inline double smpi_radix_value_of(const struct smpi_radix *r, uint64_t head, uint64_t tail)
{
    return smpi_radix_value_scaled(head, tail, r->head_scale, r->inv_head_scale, r->hs_hi,
                                   r->hs_lo, r->inv_tail_scale);
}

static inline double smpi_radix_value(const struct smpi_radix *r, uint64_t head, uint64_t tail)
{
    return smpi_radix_value_of(r, head, tail);
}

/* Adds digit value d at position k (1-based) to the head or tail sums. */
static inline void smpi_radix_add(const struct smpi_radix *r, unsigned k, uint64_t d,
                                 uint64_t *head, uint64_t *tail)
{
    if (k <= r->head)
        *head += d * r->weight[k - 1];
    else
        *tail += d * r->weight[k - 1];
}

/* The D digits of i, least significant first (d[k-1] is digit k of Phi). */
void smpi_radix_digits(const struct smpi_radix *r, uint64_t i, unsigned *d);

/* The variants of lib/sequence/radical_inverse.c on a prepared radix. */
double smpi_radix_plain(const struct smpi_radix *r, uint64_t i);
double smpi_radix_permuted(const struct smpi_radix *r, uint64_t i, const uint16_t *perm);
double smpi_radix_folded(const struct smpi_radix *r, uint64_t i);
double smpi_radix_owen(const struct smpi_radix *r, uint64_t i, uint64_t seed);

/* A keyed bijection of 0 .. base-1 (Owen scrambling in base b). */
unsigned smpi_hashed_digit_permute(unsigned d, unsigned base, uint64_t key);

/* Bases up to 64: the first d+1 steps of a forward Fisher-Yates shuffle
 * (position d is final after step d).  Step i draws i + floor(x (b-i) / 2^64)
 * and keeps x (b-i) mod 2^64, so successive draws are the mixed-radix digits
 * of one word; the word is re-hashed before its draws' product passes 2^32:
 * each choice is uniform within 2^-32 relative.  Inline: the pixel samplers'
 * Halton permutes digits as they come (lib/pixel/pixel_halton.c). */
static inline unsigned smpi_shuffled_small_permute(unsigned d, unsigned base, uint64_t key)
{
    unsigned char a[64];
    for (unsigned k = 0; k < base; k++)
        a[k] = (unsigned char)k;
    uint64_t used = 1;
    for (unsigned i = 0; i <= d && i + 1 < base; i++) {
        uint64_t r = base - i;
        if (used > (UINT64_C(1) << 32) / r) {
            key = smpi_mix64(key);
            used = 1;
        }
        unsigned j = i + (unsigned)smpi_bounded(key, r);
        key *= r;
        used *= r;
        unsigned char t = a[i];
        a[i] = a[j];
        a[j] = t;
    }
    return a[d];
}


#endif
