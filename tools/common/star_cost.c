/* A model of smp_star_discrepancy()'s run time, for discrep's choice
 * between the exact value and bounds (and bench_star's column beside the
 * measured times).  It is the tool's: seconds on one machine, fitted to
 * that machine's times, are a decision of the caller's, not a property of
 * the library's algorithm. */
#include "common/star_cost.h"

#include <math.h>

/* t_ref (N / n_ref)^a, fitted to the scrambled Sobol' times of `make bench
 * FULL=1` of 2026-12-14 (bench/results/star.md: one core of an idle 2-core
 * AMD EPYC, the slower of the two kinds of set):
 * t_ref at the largest N that finished within 10 s; a from the last two
 * sizes that did (d = 3..6), rounded up by about 0.5 at d = 5 (the growth
 * steepens with N); at d = 7 and 8, where only N = 100 finished, a between
 * that lower bound (300 stopped) and DEM's 1 + d/2.  d = 2 from the
 * 2^16..2^20 times of discrep.md. */
double star_cost_seconds(size_t n, unsigned d)
{
    static const double t_ref[] = {0, 0, 0, 3.85, 8.55, 1.69, 9.72, 0.43, 1.13};
    static const double n_ref[] = {0, 0, 0, 3000, 1000, 300, 300, 100, 100};
    static const double a[] = {0, 0, 0, 2.25, 3.2, 2.8, 3.3, 4.0, 4.5};
    double nn = (double)n + 2, lg = log2(nn);
    if (d <= 1)
        return 1e-8 * nn * lg;
    if (d == 2)
        return 2.5e-8 * nn * lg * lg;
    if (d <= 8)
        return t_ref[d] * pow(nn / n_ref[d], a[d]);
    return t_ref[8] * pow(10.0, d - 8.0) * pow(nn / 100.0, 1.0 + d / 2.0);
}
