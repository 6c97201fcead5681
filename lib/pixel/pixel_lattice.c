/* The rank-1 lattice back-ends (as OpenQMC's lattice and latticebn): the
 * extensible lattice sequence of lib/sequence/lattice.h, x_j(i) =
 * frac(phi_2(i) z_j), with z the lattice helper's embedded CBC vector.
 * Per pixel (lattice) or per key (latticebn) the index is XORed with an
 * offset c: for i < 2^k, phi_2(i ^ c) = phi_2(j) + phi_2(c's bits >= k),
 * j < 2^k, so each 2^k prefix is the 2^k-point lattice shifted; then a
 * Cranley-Patterson rotation per dimension, in 64-bit fixed point (an
 * integer add mod 2^64), which shifts it again.  Every z_j is odd: each
 * dimension of a 2^k prefix hits each of the 2^k strata once.  latticebn
 * adds a blue-noise rotation from the rank tile (a shift keeps the lattice,
 * where the Sobol' variants need an XOR). */
#include <stdlib.h>

#include "pixel/pixel_impl.h"
#include "sequence/lattice.h"

static int lattice_init(smp_pixel_sampler *s)
{
    if (s->p.dims > SMPI_LATTICE_MAX_DIMS)
        return SMP_EINVAL;
    s->max_index = (uint64_t)1 << 32;
    return SMP_OK;
}

static inline uint64_t lattice_point(uint64_t index, unsigned dim, uint64_t pk)
{
    uint32_t i = (uint32_t)(index ^ (pk >> 32));
    uint32_t x = smpi_reverse32(i) * smpi_lattice_z[dim];   /* mod 2^32 */
    return ((uint64_t)x << 32) + smpi_mix64(pk + 1 + dim);
}

static uint64_t lattice_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                             unsigned dim, uint64_t key)
{
    (void)s;
    return lattice_point(index, dim, smpi_pixel_key(key, px, py));
}

const struct smpi_pixel_backend smpi_pixel_lattice_be = {
    { "lattice", "rank-1 lattice sequence (embedded CBC vector), offset and rotated per pixel", 1, 0 },
    lattice_init, lattice_bits,
};

static int latticebn_init(smp_pixel_sampler *s)
{
    int rc = lattice_init(s);
    if (rc != SMP_OK)
        return rc;
    s->rank = malloc((size_t)SMPI_BN_SIDE * SMPI_BN_SIDE * sizeof *s->rank);
    return s->rank ? smpi_bn_rank_tile(s->rank) : SMP_ENOMEM;
}

static uint64_t latticebn_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                               uint64_t index, unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(key);
    return lattice_point(index, dim, pk) +
           smpi_bn_dither(s->rank, px, py, smpi_mix64(pk + 0x100 + dim));
}

const struct smpi_pixel_backend smpi_pixel_latticebn_be = {
    { "latticebn", "the rank-1 lattice with a blue-noise rotation per pixel: blue-noise error", 1, 1 },
    latticebn_init, latticebn_bits,
};
