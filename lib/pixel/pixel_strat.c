/* The stratified back-ends: independent, stratified (jittered), grid, cmj,
 * bestcandidate, pmj02 and pmj02bn.  Dimensions go in pairs (2k, 2k+1),
 * each pair its own randomization: "padding" (pbrt-v4, 8.5 and 8.7). */
#include <stdlib.h>

#include "pixel/pixel_impl.h"

/* A double in [0,1) as a 64-bit fraction (exact: 53 bits at most). */
static inline uint64_t frac_of(double v) { return (uint64_t)(v * 0x1p64); }

static uint64_t independent_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                 uint64_t index, unsigned dim, uint64_t key)
{
    return smpi_pixel_independent(s, px, py, index, dim, key);
}

static int independent_init(smp_pixel_sampler *s)
{
    s->max_index = UINT64_MAX;
    return SMP_OK;
}

const struct smpi_pixel_backend smpi_pixel_independent_be = {
    { "independent", "independent uniform values, a hash of (seed, pixel, index, dimension)", 1, 0 },
    independent_init, independent_bits,
};

static int factor_init(smp_pixel_sampler *s)
{
    smpi_pixel_factor(s->p.spp, &s->nx, &s->ny);
    return SMP_OK;
}

/* Jittered sampling (PBRT 7.3): the pair's nx x ny strata, each hit once,
 * in an order permuted by a hash of (pixel, pair) so that pairs are
 * randomly associated; the jitter a hash of (pixel, pair, stratum, axis). */
static uint64_t stratified_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                uint64_t index, unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(smpi_pixel_key(key, px, py) + dim / 2);
    uint64_t st = smp_permute(index % s->p.spp, s->p.spp, pk);
    uint64_t cell = dim & 1 ? st / s->nx : st % s->nx, n = dim & 1 ? s->ny : s->nx;
    double jitter = smpi_unit_from_bits(smpi_hash3(pk, st, dim & 1));
    double v = ((double)cell + jitter) / (double)n;
    return frac_of(v < 1.0 ? v : SMP_ONE_MINUS_EPSILON);
}

const struct smpi_pixel_backend smpi_pixel_stratified_be = {
    { "stratified", "jittered nx x ny strata per pixel and dimension pair, shuffled per pair", 0, 0 },
    factor_init, stratified_bits,
};

/* The regular grid: the nx x ny cell centres, the same in every pixel (at 1
 * spp the pixel centre), deterministic: no seed. */
static uint64_t grid_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                          unsigned dim, uint64_t key)
{
    (void)px, (void)py, (void)key;
    uint64_t st = index % s->p.spp;
    uint64_t cell = dim & 1 ? st / s->nx : st % s->nx, n = dim & 1 ? s->ny : s->nx;
    return frac_of(((double)cell + 0.5) / (double)n);
}

const struct smpi_pixel_backend smpi_pixel_grid_be = {
    { "grid", "the centres of an nx x ny grid in every pixel (the pixel centre at 1 spp)", 0, 0 },
    factor_init, grid_bits,
};

/* Kensler's correlated multi-jittered pattern (smp_cmj), nx x ny, its seed a
 * hash of (pixel, pair): a new permutation per pixel. */
static uint64_t cmj_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                         unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(smpi_pixel_key(key, px, py) + dim / 2);
    return frac_of(smp_cmj(index % s->p.spp, s->nx, s->ny, pk, dim & 1));
}

const struct smpi_pixel_backend smpi_pixel_cmj_be = {
    { "cmj", "correlated multi-jittered (Kensler 2013), permuted per pixel and pair", 0, 0 },
    factor_init, cmj_bits,
};

/* Best candidate: one toroidal tile of spp points (Mitchell's algorithm on
 * the torus, the library's bestcandidate) reused in every pixel, as the
 * notes say, under a toroidal rotation per (pixel, pair), which keeps
 * every toroidal distance of the tile (a rotation in 64-bit fixed point is
 * an integer add mod 2^64), and an order permuted per (pixel, pair). */
static int bestcandidate_init(smp_pixel_sampler *s)
{
    struct smp_params q;
    smp_params_default(&q);
    q.dims = 2;
    q.n = s->p.spp;
    q.seed = s->p.seed;
    smp_sampler *bc;
    int rc = smp_sampler_create_family(&smp_family_bestcandidate, &q, &bc);
    if (rc != SMP_OK)
        return rc;
    s->tile = malloc(2 * (size_t)s->p.spp * sizeof *s->tile);
    if (!s->tile) {
        smp_sampler_free(bc);
        return SMP_ENOMEM;
    }
    for (uint64_t i = 0; i < s->p.spp; i++)
        for (unsigned d = 0; d < 2; d++)
            s->tile[2 * i + d] = frac_of(smp_sampler_value(bc, i, d));
    smp_sampler_free(bc);
    return SMP_OK;
}

