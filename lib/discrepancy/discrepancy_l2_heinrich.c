/* The pair sum of the L2 family in O(N log^(d-1) N) for d >= 3, for the
 * kernels whose one-coordinate factor is alpha(min) beta(max) (L2-star,
 * modified L2, unanchored): the divide and conquer of Heinrich 1996
 * ("Efficient algorithms for computing the L2-discrepancy", Math. Comp. 65).
 *
 * Split the points at the median of coordinate k: for i below and j above,
 * that coordinate's factor is alpha(x_ik) beta(x_jk), a weight of each point,
 * so the pairs across the split are a bichromatic sum (A below, B above) over
 * the remaining coordinates, and the pairs on one side are the same problem
 * at half the size.  A bichromatic sum splits the same way: the halves keep
 * their coordinate, and the two crossing pairings (A below with B above, A
 * above with B below) move to the next coordinate with the factor folded
 * into the weights.  The last two coordinates are a sweep in the first and
 * Fenwick trees over the ranks of the second, O(n log n).  Every weight and
 * sum is a double-double; all terms are positive, so nothing cancels. */
#include "discrepancy/discrepancy_l2_impl.h"
#include "discrepancy/fenwick_dd.h"
#include "core/key_sort.h"

#include <stdlib.h>

struct item { size_t idx, rank; smpi_dd w; int side; };

struct heinrich {
    enum smp_l2_kind kind;
    const double *x;
    unsigned d;
    int failed;   /* out of memory somewhere below */
};

/* Below this many items a sum is done pair by pair. */
enum { DIRECT = 24 };

/* The order of the items by coordinate k, ties by point index (the same
 * order every run, whatever order the items come in), as positions in
 * keys[m].index; the keys' key fields are scratch afterwards.  key_sort
 * keeps ties in position order (items are not in index order below the
 * top level), so each run of equal keys is then sorted again, by index:
 * idx < n < 2^53 is exact as a key.  0, or -1 out of memory. */
static int order_by(const struct heinrich *h, const struct item *it, size_t n, unsigned k,
                    struct smpi_keyed *keys)
{
    for (size_t m = 0; m < n; m++)
        keys[m] = (struct smpi_keyed){h->x[it[m].idx * h->d + k], m};
    if (smpi_sort_keyed(keys, n) != 0)
        return -1;
    for (size_t a = 0, b; a < n; a = b) {
        for (b = a + 1; b < n && keys[b].key == keys[a].key; b++)
            ;
        if (b - a < 2)
            continue;
        for (size_t m = a; m < b; m++)
            keys[m].key = (double)it[keys[m].index].idx;
        if (smpi_sort_keyed(keys + a, b - a) != 0)
            return -1;
    }
    return 0;
}

/* Sorts the items by coordinate k; 0, or -1 out of memory. */
static int sort_by(struct heinrich *h, struct item *it, size_t n, unsigned k)
{
    struct smpi_keyed *keys = malloc(n * sizeof *keys);
    struct item *tmp = malloc(n * sizeof *tmp);
    if (!keys || !tmp || order_by(h, it, n, k, keys) != 0) {
        free(keys);
        free(tmp);
        h->failed = 1;
        return -1;
    }
    for (size_t m = 0; m < n; m++)
        tmp[m] = it[keys[m].index];
    for (size_t m = 0; m < n; m++)
        it[m] = tmp[m];
    free(keys);
    free(tmp);
    return 0;
}

/* prod over coordinates k.. of alpha(min) beta(max), for two points. */
static smpi_dd kernel_from(const struct heinrich *h, size_t i, size_t j, unsigned k)
{
    smpi_dd p = smpi_dd_make(1);
    for (; k < h->d; k++) {
        double a = h->x[i * h->d + k], b = h->x[j * h->d + k];
        double mn = a < b ? a : b, mx = a < b ? b : a;
        p = smpi_dd_mul(p, smpi_dd_mul(smpi_l2_alpha(h->kind, mn), smpi_l2_beta(h->kind, mx)));
    }
    return p;
}

