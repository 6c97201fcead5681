/* grid: the regular grid of N cell centres.  N is split into the most
 * balanced product n_0 x ... x n_{d-1} = N (n_0 >= n_1 >= ...), so N is
 * honoured exactly; a prime N degenerates to N x 1.  Point i has the
 * mixed-radix digits of i as its cell coordinates, dimension 0 fastest. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "stratified/strata.h"

struct grid_state {
    uint64_t stride[64], cells[64];
};

static int grid_init(smp_sampler *s)
{
    unsigned d = s->params.dims;
    struct grid_state *g = malloc(sizeof *g);
    if (!g)
        return SMP_ENOMEM;
    smpi_balanced_factors(s->params.n, d, g->cells);
    uint64_t stride = 1;
    for (unsigned j = 0; j < d; j++) {
        g->stride[j] = stride;
        stride *= g->cells[j];
    }
    s->state = g;
    return SMP_OK;
}

static double grid_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct grid_state *g = s->state;
    uint64_t c = (i / g->stride[dim]) % g->cells[dim];
    return smpi_stratum_value(c, 0.5, g->cells[dim]);
}

const struct smp_family smp_family_grid = {
    .info = { "grid", NULL, "regular grid of cell centres, N = n_0 x ... x n_{d-1} balanced",
              SMP_KIND_SEQUENCE, 64, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 40 },
    .init = grid_init,
    .value = grid_value,
};
