/* Internal: pieces of the base-2 Owen scramble the Sobol' sampler caches. */
#ifndef SMP_OWEN_H
#define SMP_OWEN_H

#include <stdint.h>

/* Position of the most significant set bit of v != 0. */
static inline unsigned smp_top_bit64(uint64_t v)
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
static inline unsigned smp_low_bit64(uint64_t v)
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

/* The seed as the scramble's hashes use it. */
uint64_t smp_owen_key64(uint64_t seed);

/* The flip mask of smp_owen_scramble64 for the bits of v below its top len
 * bits; len is 0 or follows a set bit of v (a run boundary). */
uint64_t smp_owen_flips64(uint64_t v, uint64_t key, unsigned len);

#endif
