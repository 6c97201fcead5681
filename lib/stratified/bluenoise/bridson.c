/* bridson: Poisson-disk sampling in O(N) (Bridson 2007, "Fast Poisson disk
 * sampling in arbitrary dimensions"), in its boundary variant.  From a
 * random first point, keep an active list; take an active point, try K
 * candidates on the circle of radius 2r(1 + 1e-7) around it, evenly spaced
 * in angle from a random start (K = --max-attempts, default 7); accept the
 * first with no point closer than 2r (background grid, O(1)), else retire
 * the active point (picked among the most recent, see bridson_grow).
 * Bridson's K tries leave small holes; a final maximal fill (disk_grid.c)
 * closes them, so the set is maximal.  Since the front grows from one
 * point, stopping at N would leave part of the square empty: the whole
 * square is filled and, when more than N fit, N of them are kept at
 * random.  With -r 0 the radius is derived from N so that a filled square
 * holds just over N points (N pi r^2 = 0.615; filled, N pi r^2 measures
 * 0.621-0.623 on the torus and 0.623-0.625 in the square at N = 10^5, wider
 * for small N), shrunk by 3% and retried if short (small N, now and then).
 * With N = 0 and -r R the whole filled square is kept, as many as fit;
 * fewer than N placed is SMP_EFULL, an error (nothing left to free). */
#include <math.h>
#include <stdlib.h>

#include "core/elementary.h"
#include "stratified/bluenoise/disk_grid.h"
#include "stratified/bluenoise/nd_disk.h"
#include "stratified/strata.h"
#include "stratified/bluenoise/whole_set.h"

static double wrap01(double t)
{
    if (t < 0)
        t += 1;
    if (t >= 1)
        t -= 1;
    return t;
}

/* The candidate point (px + dx, py + dy), wrapped on the torus; 0 when it
 * falls outside the square (no torus). */
static int place_candidate(const struct disk_grid *dg, double px, double py, double dx,
                           double dy, double *x, double *y)
{
    *x = px + dx;
    *y = py + dy;
    if (dg->torus) {
        *x = wrap01(*x);
        *y = wrap01(*y);
        return 1;
    }
    return *x >= 0 && *x < 1 && *y >= 0 && *y < 1;
}

/* A uniform direction (c, s), c^2 + s^2 = 1: a point uniform in the unit
 * disk by rejection from its square, normalised (no sin or cos). */
static void random_direction(struct smpi_pcg32 *rng, double *c, double *s)
{
    double u, v, q;
    do {
        u = 0x1p-31 * ((double)smpi_pcg32_next(rng) - 0x1p31);
        v = 0x1p-31 * ((double)smpi_pcg32_next(rng) - 0x1p31);
        q = u * u + v * v;
    } while (q > 1 || q < 0x1p-20);
    q = 1 / sqrt(q);
    *c = u * q;
    *s = v * q;
}

/* Bridson's growth in the boundary variant (the "improved" Bridson
 * sampler: candidates on the circle of radius 2r(1 + eps) around the
 * active point, K of them evenly spaced in angle from a random start,
 * tried in sequence).  A candidate just outside the disk of its parent
 * packs the front tightly, so far fewer candidates are wasted than with
 * Bridson's uniform annulus [2r, 4r); the minimum distance is still that of
 * the exact test smpi_dg_conflict, never of the circle's radius.  The active
 * point is drawn at random among the 64 most recent rather than among all:
 * the grid is then read where it was just written, so it stays in cache (a
 * uniform pick costs a cache miss per test on a 10^6-point grid). */
static int bridson_grow(struct disk_grid *dg, struct smpi_pcg32 *rng, unsigned k)
{
    enum { WINDOW = 64 };
    uint32_t *active = malloc((size_t)dg->g * dg->g * sizeof *active);
    if (!active)
        return -1;
    /* eps = 1e-7: outside the parent's disk by far more than a rounding */
    double rho = 2 * dg->r * (1 + 1e-7), rc, rs;
    /* the rotation by 1/K turn, not libm's cos and sin: the same set on
     * every platform */
    smpi_sincospi(2 * (1.0 / k), &rs, &rc);
    size_t live = 1;
    /* y drawn first: the order the x86-64 build had (its arguments were
     * unsequenced), now the same on every target */
    double y0 = smpi_pcg32_unit(rng);
    double x0 = smpi_pcg32_unit(rng);
    smpi_dg_insert(dg, x0, y0);
    active[0] = 0;
    while (live) {
        size_t a = live - 1 - (size_t)smpi_bounded((uint64_t)smpi_pcg32_next(rng) << 32,
                                                    live < WINDOW ? live : WINDOW);
        const double *p = dg->pts + 2 * (size_t)active[a];
        double px = p[0], py = p[1], x, y, c, s;
        random_direction(rng, &c, &s);
        c *= rho;
        s *= rho;
        unsigned t;
        for (t = 0; t < k; t++) {
            if (place_candidate(dg, px, py, c, s, &x, &y) && !smpi_dg_conflict(dg, x, y))
                break;
            double c2 = c * rc - s * rs;     /* rotate by 2 pi / K */
            s = c * rs + s * rc;
            c = c2;
        }
        if (t < k) {
            active[live++] = (uint32_t)dg->count;
            smpi_dg_insert(dg, x, y);
        } else {
            active[a] = active[--live];
        }
    }
    free(active);
    return 0;
}

/* Keeps n of the count points, chosen uniformly (partial Fisher-Yates). */
static void keep_random_subset(double *xy, uint64_t count, uint64_t n, struct smpi_pcg32 *rng)
{
    for (uint64_t k = 0; k < n; k++) {
        uint64_t bits = smpi_pcg32_next64(rng);
        uint64_t j = k + smpi_bounded(bits, count - k);
        double tx = xy[2 * k], ty = xy[2 * k + 1];
        xy[2 * k] = xy[2 * j];
        xy[2 * k + 1] = xy[2 * j + 1];
        xy[2 * j] = tx;
        xy[2 * j + 1] = ty;
    }
}

/* The whole square filled, then N of its points kept at random. */
static int bridson_place(struct disk_grid *dg, struct smpi_pcg32 *rng, const struct smp_params *p)
{
    if (bridson_grow(dg, rng, p->max_attempts ? p->max_attempts : 7) ||
        smpi_dg_fill_maximal(dg, rng, UINT64_MAX, 1, 1))
        return -1;
    /* n = 0 (with a radius): as many as fit, the whole filled square */
    uint64_t n = p->n ? p->n : UINT64_MAX;
    if (dg->count > n)
        keep_random_subset(dg->pts, dg->count, n, rng);
    return 0;
}

static int bridson_init(smp_sampler *s)
{
    static const struct smpi_disk_set kind = { bridson_place, 0x62726964u, 0.615, 0.97 };
    if (s->params.dims >= SMPI_ND_MIN_DIMS)
        return smpi_nd_disk_init(s, 1);
    return smpi_disk_set_init(s, &kind);
}

const struct smp_family smp_family_bridson = {
    .info = { "bridson", NULL, "Poisson disk, Bridson's O(N) algorithm, maximal",
              SMP_KIND_WHOLE_SET, SMPI_ND_MAX_DIMS, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 26 },
    .init = bridson_init,
    .value = whole_set_value,
    .fill_to_radius = 1,
};
