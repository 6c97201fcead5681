/* The pair sum of the L2 family in O(N log N) for d <= 2, for the kernels
 * whose one-coordinate factor is alpha(min) * beta(max): L2-star (1, 1 - t),
 * modified L2 (1, 2 - t) and unanchored (t, 1 - t).  After Heinrich 1996
 * ("Efficient algorithms for computing the L2-discrepancy"): sort by the
 * first coordinate, so its factor is alpha(x_j) beta(x_i) for every earlier
 * j; split the earlier points by y_j <= y_i or y_j > y_i, and keep the two
 * sums of their weights in Fenwick trees over the ranks of y.  Every sum is a
 * double-double. */
#include "discrepancy/discrepancy_l2_impl.h"
#include "discrepancy/fenwick_dd.h"
#include "core/key_sort.h"

#include <stdlib.h>

/* Sorts indices 0..n-1 by x[i*d + k] (ties by index). */
static struct smp_keyed *sorted_by(const double *x, size_t n, unsigned d, unsigned k)
{
    struct smp_keyed *s = malloc(n * sizeof *s);
    if (!s)
        return NULL;
    for (size_t i = 0; i < n; i++)
        s[i] = (struct smp_keyed){x[i * d + k], i};
    if (smp_sort_keyed(s, n) != 0) {
        free(s);
        return NULL;
    }
    return s;
}

static smp_dd sweep_1d(enum smp_l2_kind kind, const struct smp_keyed *s, size_t n)
{
    smp_dd total = smp_dd_make(0), alphas = smp_dd_make(0);
    for (size_t i = 0; i < n; i++) {
        total = smp_dd_add(total, smp_dd_mul(alphas, smp_l2_beta(kind, s[i].key)));
        alphas = smp_dd_add(alphas, smp_l2_alpha(kind, s[i].key));
    }
    return total;
}

/* trees: the weights alpha(x_j) alpha(y_j) (a) and alpha(x_j) beta(y_j) (b)
 * of the earlier points, by rank of y. */
static smp_dd sweep_2d(enum smp_l2_kind kind, const double *x, size_t n,
                       const struct smp_keyed *sx, const size_t *rank, struct smp_fenwick_dd2 *trees)
{
    smp_dd total = smp_dd_make(0), all_above = smp_dd_make(0);
    for (size_t m = 0; m < n; m++) {
        size_t i = sx[m].index;
        double xi = x[2 * i], yi = x[2 * i + 1];
        /* Earlier points j: x_j <= x_i.  y_j <= y_i: alpha(y_j) beta(y_i). */
        struct smp_fenwick_dd2 pre = smp_fenwick_dd2_prefix(trees, rank[i] + 1);
        smp_dd lo = pre.a;
        smp_dd hi = smp_dd_add(all_above, smp_dd_neg(pre.b));
        smp_dd y_part = smp_dd_add(smp_dd_mul(lo, smp_l2_beta(kind, yi)),
                                   smp_dd_mul(hi, smp_l2_alpha(kind, yi)));
        total = smp_dd_add(total, smp_dd_mul(y_part, smp_l2_beta(kind, xi)));
        smp_dd ax = smp_l2_alpha(kind, xi);
        smp_dd wa = smp_dd_mul(ax, smp_l2_alpha(kind, yi));
        smp_dd wb = smp_dd_mul(ax, smp_l2_beta(kind, yi));
        smp_fenwick_dd2_add(trees, n, rank[i], wa, wb);
        all_above = smp_dd_add(all_above, wb);
    }
    return total;
}

int smp_l2_sweep_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         smp_dd *sum)
{
    struct smp_keyed *sx = sorted_by(x, n, d, 0);
    if (!sx)
        return SMP_ENOMEM;
    if (d == 1) {
        *sum = sweep_1d(kind, sx, n);
        free(sx);
        return SMP_OK;
    }
    struct smp_keyed *sy = sorted_by(x, n, d, 1);
    size_t *rank = malloc(n * sizeof *rank);
    struct smp_fenwick_dd2 *trees = calloc(n, sizeof *trees);
    int rc = sy && rank && trees ? SMP_OK : SMP_ENOMEM;
    if (rc == SMP_OK) {
        /* Equal y share the largest rank of their run, so that "<= y_i" is a prefix. */
        for (size_t m = n; m-- > 0;)
            rank[sy[m].index] = m + 1 < n && sy[m + 1].key == sy[m].key ? rank[sy[m + 1].index] : m;
        *sum = sweep_2d(kind, x, n, sx, rank, trees);
    }
    free(sx);
    free(sy);
    free(rank);
    free(trees);
    return rc;
}