/* Pair by pair: all pairs (mono) or the pairs of different sides. */
static smpi_dd direct(const struct heinrich *h, const struct item *it, size_t n, unsigned k,
                     int mono)
{
    smpi_dd s = smpi_dd_make(0);
    for (size_t a = 0; a < n; a++)
        for (size_t b = a + 1; b < n; b++)
            if (mono || it[a].side != it[b].side)
                s = smpi_dd_add(s, smpi_dd_mul(smpi_dd_mul(it[a].w, it[b].w),
                                             kernel_from(h, it[a].idx, it[b].idx, k)));
    return s;
}

/* The bichromatic sum over the last two coordinates k, k + 1: sweep in k
 * (every earlier point has the smaller x_k); the earlier points of the other
 * side split by y <= y_j (factor alpha(y_i) beta(y_j)) or above (alpha(y_j)
 * beta(y_i)), their weights w alpha(x_k) alpha(y) and w alpha(x_k) beta(y)
 * kept per side in a Fenwick tree of pairs over the ranks of y (a: the
 * first weight, b: the second).  trees: scratch of 2 n pairs, side s at
 * trees + s n. */
static smpi_dd sweep_2d(struct heinrich *h, struct item *it, size_t n, unsigned k, int sorted,
                       struct smpi_fenwick_dd2 *trees)
{
    struct smpi_keyed *keys = (struct smpi_keyed *)(trees + 2 * n);
    if (order_by(h, it, n, k + 1, keys) != 0) {
        h->failed = 1;
        return smpi_dd_make(0);
    }
    for (size_t m = 0; m < n; m++)
        it[keys[m].index].rank = m;
    if (!sorted && sort_by(h, it, n, k) != 0)
        return smpi_dd_make(0);
    for (size_t m = 0; m < 2 * n; m++)
        trees[m] = (struct smpi_fenwick_dd2){ smpi_dd_make(0), smpi_dd_make(0) };
    smpi_dd total = smpi_dd_make(0), upper_total[2] = {smpi_dd_make(0), smpi_dd_make(0)};
    for (size_t m = 0; m < n; m++) {
        const struct item *p = &it[m];
        double xk = h->x[p->idx * h->d + k], y = h->x[p->idx * h->d + k + 1];
        int o = !p->side;   /* the other side's trees */
        struct smpi_fenwick_dd2 pre = smpi_fenwick_dd2_prefix(trees + (size_t)o * n, p->rank + 1);
        smpi_dd below = pre.a;
        smpi_dd above = smpi_dd_add(upper_total[o], smpi_dd_neg(pre.b));
        smpi_dd f = smpi_dd_add(smpi_dd_mul(below, smpi_l2_beta(h->kind, y)),
                              smpi_dd_mul(above, smpi_l2_alpha(h->kind, y)));
        total = smpi_dd_add(total, smpi_dd_mul(smpi_dd_mul(p->w, smpi_l2_beta(h->kind, xk)), f));
        smpi_dd wa = smpi_dd_mul(p->w, smpi_l2_alpha(h->kind, xk));
        smpi_dd wb = smpi_dd_mul(wa, smpi_l2_beta(h->kind, y));
        smpi_fenwick_dd2_add(trees + (size_t)p->side * n, n, p->rank,
                            smpi_dd_mul(wa, smpi_l2_alpha(h->kind, y)), wb);
        upper_total[p->side] = smpi_dd_add(upper_total[p->side], wb);
    }
    return total;
}

static smpi_dd bichromatic(struct heinrich *h, struct item *it, size_t n, unsigned k, int sorted);

/* The items of side `want_a` (0 or 1: A) from one half and of B from the
 * other, with the coordinate-k factor folded in: alpha for the half below
 * the split, beta for the one above. */
