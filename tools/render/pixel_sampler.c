/* Per-pixel rotated sample patterns from the sampler registry. */
#include "render/pixel_sampler.h"

#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"

static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double pixel_hash_unit(uint64_t a, uint64_t b, uint64_t c)
{
    uint64_t h = mix64(a + 0x9e3779b97f4a7c15ULL);
    h = mix64(h ^ (b + 0x9e3779b97f4a7c15ULL));
    h = mix64(h ^ (c + 0x9e3779b97f4a7c15ULL));
    return (double)(h >> 11) * 0x1p-53;
}

int pixel_sampler_init(struct pixel_sampler *ps, const char *name, unsigned dims, unsigned n,
                       uint64_t seed, int *usage, char *err, size_t errlen)
{
    const struct smp_sampler_info *in = smp_sampler_find(name);
    *usage = 1;
    ps->base = NULL;
    if (!in) {
        snprintf(err, errlen, "unknown sampler '%s' (sampgen --list)", name);
        return -1;
    }
    if (in->max_dims < dims) {
        snprintf(err, errlen, "sampler %s has %u dimension%s, the scene reads %u", name,
                 in->max_dims, in->max_dims == 1 ? "" : "s", dims);
        return -1;
    }
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.n = n;
    p.seed = seed;
    smp_sampler *s;
    int rc = smp_sampler_create(name, &p, &s);
    if (rc != SMP_OK) {
        snprintf(err, errlen, "sampler %s: %s", name, smp_strerror(rc));
        return -1;
    }
    *usage = 0;
    ps->dims = dims;
    ps->n = n;
    ps->seed = seed;
    ps->base = malloc(sizeof(double) * dims * (size_t)n);
    rc = ps->base ? smp_sampler_fill(s, 0, n, ps->base) : SMP_ENOMEM;
    smp_sampler_free(s);
    if (rc != SMP_OK) {
        snprintf(err, errlen, "sampler %s: %s", name, smp_strerror(rc));
        pixel_sampler_free(ps);
        return -1;
    }
    return 0;
}

void pixel_sampler_free(struct pixel_sampler *ps)
{
    free(ps->base);
    ps->base = NULL;
}

void pixel_sampler_shift(const struct pixel_sampler *ps, uint64_t pixel, double *shift)
{
    for (unsigned d = 0; d < ps->dims; d++)
        shift[d] = pixel_hash_unit(ps->seed, pixel, d);
}
