/* nrooks (lhs): Latin hypercube sampling (McKay, Beckman, Conover 1979; the
 * seed's "N-rooks"): every dimension split into N strata, point i in stratum
 * pi_j(i) of dimension j, jittered inside it by --jitter A, with pi_j an
 * independent hashed permutation per dimension.  O(1) per coordinate. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "stratified/strata.h"

static int nrooks_init(smp_sampler *s)
{
    unsigned d = s->params.dims;
    struct smpi_perm *perm = malloc(d * sizeof *perm);
    if (!perm)
        return SMP_ENOMEM;
    for (unsigned j = 0; j < d; j++)
        smpi_perm_init(&perm[j], s->params.n, smpi_hash3(s->params.seed, j, 0x6e726f6f6bu));
    s->state = perm;
    return SMP_OK;
}

static double nrooks_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct smpi_perm *perm = s->state;
    i %= s->params.n;                       /* past N: wraps */
    double off = smpi_jitter_offset(s->params.jitter, smpi_hash3(s->params.seed, dim, ~i));
    return smpi_stratum_value(smpi_perm_apply(&perm[dim], i), off, s->params.n);
}

const struct smp_family smp_family_nrooks = {
    .info = { "nrooks", "lhs", "Latin hypercube (N-rooks): N jittered strata per dimension",
              SMP_KIND_SEQUENCE, 1024, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 40 },
    .init = nrooks_init,
    .value = nrooks_value,
};
