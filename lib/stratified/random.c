/* random: independent uniform points, "Poisson" sampling in the seed's
 * terms.  Counter-based: coordinate (i, dim) is the hash of (seed, dim, i),
 * so any point is computed alone, in O(1), with the same bits everywhere. */
#include "core/sampler_impl.h"
#include "core/hash.h"
#include "stratified/strata.h"

static double random_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    return smpi_unit_from_bits(smpi_hash3(s->params.seed, dim, i));
}

const struct smp_family smp_family_random = {
    .info = { "random", NULL, "independent uniform points (counter-based hash, random access)",
              SMP_KIND_SEQUENCE, 1u << 20, 0, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              UINT64_MAX },
    .value = random_value,
};
