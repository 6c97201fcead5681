/* Random access into a tiled pattern: the seed's use of best-candidate
 * sampling ("compute a pattern which is reused by tiling the image plane",
 * PBRT 7.5).  A toroidal whole set (bestcandidate; poisson or bridson with
 * --torus) tiles the plane seamlessly; point k of tile (tx, ty) is the
 * pattern's point k translated to the tile and scaled to its size. */
#include "core/sampler_impl.h"

int smp_tile_point(const smp_sampler *s, double tile, int64_t tx, int64_t ty, uint64_t k,
                   double xy[2])
{
    if (!s || !(tile > 0) || s->params.dims != 2)
        return SMP_EINVAL;
    if (k >= s->count)
        return SMP_ERANGE;
    xy[0] = ((double)tx + smp_sampler_value(s, k, 0)) * tile;
    xy[1] = ((double)ty + smp_sampler_value(s, k, 1)) * tile;
    return SMP_OK;
}

int smp_tile_window(const smp_sampler *s, double tile, double x0, double y0, double x1,
                    double y1, double *out, uint64_t cap, uint64_t *found)
{
    if (!s || !(tile > 0) || s->params.dims != 2 || !(x0 <= x1 && y0 <= y1) || !found)
        return SMP_EINVAL;
    *found = 0;
    int64_t ta = (int64_t)(x0 / tile) - 1, tb = (int64_t)(x1 / tile) + 1;
    int64_t ua = (int64_t)(y0 / tile) - 1, ub = (int64_t)(y1 / tile) + 1;
    for (int64_t ty = ua; ty <= ub; ty++)
        for (int64_t tx = ta; tx <= tb; tx++)
            for (uint64_t k = 0; k < s->count; k++) {
                double p[2] = { ((double)tx + smp_sampler_value(s, k, 0)) * tile,
                                ((double)ty + smp_sampler_value(s, k, 1)) * tile };
                if (p[0] < x0 || p[0] >= x1 || p[1] < y0 || p[1] >= y1)
                    continue;
                if (*found < cap) {
                    out[2 * *found] = p[0];
                    out[2 * *found + 1] = p[1];
                }
                ++*found;
            }
    return *found <= cap ? SMP_OK : SMP_ERANGE;
}
