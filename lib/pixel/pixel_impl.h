/* Internal: the pixel sampler object and the back-end interface.  Every
 * back-end answers (pixel, index, dimension, key) with a 64-bit binary
 * fraction; the public functions turn it into a double (top 53 bits) or a
 * float (top 24 bits), so neither can round up to 1.  key seeds the
 * randomization: the sampler's root key for smp_pixel_sample, a domain's
 * key for smp_pixel_draw. */
#ifndef SMP_PIXEL_IMPL_H
#define SMP_PIXEL_IMPL_H

#include <stdint.h>

#include "sampling.h"
#include "core/hash.h"
#include "sequence/radix.h"
#include "sequence/owen.h"

/* key is the key dimension dim reads: the pixel's, smpi_pixel_key(domain
 * key, px, py), where the back-end's pixel_key says so, else the domain's
 * own.  The caller hashes the pixel once for every dimension it draws of a
 * sample (a draw of four: one hash of the pixel, not four), and one key
 * keeps the arguments in registers (six). */
typedef uint64_t smpi_pixel_fn(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                               uint64_t index, unsigned dim, uint64_t key);
/* Dimensions 2j and 2j+1 at once into out (bits of 2j, of 2j+1), key as
 * for dimension 2j: what the two share (the pair's key, its permutation,
 * zsobol's reordered index) is computed once.  The same values as two
 * calls of bits. */
typedef void smpi_pixel_pair_fn(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                uint64_t index, unsigned j, uint64_t key, uint64_t out[2]);

/* Which dimensions read the pixel's key: none, every one, or 0 and 1 only. */
enum { SMPI_PK_NONE = 0, SMPI_PK_ALL = 1, SMPI_PK_LOW2 = 2 };

struct smpi_pixel_backend {
    struct smp_pixel_info info;
    int (*init)(smp_pixel_sampler *s);   /* tables; SMP_OK or an error */
    smpi_pixel_fn *bits;
    int pixel_key;                       /* SMPI_PK_* */
    smpi_pixel_pair_fn *pair;            /* NULL: bits twice */
};

/* A 256-entry-per-byte form of a Sobol' generator matrix: the fraction of
 * index i is the XOR of byte[b][(i >> 8b) & 255] over its bytes. */
typedef uint64_t smpi_sobol_bytes[8][256];

struct smp_pixel_sampler {
    const struct smpi_pixel_backend *be;
    struct smp_pixel_params p;
    uint64_t root_key;
    uint64_t max_index;
    unsigned pk_below;            /* dimensions below it read the pixel's key */
    uint32_t nx, ny;              /* stratified, cmj, grid: spp = nx ny */
    unsigned log2n;               /* pmj02: table size; zsobol: samples; sobol: pixel bits */
    unsigned res_bits;            /* zsobol: Morton bits per axis */
    unsigned ntab;                /* Sobol' byte tables held */
    smpi_sobol_bytes *sob;        /* ntab of them */
    uint64_t inv[32];             /* sobol: the pixel-finding matrix, inverted (columns) */
    uint32_t *pmj;                /* pmj02: 2^log2n (x, y) pairs, 32-bit fractions */
    uint64_t *tile;               /* bestcandidate: spp (x, y) pairs, 64-bit fractions */
    uint16_t *rank;               /* blue-noise variants: a rank tile, SMPI_BN_SIDE^2 */
    uint64_t h_s2, h_s3, h_stride, h_off2, h_off3;   /* halton: scales and CRT multipliers */
    unsigned h_j, h_k;
    struct smpi_radix *rad;       /* halton: the radix of each dimension's base, p.dims */
};

/* The blue-noise rank tile: side 64, ranks 0 .. 4095 (void and cluster). */
enum { SMPI_BN_LOG2 = 6, SMPI_BN_SIDE = 1 << SMPI_BN_LOG2 };
int smpi_bn_rank_tile(uint16_t *rank);
/* The rank of pixel (x, y) under the toroidal offset chosen by h, as the
 * top 12 bits of a 64-bit fraction (the dither the bn variants XOR in). */
