/* How good are the samples: exact star discrepancy, the L2 family of
 * discrepancies and geometric measures of point sets in [0,1]^d.
 * Included by <sampling.h>.  Point sets are point-major: x[i*d + k] is
 * coordinate k of point i.  See smp_discrepancy(3). */
#ifndef SAMPLING_DISCREPANCY_H
#define SAMPLING_DISCREPANCY_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

/* A caller-supplied "parallel for", so that the library stays thread-free:
 * run() must call task(arg, k) exactly once for every k in [0, count), in any
 * order and on any threads, and return when every call has finished.  The
 * library reduces the tasks' results in a fixed order: the same bits for any
 * number of threads.  A NULL struct smp_parallel means "one thread". */
struct smp_parallel {
    void (*run)(void *ctx, size_t count, void (*task)(void *arg, size_t k), void *arg);
    void *ctx;
};

/* Progress and cancellation for long computations: report() is called now and
 * then with the fraction done (0..1); a nonzero return stops the work, which
 * then returns SMP_ERANGE.  NULL: no reports, never stopped. */
struct smp_progress {
    int (*report)(void *ctx, double fraction);
    void *ctx;
};

/* ---- The L2 family ------------------------------------------------------- */
enum smp_l2_kind {
    SMP_L2_STAR = 0,      /* Warnock's L2-star discrepancy (anchored boxes) */
    SMP_L2_CENTERED,      /* Hickernell's centred L2 discrepancy */
    SMP_L2_WRAP,          /* Hickernell's wrap-around L2 discrepancy */
    SMP_L2_MIXTURE,       /* Zhou, Fang and Ning's mixture discrepancy */
    SMP_L2_SYMMETRIC,     /* Hickernell's symmetric L2 discrepancy */
    SMP_L2_GENERALIZED,   /* Hickernell's generalised (modified) L2-star: every projection */
    SMP_L2_UNANCHORED,    /* L2 discrepancy over all boxes [a,b) */
    SMP_L2_DIAPHONY,      /* Zinterhof's diaphony, normalised to [0,1] */
    SMP_L2_KIND_COUNT
};

/* Name <-> kind, for command lines ("l2star", "cd", "wd", "md", "sd", "gl2",
 * "ul2", "diaphony"); NULL / -1 when unknown. */
const char *smp_l2_name(enum smp_l2_kind kind);
int smp_l2_from_name(const char *name);

enum smp_l2_algorithm {
    SMP_L2_AUTO = 0,      /* the faster of the two where both apply */
    SMP_L2_PAIRS,         /* the O(N^2 d) pair sum, blocked and symmetric */
    SMP_L2_SWEEP          /* sub-quadratic: d <= 2 a sort + Fenwick sweep, O(N log N);
                             d >= 3 Heinrich's divide and conquer, O(N log^(d-1) N)
                             (l2star, gl2, ul2 only) */
};

/* Flags reported by smp_l2_discrepancy(). */
#define SMP_L2_CLAMPED  1u   /* the computed square was below zero by rounding: clamped to 0 */
#define SMP_L2_USED_SWEEP 2u /* the sweep (d <= 2) or Heinrich's algorithm (d >= 3) was used */

/* The square of the discrepancy `kind` of the n points x (d coordinates each,
 * in [0,1]) in *squared (take sqrt() for the discrepancy itself), within
 * 1e-12 of D relative: double-double sums, and per-pair products either plain
 * under an error bound or compensated (smp_discrepancy(3)).  par may be NULL.
 * Returns SMP_OK, SMP_EINVAL (n or d zero, unknown kind, a sweep asked where it
 * does not apply), SMP_ENOMEM. */
int smp_l2_discrepancy(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                       enum smp_l2_algorithm algo, const struct smp_parallel *par,
                       double *squared, unsigned *flags);

/* Whether SMP_L2_SWEEP applies to kind in d dimensions: every kind for
 * d <= 2, l2star, gl2 and ul2 for any d. */
int smp_l2_sweep_applies(enum smp_l2_kind kind, unsigned d);

