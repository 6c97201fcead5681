/* Internal: what the whole-set 2-D samplers share -- the generated points,
 * xy pairs, read back by value(), and the radius derived from N. */
#ifndef SMP_WHOLE_SET_H
#define SMP_WHOLE_SET_H

#include <math.h>

#include "core/sampler_impl.h"

/* Coordinate dim of point i of a whole set stored as d-tuples in s->state
 * (xy pairs in 2-D); 0 past the points placed (there is no point to read). */
static inline double whole_set_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const double *xy = s->state;
    unsigned d = s->params.dims;
    return i < s->count && dim < d ? xy[d * i + dim] : 0.0;
}

/* The radius r (points 2r apart) at which N disks of radius r cover the
 * fraction phi of the unit square: N pi r^2 = phi. */
static inline double radius_for_density(uint64_t n, double phi)
{
    return sqrt(phi / (3.14159265358979323846 * (double)n));
}

#endif
