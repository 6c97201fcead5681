/* The O(N^2 d) pair sum sum_{i<j} prod_k k1(x_ik, x_jk) of the L2 family.
 * Each unordered pair is visited once (the i-j symmetry), the j loop runs
 * over cache-sized tiles of coordinate-major data and is vectorised, and the
 * row blocks are independent tasks reduced in a fixed order, so the result
 * has the same bits for any number of threads.
 *
 * Accuracy: every factor k1 is formed as an unevaluated sum h + l that is
 * exact to about 2^-100 (error-free transformations), the product over k is
 * compensated (Graillat 2009, "Accurate floating-point product"), and each
 * term is accumulated with TwoSum.  The pair terms are O(1) while their mean
 * minus the other terms is D^2, which can be 1e-13 and smaller: plain double
 * terms would leave a relative error near eps / (N D^2). */
#include "discrepancy_l2_impl.h"

#include <stdlib.h>

#define INLINE static inline __attribute__((always_inline))

/* (h, l) = a + b, a + b exact to the error of the lows (sloppy double-double). */
INLINE void qadd(double ah, double al, double bh, double bl, double *h, double *l)
{
    double e;
    *h = smp_two_sum(ah, bh, &e);
    *l = e + al + bl;
}

INLINE void qmul(double ah, double al, double bh, double bl, double *h, double *l)
{
    double e;
    *h = smp_two_prod(ah, bh, &e);
    *l = fma(ah, bl, fma(al, bh, e));
}

/* |a - b| exactly, as h + l. */
INLINE void abs_diff(double a, double b, double *h, double *l)
{
    double e, s = smp_two_sum(a, -b, &e);
    double neg = s < 0 ? -1.0 : 1.0;
    *h = s * neg;
    *l = e * neg;
}

/* The one-coordinate kernel k1(a, b) of each measure, as h + l.  i and j
 * index the coordinate-major arrays (for the centred kernels). */
INLINE void factor(const struct pair_data *c, size_t i, size_t j, double *h, double *l)
{
    const double a = c->x[i], b = c->x[j];
    const double mx = a > b ? a : b, mn = a > b ? b : a;
    double th, tl, ph, pl;
    switch (c->kind) {
    case SMP_L2_STAR: *h = smp_fast_two_sum(1.0, -mx, l); return;
    case SMP_L2_GENERALIZED: *h = smp_fast_two_sum(2.0, -mx, l); return;
    case SMP_L2_UNANCHORED:   /* min (1 - max) */
        th = smp_fast_two_sum(1.0, -mx, &tl);
        qmul(mn, 0, th, tl, h, l);
        return;
    case SMP_L2_CENTERED: {   /* 1 + u/2 + v/2 - |a-b|/2 = 1 + [same side] min(u, v) */
        double ui = c->uh[i], uj = c->uh[j], li = c->ul[i], lj = c->ul[j];
        double same = c->side[i] * c->side[j] > 0 ? 1.0 : 0.0;
        double mh = (ui < uj ? ui : uj) * same;
        double ml = (ui < uj ? li : lj) * same;
        *h = smp_fast_two_sum(1.0, mh, &th);
        *l = th + ml;
        return;
    }
    case SMP_L2_MIXTURE: {    /* 15/8 - u/4 - v/4 - 3t/4 + t^2/2 */
        abs_diff(a, b, &th, &tl);
        qadd(c->uh[i], c->ul[i], c->uh[j], c->ul[j], &ph, &pl);
        double sh, sl, qh, ql;
        qmul(th, tl, th, tl, &qh, &ql);                 /* t^2 */
        qmul(th, tl, -1.5, 0, &sh, &sl);                /* -3t/2 */
        qadd(qh, ql, sh, sl, &qh, &ql);
        qadd(qh, ql, -0.5 * ph, -0.5 * pl, &qh, &ql);   /* - (u+v)/2 */
        qadd(3.75, 0, qh, ql, h, l);                    /* 15/4 + ... */
        *h *= 0.5;
        *l *= 0.5;
        return;
    }
    case SMP_L2_WRAP:         /* 3/2 - t (1 - t) */
        abs_diff(a, b, &th, &tl);
        ph = smp_fast_two_sum(1.0, -th, &pl);
        pl -= tl;
        qmul(th, tl, ph, pl, &ph, &pl);
        qadd(1.5, 0, -ph, -pl, h, l);
        return;
    case SMP_L2_SYMMETRIC:    /* 2 (1 - t) */
        abs_diff(a, b, &th, &tl);
        *h = 2.0 * smp_fast_two_sum(1.0, -th, l);
        *l = 2.0 * (*l - tl);
        return;
    case SMP_L2_DIAPHONY:     /* 1 + 2 pi^2 (t^2 - t + 1/6) = 1 + pi^2/3 + 2 pi^2 t (t - 1) */
        abs_diff(a, b, &th, &tl);
        ph = smp_fast_two_sum(-1.0, th, &pl);
        pl += tl;
        qmul(th, tl, ph, pl, &ph, &pl);
        qmul(ph, pl, c->pi2.hi, c->pi2.lo, &ph, &pl);
        qadd(c->diaph0.hi, c->diaph0.lo, ph, pl, h, l);
        return;
    default: *h = 0; *l = 0; return;
    }
}

