/* Internal: pieces of the base-2 Owen scramble the Sobol' sampler caches. */
#ifndef SMP_OWEN_H
#define SMP_OWEN_H

#include <stdint.h>

/* Position of the most significant set bit of v != 0. */
static inline unsigned smpi_top_bit64(uint64_t v)
{
#if defined(__GNUC__) || defined(__clang__)
    return 63u - (unsigned)__builtin_clzll(v);
#else
    unsigned k = 0;
    while (v >>= 1)
        k++;
    return k;
#endif
}

/* Number of trailing zero bits of v != 0. */
static inline unsigned smpi_low_bit64(uint64_t v)
{
#if defined(__GNUC__) || defined(__clang__)
    return (unsigned)__builtin_ctzll(v);
#else
    unsigned k = 0;
    while (!(v & 1)) {
        v >>= 1;
        k++;
    }
    return k;
#endif
}

/* The top 53 bits as a double in [0,1), exact (through int64_t: below 2^53
 * the signed conversion is one instruction where unsigned is not). */
static inline double smpi_bits_to_unit_inline(uint64_t bits)
{
    return (double)(int64_t)(bits >> 11) * 0x1p-53;
}

/* Bits mirrored, byte swap first where the compiler has one. */
static inline uint64_t smpi_reverse64_inline(uint64_t v)
{
#if defined(__GNUC__) || defined(__clang__)
    v = __builtin_bswap64(v);
#else
    v = (v >> 32) | (v << 32);
    v = ((v >> 16) & 0x0000ffff0000ffffu) | ((v & 0x0000ffff0000ffffu) << 16);
    v = ((v >> 8) & 0x00ff00ff00ff00ffu) | ((v & 0x00ff00ff00ff00ffu) << 8);
#endif
    v = ((v >> 4) & 0x0f0f0f0f0f0f0f0fu) | ((v & 0x0f0f0f0f0f0f0f0fu) << 4);
    v = ((v >> 2) & 0x3333333333333333u) | ((v & 0x3333333333333333u) << 2);
    return ((v >> 1) & 0x5555555555555555u) | ((v & 0x5555555555555555u) << 1);
}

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

/* The coins of one run: SplitMix64's finalizer (hash.h's smpi_mix64). */
static inline uint64_t smpi_owen_coins(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9u;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebu;
    return x ^ (x >> 31);
}

/*
 * The flip mask of smp_owen_scramble64 for the bits of v below its top len
 * bits; len is 0 or follows a set bit of v (a run boundary).
 *
 * Owen's scramble flips bit k of v by a fair coin chosen by the node, the
 * k-1 bits above it.  A node's prefix is some q ending in a set bit (or
 * empty) followed by z zeros; its coin is bit 63-|q|-z of one hash of q.
 * The pairs (q, z) name every node once, so all coins are independent, and a
 * value costs one hash per run: popcount(v) + 1 hashes.
 */
static inline uint64_t smpi_owen_flips64(uint64_t v, uint64_t key, unsigned len)
{
    uint64_t flips = 0;
    while (len < 64) {
        /* the node q (the top len bits of v), marked by a leading 1 */
        uint64_t q = len ? (v >> (64 - len)) | (UINT64_C(1) << len) : 1;
        uint64_t coins = smpi_owen_coins(q ^ key);
        uint64_t open = ~UINT64_C(0) >> len, rest = v & open;
        if (!rest)
            return flips | (coins & open);
        /* this run covers the zeros down to and including the next set bit */
        unsigned b = smpi_top_bit64(rest);
        flips |= coins & open & ~((UINT64_C(1) << b) - 1);
        len = 64 - b;
    }
    return flips;
}

#endif