static inline uint64_t smpi_bn_dither(const uint16_t *rank, uint32_t x, uint32_t y, uint64_t h)
{
    uint32_t tx = (x + (uint32_t)h) & (SMPI_BN_SIDE - 1);
    uint32_t ty = (y + (uint32_t)(h >> 32)) & (SMPI_BN_SIDE - 1);
    return (uint64_t)rank[ty * SMPI_BN_SIDE + tx] << (64 - 2 * SMPI_BN_LOG2);
}

/* The key of a pixel under key: one hash of both. */
static inline uint64_t smpi_pixel_key(uint64_t key, uint32_t px, uint32_t py)
{
    return smpi_mix64(key ^ smpi_mix64(((uint64_t)py << 32 | px) + 0x9e3779b97f4a7c15u));
}

/* The Sobol' fraction of index i from byte tables t. */
static inline uint64_t smpi_sobol_from_bytes(const smpi_sobol_bytes t, uint64_t i)
{
    uint64_t r = 0;
    for (unsigned b = 0; i; b++, i >>= 8)
        r ^= t[b][i & 255];
    return r;
}
int smpi_sobol_bytes_init(smp_pixel_sampler *s, unsigned n);

/* A uniform 64-bit fraction of a hash of the pixel's key pk, for
 * dimensions past p.dims.  (Here, inline, and not in pixel.c: the
 * back-ends' objects use it and pixel.c names the back-ends, which would
 * make a cycle of objects.) */
static inline uint64_t smpi_pixel_independent(uint64_t pk, uint64_t index, unsigned dim)
{
    return smpi_hash3(pk, index, dim);
}

/* The most balanced factorisation spp = nx ny, nx >= ny. */
static inline void smpi_pixel_factor(uint32_t spp, uint32_t *nx, uint32_t *ny)
{
    uint32_t y = 1;
    for (uint32_t d = 1; (uint64_t)d * d <= spp; d++)
        if (spp % d == 0)
            y = d;
    *ny = y;
    *nx = spp / y;
}

extern const struct smpi_pixel_backend smpi_pixel_independent_be, smpi_pixel_stratified_be,
    smpi_pixel_grid_be, smpi_pixel_cmj_be, smpi_pixel_bestcandidate_be, smpi_pixel_pmj02_be,
    smpi_pixel_pmj02bn_be, smpi_pixel_halton_be, smpi_pixel_sobol_be, smpi_pixel_paddedsobol_be,
    smpi_pixel_sobolbn_be, smpi_pixel_zsobol_be, smpi_pixel_lattice_be, smpi_pixel_latticebn_be;


/* The index of a pair's sample, Owen-scrambled top-down over its low `bits`
 * bits (1..64) under key: each bit flipped by a hash of the bits above it
 * (Laine-Karras, smpi_fastowen64), so the first 2^k indices still map onto
 * one aligned block of 2^k (a (0,k,2)-net of a (0,2)-sequence, as an XOR
 * offset gives), but two pairs with other keys run through their blocks in
 * unrelated orders.  An XOR offset alone gave every pair the same order up
 * to a constant: in a digital sequence point i ^ c is point i XOR point c,
 * so the top strata of pairs (0,1) and (2,3) were the same or opposite in
 * every sample of a pixel (the lens or time tied to the film position:
 * motion blur worse than independent sampling; Burley 2020, "Practical
 * hash-based Owen scrambling", shuffles the index for this). */
static inline uint64_t smpi_pixel_index_scramble(uint64_t index, unsigned bits, uint64_t key)
{
    unsigned sh = 64 - bits;
    uint64_t lo = bits == 64 ? index : index & (((uint64_t)1 << bits) - 1);
    return (index ^ lo) | (smpi_fastowen64(lo << sh, key, smpi_mix64(key) | 1) >> sh);
}

#endif
