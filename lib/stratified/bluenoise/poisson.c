/* poisson: Poisson-disk sampling by dart throwing, the seed's algorithm
 * (PBRT 7.5; Cook 1986): a uniform dart is rejected when it lies closer than
 * 2r to an accepted point.  Not O(N^2): a background grid answers "is any
 * point within 2r?" in O(1), and darts land only in the squares of the grid
 * not yet covered by a disk of radius 2r, squares split in four level by
 * level (Ebeida et al. 2011, "Efficient maximal Poisson-disk sampling") --
 * the same distribution as darts anywhere, since a dart in a covered square
 * would be rejected anyway.  Stops when N points are placed or no square is
 * left (the set is maximal).  --max-attempts K: darts per live square and
 * level (default 2).  With -r 0 the radius is derived from N: N disks of
 * radius r covering half the square (N pi r^2 = 0.5, below the 0.547 at
 * which random darts jam), shrunk by 5% and retried if a set jams early.
 * With N = 0 and -r R the set is filled to maximal, as many as fit; fewer
 * than N placed is SMP_EFULL, an error (smp_sampler_create frees the set).
 * Expected O(N) time, O(1/r^2) memory. */
#include <stdlib.h>

#include "stratified/bluenoise/disk_grid.h"
#include "stratified/bluenoise/nd_disk.h"
#include "stratified/bluenoise/whole_set.h"

/* Darts until N points are placed or no square is left. */
static int poisson_place(struct disk_grid *dg, struct smpi_pcg32 *rng, const struct smp_params *p)
{
    /* n = 0 (with a radius): as many as fit, the maximal set */
    uint64_t stop = p->n ? p->n : UINT64_MAX;
    return smpi_dg_fill_maximal(dg, rng, stop, p->max_attempts ? p->max_attempts : 2, 0);
}

static int poisson_init(smp_sampler *s)
{
    static const struct smpi_disk_set kind = { poisson_place, 0x706f6973u, 0.5, 0.95 };
    if (s->params.dims >= SMPI_ND_MIN_DIMS)
        return smpi_nd_disk_init(s, 0);
    return smpi_disk_set_init(s, &kind);
}

const struct smp_family smp_family_poisson = {
    .info = { "poisson", NULL, "Poisson disk by dart throwing (grid-accelerated, maximal)",
              SMP_KIND_WHOLE_SET, SMPI_ND_MAX_DIMS, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 26 },
    .init = poisson_init,
    .value = whole_set_value,
    .fill_to_radius = 1,
};
