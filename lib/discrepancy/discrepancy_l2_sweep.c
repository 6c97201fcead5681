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
static struct smpi_keyed *sorted_by(const double *x, size_t n, unsigned d, unsigned k)
{
    struct smpi_keyed *s = malloc(n * sizeof *s);
    if (!s)
        return NULL;
    for (size_t i = 0; i < n; i++)
        s[i] = (struct smpi_keyed){x[i * d + k], i};
    if (smpi_sort_keyed(s, n) != 0) {
        free(s);
        return NULL;
    }
    return s;
}

static smpi_dd sweep_1d(enum smp_l2_kind kind, const struct smpi_keyed *s, size_t n)
{
    smpi_dd total = smpi_dd_make(0), alphas = smpi_dd_make(0);
    for (size_t i = 0; i < n; i++) {
        total = smpi_dd_add(total, smpi_dd_mul(alphas, smpi_l2_beta(kind, s[i].key)));
        alphas = smpi_dd_add(alphas, smpi_l2_alpha(kind, s[i].key));
    }
    return total;
}

/* trees: the weights alpha(x_j) alpha(y_j) (a) and alpha(x_j) beta(y_j) (b)
 * of the earlier points, by rank of y. */
static smpi_dd sweep_2d(enum smp_l2_kind kind, const double *x, size_t n,
                       const struct smpi_keyed *sx, const size_t *rank, struct smpi_fenwick_dd2 *trees)
{
    smpi_dd total = smpi_dd_make(0), all_above = smpi_dd_make(0);
    for (size_t m = 0; m < n; m++) {
        size_t i = sx[m].index;
        double xi = x[2 * i], yi = x[2 * i + 1];
        /* Earlier points j: x_j <= x_i.  y_j <= y_i: alpha(y_j) beta(y_i). */
        struct smpi_fenwick_dd2 pre = smpi_fenwick_dd2_prefix(trees, rank[i] + 1);
        smpi_dd lo = pre.a;
        smpi_dd hi = smpi_dd_add(all_above, smpi_dd_neg(pre.b));
        smpi_dd y_part = smpi_dd_add(smpi_dd_mul(lo, smpi_l2_beta(kind, yi)),
                                   smpi_dd_mul(hi, smpi_l2_alpha(kind, yi)));
        total = smpi_dd_add(total, smpi_dd_mul(y_part, smpi_l2_beta(kind, xi)));
        smpi_dd ax = smpi_l2_alpha(kind, xi);
        smpi_dd wa = smpi_dd_mul(ax, smpi_l2_alpha(kind, yi));
        smpi_dd wb = smpi_dd_mul(ax, smpi_l2_beta(kind, yi));
        smpi_fenwick_dd2_add(trees, n, rank[i], wa, wb);
        all_above = smpi_dd_add(all_above, wb);
    }
    return total;
}

int smpi_l2_sweep_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         smpi_dd *sum)
{
    struct smpi_keyed *sx = sorted_by(x, n, d, 0);
    if (!sx)
        return SMP_ENOMEM;
    if (d == 1) {
        *sum = sweep_1d(kind, sx, n);
        free(sx);
        return SMP_OK;
    }
    struct smpi_keyed *sy = sorted_by(x, n, d, 1);
    size_t *rank = malloc(n * sizeof *rank);
    struct smpi_fenwick_dd2 *trees = calloc(n, sizeof *trees);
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