/* Adds prod_k k1(x_i, x_j) for j in [j0, j1) to the accumulators at j - base.
 * D is the dimension as a compile-time constant (the product then stays in
 * registers and the j loop vectorises), or 0 for any dimension. */
INLINE void row_tile(const struct pair_data *c, unsigned D, size_t i, size_t j0, size_t j1,
                     size_t base, double *restrict acc_h, double *restrict acc_l)
{
    size_t len = j1 - j0, n = c->stride;
    double *restrict ah = acc_h + (j0 - base), *restrict al = acc_l + (j0 - base);
    if (D) {
        for (size_t t = 0; t < len; t++) {
            double ph = 1.0, pl = 0.0, fh, fl, e;
#pragma GCC unroll 8
            for (unsigned k = 0; k < D; k++) {
                factor(c, k * n + i, k * n + j0 + t, &fh, &fl);
                qmul(ph, pl, fh, fl, &ph, &pl);
            }
            ah[t] = smp_two_sum(ah[t], ph, &e);
            al[t] += e + pl;
        }
        return;
    }
    double ph[TILE], pl[TILE];
    for (size_t t = 0; t < len; t++) {
        ph[t] = 1.0;
        pl[t] = 0.0;
    }
    for (unsigned k = 0; k < c->d; k++)
        for (size_t t = 0; t < len; t++) {
            double fh, fl;
            factor(c, k * n + i, k * n + j0 + t, &fh, &fl);
            qmul(ph[t], pl[t], fh, fl, &ph[t], &pl[t]);
        }
    for (size_t t = 0; t < len; t++) {
        double e;
        ah[t] = smp_two_sum(ah[t], ph[t], &e);
        al[t] += e + pl[t];
    }
}

/* Rows [r0, r1) against every later point, tile by tile so that the tile's
 * coordinates stay in cache across the rows. */
INLINE void row_block(const struct pair_data *c, unsigned D, size_t r0, size_t r1, smp_dd *out)
{
    double acc_h[TILE], acc_l[TILE];
    smp_dd s = smp_dd_make(0);
    for (size_t jt = r0; jt < c->n; jt += TILE) {
        size_t jend = jt + TILE < c->n ? jt + TILE : c->n;
        for (size_t t = 0; t < TILE; t++)
            acc_h[t] = acc_l[t] = 0.0;
        for (size_t i = r0; i < r1 && i + 1 < jend; i++) {
            size_t j0 = i + 1 > jt ? i + 1 : jt;
            row_tile(c, D, i, j0, jend, jt, acc_h, acc_l);
        }
        for (size_t t = 0; t < TILE; t++)
            s = smp_dd_add(s, (smp_dd){acc_h[t], acc_l[t]});
    }
    *out = s;
}

/* Specialised copies of row_block for each kernel and each d <= 8. */
INLINE void row_block_kind(const struct pair_data *c, enum smp_l2_kind kind, size_t r0,
                           size_t r1, smp_dd *out)
{
    struct pair_data cc = *c;
    cc.kind = kind;
    switch (c->d) {
    case 1: row_block(&cc, 1, r0, r1, out); return;
    case 2: row_block(&cc, 2, r0, r1, out); return;
    case 3: row_block(&cc, 3, r0, r1, out); return;
    case 4: row_block(&cc, 4, r0, r1, out); return;
    case 5: row_block(&cc, 5, r0, r1, out); return;
    case 6: row_block(&cc, 6, r0, r1, out); return;
    case 7: row_block(&cc, 7, r0, r1, out); return;
    case 8: row_block(&cc, 8, r0, r1, out); return;
    default: row_block(&cc, 0, r0, r1, out); return;
    }
}

