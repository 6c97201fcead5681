/* bestcandidate: Mitchell's best-candidate sampling (Mitchell 1991,
 * "Spectrally optimal sampling for distribution ray tracing"; PBRT 7.5):
 * for the i-th point draw k*i uniform candidates (k = -k, default 10) and
 * keep the one farthest from the points already accepted.  Distances are
 * toroidal, so the pattern tiles the plane (smp_tile_point, tile.c); --torus
 * is implied.  Acceleration: the accepted points sit in a grid of about one
 * point per cell, rebuilt each time their number doubles, and a candidate is
 * dropped as soon as one point is found nearer than the best candidate so
 * far.  The work is still sum k*i = k N^2 / 2 candidates: O(k N^2) time,
 * O(N) memory.  Every prefix is itself a best-candidate pattern: the set
 * is progressive. */
#include <stdlib.h>

#include "whole_set.h"
#include "hash.h"
#include "strata.h"

struct bc_grid {
    uint32_t g;
    double cell;
    int32_t *head, *next;    /* per-cell lists of point indices */
    const double *xy;
};

/* The cell of a coordinate in [0,1), clamped (t * g may round up to g). */
static uint32_t bc_cell(double t, uint32_t g)
{
    uint32_t c = (uint32_t)(t * g);
    return c < g ? c : g - 1;
}

static int bc_grid_build(struct bc_grid *bg, const double *xy, uint64_t count)
{
    uint32_t g = 1;
    while ((uint64_t)(g + 1) * (g + 1) <= count)
        g++;
    free(bg->head);
    bg->head = malloc((size_t)g * g * sizeof *bg->head);
    if (!bg->head)
        return -1;
    bg->g = g;
    bg->cell = 1.0 / g;
    bg->xy = xy;
    for (size_t c = 0; c < (size_t)g * g; c++)
        bg->head[c] = -1;
    for (uint64_t k = 0; k < count; k++) {
        size_t c = (size_t)bc_cell(xy[2 * k + 1], g) * g + bc_cell(xy[2 * k], g);
        bg->next[k] = bg->head[c];
        bg->head[c] = (int32_t)k;
    }
    return 0;
}

static double torus_d2(const double *p, double x, double y)
{
    double dx = p[0] > x ? p[0] - x : x - p[0], dy = p[1] > y ? p[1] - y : y - p[1];
    dx = dx > 0.5 ? 1 - dx : dx;
    dy = dy > 0.5 ? 1 - dy : dy;
    return dx * dx + dy * dy;
}

/* Squared toroidal distance from (x, y) to the nearest point, searching
 * rings of cells outwards; returns early, with some distance <= beat, as
 * soon as a point at most sqrt(beat) away is found. */
static double bc_nearest(const struct bc_grid *bg, double x, double y, double beat)
{
    int64_t g = bg->g, cx = bc_cell(x, bg->g), cy = bc_cell(y, bg->g);
    double best = 4.0;
    for (int64_t ring = 0; ring <= g; ring++) {
        double lo = ring > 0 ? (double)(ring - 1) * bg->cell : 0;
        if (lo * lo >= best)
            break;
        for (int64_t dy = -ring; dy <= ring; dy++)
            for (int64_t dx = -ring; dx <= ring; dx += (dy == -ring || dy == ring) ? 1 : 2 * ring) {
                int64_t ux = ((cx + dx) % g + g) % g, uy = ((cy + dy) % g + g) % g;
                for (int32_t k = bg->head[uy * g + ux]; k >= 0; k = bg->next[k]) {
                    double d2 = torus_d2(bg->xy + 2 * k, x, y);
                    if (d2 < best && (best = d2) <= beat)
                        return best;
                }
                if (ring == 0)
                    break;
            }
    }
    return best;
}

/* Appends the best of `cands` candidates to the grid. */
static void bc_add_point(struct bc_grid *bg, double *xy, uint64_t i, uint64_t cands,
                         struct smp_pcg32 *rng)
{
    double bx = 0, by = 0, bd = -1;
    for (uint64_t c = 0; c < cands; c++) {
        double x = smp_pcg32_unit_fast(rng), y = smp_pcg32_unit_fast(rng);
        double d2 = i ? bc_nearest(bg, x, y, bd) : 0;
        if (d2 > bd) {
            bd = d2;
            bx = x;
            by = y;
        }
    }
    xy[2 * i] = bx;
    xy[2 * i + 1] = by;
    size_t cell = (size_t)bc_cell(by, bg->g) * bg->g + bc_cell(bx, bg->g);
    bg->next[i] = bg->head[cell];
    bg->head[cell] = (int32_t)i;
}

static int bc_init(smp_sampler *s)
{
    uint64_t n = s->params.n, k = s->params.candidates ? s->params.candidates : 10;
    if (s->params.dims != 2)
        return SMP_EINVAL;
    double *xy = malloc(2 * n * sizeof *xy);
    struct bc_grid bg = { 0, 0, NULL, malloc(n * sizeof(int32_t)), xy };
    struct smp_pcg32 rng;
    smp_pcg32_seed(&rng, s->params.seed, 0x62657374u);
    int rc = xy && bg.next && bc_grid_build(&bg, xy, 0) == 0 ? SMP_OK : SMP_ENOMEM;
    for (uint64_t i = 0, rebuilt = 1; i < n && rc == SMP_OK; i++) {
        bc_add_point(&bg, xy, i, i ? k * i : 1, &rng);
        if (i + 1 >= 2 * rebuilt && bc_grid_build(&bg, xy, i + 1) == 0)
            rebuilt = i + 1;
        else if (i + 1 >= 2 * rebuilt)
            rc = SMP_ENOMEM;
    }
    free(bg.head);
    free(bg.next);
    if (rc != SMP_OK) {
        free(xy);
        return rc;
    }
    s->state = xy;
    return SMP_OK;
}

const struct smp_family smp_family_bestcandidate = {
    .info = { "bestcandidate", NULL, "Mitchell's best candidate, k*i candidates, toroidal (tiles)",
              SMP_KIND_WHOLE_SET, 2, 1, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 24 },
    .init = bc_init,
    .value = whole_set_value,
};
