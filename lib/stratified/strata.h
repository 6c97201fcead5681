/* Internal: what the stratified samplers share -- hashed permutations of
 * [0,n) (after Kensler 2013, section 3, with our own bijection), balanced
 * factorisations of N into strata, and a jittered offset inside a stratum. */
#ifndef SMP_STRATA_H
#define SMP_STRATA_H

#include <stdint.h>

#include "core/hash.h"
#include "sampling.h"

/* A pseudo-random permutation of [0,n) keyed by a seed: a bijection of the
 * next power of two, iterated until it lands below n ("cycle walking"), so
 * fewer than two rounds on average.  Random access, no storage. */
struct smpi_perm {
    uint64_t n, mask;
    unsigned shift;
    uint64_t key[4];
};

static inline unsigned smpi_bit_length(uint64_t x)
{
    unsigned b = 0;
    while (x) {
        b++;
        x >>= 1;
    }
    return b;
}

static inline void smpi_perm_init(struct smpi_perm *p, uint64_t n, uint64_t seed)
{
    unsigned bits = n > 1 ? smpi_bit_length(n - 1) : 0;
    p->n = n;
    p->mask = bits >= 64 ? ~(uint64_t)0 : ((uint64_t)1 << bits) - 1;
    p->shift = (bits + 1) / 2 ? (bits + 1) / 2 : 1;
    for (int k = 0; k < 4; k++)
        p->key[k] = smpi_mix64(seed + 0x632be59bd9b4e019u * (uint64_t)(k + 1));
}

/* Each round is invertible modulo 2^bits: xor with a key, multiply by an odd
 * constant, xor-shift right within the mask. */
static inline uint64_t smpi_perm_apply(const struct smpi_perm *p, uint64_t i)
{
    if (p->n <= 1)
        return 0;
    /* an index past n is taken modulo n: cycle walking from outside [0,n)
     * could circle for ever among values >= n */
    uint64_t x = i < p->n ? i : i % p->n;
    do {
        for (int k = 0; k < 4; k++) {
            x = ((x ^ p->key[k]) * 0xd6e8feb86659fd93u) & p->mask;
            x ^= x >> p->shift;
        }
    } while (x >= p->n);
    return x;
}

/* The largest r with r^k <= n (k >= 1). */
static inline uint64_t smpi_int_root(uint64_t n, unsigned k)
{
    uint64_t lo = 1, hi = n;
    while (lo < hi) {
        uint64_t mid = lo + (hi - lo + 1) / 2, acc = 1;
        int over = 0;
        for (unsigned j = 0; j < k && !over; j++) {
            if (acc > n / mid)
                over = 1;
            else
                acc *= mid;
        }
        if (over)
            hi = mid - 1;
        else
            lo = mid;
    }
    return lo;
}

/* N = f[0] * ... * f[k-1], each factor the largest divisor of what is left
 * not above its k-th root: the most balanced grid with exactly N cells that a
 * greedy split finds (a prime N gives 1 x ... x N).  Factors sorted so that
 * f[0] >= f[1] >= ... (wider than tall, as images are). */
static inline void smpi_balanced_factors(uint64_t n, unsigned k, uint64_t *f)
{
    uint64_t rest = n;
    for (unsigned j = 0; j + 1 < k; j++) {
        uint64_t r = smpi_int_root(rest, k - j);
        while (rest % r)
            r--;
        f[j] = r;
        rest /= r;
    }
    f[k - 1] = rest;
    for (unsigned a = 0; a < k; a++)           /* insertion sort, k is tiny */
        for (unsigned b = a; b > 0 && f[b] > f[b - 1]; b--) {
            uint64_t t = f[b]; f[b] = f[b - 1]; f[b - 1] = t;
        }
}

/* The offset inside a stratum: the centre moved by A (u - 1/2), u uniform,
 * so A = 0 is the centre and A = 1 is uniform over the stratum (exactly u). */
static inline double smpi_jitter_offset(double amplitude, uint64_t bits)
{
    return 0.5 + amplitude * (smpi_unit_from_bits(bits) - 0.5);
}

/* (cell + offset) / cells, kept below 1 (the sum may round up to cells). */
static inline double smpi_stratum_value(uint64_t cell, double offset, uint64_t cells)
{
    /* through int64: cells <= 2^40, and x86-64 converts int64 in one step */
    double v = ((double)(int64_t)cell + offset) / (double)(int64_t)cells;
    return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
}

#endif