static uint64_t bestcandidate_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                   uint64_t index, unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(smpi_pixel_key(key, px, py) + dim / 2);
    uint64_t k = smp_permute(index % s->p.spp, s->p.spp, pk);
    return s->tile[2 * k + (dim & 1)] + smpi_mix64(pk + 1 + (dim & 1));
}

const struct smpi_pixel_backend smpi_pixel_bestcandidate_be = {
    { "bestcandidate", "a toroidal best-candidate tile of spp points, rotated per pixel and pair", 0, 0 },
    bestcandidate_init, bestcandidate_bits,
};

/* pmj02 (Christensen, Kensler, Kilpatrick 2018) through hashing rather than
 * per-pixel tables: one table of the library's pmj02 sequence, 2^m points
 * (m >= 12, 2^m >= 4 spp, up to 2^20), made at creation; pixel and pair choose a block
 * offset c (index XOR c: the points of an aligned block of a (0,2) sequence,
 * a (0,k,2)-net at every 2^k prefix) and a digital shift (XOR of the
 * fraction, which keeps every elementary interval count).  The bits below the
 * table's 32 are hashed.  Indices past 2^m go on in further blocks, each
 * its own offset and shift. */
static int pmj02_init(smp_pixel_sampler *s)
{
    unsigned m = 12;
    while (m < 20 && ((uint64_t)1 << m) < 4 * (uint64_t)s->p.spp)
        m++;
    struct smp_params q;
    smp_params_default(&q);
    q.dims = 2;
    q.seed = s->p.seed;
    smp_sampler *pm;
    int rc = smp_sampler_create_family(&smp_family_pmj02, &q, &pm);
    if (rc != SMP_OK)
        return rc;
    size_t n = (size_t)1 << m;
    s->pmj = malloc(2 * n * sizeof *s->pmj);
    if (!s->pmj) {
        smp_sampler_free(pm);
        return SMP_ENOMEM;
    }
    for (size_t i = 0; i < n; i++)
        for (unsigned d = 0; d < 2; d++)
            s->pmj[2 * i + d] = (uint32_t)(frac_of(smp_sampler_value(pm, i, d)) >> 32);
    smp_sampler_free(pm);
    s->log2n = m;
    s->max_index = UINT64_MAX;
    return SMP_OK;
}

static inline uint64_t pmj02_point(const smp_pixel_sampler *s, uint64_t index, unsigned dim,
                                   uint64_t pk, uint64_t shift)
{
    uint64_t mask = ((uint64_t)1 << s->log2n) - 1;
    uint64_t h = smpi_mix64(pk ^ (index >> s->log2n));
    uint64_t t = (index ^ h) & mask;
    uint64_t hi = (uint64_t)s->pmj[2 * t + (dim & 1)] << 32;
    uint64_t lo = smpi_mix64(h + index) >> 32;
    return (hi | lo) ^ shift;
}

static uint64_t pmj02_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                           unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(smpi_pixel_key(key, px, py) + dim / 2);
    return pmj02_point(s, index, dim, pk, smpi_mix64(pk + 1 + (dim & 1)) & 0xffffffff00000000u);
}

const struct smpi_pixel_backend smpi_pixel_pmj02_be = {
    { "pmj02", "progressive multi-jittered (0,2), one table, offset and XOR-shifted per pixel", 1, 0 },
    pmj02_init, pmj02_bits,
};

/* pmj02bn: every pixel reads the same points (offsets per pair, not per
 * pixel), digitally shifted by a blue-noise rank tile: neighbouring pixels'
 * values differ in their top bits as the tile's ranks do, so the error of a
 * pixel and its neighbours' is negatively correlated (Georgiev and Fajardo
 * 2016's blue-noise dithering, with an XOR for the CP rotation so each
 * pixel keeps its nets). */
static int bn_init(smp_pixel_sampler *s)
{
    s->rank = malloc((size_t)SMPI_BN_SIDE * SMPI_BN_SIDE * sizeof *s->rank);
    return s->rank ? smpi_bn_rank_tile(s->rank) : SMP_ENOMEM;
}

static int pmj02bn_init(smp_pixel_sampler *s)
{
    int rc = pmj02_init(s);
    return rc == SMP_OK ? bn_init(s) : rc;
}

static uint64_t pmj02bn_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                             uint64_t index, unsigned dim, uint64_t key)
{
    uint64_t pk = smpi_mix64(key + dim / 2);
    uint64_t dither = smpi_bn_dither(s->rank, px, py, smpi_mix64(pk + 1 + (dim & 1)));
    return pmj02_point(s, index, dim, pk, dither);
}

const struct smpi_pixel_backend smpi_pixel_pmj02bn_be = {
    { "pmj02bn", "pmj02 with a blue-noise dither per pixel: blue-noise error", 1, 1 },
    pmj02bn_init, pmj02bn_bits,
};
