/* A Fenwick (binary indexed) tree of double-double sums (Fenwick 1994,
 * "A new data structure for cumulative frequency tables"): add at a
 * position and the sum of a prefix, each O(log m).  Shared by the 2-D L2
 * sweep and Heinrich's divide and conquer, whose weights are all >= 0: the
 * one-sign add of dd.h (a third fewer operations) is then exact to about
 * 2^-104 of each sum. */
#ifndef SMP_FENWICK_DD_H
#define SMP_FENWICK_DD_H

#include <stddef.h>

#include "dd.h"

/* tree[0..m-1], all zero at the start: position pos gains v >= 0. */
static inline void smp_fenwick_dd_add(smp_dd *tree, size_t m, size_t pos, smp_dd v)
{
    for (size_t p = pos + 1; p <= m; p += p & (~p + 1))
        tree[p - 1] = smp_dd_add_same_sign(tree[p - 1], v);
}

/* The sum of positions 0..count-1. */
static inline smp_dd smp_fenwick_dd_prefix(const smp_dd *tree, size_t count)
{
    smp_dd s = smp_dd_make(0);
    for (size_t p = count; p > 0; p &= p - 1)
        s = smp_dd_add_same_sign(s, tree[p - 1]);
    return s;
}

/* Two such trees in one array of pairs, walked together (one index walk
 * and one cache line a node for both): the same sums, in the same order, as
 * two trees. */
struct smp_fenwick_dd2 { smp_dd a, b; };

static inline void smp_fenwick_dd2_add(struct smp_fenwick_dd2 *tree, size_t m, size_t pos,
                                       smp_dd va, smp_dd vb)
{
    for (size_t p = pos + 1; p <= m; p += p & (~p + 1)) {
        tree[p - 1].a = smp_dd_add_same_sign(tree[p - 1].a, va);
        tree[p - 1].b = smp_dd_add_same_sign(tree[p - 1].b, vb);
    }
}

static inline struct smp_fenwick_dd2 smp_fenwick_dd2_prefix(const struct smp_fenwick_dd2 *tree,
                                                            size_t count)
{
    struct smp_fenwick_dd2 s = { smp_dd_make(0), smp_dd_make(0) };
    for (size_t p = count; p > 0; p &= p - 1) {
        s.a = smp_dd_add_same_sign(s.a, tree[p - 1].a);
        s.b = smp_dd_add_same_sign(s.b, tree[p - 1].b);
    }
    return s;
}

#endif
