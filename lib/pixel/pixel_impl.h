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

typedef uint64_t smpi_pixel_fn(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                               uint64_t index, unsigned dim, uint64_t key);

struct smpi_pixel_backend {
    struct smp_pixel_info info;
    int (*init)(smp_pixel_sampler *s);   /* tables; SMP_OK or an error */
    smpi_pixel_fn *bits;
};

/* A 256-entry-per-byte form of a Sobol' generator matrix: the fraction of
 * index i is the XOR of byte[b][(i >> 8b) & 255] over its bytes. */
typedef uint64_t smpi_sobol_bytes[8][256];

struct smp_pixel_sampler {
    const struct smpi_pixel_backend *be;
    struct smp_pixel_params p;
    uint64_t root_key;
    uint64_t max_index;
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

/* A uniform 64-bit fraction of a hash, for dimensions past p.dims.  (Here,
 * inline, and not in pixel.c: the back-ends' objects use it and pixel.c
 * names the back-ends, which would make a cycle of objects.) */
static inline uint64_t smpi_pixel_independent(const smp_pixel_sampler *s, uint32_t px,
                                              uint32_t py, uint64_t index, unsigned dim,
                                              uint64_t key)
{
    (void)s;
    return smpi_hash3(smpi_pixel_key(key, px, py), index, dim);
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

#endif
