/* Stratified and blue-noise samplers: random, grid, jitter, nrooks (lhs),
 * cmj, hexjitter, pmj02 (random access), poisson, bridson, bestcandidate
 * (whole sets).  They are created by name through smp_sampler_create(); this
 * header adds the pieces a renderer uses directly.  See smp_stratified(3).
 * Included by <sampling.h>. */
#ifndef SAMPLING_STRATIFIED_H
#define SAMPLING_STRATIFIED_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

struct smp_sampler;

/* A pseudo-random permutation of [0,n) keyed by seed, at index i < n (a
 * hashed bijection with cycle walking, after Kensler 2013): the strata
 * shuffle of jitter, nrooks and cmj.  O(1) expected, no storage; 0 if n <= 1. */
uint64_t smp_permute(uint64_t i, uint64_t n, uint64_t seed);

/* Correlated multi-jittered sampling as a pure function (Kensler 2013,
 * "Correlated Multi-Jittered Sampling", Pixar TM 13-01: cmj(s, m, n, p)):
 * coordinate dim of sample i (taken mod m n) of the m x n pattern keyed by
 * seed.  Each of the m x n cells holds one point of a pair of dimensions,
 * and each axis's m n fine strata one each (N-rooks); dimensions 2k, 2k+1
 * are pair k, its own pattern.  The cmj sampler's values for N = m n
 * (m x n its most balanced factorisation, m >= n), seed and jitter 1.
 * Values in [0,1); 0.0 when m or n is 0 or m n > 2^52. */
double smp_cmj(uint64_t i, uint32_t m, uint32_t n, uint64_t seed, unsigned dim);

/* Point k of tile (tx, ty) of a tiled 2-D whole set (bestcandidate, or
 * poisson/bridson made with --torus): ((tx + x_k) tile, (ty + y_k) tile).
 * SMP_EINVAL for a bad sampler or tile <= 0, SMP_ERANGE for k >= count. */
int smp_tile_point(const struct smp_sampler *s, double tile, int64_t tx, int64_t ty, uint64_t k,
                   double xy[2]);

/* Every point of the tiled pattern inside [x0,x1) x [y0,y1) (e.g. a pixel),
 * as xy pairs into out (room for cap points); *found is how many there are.
 * SMP_ERANGE when more than cap (the first cap are written). */
int smp_tile_window(const struct smp_sampler *s, double tile, double x0, double y0, double x1,
                    double y1, double *out, uint64_t cap, uint64_t *found);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
