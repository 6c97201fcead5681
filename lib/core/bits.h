/* Internal: bit tricks every module shares -- bit reversal, the positions of
 * the highest and lowest set bits, and the top 53 bits of a word as a double
 * in [0,1).  Pure functions: the same bits on every platform. */
#ifndef SMP_BITS_H
#define SMP_BITS_H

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

/* The 32 bits of v mirrored (the base-2 van der Corput digits of v). */
static inline uint32_t smpi_reverse32(uint32_t v)
{
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
}

/* The 64 bits of v mirrored, byte swap first where the compiler has one. */
static inline uint64_t smpi_reverse64(uint64_t v)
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

/* The top 53 bits as a double in [0,1): exact, never 1.0.  Converted through
 * int64_t (the value fits in 53 bits): one instruction on x86-64, where an
 * unsigned 64-bit conversion takes a branch and several. */
static inline double smpi_unit_from_bits(uint64_t bits)
{
    return (double)(int64_t)(bits >> 11) * 0x1p-53;
}

#endif
