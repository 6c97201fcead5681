/* The pixel sampler object: creation by name, the sample functions, the
 * domain tree and the camera sample (PBRT 7.2, the image sampling
 * interface; pbrt-v4's Sampler and CameraSample; OpenQMC's domain tree). */
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "pixel/pixel_impl.h"

static const struct smpi_pixel_backend *const backends[] = {
    &smpi_pixel_independent_be, &smpi_pixel_stratified_be, &smpi_pixel_grid_be,
    &smpi_pixel_halton_be,      &smpi_pixel_sobol_be,      &smpi_pixel_paddedsobol_be,
    &smpi_pixel_zsobol_be,      &smpi_pixel_sobolbn_be,    &smpi_pixel_pmj02_be,
    &smpi_pixel_pmj02bn_be,     &smpi_pixel_lattice_be,    &smpi_pixel_latticebn_be,
    &smpi_pixel_cmj_be,         &smpi_pixel_bestcandidate_be,
};
enum { NBACKENDS = sizeof backends / sizeof backends[0] };

void smp_pixel_params_default(struct smp_pixel_params *p)
{
    if (!p)
        return;
    *p = (struct smp_pixel_params){ .width = 1, .height = 1, .spp = 16, .dims = 8, .seed = 0 };
}

size_t smp_pixel_list_count(void) { return NBACKENDS; }

const struct smp_pixel_info *smp_pixel_list_at(size_t k)
{
    return k < NBACKENDS ? &backends[k]->info : NULL;
}

static const struct smpi_pixel_backend *find(const char *name)
{
    for (size_t k = 0; name && k < NBACKENDS; k++)
        if (!strcmp(backends[k]->info.name, name))
            return backends[k];
    return NULL;
}

const struct smp_pixel_info *smp_pixel_find(const char *name)
{
    const struct smpi_pixel_backend *b = find(name);
    return b ? &b->info : NULL;
}

void smp_pixel_sampler_free(smp_pixel_sampler *s)
{
    if (!s)
        return;
    free(s->sob);
    free(s->pmj);
    free(s->tile);
    free(s->rank);
    free(s->rad);
    free(s);
}

int smp_pixel_sampler_create(const char *name, const struct smp_pixel_params *p,
                             smp_pixel_sampler **out)
{
    if (!out)
        return SMP_EINVAL;
    *out = NULL;
    const struct smpi_pixel_backend *be = find(name);
    if (!be || !p || !p->width || !p->height || !p->spp || !p->dims)
        return SMP_EINVAL;
    smp_pixel_sampler *s = calloc(1, sizeof *s);
    if (!s)
        return SMP_ENOMEM;
    s->be = be;
    s->p = *p;
    s->root_key = smpi_mix64(p->seed ^ 0x706978656c5f6b65u);
    s->max_index = p->spp;
    s->pk_below = be->pixel_key == SMPI_PK_ALL ? UINT_MAX : be->pixel_key == SMPI_PK_LOW2 ? 2 : 0;
    int rc = be->init ? be->init(s) : SMP_OK;
    if (rc != SMP_OK) {
        smp_pixel_sampler_free(s);
        return rc;
    }
    *out = s;
    return SMP_OK;
}

const struct smp_pixel_info *smp_pixel_sampler_get_info(const smp_pixel_sampler *s)
{
    return s ? &s->be->info : NULL;
}

uint64_t smp_pixel_sampler_max_index(const smp_pixel_sampler *s) { return s ? s->max_index : 0; }

/* The pixel inside the image: a division only for a pixel outside it
 * (predicted away). */
static inline void wrap(const smp_pixel_sampler *s, uint32_t *px, uint32_t *py)
{
    if (*px >= s->p.width)
        *px %= s->p.width;
    if (*py >= s->p.height)
        *py %= s->p.height;
}

/* Whether dimension dim reads the pixel's key. */
static inline int reads_pk(const smp_pixel_sampler *s, unsigned dim)
{
    return dim < s->pk_below || dim >= s->p.dims;
}

/* The back-end's fraction under the domain's key; past dims, independent
 * values (as pbrt pads).  pk: the pixel's key, where dim reads it. */
