/* Optimised point sets: a set improved in place by a measure (smp_optimize(3)).
 * Pure functions: no I/O, no global state, the same result for the same seed. */
#ifndef SAMPLING_OPTIMIZE_H
#define SAMPLING_OPTIMIZE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

/* What an optimisation did: the measure before and after, the proposals
 * tried and those kept. */
struct smp_optimize_report {
    double before, after;
    uint64_t tried, kept;
};

/* Random-CD (scipy.stats.qmc's optimization="random-cd"; Jin, Chen and
 * Sudjianto 2005): repeatedly two points and a dimension drawn at random,
 * their coordinates in that dimension swapped when that lowers the centred
 * L2 discrepancy (Hickernell 1998), the change computed in O(n d) per
 * proposal.  Stops after `iterations` proposals (0: 10000) or 100 in a row
 * that do not lower it.  Swapping within a dimension keeps each
 * dimension's values: a Latin hypercube stays one.  x: n points of d
 * coordinates in [0,1], changed in place.  rep (may be NULL): the squared
 * centred discrepancy before and after.  SMP_OK, SMP_EINVAL (n < 2, d 0),
 * SMP_ENOMEM. */
int smp_optimize_random_cd(double *x, size_t n, unsigned d, uint64_t iterations, uint64_t seed,
                           struct smp_optimize_report *rep);

/* Lloyd relaxation on the torus, d = 2 or 3: `iterations` times every point
 * moved to the centroid of its Voronoi cell.  2-D: the cells exact, from the
 * periodic Delaunay triangulation (the points snapped to multiples of
 * 2^-52 first); the energy (the sum over cells of the second moment about
 * their point) never increases.  A 2-D set too sparse to triangulate
 * (a circumradius of 1/5 or more, below about 25 points) and 3-D: the
 * centroids estimated on a fixed quasi-random probe set of 64 n points
 * (the R_d Kronecker sequence shifted by the seed); the probe energy (the
 * mean squared toroidal distance from a probe to its nearest point) never
 * increases.  rep (may be NULL): that energy before and after, tried the
 * iterations asked, kept those done (fewer only when a 2-D set stops
 * triangulating).  SMP_OK, SMP_EINVAL (x NULL, n 0 or above 2^26, d not 2
 * or 3), SMP_ENOMEM. */
int smp_optimize_lloyd(double *x, size_t n, unsigned d, unsigned iterations, uint64_t seed,
                       struct smp_optimize_report *rep);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif
#ifdef __cplusplus
}
#endif

#endif
