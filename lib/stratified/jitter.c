/* jitter: stratified jittered sampling (PBRT 7.3; Cook 1986).  Each pair of
 * dimensions (0,1), (2,3), ... is its own 2-D stratification of [0,1)^2 into
 * nx x ny = N cells (the most balanced factorisation, nx >= ny), one point per
 * cell, moved from the cell centre by --jitter A times a uniform offset.  The
 * pairs are associated at random (the seed's "make separate strata for each
 * dimension, randomly associate them"): pair p visits its cells in the order
 * of a hashed permutation of [0,N) keyed by (seed, p), so D dimensions cost
 * N strata per pair, never N^D.  An odd last dimension is a 1-D jitter with
 * N strata.  Random access: O(1) per coordinate. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "stratified/strata.h"

struct jitter_state {
    uint64_t nx, ny;
    unsigned pairs;          /* permutations in perm[]: one per pair (+1 if odd) */
    struct smpi_perm perm[];  /* perm[p] orders the cells of pair p */
};

static int jitter_init(smp_sampler *s)
{
    unsigned d = s->params.dims, pairs = (d + 1) / 2;
    struct jitter_state *j = malloc(sizeof *j + pairs * sizeof j->perm[0]);
    if (!j)
        return SMP_ENOMEM;
    uint64_t f[2];
    smpi_balanced_factors(s->params.n, 2, f);
    j->nx = f[0];
    j->ny = f[1];
    j->pairs = pairs;
    for (unsigned p = 0; p < pairs; p++)
        smpi_perm_init(&j->perm[p], s->params.n, smpi_hash3(s->params.seed, p, 0x6a6974746572u));
    s->state = j;
    return SMP_OK;
}

static double jitter_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct jitter_state *j = s->state;
    i %= s->params.n;                       /* past N: wraps */
    unsigned p = dim / 2;
    uint64_t n = s->params.n;
    uint64_t cell = p == 0 ? i : smpi_perm_apply(&j->perm[p], i);
    double off = smpi_jitter_offset(s->params.jitter, smpi_hash3(s->params.seed, dim, i));
    if (2 * p + 1 == s->params.dims)        /* odd last dimension: 1-D strata */
        return smpi_stratum_value(cell, off, n);
    return dim % 2 == 0 ? smpi_stratum_value(cell % j->nx, off, j->nx)
                        : smpi_stratum_value(cell / j->nx, off, j->ny);
}

const struct smp_family smp_family_jitter = {
    .info = { "jitter", NULL, "stratified jittered sampling, strata per dimension pair",
              SMP_KIND_SEQUENCE, 1024, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 40 },
    .init = jitter_init,
    .value = jitter_value,
};
