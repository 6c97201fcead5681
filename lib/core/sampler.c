/* The generic sampler object: parameter checks, dispatch.  Nothing here refers
 * to the registry (lib/registry/registry.c): creating a sampler from its family
 * handle links that family only. */
#include <stdlib.h>
#include <string.h>

#include "core/hash.h"
#include "core/sampler_impl.h"

const char *smp_strerror(int status)
{
    switch (status) {
    case SMP_OK: return "success";
    case SMP_EINVAL: return "invalid argument";
    case SMP_ENOMEM: return "out of memory";
    case SMP_ENOTSUP: return "not supported by this sampler";
    case SMP_ERANGE: return "beyond the sampler's limits";
    case SMP_EFULL: return "could not place all points";
    default: return "unknown error";
    }
}

static const char *const scramble_names[SMP_SCRAMBLE_COUNT] = {
    "none", "shift", "xor", "owen", "fastowen", "baker"
};

const char *smp_scramble_name(enum smp_scramble s)
{
    return (unsigned)s < SMP_SCRAMBLE_COUNT ? scramble_names[s] : NULL;
}

int smp_scramble_from_name(const char *name)
{
    for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++)
        if (strcmp(name, scramble_names[s]) == 0)
            return s;
    return -1;
}

void smp_params_default(struct smp_params *p)
{
    memset(p, 0, sizeof *p);
    p->dims = 2;
    p->n = 1024;
    p->seed = 1;
    p->scramble = SMP_SCRAMBLE_NONE;
    p->jitter = 1.0;
}

const struct smp_sampler_info *smp_family_info(const struct smp_family *f)
{
    return &f->info;
}

int smp_sampler_create_family(const struct smp_family *f, const struct smp_params *p,
                              smp_sampler **out)
{
    *out = NULL;
    if (!f || !p || p->dims == 0)
        return SMP_EINVAL;
    if (p->dims > f->info.max_dims)
        return SMP_ERANGE;
    if ((unsigned)p->scramble >= SMP_SCRAMBLE_COUNT)
        return SMP_EINVAL;
    if (!(f->info.scrambles & SMP_SCRAMBLE_BIT(p->scramble)))
        return SMP_ENOTSUP;
    /* n = 0: an error, but for "as many as fit" at a given radius */
    int as_many = f->fill_to_radius && p->n == 0 && p->radius > 0;
    if (f->info.needs_n && !as_many && (p->n == 0 || p->n > f->info.max_n))
        return p->n == 0 ? SMP_EINVAL : SMP_ERANGE;
    if (!(p->jitter >= 0.0 && p->jitter <= 1.0))
        return SMP_EINVAL;
    smp_sampler *s = calloc(1, sizeof *s);
    if (!s)
        return SMP_ENOMEM;
    s->family = f;
    s->params = *p;
    s->count = f->info.needs_n ? p->n : f->info.max_n;
    int rc = f->init ? f->init(s) : SMP_OK;
    if (rc == SMP_OK && as_many && s->count > f->info.max_n)
        rc = SMP_ERANGE;
    if (rc != SMP_OK) {
        /* SMP_EFULL too: an error leaves nothing to free */
        smp_sampler_free(s);
        return rc;
    }
    *out = s;
    return SMP_OK;
}

void smp_sampler_free(smp_sampler *s)
{
    if (!s)
        return;
    if (s->family->fini)
        s->family->fini(s);
    else
        free(s->state);
    free(s);
}

const struct smp_sampler_info *smp_sampler_get_info(const smp_sampler *s)
{
    return &s->family->info;
}

uint64_t smp_sampler_count(const smp_sampler *s)
{
    return s->count;
}

/* A coordinate past the sampler's dimensions (dim >= dims) is padding, as
 * pbrt-v4's samplers pad a path that asks for more dimensions than they
 * provide: an independent uniform value, the random sampler's value (i, dim)
 * for the same seed (lib/stratified/random.c: the top 53 bits of
 * hash3(seed, dim, i)).  It is decided here, before the family is asked,
 * because the families hold tables for their dims only (jitter, nrooks and
 * cmj read past them, grid read an array left unset).  A value, not an
 * error code, keeps smp_sampler_value() a total function into [0,1), the
 * documented promise; smp_sampler(3) says so. */
double smp_sampler_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    if (dim >= s->params.dims)
        return smpi_unit_from_bits(smpi_hash3(s->params.seed, dim, i));
    return s->family->value(s, i, dim);
}

int smp_sampler_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    if (count == 0)
        return SMP_OK;
    if (start >= s->count || count > s->count - start)
        return SMP_ERANGE;
    if (s->family->fill) {
        s->family->fill(s, start, count, out);
        return SMP_OK;
    }
    unsigned d = s->params.dims;
    for (uint64_t k = 0; k < count; k++)
        for (unsigned j = 0; j < d; j++)
            out[k * d + j] = s->family->value(s, start + k, j);
    return SMP_OK;
}
