/* The registry: every sampler family, in the order `sampgen --list` shows. */
#include "sampler_impl.h"

extern const struct smp_family smp_family_vdc;
extern const struct smp_family smp_family_halton;
extern const struct smp_family smp_family_halton_zaremba;
extern const struct smp_family smp_family_hammersley;
extern const struct smp_family smp_family_hammersley_zaremba;
extern const struct smp_family smp_family_sobol;
extern const struct smp_family smp_family_zerotwo;

const struct smp_family *const smp_families[] = {
    &smp_family_vdc,
    &smp_family_halton,
    &smp_family_halton_zaremba,
    &smp_family_hammersley,
    &smp_family_hammersley_zaremba,
    &smp_family_sobol,
    &smp_family_zerotwo,
};

const size_t smp_family_count = sizeof smp_families / sizeof smp_families[0];
