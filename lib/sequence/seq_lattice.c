/* The rank-1 lattice sampler: the embedded generating vector of
 * sequence/lattice.h as an extensible lattice sequence (Hickernell and
 * Hong 1997; Cools, Kuo and Nuyens 2006).  Point i is frac(phi_2(i) z), phi_2
 * the base-2 radical inverse: the first 2^m points are exactly the rank-1
 * lattice {k (z mod 2^m) / 2^m}, k < 2^m, and any other n is the first n
 * points of that order (every prefix a union of shifted smaller lattices).
 *
 * Randomizations, on the 64-bit fraction: shift, a Cranley-Patterson rotation
 * by a seeded u_j a dimension; baker, the shift then the baker's (tent)
 * transform t(x) = 1 - |2x - 1| (Hickernell, "Obtaining O(N^-2+e)
 * convergence for lattice quadrature rules", 2002), which makes the shifted
 * rule integrate non-periodic smooth integrands at the periodic rate. */
#include <stdlib.h>

#include "core/bits.h"
#include "core/hash.h"
#include "core/sampler_impl.h"
#include "sequence/lattice.h"

struct lattice_state {
    enum smp_scramble scramble;
    unsigned dims;
    uint64_t shift[];     /* u_j as a 64-bit fraction (0 unshifted) */
};

static int lattice_init(smp_sampler *s)
{
    const struct smp_params *p = &s->params;
    struct lattice_state *st = calloc(1, sizeof *st + (size_t)p->dims * sizeof st->shift[0]);
    if (!st)
        return SMP_ENOMEM;
    s->state = st;
    st->scramble = p->scramble;
    st->dims = p->dims;
    if (p->scramble != SMP_SCRAMBLE_NONE)
        for (unsigned j = 0; j < p->dims; j++)
            st->shift[j] = smpi_hash3(p->seed, j, 0x6c61747469636575u);
    return SMP_OK;
}

/* The tent on a 64-bit fraction y: 2y below 1/2, else 2 (1 - y) taken at
 * the cell's far edge (2^64 - 1 - y, doubled, plus one), so 1/2 maps to the
 * largest fraction and the result stays below 1. */
static uint64_t tent64(uint64_t y)
{
    return y >> 63 ? (~y << 1) | 1u : y << 1;
}

static double lattice_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct lattice_state *st = s->state;
    /* frac(phi_2(i) z_j) exactly, as the top 32 bits of a 64-bit fraction */
    uint64_t x = (uint64_t)(smpi_reverse32((uint32_t)i) * smpi_lattice_z[dim]) << 32;
    x += st->shift[dim];
    if (st->scramble == SMP_SCRAMBLE_BAKER)
        x = tent64(x);
    return smpi_unit_from_bits(x);
}

#define LATTICE_SCRAMBLES (SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_SHIFT) | \
    SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_BAKER))

const struct smp_family smp_family_lattice = {
    .info = { "lattice", "rank1", "rank-1 lattice, embedded CBC vector (Nuyens-Cools), radical-inverse order",
              SMP_KIND_SEQUENCE, SMPI_LATTICE_MAX_DIMS, 0, 1, LATTICE_SCRAMBLES, UINT64_C(1) << 32 },
    .init = lattice_init,
    .value = lattice_value,
};