/* ---- Spherical cap discrepancy ------------------------------------------ */
/* The cap discrepancy of n points on the unit sphere (x: n x 3, each within
 * 1e-6 of unit length; normalised), sup over spherical caps C of
 * |#(points in C)/n - area(C)/(4 pi)|, bracketed: *lower is attained by a cap
 * (the exact sup over heights for the centres at the points and at a K x K
 * grid on each cube face, projected), *upper = *lower + (pi/3) sqrt(2) / (2K)
 * bounds D (every centre within (pi/3) sqrt(2)/K of the grid's).  K = 0: 48.
 * O(K^2 n log n).  SMP_EINVAL (n = 0, K > 4096, a point off the sphere),
 * SMP_ENOMEM.  See smp_discrepancy(3). */
int smp_cap_discrepancy(const double *x, size_t n, unsigned k, double *lower, double *upper);

/* ---- Star discrepancy ---------------------------------------------------- */
/* The exact star discrepancy D*_N: the supremum over anchored boxes [0,q) and
 * [0,q] of |volume - fraction of points inside|.  d = 1: closed form after
 * sorting; d = 2: a kinetic-segment-tree sweep in O(N log^2 N); d >= 3:
 * Dobkin, Eppstein and Mitchell's cells over the first d - 1 axes with a
 * sweep of the last, and branch and bound.  progress may be NULL.  Returns
 * SMP_OK, SMP_EINVAL, SMP_ENOMEM, SMP_ENOTSUP (d > 4096), SMP_ERANGE
 * (stopped by progress; *value is then the best box seen, <= D*_N). */
int smp_star_discrepancy(const double *x, size_t n, unsigned d,
                         const struct smp_progress *progress, double *value);

/* A lower bound: the best local discrepancy found by threshold accepting
 * (Gnewuch, Wahlstrom and Winzen 2012), `iterations` steps for open and as
 * many for closed boxes, from seed.  d <= 255.
 * Returns SMP_OK, SMP_EINVAL, SMP_ENOMEM. */
int smp_star_lower(const double *x, size_t n, unsigned d, uint64_t iterations, uint64_t seed,
                   double *lower);

/* An upper bound by Thiemard's delta-bracketing cover (Thiemard 2001):
 * D*_N <= *upper <= D*_N + delta.  known: a value known to be <= D*_N (0, or
 * a lower bound), which lets the cover skip boxes.  progress may stop it:
 * then SMP_ERANGE and *upper is still >= D*_N (the largest bracket of the
 * boxes not finished; <= 1), without the delta guarantee.  d <= 255, n < 2^32.
 * Returns SMP_OK, SMP_EINVAL, SMP_ENOMEM, SMP_ERANGE. */
int smp_star_upper(const double *x, size_t n, unsigned d, double delta, double known,
                   const struct smp_progress *progress, double *upper);

/* Both: lower <= D*_N <= upper, upper - D*_N <= delta. */
int smp_star_bounds(const double *x, size_t n, unsigned d, double delta, uint64_t iterations,
                    uint64_t seed, const struct smp_progress *progress, double *lower,
                    double *upper);

/* The extreme (unanchored) discrepancy: the supremum over all boxes [a,b),
 * [a,b] in [0,1]^d of |volume - fraction inside|.  d = 1 exact in O(N log N);
 * d = 2 exact in O(N^3).  Other d: SMP_ENOTSUP. */
int smp_extreme_discrepancy(const double *x, size_t n, unsigned d, double *value);

/* ---- Geometric measures -------------------------------------------------- */
/* The smallest distance between two of the n points (Euclidean, or on the
 * unit torus when torus is set), by a k-d tree in O(N log N).  n >= 2. */
int smp_min_distance(const double *x, size_t n, unsigned d, int torus, double *dist);
/* The mean over points of the distance to the nearest other point. */
int smp_mean_nn_distance(const double *x, size_t n, unsigned d, int torus, double *mean);
/* Both at once (one tree, one search per point); either pointer may be NULL.
 * d <= 255. */
int smp_nn_stats(const double *x, size_t n, unsigned d, int torus, double *min, double *mean);
/* The same, the searches spread over par's tasks (NULL: one thread); the
 * same bits for any number of threads. */
int smp_nn_stats_parallel(const double *x, size_t n, unsigned d, int torus,
                          const struct smp_parallel *par, double *min, double *mean);
/* The spacing of the densest packing of n points in the unit torus in 2-D
 * (hexagonal): sqrt(2 / (sqrt(3) n)); mindist divided by it is PSA's
 * normalised minimum distance. */
double smp_hex_spacing(size_t n);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
