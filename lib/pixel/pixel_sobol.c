/* The Sobol' back-ends: sobol (one sequence over the image, as pbrt-v4's
 * SobolSampler), paddedsobol (per pixel and pair), sobolbn (its blue-noise
 * variant) and zsobol (Ahmed and Wonka 2020).  The generator matrices of the
 * dimensions used are tabulated per byte of the index at creation; the
 * randomization is the hash-based nested (Owen) scramble of Laine-Karras
 * and Burley (lib/sequence/owen.h), which keeps every elementary interval. */
#include <stdlib.h>

#include "pixel/pixel_impl.h"
#include "sequence/owen.h"

int smpi_sobol_bytes_init(smp_pixel_sampler *s, unsigned n)
{
    s->sob = malloc(n * sizeof *s->sob);
    if (!s->sob)
        return SMP_ENOMEM;
    s->ntab = n;
    for (unsigned d = 0; d < n; d++) {
        uint64_t col[SMP_SOBOL_COLUMNS];
        if (smp_sobol_matrix(d, col) != SMP_OK)
            return SMP_EINVAL;
        /* entry v of byte b: the XOR of the columns of v's set bits */
        for (unsigned b = 0; b < 8; b++) {
            s->sob[d][b][0] = 0;
            for (unsigned v = 1; v < 256; v++) {
                unsigned low = smpi_low_bit64(v);
                s->sob[d][b][v] = s->sob[d][b][v & (v - 1)] ^ col[8 * b + low];
            }
        }
    }
    return SMP_OK;
}

/* Owen scramble of the fraction v by the hash-based nested scramble keyed by h. */
static inline uint64_t scramble(uint64_t v, uint64_t h)
{
    return smpi_fastowen64(v, h, smpi_mix64(h) | 1);
}

/* ---- sobol: one (0,2) sequence over the image (pbrt-v4's SobolSampler).
 * The image is a 2^m x 2^m grid of cells of the first two dimensions; the
 * first 2^(2m) points put one point in each cell, and so does every aligned
 * block of 2^(2m) (a (0,2)-sequence).  Sample i of a pixel is the point of
 * block i in the pixel's cell: index (i << 2m) | d with d solving a 2m x 2m
 * linear system over GF(2) (the cell's top bits are linear in the index's
 * bits), inverted once here.  The later dimensions are the sequence's,
 * Owen-scrambled over the whole image. */
static int sobol_init(smp_pixel_sampler *s)
{
    uint32_t side = s->p.width > s->p.height ? s->p.width : s->p.height;
    unsigned m = 1;
    while (((uint64_t)1 << m) < side)
        m++;
    if (m > 16)
        return SMP_ERANGE;
    unsigned dims = s->p.dims > 5 ? s->p.dims : 5;
    if (dims > SMP_SOBOL_MAX_DIMS)
        return SMP_EINVAL;
    int rc = smpi_sobol_bytes_init(s, dims);
    if (rc != SMP_OK)
        return rc;
    s->log2n = m;
    unsigned n = 2 * m;
    /* column k of A: the cell bits (x's top m, then y's top m) of index bit k */
    uint64_t a[32], inv[32];
    for (unsigned k = 0; k < n; k++) {
        uint64_t x = s->sob[0][k / 8][1u << (k % 8)], y = s->sob[1][k / 8][1u << (k % 8)];
        a[k] = (x >> (64 - m)) << m | (y >> (64 - m));
        inv[k] = (uint64_t)1 << k;
    }
    /* Gauss-Jordan on the columns: reduce A to the identity, the same
     * column operations turning the identity into the inverse's columns
     * (after the sort by pivot row below). */
    for (unsigned r = 0; r < n; r++) {
        unsigned c = r;
        while (c < n && !(a[c] >> r & 1))
            c++;
        if (c == n)
            return SMP_EINVAL;   /* not (0,2): cannot happen for Sobol' 0, 1 */
        uint64_t t = a[c]; a[c] = a[r]; a[r] = t;
        t = inv[c]; inv[c] = inv[r]; inv[r] = t;
        for (unsigned k = 0; k < n; k++)
            if (k != r && (a[k] >> r & 1)) {
                a[k] ^= a[r];
                inv[k] ^= inv[r];
            }
    }
    /* now column r of A is e_r: target bit r needs index bits inv[r] */
    for (unsigned r = 0; r < n; r++)
        s->inv[r] = inv[r];
    s->max_index = n >= 64 ? 1 : (uint64_t)1 << (64 - n);
    return SMP_OK;
}

static uint64_t sobol_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                           unsigned dim, uint64_t key)
{
    unsigned m = s->log2n, n = 2 * m;
    uint64_t hi = index << n;
    /* the cell bits wanted, less those the high part of the index gives */
    uint64_t x = smpi_sobol_from_bytes(s->sob[0], hi), y = smpi_sobol_from_bytes(s->sob[1], hi);
    uint64_t t = ((uint64_t)px << m | py) ^ ((x >> (64 - m)) << m | (y >> (64 - m)));
    uint64_t d = 0;
    for (; t; t &= t - 1)
        d ^= s->inv[smpi_low_bit64(t)];
    uint64_t v = smpi_sobol_from_bytes(s->sob[dim], hi | d);
    if (dim >= 2)
        return scramble(v, smpi_mix64(key + dim));
    /* The position inside the pixel, scrambled by a tree keyed by the pixel:
     * an Owen scramble of the image's sequence below the pixel level (the
     * cells stay), without which neighbours' positions are nearly
     * complementary (correlation -0.98 at one index). */
    return scramble(v << m, smpi_mix64(smpi_pixel_key(key, px, py) + dim));
}