static inline uint64_t bits_of(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                               uint64_t index, unsigned dim, uint64_t key, uint64_t pk)
{
    if (dim >= s->p.dims)
        return smpi_pixel_independent(pk, index, dim);
    return s->be->bits(s, px, py, index, dim, dim < s->pk_below ? pk : key);
}

static inline uint64_t bits_one(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                uint64_t index, unsigned dim, uint64_t key)
{
    wrap(s, &px, &py);
    uint64_t pk = reads_pk(s, dim) ? smpi_pixel_key(key, px, py) : 0;
    return bits_of(s, px, py, index, dim, key, pk);
}

/* The top 24 bits: exactly representable, below 1. */
static inline float float_of(uint64_t bits) { return (float)(uint32_t)(bits >> 40) * 0x1p-24f; }

double smp_pixel_sample(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                        unsigned dim)
{
    return smpi_unit_from_bits(bits_one(s, px, py, index, dim, s->root_key));
}

float smp_pixel_sample_float(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                             uint64_t index, unsigned dim)
{
    return float_of(bits_one(s, px, py, index, dim, s->root_key));
}

/* Dimensions 0 .. n-1 (n <= 4) of d's sample: the pixel's key hashed once
 * for all of them, a pair at a time where the back-end has a pair path. */
static void draw_bits(const struct smp_pixel_domain *d, unsigned n, uint64_t *out)
{
    const smp_pixel_sampler *s = d->sampler;
    uint32_t px = d->px, py = d->py;
    wrap(s, &px, &py);
    int any = 0;
    for (unsigned j = 0; j < n; j++)
        any |= reads_pk(s, j);
    uint64_t pk = any ? smpi_pixel_key(d->key, px, py) : 0;
    unsigned j = 0;
    if (s->be->pair)
        for (; j + 2 <= n && j + 2 <= s->p.dims; j += 2)
            s->be->pair(s, px, py, d->index, j / 2, j < s->pk_below ? pk : d->key, out + j);
    for (; j < n; j++)
        out[j] = bits_of(s, px, py, d->index, j, d->key, pk);
}

struct smp_pixel_domain smp_pixel_domain_root(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                              uint64_t index)
{
    return (struct smp_pixel_domain){ .sampler = s, .index = index, .key = s->root_key,
                                      .px = px, .py = py };
}

struct smp_pixel_domain smp_pixel_domain_new(const struct smp_pixel_domain *d, uint64_t key)
{
    struct smp_pixel_domain c = *d;
    /* the child's key: a hash of the parent's and its own (a tree of keys) */
    c.key = smpi_mix64(d->key ^ smpi_mix64(key + 0x6a09e667f3bcc909u));
    return c;
}

void smp_pixel_draw(const struct smp_pixel_domain *d, unsigned n, double *out)
{
    uint64_t b[4];
    n = n < 4 ? n : 4;
    draw_bits(d, n, b);
    for (unsigned j = 0; j < n; j++)
        out[j] = smpi_unit_from_bits(b[j]);
}

void smp_pixel_draw_float(const struct smp_pixel_domain *d, unsigned n, float *out)
{
    uint64_t b[4];
    n = n < 4 ? n : 4;
    draw_bits(d, n, b);
    for (unsigned j = 0; j < n; j++)
        out[j] = float_of(b[j]);
}

void smp_pixel_camera_sample(const smp_pixel_sampler *s, const struct smp_filter_sampler *filter,
                             uint32_t px, uint32_t py, uint64_t index,
                             struct smp_camera_sample *cs)
{
    double u0 = smp_pixel_sample(s, px, py, index, 0), u1 = smp_pixel_sample(s, px, py, index, 1);
    if (filter) {
        double ox, oy;
        cs->weight = smp_filter_sample(filter, u0, u1, &ox, &oy);
        cs->film[0] = (double)px + 0.5 + ox;
        cs->film[1] = (double)py + 0.5 + oy;
    } else {
        cs->weight = 1.0;
        cs->film[0] = (double)px + u0;
        cs->film[1] = (double)py + u1;
    }
    double l0 = smp_pixel_sample(s, px, py, index, 2), l1 = smp_pixel_sample(s, px, py, index, 3);
    /* Shirley and Chiu's concentric map: lib/warp's (smp_warp(3)) */
    smp_warp_disk((const double[2]){ l0, l1 }, cs->lens);
    cs->time = smp_pixel_sample(s, px, py, index, 4);
}
