/* The registry: every sampler family, in the order `sampgen --list` shows. */
#include "core/sampler_impl.h"

extern const struct smp_family smp_family_vdc;
extern const struct smp_family smp_family_halton;
extern const struct smp_family smp_family_halton_zaremba;
extern const struct smp_family smp_family_hammersley;
extern const struct smp_family smp_family_hammersley_zaremba;
extern const struct smp_family smp_family_sobol;
extern const struct smp_family smp_family_zerotwo;
/* stratified and blue-noise (smp_stratified(3)) */
extern const struct smp_family smp_family_random;
extern const struct smp_family smp_family_grid;
extern const struct smp_family smp_family_jitter;
extern const struct smp_family smp_family_nrooks;
extern const struct smp_family smp_family_cmj;
extern const struct smp_family smp_family_hexjitter;
extern const struct smp_family smp_family_pmj02;
extern const struct smp_family smp_family_poisson;
extern const struct smp_family smp_family_bridson;
extern const struct smp_family smp_family_bestcandidate;

const struct smp_family *const smp_families[] = {
    &smp_family_vdc,
    &smp_family_halton,
    &smp_family_halton_zaremba,
    &smp_family_hammersley,
    &smp_family_hammersley_zaremba,
    &smp_family_sobol,
    &smp_family_zerotwo,
    &smp_family_random,
    &smp_family_grid,
    &smp_family_jitter,
    &smp_family_nrooks,
    &smp_family_cmj,
    &smp_family_hexjitter,
    &smp_family_pmj02,
    &smp_family_poisson,
    &smp_family_bridson,
    &smp_family_bestcandidate,
};

const size_t smp_family_count = sizeof smp_families / sizeof smp_families[0];
