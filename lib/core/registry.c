/* The registry: every sampler family, in the order `sampgen --list` shows. */
#include "core/sampler_impl.h"

extern const struct smpi_family smpi_family_vdc;
extern const struct smpi_family smpi_family_halton;
extern const struct smpi_family smpi_family_halton_zaremba;
extern const struct smpi_family smpi_family_hammersley;
extern const struct smpi_family smpi_family_hammersley_zaremba;
extern const struct smpi_family smpi_family_sobol;
extern const struct smpi_family smpi_family_zerotwo;
/* stratified and blue-noise (smp_stratified(3)) */
extern const struct smpi_family smpi_family_random;
extern const struct smpi_family smpi_family_grid;
extern const struct smpi_family smpi_family_jitter;
extern const struct smpi_family smpi_family_nrooks;
extern const struct smpi_family smpi_family_cmj;
extern const struct smpi_family smpi_family_hexjitter;
extern const struct smpi_family smpi_family_pmj02;
extern const struct smpi_family smpi_family_poisson;
extern const struct smpi_family smpi_family_bridson;
extern const struct smpi_family smpi_family_bestcandidate;

const struct smpi_family *const smpi_families[] = {
    &smpi_family_vdc,
    &smpi_family_halton,
    &smpi_family_halton_zaremba,
    &smpi_family_hammersley,
    &smpi_family_hammersley_zaremba,
    &smpi_family_sobol,
    &smpi_family_zerotwo,
    &smpi_family_random,
    &smpi_family_grid,
    &smpi_family_jitter,
    &smpi_family_nrooks,
    &smpi_family_cmj,
    &smpi_family_hexjitter,
    &smpi_family_pmj02,
    &smpi_family_poisson,
    &smpi_family_bridson,
    &smpi_family_bestcandidate,
};

const size_t smpi_family_count = sizeof smpi_families / sizeof smpi_families[0];