const struct smpi_pixel_backend smpi_pixel_sobol_be = {
    { "sobol", "one Sobol' sequence over the image (pbrt-v4's SobolSampler), Owen-scrambled", 1, 0 },
    sobol_init, sobol_bits,
};

/* ---- paddedsobol: Sobol' dimensions 0 and 1 for every pair of every
 * pixel, the index XORed with a hash of (pixel, pair) (an aligned block
 * again: a net at each 2^k prefix) and each value Owen-scrambled by a hash
 * of (pixel, pair, axis).  Indices below 2^32 keep a 32-bit offset. */
static int two_tables(smp_pixel_sampler *s)
{
    s->max_index = UINT64_MAX;
    return smpi_sobol_bytes_init(s, 2);
}

static inline uint64_t padded(const smp_pixel_sampler *s, uint64_t index, unsigned dim,
                              uint64_t pk)
{
    uint64_t i = index ^ (pk >> 32);
    return scramble(smpi_sobol_from_bytes(s->sob[dim & 1], i), smpi_mix64(pk + 1 + (dim & 1)));
}

static uint64_t paddedsobol_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                 uint64_t index, unsigned dim, uint64_t key)
{
    return padded(s, index, dim, smpi_mix64(smpi_pixel_key(key, px, py) + dim / 2));
}

const struct smpi_pixel_backend smpi_pixel_paddedsobol_be = {
    { "paddedsobol", "Sobol' (0,2) per pixel and pair, Owen-scrambled from a hash of both", 1, 0 },
    two_tables, paddedsobol_bits,
};

/* ---- sobolbn: paddedsobol's pattern shared by every pixel (offset and
 * scramble per pair), then digitally shifted by a blue-noise rank tile (see
 * pmj02bn). */
static int sobolbn_init(smp_pixel_sampler *s)
{
    int rc = two_tables(s);
    if (rc != SMP_OK)
        return rc;
    s->rank = malloc((size_t)SMPI_BN_SIDE * SMPI_BN_SIDE * sizeof *s->rank);
    return s->rank ? smpi_bn_rank_tile(s->rank) : SMP_ENOMEM;
}

static uint64_t sobolbn_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                             uint64_t index, unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(key + dim / 2);
    return padded(s, index, dim, pk) ^
           smpi_bn_dither(s->rank, px, py, smpi_mix64(pk + 3 + (dim & 1)));
}

const struct smpi_pixel_backend smpi_pixel_sobolbn_be = {
    { "sobolbn", "Owen-scrambled Sobol' with a blue-noise dither per pixel: blue-noise error", 1, 1 },
    sobolbn_init, sobolbn_bits,
};

/* ---- zsobol (Ahmed and Wonka 2020, "Screen-Space Blue-Noise Diffusion of
 * Monte Carlo Sampling Error via Hierarchical Ordering of Pixels"): the
 * pixels in Morton order, pixel p's samples the block p of one Sobol'
 * sequence, so that every 2^j x 2^j square of pixels holds a net.  Each
 * base-4 digit of the index goes through one of the 24 permutations of
 * {0,1,2,3}, chosen by a hash of the digits above it and the pair: the
 * order within each square of four is random, the nets stay. */
static const uint8_t perm4[24][4] = {
    {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1},
    {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0},
    {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {2, 3, 1, 0},
    {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0},
};

static uint64_t morton2(uint32_t x, uint32_t y)
{
    uint64_t r = 0;
    for (unsigned b = 0; b < 32 && (x >> b | y >> b); b++)
        r |= ((uint64_t)(x >> b & 1) << (2 * b + 1)) | ((uint64_t)(y >> b & 1) << (2 * b));
    return r;
}

static int zsobol_init(smp_pixel_sampler *s)
{
    uint32_t side = s->p.width > s->p.height ? s->p.width : s->p.height;
    unsigned r = 0, l = 0;
    while (((uint64_t)1 << r) < side)
        r++;
    while (((uint64_t)1 << l) < s->p.spp)
        l++;
    if (r > 16 || 2 * r + l > 64)
        return SMP_ERANGE;
    s->res_bits = r;
    s->log2n = l;
    int rc = smpi_sobol_bytes_init(s, 2);
    s->max_index = (uint64_t)1 << l;
    return rc;
}

static uint64_t zsobol_index(const smp_pixel_sampler *s, uint64_t z, uint64_t pk)
{
    unsigned total = 2 * s->res_bits + s->log2n, odd = total & 1;
    uint64_t out = 0;
    /* digits from the top; the one below the top digits is a single bit when
     * total is odd (flipped by a hash of the bits above) */
    for (int sh = (int)total - 2; sh >= (int)odd; sh -= 2) {
        uint64_t digit = z >> sh & 3, above = sh + 2 < 64 ? z >> (sh + 2) : 0;
        unsigned p = (unsigned)(smpi_mix64(above ^ pk) % 24);
        out |= (uint64_t)perm4[p][digit] << sh;
    }
    if (odd)
        out |= (z & 1) ^ (smpi_mix64((z >> 1) ^ pk ^ 0x5bd1e995u) & 1);
    return out;
}

static uint64_t zsobol_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                            unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(key + dim / 2);
    uint64_t z = morton2(px, py) << s->log2n | (index & (s->max_index - 1));
    uint64_t i = zsobol_index(s, z, pk);
    return scramble(smpi_sobol_from_bytes(s->sob[dim & 1], i), smpi_mix64(pk + 1 + (dim & 1)));
}

const struct smpi_pixel_backend smpi_pixel_zsobol_be = {
    { "zsobol", "Morton-ordered Sobol' (Ahmed and Wonka 2020): blue-noise error", 0, 1 },
    zsobol_init, zsobol_bits,
};
