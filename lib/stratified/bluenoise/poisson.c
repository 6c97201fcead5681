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
#include "stratified/bluenoise/whole_set.h"

/* Places up to p->n points at radius r; their xy pairs in *pts. */
static int poisson_run(smp_sampler *s, double r, double **pts)
{
    const struct smp_params *p = &s->params;
    struct disk_grid dg;
    if (smpi_dg_init(&dg, r, p->torus))
        return SMP_ERANGE;
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, p->seed, 0x706f6973u);
    /* n = 0 (with a radius): as many as fit, the maximal set */
    uint64_t stop = p->n ? p->n : UINT64_MAX;
    if (smpi_dg_fill_maximal(&dg, &rng, stop, p->max_attempts ? p->max_attempts : 2, 0)) {
        smpi_dg_free(&dg);
        return SMP_ENOMEM;
    }
    s->count = dg.count;
    *pts = dg.pts;
    dg.pts = NULL;
    smpi_dg_free(&dg);
    return p->n == 0 || s->count == p->n ? SMP_OK : SMP_EFULL;
}

static int poisson_init(smp_sampler *s)
{
    if (s->params.dims != 2 || !(s->params.radius >= 0 && s->params.radius < 0.5))
        return SMP_EINVAL;
    int derived = s->params.radius == 0;
    double r = derived ? radius_for_density(s->params.n, 0.5) : s->params.radius;
    for (int tries = 0;; tries++) {
        double *pts = NULL;
        int rc = poisson_run(s, r, &pts);
        free(s->state);
        s->state = pts;
        if (rc != SMP_EFULL || !derived || tries == 40)
            return rc;
        r *= 0.95;
    }
}

const struct smp_family smp_family_poisson = {
    .info = { "poisson", NULL, "Poisson disk by dart throwing (grid-accelerated, maximal)",
              SMP_KIND_WHOLE_SET, 2, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 26 },
    .init = poisson_init,
    .value = whole_set_value,
    .fill_to_radius = 1,
};
