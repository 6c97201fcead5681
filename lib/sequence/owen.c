/* Base-2 scrambles of binary fractions: bit reversal, exact nested uniform
 * (Owen 1995) scrambling and its hash-based approximation (Laine and Karras
 * 2011, Burley 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4)). */
#include "core/bits.h"
#include "core/hash.h"
#include "sequence/owen.h"
#include "sampling.h"

uint32_t smp_reverse_bits32(uint32_t v)
{
    return smpi_reverse32(v);
}

uint64_t smp_reverse_bits64(uint64_t v)
{
    return smpi_reverse64(v);
}

uint64_t smpi_owen_key64(uint64_t seed)
{
    return smpi_mix64(seed + 0x9e3779b97f4a7c15u);
}

uint64_t smp_owen_scramble64(uint64_t v, uint64_t seed)
{
    return smpi_owen64(v, smpi_owen_key64(seed));
}

uint32_t smp_owen_scramble32(uint32_t v, uint32_t seed)
{
    /* the 32-bit fraction is the top half of a 64-bit one with zero low bits;
     * the zeros' coins come from the last run's hash and are dropped */
    uint64_t w = (uint64_t)v << 32;
    return (uint32_t)(smpi_owen64(w, smpi_owen_key64(seed)) >> 32);
}

/* Burley's Laine-Karras-style hash on reversed bits: each step (add, odd
 * multiply, xor with an even multiple) changes a bit only as a function of
 * the bits below it, so reversed back it is a nested scramble. */
uint32_t smp_fastowen_scramble32(uint32_t v, uint32_t seed)
{
    uint32_t x = smp_reverse_bits32(v);
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return smp_reverse_bits32(x);
}

/* The same on 64 bits, with even constants of our own (owen.h). */
uint64_t smp_fastowen_scramble64(uint64_t v, uint64_t seed)
{
    return smpi_fastowen64(v, seed, smpi_mix64(seed) | 1u);
}
