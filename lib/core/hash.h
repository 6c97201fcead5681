/* Internal: integer hashes and a small counter-based generator, shared by every
 * randomized construction.  Pure functions: the same bits on every platform. */
#ifndef SMP_HASH_H
#define SMP_HASH_H

#include <stdint.h>

#include "core/bits.h"

/* The 64-bit finalizer of SplitMix64 (Steele, Lea, Flood 2014): a bijection
 * with full avalanche, used to turn (seed, counter) into independent bits. */
static inline uint64_t smpi_mix64(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9u;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebu;
    x ^= x >> 31;
    return x;
}

/* Hash of a seed and two counters, e.g. (seed, dimension, index). */
static inline uint64_t smpi_hash3(uint64_t seed, uint64_t a, uint64_t b)
{
    return smpi_mix64(smpi_mix64(smpi_mix64(seed + 0x9e3779b97f4a7c15u) ^ a) + b);
}

/* A uniform integer in [0, bound) from 64 random bits, by the multiply-shift
 * method (Lemire 2019) without rejection: bias below bound / 2^64. */
static inline uint64_t smpi_bounded(uint64_t bits, uint64_t bound)
{
    uint64_t hi = bits >> 32, lo = bits & 0xffffffffu;
    uint64_t bh = bound >> 32, bl = bound & 0xffffffffu;
    /* high 64 bits of the 128-bit product bits * bound */
    uint64_t t = lo * bl;
    uint64_t m1 = hi * bl + (t >> 32);
    uint64_t m2 = lo * bh + (m1 & 0xffffffffu);
    return hi * bh + (m1 >> 32) + (m2 >> 32);
}

/* PCG32 (O'Neill 2014), for whole-set samplers that draw sequentially. */
struct smpi_pcg32 { uint64_t state, inc; };

static inline uint32_t smpi_pcg32_next(struct smpi_pcg32 *g)
{
    uint64_t old = g->state;
    g->state = old * 6364136223846793005u + g->inc;
    uint32_t xorshifted = (uint32_t)(((old >> 18) ^ old) >> 27);
    uint32_t rot = (uint32_t)(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
}

static inline void smpi_pcg32_seed(struct smpi_pcg32 *g, uint64_t seed, uint64_t stream)
{
    g->state = 0;
    g->inc = (stream << 1) | 1u;
    smpi_pcg32_next(g);
    g->state += seed;
    smpi_pcg32_next(g);
}

/* 64 random bits from two draws, the first the high word.  The draws are
 * separate declarations: the operands of one expression (a | b, f(a(), b()))
 * are unsequenced in C, and compilers order them differently on different
 * targets, which gave other bits on aarch64 and armhf. */
static inline uint64_t smpi_pcg32_next64(struct smpi_pcg32 *g)
{
    uint64_t hi = smpi_pcg32_next(g);
    uint64_t lo = smpi_pcg32_next(g);
    return (hi << 32) | lo;
}

/* A double in [0,1) with 53 random bits from two draws. */
static inline double smpi_pcg32_unit(struct smpi_pcg32 *g)
{
    return smpi_unit_from_bits(smpi_pcg32_next64(g));
}

#endif
