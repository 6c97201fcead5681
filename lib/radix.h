/* Internal: how a radical inverse in base b is summed, shared by the pure
 * functions (lib/radical_inverse.c) and the Halton family's odometer.
 *
 * The D digit positions (D = smp_radical_inverse_digits(b)) split in a head,
 * positions 1 .. J with b^J <= 2^53, and a tail, positions J+1 .. D.  Both
 * are summed as exact integers, head = sum d_k b^(J-k) < 2^53 and
 * tail = sum d_k b^(D-k) < b^(D-J) <= b^2 2^11.  The value is head / b^J,
 * one correctly rounded division, when the tail is zero (every unscrambled
 * index below b^J, i.e. below 2^53 in base 2); otherwise that quotient plus
 * (exact remainder + tail / b^(D-J)) / b^J, rounded once more: within about
 * half an ulp and a tiny fraction more of the exact D-digit sum. */
#ifndef SMP_RADIX_H
#define SMP_RADIX_H

#include <math.h>
#include <stdint.h>

#include "sampling.h"

#define SMP_RADIX_MAX_DIGITS 64

struct smp_radix {
    unsigned base;
    unsigned digits;            /* D */
    unsigned head;              /* J */
    double head_scale;          /* b^J */
    double tail_scale;          /* b^(D-J) */
    uint64_t weight[SMP_RADIX_MAX_DIGITS]; /* weight of position k at [k-1] */
};

/* base in 2 .. 65535. */
void smp_radix_init(struct smp_radix *r, unsigned base);

static inline double smp_radix_value(const struct smp_radix *r, uint64_t head, uint64_t tail)
{
    double q = (double)head / r->head_scale;
    if (tail) {
        /* head - q b^J is exact (the remainder of a correctly rounded
         * division): the tail corrects q with one more rounding */
        double rem = fma(-q, r->head_scale, (double)head);
        q += (rem + (double)tail / r->tail_scale) / r->head_scale;
    }
    return q < SMP_ONE_MINUS_EPSILON ? q : SMP_ONE_MINUS_EPSILON;
}

/* Adds digit value d at position k (1-based) to the head or tail sums. */
static inline void smp_radix_add(const struct smp_radix *r, unsigned k, uint64_t d,
                                 uint64_t *head, uint64_t *tail)
{
    if (k <= r->head)
        *head += d * r->weight[k - 1];
    else
        *tail += d * r->weight[k - 1];
}

/* A keyed bijection of 0 .. base-1 (Owen scrambling in base b). */
unsigned smp_hashed_digit_permute(unsigned d, unsigned base, uint64_t key);

#endif
