/* pmj02: progressive multi-jittered (0,2) sequences (Christensen, Kensler,
 * Kilpatrick 2018, "Progressive Multi-Jittered Sample Sequences", EGSR).
 * Every prefix of 2^m points has one point in every elementary interval
 * [a/2^k, (a+1)/2^k) x [b/2^(m-k), (b+1)/2^(m-k)) of area 2^-m.
 *
 * Construction, random access: Helmer, Christensen and Kensler (2021,
 * "Stochastic Generation of (t,s) Sample Sequences", EGSR) show that the
 * pmj02 sequence is a nested uniform (Owen) scrambling of the base-2 (0,2)
 * sequence (van der Corput, Sobol' dimension 2).  So point i is that
 * sequence's point i with every bit flipped by a hash of the bits above it
 * (32 levels; below them, uniform bits hashed from the whole prefix, which is
 * Owen scrambling carried to full double precision).  Pairs of dimensions
 * (0,1), (2,3), ... are scrambled independently; pair p >= 1 also reads its
 * index through a shuffle that maps every block [2^m, 2^(m+1)) onto itself,
 * so each pair keeps the property for every power-of-two prefix while pairs
 * are decorrelated.  O(32) hashes per coordinate; no tables. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "core/bits.h"
#include "core/hash.h"

/* Sobol' dimension 2 (primitive polynomial x + 1): the generator matrix is
 * Pascal's triangle mod 2; column k is v_k = v_{k-1} ^ (v_{k-1} >> 1). */
static uint32_t sobol2(uint32_t i)
{
    uint32_t r = 0, v = 0x80000000u;
    for (; i; i >>= 1, v ^= v >> 1)
        if (i & 1)
            r ^= v;
    return r;
}

/* Owen scrambling of the 32-bit binary fraction v: bit b (from the top) is
 * flipped by a hash of the bits above it; then 21 more uniform bits hashed
 * from all 32 give a double with 53 bits, exact, below 1. */
static double owen_to_double(uint32_t v, uint64_t key)
{
    uint32_t out = v;
    for (unsigned depth = 0; depth < 32; depth++) {
        uint64_t node = ((uint64_t)v >> (32 - depth)) | ((uint64_t)1 << depth);
        out ^= (uint32_t)(smpi_mix64(key ^ (node * 0x9e3779b97f4a7c15u)) >> 63) << (31 - depth);
    }
    uint64_t tail = smpi_mix64(key + 0xda942042e4dd58b5u * ((uint64_t)v + 1)) >> 43;
    return (double)(((uint64_t)out << 21) | tail) * 0x1p-53;
}

/* A permutation of [0, 2^32) that maps each [2^m, 2^(m+1)) onto itself:
 * below the top set bit, each bit is flipped by a hash of the bits above it. */
static uint32_t block_shuffle(uint32_t i, uint64_t key)
{
    uint32_t out = i;
    for (int b = 30; b >= 0; b--) {
        uint64_t above = i >> (b + 1);
        if (above)
            out ^= (uint32_t)(smpi_hash3(key, above, (uint64_t)b) >> 63) << b;
    }
    return out;
}

static double pmj02_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    unsigned pair = dim / 2;
    uint64_t key = smpi_hash3(s->params.seed, dim, 0x706d6a3032u);
    uint32_t idx = (uint32_t)i;
    if (pair > 0)
        idx = block_shuffle(idx, smpi_hash3(s->params.seed, pair, 0x73687566u));
    return owen_to_double(dim % 2 ? sobol2(idx) : smpi_reverse32(idx), key);
}

const struct smp_family smp_family_pmj02 = {
    .info = { "pmj02", NULL, "progressive multi-jittered (0,2) sequence, Owen-scrambled form",
              SMP_KIND_SEQUENCE, 1024, 0, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 32 },
    .value = pmj02_value,
};