INLINE void row_block_any(const struct pair_data *c, size_t r0, size_t r1, smp_dd *out)
{
    switch (c->kind) {
    case SMP_L2_STAR: row_block_kind(c, SMP_L2_STAR, r0, r1, out); return;
    case SMP_L2_CENTERED: row_block_kind(c, SMP_L2_CENTERED, r0, r1, out); return;
    case SMP_L2_WRAP: row_block_kind(c, SMP_L2_WRAP, r0, r1, out); return;
    case SMP_L2_MIXTURE: row_block_kind(c, SMP_L2_MIXTURE, r0, r1, out); return;
    case SMP_L2_SYMMETRIC: row_block_kind(c, SMP_L2_SYMMETRIC, r0, r1, out); return;
    case SMP_L2_GENERALIZED: row_block_kind(c, SMP_L2_GENERALIZED, r0, r1, out); return;
    case SMP_L2_UNANCHORED: row_block_kind(c, SMP_L2_UNANCHORED, r0, r1, out); return;
    case SMP_L2_DIAPHONY: row_block_kind(c, SMP_L2_DIAPHONY, r0, r1, out); return;
    default: *out = smp_dd_make(0); return;
    }
}

__attribute__((optimize("O3")))
static void row_block_generic(const struct pair_data *c, size_t r0, size_t r1, smp_dd *out)
{
    row_block_any(c, r0, r1, out);
}


static void pair_task(void *arg, size_t k)
{
    struct pair_data *c = arg;
    size_t r0 = k * ROWS, r1 = r0 + ROWS < c->n ? r0 + ROWS : c->n;
#ifdef SMP_HAVE_AVX2_PAIRS
    if (c->use_avx2) {
        smp_l2_row_block_avx2(c, r0, r1, &c->block_sum[k], &c->block_sq[k]);
        return;
    }
#endif
    row_block_generic(c, r0, r1, &c->block_sum[k]);
}

static int make_pair_data(struct pair_data *c, enum smp_l2_kind kind, const double *x,
                          size_t n, unsigned d)
{
    int centred = kind == SMP_L2_CENTERED || kind == SMP_L2_MIXTURE;
    size_t stride = n + SMP_PAIR_PAD, nd = stride * d, blocks = (n + ROWS - 1) / ROWS;
    *c = (struct pair_data){.kind = kind, .n = n, .stride = stride, .d = d};
    c->x = calloc(nd * (centred ? 4 : 1), sizeof *c->x);
    c->block_sum = malloc(blocks * sizeof *c->block_sum);
    c->block_sq = calloc(blocks, sizeof *c->block_sq);
    if (!c->x || !c->block_sum || !c->block_sq)
        return SMP_ENOMEM;
    const smp_dd pi = {3.141592653589793, 1.2246467991473532e-16};
    smp_dd pi2 = smp_dd_mul(pi, pi);
    c->pi2 = smp_dd_mul_d(pi2, 2.0);
    c->diaph0 = smp_dd_add_d(smp_dd_div(pi2, smp_dd_make(3)), 1.0);
    for (size_t i = 0; i < n; i++)
        for (unsigned k = 0; k < d; k++)
            c->x[(size_t)k * stride + i] = x[i * d + k];
    if (!centred)
        return SMP_OK;
    c->uh = c->x + nd;
    c->ul = c->uh + nd;
    c->side = c->ul + nd;
    for (size_t m = 0; m < nd; m++) {
        c->uh[m] = smp_two_sum(c->x[m], -0.5, &c->ul[m]);
        c->side[m] = c->uh[m] > 0 ? 1.0 : c->uh[m] < 0 ? -1.0 : 0.0;
        c->uh[m] *= c->side[m] < 0 ? -1.0 : 1.0;
        c->ul[m] *= c->side[m] < 0 ? -1.0 : 1.0;
    }
    return SMP_OK;
}

static int cpu_has_avx2(void)
{
#ifdef SMP_HAVE_AVX2_PAIRS
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}

int smp_l2_pairs_plain_available(enum smp_l2_kind kind)
{
    return cpu_has_avx2() && kind != SMP_L2_DIAPHONY;
}

int smp_l2_pairs_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         const struct smp_parallel *par, int compensated, smp_dd *sum,
                         double *sumsq)
{
    struct pair_data c;
    int rc = make_pair_data(&c, kind, x, n, d);
    c.use_avx2 = cpu_has_avx2();
    c.compensated = compensated || !c.use_avx2;
    if (rc == SMP_OK) {
        size_t blocks = (n + ROWS - 1) / ROWS;
        if (par && par->run)
            par->run(par->ctx, blocks, pair_task, &c);
        else
            for (size_t k = 0; k < blocks; k++)
                pair_task(&c, k);
        smp_dd s = smp_dd_make(0);
        double q = 0;
        for (size_t k = 0; k < blocks; k++) {
            s = smp_dd_add(s, c.block_sum[k]);
            q += c.block_sq[k];
        }
        *sum = s;
        if (sumsq)
            *sumsq = q;
    }
    free(c.x);
    free(c.block_sum);
    free(c.block_sq);
    return rc;
}
