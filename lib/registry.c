/* The registry: every sampler family, in the order `sampgen --list` shows. */
#include "sampler_impl.h"

extern const struct smp_family smp_family_vdc;

const struct smp_family *const smp_families[] = {
    &smp_family_vdc,
};

const size_t smp_family_count = sizeof smp_families / sizeof smp_families[0];
