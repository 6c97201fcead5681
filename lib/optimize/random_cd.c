/* Random-CD: the centred L2 discrepancy lowered by coordinate swaps
 * (optimize.h).
 *
 * Hickernell (1998), "A generalized discrepancy and quadrature error bound",
 * Math. Comp. 67: with z = x - 1/2,
 *   CD^2 = (13/12)^d - (2/n) sum_i g_i + (1/n^2) sum_i sum_j c_ij,
 *   g_i  = prod_k a(x_ik),  a(t) = 1 + |t - 1/2| / 2 - (t - 1/2)^2 / 2,
 *   c_ij = prod_k b(x_ik, x_jk),
 *   b(s, t) = 1 + |s - 1/2| / 2 + |t - 1/2| / 2 - |s - t| / 2.
 * Swapping x_ik and x_jk changes only g_i, g_j, the c_il and c_jl (l not
 * i or j) and c_ii, c_jj (c_ij keeps its factors: b is symmetric); each
 * changes by one factor, so the change of CD^2 costs O(n d) for the c_il
 * (recomputed, not kept in an n x n matrix: O(n) memory) -- the update of
 * Jin, Chen and Sudjianto (2005), "An efficient algorithm for constructing
 * optimal design of computer experiments", J. Stat. Plan. Inference 134.
 * a >= 1 and b >= 1 on [0,1] (|s - t| <= |s - 1/2| + |t - 1/2|): the
 * divisions by the old factors are safe.  The proposals follow scipy's
 * random-cd (a dimension and two points uniform, kept when lower, stop
 * after 100 in a row not kept).  The running CD^2 is kept in double-double
 * (its changes are small differences of large sums). */
#include <stdlib.h>
#include <math.h>

#include "core/dd.h"
#include "core/hash.h"
#include "sampling.h"

static double fa(double t)
{
    double z = fabs(t - 0.5);
    return 1 + z / 2 - z * z / 2;
}

static double fb(double s, double t)
{
    return 1 + fabs(s - 0.5) / 2 + fabs(t - 0.5) / 2 - fabs(s - t) / 2;
}

/* c_il over every dimension. */
static double pair_c(const double *x, size_t i, size_t l, unsigned d)
{
    double c = 1;
    for (unsigned k = 0; k < d; k++)
        c *= fb(x[i * d + k], x[l * d + k]);
    return c;
}

/* The change of n^2 CD^2 when x_ik and x_jk are swapped. */
static double swap_delta(const double *x, const double *g, size_t n, unsigned d, size_t i,
                         size_t j, unsigned k)
{
    double xi = x[i * d + k], xj = x[j * d + k];
    /* g_i and g_j, times -2n */
    double gi = g[i] * (fa(xj) / fa(xi)), gj = g[j] * (fa(xi) / fa(xj));
    double delta = -2.0 * (double)n * ((gi - g[i]) + (gj - g[j]));
    /* c_ii = prod (1 + |z_ik|), c_jj */
    double cii = pair_c(x, i, i, d), cjj = pair_c(x, j, j, d);
    double ri = (1 + fabs(xj - 0.5)) / (1 + fabs(xi - 0.5));
    delta += cii * (ri - 1) + cjj * (1 / ri - 1);
    /* the c_il and c_jl, twice (c_li, c_lj) */
    double s = 0;
    for (size_t l = 0; l < n; l++) {
        if (l == i || l == j)
            continue;
        double xl = x[l * d + k];
        double bi = fb(xi, xl), bj = fb(xj, xl);
        double cil = pair_c(x, i, l, d), cjl = pair_c(x, j, l, d);
        s += cil * (bj / bi - 1) + cjl * (bi / bj - 1);
    }
    return delta + 2 * s;
}

int smp_optimize_random_cd(double *x, size_t n, unsigned d, uint64_t iterations, uint64_t seed,
                           struct smp_optimize_report *rep)
{
    if (!x || n < 2 || d == 0)
        return SMP_EINVAL;
    double cd2;
    int rc = smp_l2_discrepancy(SMP_L2_CENTERED, x, n, d, SMP_L2_PAIRS, NULL, &cd2, NULL);
    if (rc != SMP_OK)
        return rc;
    double *g = malloc(n * sizeof *g);
    if (!g)
        return SMP_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        g[i] = 1;
        for (unsigned k = 0; k < d; k++)
            g[i] *= fa(x[i * d + k]);
    }
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, seed, 0x72636421u);
    uint64_t iters = iterations ? iterations : 10000, tried = 0, kept = 0, still = 0;
    double n2 = (double)n * (double)n;
    smpi_dd run = smpi_dd_make(cd2);
    for (; tried < iters && still < 100; tried++) {
        unsigned k = (unsigned)smpi_bounded(smpi_pcg32_next64(&rng), d);
        size_t i = (size_t)smpi_bounded(smpi_pcg32_next64(&rng), n);
        size_t j = (size_t)smpi_bounded(smpi_pcg32_next64(&rng), n - 1);
        j += j >= i;                          /* two distinct points */
        double delta = swap_delta(x, g, n, d, i, j, k) / n2;
        if (!(delta < 0) || x[i * d + k] == x[j * d + k]) {
            still++;
            continue;
        }
        double xi = x[i * d + k], xj = x[j * d + k];
        g[i] *= fa(xj) / fa(xi);
        g[j] *= fa(xi) / fa(xj);
        x[i * d + k] = xj;
        x[j * d + k] = xi;
        run = smpi_dd_add_d(run, delta);
        kept++;
        still = 0;
    }
    free(g);
    if (rep) {
        rep->before = cd2;
        rep->after = run.hi + run.lo;
        rep->tried = tried;
        rep->kept = kept;
    }
    return SMP_OK;
}
