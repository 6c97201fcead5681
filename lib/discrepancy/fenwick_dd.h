/* A Fenwick (binary indexed) tree of double-double sums (Fenwick 1994,
 * "A new data structure for cumulative frequency tables"): add at a
 * position and the sum of a prefix, each O(log m).  Shared by the 2-D L2
 * sweep and Heinrich's divide and conquer, whose weights are all >= 0: the
 * one-sign add of dd.h (a third fewer operations) is then exact to about
 * 2^-104 of each sum. */
#ifndef SMP_FENWICK_DD_H
#define SMP_FENWICK_DD_H

#include <stddef.h>

#include "core/dd.h"

/* Two trees in one array of pairs, walked together (one index walk and one
 * cache line a node for both).  tree[0..m-1], all zero at the start:
 * position pos gains va (in .a) and vb (in .b), both >= 0; the prefix of
 * positions 0..count-1 gives both sums. */
struct smpi_fenwick_dd2 { smpi_dd a, b; };

static inline void smpi_fenwick_dd2_add(struct smpi_fenwick_dd2 *tree, size_t m, size_t pos,
                                       smpi_dd va, smpi_dd vb)
{
    for (size_t p = pos + 1; p <= m; p += p & (~p + 1)) {
        tree[p - 1].a = smpi_dd_add_same_sign(tree[p - 1].a, va);
        tree[p - 1].b = smpi_dd_add_same_sign(tree[p - 1].b, vb);
    }
}

static inline struct smpi_fenwick_dd2 smpi_fenwick_dd2_prefix(const struct smpi_fenwick_dd2 *tree,
                                                            size_t count)
{
    struct smpi_fenwick_dd2 s = { smpi_dd_make(0), smpi_dd_make(0) };
    for (size_t p = count; p > 0; p &= p - 1) {
        s.a = smpi_dd_add_same_sign(s.a, tree[p - 1].a);
        s.b = smpi_dd_add_same_sign(s.b, tree[p - 1].b);
    }
    return s;
}

#endif