static smpi_dd crossing(struct heinrich *h, const struct item *below, size_t nb,
                       const struct item *above, size_t na, unsigned k, int below_side)
{
    struct item *c = malloc((nb + na) * sizeof *c);
    if (!c) {
        h->failed = 1;
        return smpi_dd_make(0);
    }
    size_t m = 0;
    for (size_t q = 0; q < nb; q++)
        if (below[q].side == below_side) {
            c[m] = below[q];
            c[m++].w = smpi_dd_mul(below[q].w, smpi_l2_alpha(h->kind, h->x[below[q].idx * h->d + k]));
        }
    for (size_t q = 0; q < na; q++)
        if (above[q].side != below_side) {
            c[m] = above[q];
            c[m++].w = smpi_dd_mul(above[q].w, smpi_l2_beta(h->kind, h->x[above[q].idx * h->d + k]));
        }
    smpi_dd s = bichromatic(h, c, m, k + 1, 0);
    free(c);
    return s;
}

/* sum over pairs of different sides of w_i w_j prod_{k' >= k} k1; sorted:
 * the items are in order of coordinate k already (the halves of a split). */
static smpi_dd bichromatic(struct heinrich *h, struct item *it, size_t n, unsigned k, int sorted)
{
    size_t na = 0;
    for (size_t m = 0; m < n; m++)
        na += it[m].side == 0;
    if (na == 0 || na == n || h->failed)
        return smpi_dd_make(0);
    if (n <= DIRECT)
        return direct(h, it, n, k, 0);
    if (k + 2 == h->d) {   /* trees, and the sort keys after them */
        struct smpi_fenwick_dd2 *trees = malloc(2 * n * sizeof *trees + n * sizeof(struct smpi_keyed));
        if (!trees) {
            h->failed = 1;
            return smpi_dd_make(0);
        }
        smpi_dd s = sweep_2d(h, it, n, k, sorted, trees);
        free(trees);
        return s;
    }
    if (!sorted && sort_by(h, it, n, k) != 0)
        return smpi_dd_make(0);
    size_t half = n / 2;
    smpi_dd s = smpi_dd_add(bichromatic(h, it, half, k, 1), bichromatic(h, it + half, n - half, k, 1));
    s = smpi_dd_add(s, crossing(h, it, half, it + half, n - half, k, 0));
    return smpi_dd_add(s, crossing(h, it, half, it + half, n - half, k, 1));
}

/* sum over all pairs of the items, coordinates 0.. (the top level). */
static smpi_dd monochromatic(struct heinrich *h, struct item *it, size_t n, int sorted)
{
    if (n <= DIRECT || h->failed)
        return direct(h, it, n, 0, 1);
    if (!sorted && sort_by(h, it, n, 0) != 0)
        return smpi_dd_make(0);
    size_t half = n / 2;
    smpi_dd s = smpi_dd_add(monochromatic(h, it, half, 1), monochromatic(h, it + half, n - half, 1));
    for (size_t m = 0; m < n; m++)
        it[m].side = m >= half;   /* below: A, above: B */
    s = smpi_dd_add(s, crossing(h, it, half, it + half, n - half, 0, 0));
    for (size_t m = 0; m < n; m++)
        it[m].side = 0;
    return s;
}

int smpi_l2_heinrich_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                            smpi_dd *sum)
{
    if (d < 3 || !smpi_l2_heinrich_applies(kind, d))
        return SMP_EINVAL;
    struct item *it = malloc(n * sizeof *it);
    if (!it)
        return SMP_ENOMEM;
    for (size_t m = 0; m < n; m++)
        it[m] = (struct item){.idx = m, .w = smpi_dd_make(1)};
    struct heinrich h = {kind, x, d, 0};
    *sum = monochromatic(&h, it, n, 0);
    free(it);
    return h.failed ? SMP_ENOMEM : SMP_OK;
}

int smpi_l2_heinrich_applies(enum smp_l2_kind kind, unsigned d)
{
    return d >= 3 && (kind == SMP_L2_STAR || kind == SMP_L2_GENERALIZED ||
                      kind == SMP_L2_UNANCHORED);
}
