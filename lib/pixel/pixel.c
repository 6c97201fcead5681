/* The pixel sampler object: creation by name, the sample functions, the
 * domain tree and the camera sample (PBRT 7.2, the image sampling
 * interface; pbrt-v4's Sampler and CameraSample; OpenQMC's domain tree). */
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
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

/* The back-end's fraction; past dims, independent values (as pbrt pads). */
static inline uint64_t bits_of(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                               uint64_t index, unsigned dim, uint64_t key)
{
    /* a division only for a pixel outside the image (predicted away) */
    if (px >= s->p.width)
        px %= s->p.width;
    if (py >= s->p.height)
        py %= s->p.height;
    if (dim >= s->p.dims)
        return smpi_pixel_independent(s, px, py, index, dim, key);
    return s->be->bits(s, px, py, index, dim, key);
}

/* The top 24 bits: exactly representable, below 1. */
static inline float float_of(uint64_t bits) { return (float)(uint32_t)(bits >> 40) * 0x1p-24f; }

double smp_pixel_sample(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                        unsigned dim)
{
    return smpi_unit_from_bits(bits_of(s, px, py, index, dim, s->root_key));
}

float smp_pixel_sample_float(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                             uint64_t index, unsigned dim)
{
    return float_of(bits_of(s, px, py, index, dim, s->root_key));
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
    n = n < 4 ? n : 4;
    for (unsigned j = 0; j < n; j++)
        out[j] = smpi_unit_from_bits(bits_of(d->sampler, d->px, d->py, d->index, j, d->key));
}

void smp_pixel_draw_float(const struct smp_pixel_domain *d, unsigned n, float *out)
{
    n = n < 4 ? n : 4;
    for (unsigned j = 0; j < n; j++)
        out[j] = float_of(bits_of(d->sampler, d->px, d->py, d->index, j, d->key));
}

/* Shirley and Chiu (1997), "A Low Distortion Map Between Disk and Square":
 * each square ring goes to a disk ring, angles proportional along it. */
static void concentric_disk(double u0, double u1, double out[2])
{
    double x = 2.0 * u0 - 1.0, y = 2.0 * u1 - 1.0, r, t, sn, cs;
    if (x == 0.0 && y == 0.0) {
        out[0] = out[1] = 0.0;
        return;
    }
    if (x * x > y * y) {
        r = x;
        t = 0.25 * (y / x);          /* angle / pi */
    } else {
        r = y;
        t = 0.5 - 0.25 * (x / y);
    }
    smpi_sincospi(t, &sn, &cs);
    out[0] = r * cs;
    out[1] = r * sn;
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
    concentric_disk(l0, l1, cs->lens);
    cs->time = smp_pixel_sample(s, px, py, index, 4);
}
