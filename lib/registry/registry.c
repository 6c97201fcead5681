/* The registry: every sampler family built into the library, in the order
 * `sampgen --list` shows, and the look-ups by name.  Only this file refers
 * to all the families: a program that names its family with
 * smp_sampler_create_family() (lib/core/sampler.c) links that family alone.
 * A library built without a module (make LIB_MODULES=..., which defines
 * SMP_NO_<MODULE>) lists none of its families. */
#include <string.h>

#include "core/sampler_impl.h"

static const struct smp_family *const families[] = {
#ifndef SMP_NO_SEQUENCE
    &smp_family_vdc,
    &smp_family_halton,
    &smp_family_halton_zaremba,
    &smp_family_hammersley,
    &smp_family_hammersley_zaremba,
    &smp_family_sobol,
    &smp_family_zerotwo,
    &smp_family_kronecker,
    &smp_family_lattice,
#endif
#ifndef SMP_NO_STRATIFIED
    /* stratified and blue-noise (smp_stratified(3)) */
    &smp_family_random,
    &smp_family_grid,
    &smp_family_jitter,
    &smp_family_nrooks,
    &smp_family_cmj,
    &smp_family_hexjitter,
    &smp_family_bcc,
    &smp_family_pmj02,
    &smp_family_poisson,
    &smp_family_bridson,
    &smp_family_bestcandidate,
#endif
    NULL   /* an array never empty, even with both modules left out */
};

static const size_t family_count = sizeof families / sizeof families[0] - 1;

size_t smp_sampler_list_count(void)
{
    return family_count;
}

const struct smp_sampler_info *smp_sampler_list_at(size_t k)
{
    return k < family_count ? &families[k]->info : NULL;
}

static const struct smp_family *find_family(const char *name)
{
    for (size_t k = 0; k < family_count; k++) {
        const struct smp_sampler_info *in = &families[k]->info;
        if (strcmp(in->name, name) == 0 || (in->alias && strcmp(in->alias, name) == 0))
            return families[k];
    }
    return NULL;
}

const struct smp_sampler_info *smp_sampler_find(const char *name)
{
    const struct smp_family *f = find_family(name);
    return f ? &f->info : NULL;
}

int smp_sampler_create(const char *name, const struct smp_params *p, smp_sampler **out)
{
    *out = NULL;
    const struct smp_family *f = name ? find_family(name) : NULL;
    if (!f)
        return SMP_EINVAL;
    return smp_sampler_create_family(f, p, out);
}
