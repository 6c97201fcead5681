/* Internal: pieces of the base-2 Owen scramble the Sobol' sampler caches. */
#ifndef SMP_OWEN_H
#define SMP_OWEN_H

#include <stdint.h>

#include "core/bits.h"
#include "core/hash.h"

/* The 64-bit Laine-Karras-style hash on a bit-reversed value x: each step
 * (xor with an even multiple, add, odd multiply) changes a bit only as a
 * function of the bits below it.  mul = smpi_mix64(seed) | 1. */
static inline uint64_t smpi_fastowen_reversed64(uint64_t x, uint64_t seed, uint64_t mul)
{
    x ^= x * 0xbf58476d1ce4e5b8u;
    x += seed;
    x *= mul;
    x ^= x * 0x94d049bb133111eau;
    x ^= x * 0xd6e8feb86659fd92u;
    return x;
}

/* The seed as the scramble's hashes use it. */
uint64_t smpi_owen_key64(uint64_t seed);

/*
 * The flip mask of smp_owen_scramble64 for the bits of v below its top len
 * bits; len is 0 or follows a set bit of v (a run boundary).
 *
 * Owen's scramble flips bit k of v by a fair coin chosen by the node, the
 * k-1 bits above it.  A node's prefix is some q ending in a set bit (or
 * empty) followed by z zeros; its coin is bit 63-|q|-z of one hash of q.
 * The pairs (q, z) name every node once, so all coins are independent, and a
 * value costs one hash per run: popcount(v) + 1 hashes, each coin word
 * smpi_mix64(q ^ key) (SplitMix64's finaliser).
 *
 * smpi_owen_run walks the runs: the run after the top len bits of v has
 * node q and covers the bits of mask; it returns the next run's len (64
 * after the last).  The Sobol' sampler's cached and block-batched forms
 * (seq_sobol.c) walk the same runs with it.
 */
static inline unsigned smpi_owen_run(uint64_t v, unsigned len, uint64_t *q, uint64_t *mask)
{
    /* the node q (the top len bits of v), marked by a leading 1 */
    *q = len ? (v >> (64 - len)) | (UINT64_C(1) << len) : 1;
    uint64_t open = ~UINT64_C(0) >> len, rest = v & open;
    if (!rest) {
        *mask = open;
        return 64;
    }
    /* this run covers the zeros down to and including the next set bit */
    unsigned b = smpi_top_bit64(rest);
    *mask = open & ~((UINT64_C(1) << b) - 1);
    return 64 - b;
}

static inline uint64_t smpi_owen_flips64(uint64_t v, uint64_t key, unsigned len)
{
    uint64_t flips = 0;
    while (len < 64) {
        uint64_t q, mask;
        len = smpi_owen_run(v, len, &q, &mask);
        flips |= smpi_mix64(q ^ key) & mask;
    }
    return flips;
}

/* Owen's scramble of the 64-bit fraction v, key = smpi_owen_key64(seed):
 * smp_owen_scramble64, with the key hashed once. */
static inline uint64_t smpi_owen64(uint64_t v, uint64_t key)
{
    return v ^ smpi_owen_flips64(v, key, 0);
}

/* smp_fastowen_scramble64 with its multiplier given: mul = smpi_mix64(seed) | 1. */
static inline uint64_t smpi_fastowen64(uint64_t v, uint64_t seed, uint64_t mul)
{
    return smpi_reverse64(smpi_fastowen_reversed64(smpi_reverse64(v), seed, mul));
}

/* The Sobol' sampler's fill (seq_sobol.c) with its instruction set chosen:
 * SMPI_SOBOL_ISA_BEST, the AVX2 paths where the CPU has them (what
 * smp_sampler_fill does), or SMPI_SOBOL_ISA_BASE, the SSE2 and scalar ones
 * on any CPU; the same bits either way.  s is a "sobol" sampler. */
enum { SMPI_SOBOL_ISA_BEST = 0, SMPI_SOBOL_ISA_BASE = 1 };
struct smp_sampler;
void smpi_sobol_fill_isa(const struct smp_sampler *s, uint64_t start, uint64_t count, double *out,
                         int isa);
/* The Owen cache of a "sobol" sampler made again by the isa's path (the
 * same bits), for the tests: SMP_OK, or SMP_ENOMEM. */
int smpi_sobol_owen_cache_isa(struct smp_sampler *s, int isa);

#endif
