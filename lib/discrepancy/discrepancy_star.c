/* The exact star discrepancy D*_N = sup over anchored boxes of |volume -
 * fraction of points inside|, with both open boxes [0,q) (where the volume
 * exceeds the count) and closed boxes [0,q] (where the count exceeds it).
 *
 * d = 1: after sorting, max_i max(i/N - x_(i), x_(i) - (i-1)/N) (Niederreiter
 * 1992, Thm. 2.6).  d = 2: the Dobkin-Eppstein sweep over x: for every upper
 * corner a in x, max over b of (a b - C(a, b)/N) is a maximum of lines in a,
 * one per critical b, whose intercepts change by a range update each time
 * the sweep passes a point: a kinetic segment tree (de Berg et al.'s
 * "kinetic heap" on a segment tree, Dobkin, Eppstein and Mitchell 1996's
 * 2-D step) answers it in O(N log^2 N).  d >= 3: Dobkin, Eppstein and
 * Mitchell's cells over the first d - 1 axes with a sweep of the last
 * (discrepancy_star_dem.c), seeded with a threshold-accepting lower bound so
 * that branch and bound drops more cells.  (Past 2^32 points, d >= 3 falls
 * back on sweeping the last coordinate over the 2-D solver, O(N^(d-1)
 * log^2 N).) */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "discrepancy/star_grid.h"
#include "core/dd.h"
#include "core/key_sort.h"

/* ---- Kinetic segment tree: max over lines k_j t + b_j, t increasing ------ */
struct kst {
    size_t m;
    double t;
    double *k, *b, *lazy, *melt;   /* best line of a node, pending shift, next change */
    double *arg;                   /* the critical b of the node's best line */
};

static void kst_pull(struct kst *s, size_t v)
{
    size_t l = 2 * v, r = 2 * v + 1;
    double vl = s->k[l] * s->t + s->b[l], vr = s->k[r] * s->t + s->b[r];
    int left = vl > vr || (vl == vr && s->k[l] >= s->k[r]);
    size_t win = left ? l : r, lose = left ? r : l;
    double melt = s->melt[l] < s->melt[r] ? s->melt[l] : s->melt[r];
    if (s->k[lose] > s->k[win]) {   /* the loser overtakes at this time */
        double tx = (s->b[win] - s->b[lose]) / (s->k[lose] - s->k[win]);
        if (tx < melt)
            melt = tx;
    }
    s->k[v] = s->k[win];
    s->b[v] = s->b[win];
    s->arg[v] = s->arg[win];
    s->melt[v] = melt;
}

static void kst_shift(struct kst *s, size_t v, double delta)
{
    s->b[v] += delta;
    s->lazy[v] += delta;
}

static void kst_push(struct kst *s, size_t v)
{
    if (s->lazy[v] != 0) {
        kst_shift(s, 2 * v, s->lazy[v]);
        kst_shift(s, 2 * v + 1, s->lazy[v]);
        s->lazy[v] = 0;
    }
}

static void kst_build(struct kst *s, size_t v, size_t lo, size_t hi, const double *slope,
                      const double *arg)
{
    s->lazy[v] = 0;
    if (lo == hi) {
        s->k[v] = slope[lo];
        s->arg[v] = arg[lo];
        s->b[v] = 0;
        s->melt[v] = INFINITY;
        return;
    }
    size_t mid = lo + (hi - lo) / 2;
    kst_build(s, 2 * v, lo, mid, slope, arg);
    kst_build(s, 2 * v + 1, mid + 1, hi, slope, arg);
    kst_pull(s, v);
}

/* Brings every node whose best line changed by time s->t up to date. */
static void kst_heaten(struct kst *s, size_t v, size_t lo, size_t hi)
{
    if (lo == hi || s->melt[v] > s->t)
        return;
    kst_push(s, v);
    size_t mid = lo + (hi - lo) / 2;
    kst_heaten(s, 2 * v, lo, mid);
    kst_heaten(s, 2 * v + 1, mid + 1, hi);
    kst_pull(s, v);
}

/* Adds delta to the intercepts of lines [l, r]. */
static void kst_add(struct kst *s, size_t v, size_t lo, size_t hi, size_t l, size_t r, double delta)
{
    if (r < lo || hi < l)
        return;
    if (l <= lo && hi <= r) {
        kst_shift(s, v, delta);
        return;
    }
    kst_push(s, v);
    size_t mid = lo + (hi - lo) / 2;
    kst_add(s, 2 * v, lo, mid, l, r, delta);
    kst_add(s, 2 * v + 1, mid + 1, hi, l, r, delta);
    kst_pull(s, v);
}

static double kst_max_at(struct kst *s, double t)
{
    s->t = t;
    kst_heaten(s, 1, 0, s->m - 1);
    return s->k[1] * t + s->b[1];
}

/* ---- The weighted 2-D problem ------------------------------------------- */
/* Scratch for one 2-D solve of up to cap points. */
struct star2 {
    size_t cap;
    double *bvals, *slope;
    size_t *order;
    struct kst tree;
};

static int star2_init(struct star2 *w, size_t cap)
{
    size_t nodes = 4 * (cap + 1) + 4;
    w->cap = cap;
    w->bvals = malloc((cap + 1) * sizeof *w->bvals);
    w->slope = malloc((cap + 1) * sizeof *w->slope);
    w->order = malloc(cap * sizeof *w->order);
    w->tree.k = malloc(5 * nodes * sizeof(double));
    if (!w->bvals || !w->slope || !w->order || !w->tree.k)
        return SMP_ENOMEM;
    w->tree.b = w->tree.k + nodes;
    w->tree.lazy = w->tree.b + nodes;
    w->tree.melt = w->tree.lazy + nodes;
    w->tree.arg = w->tree.melt + nodes;
    return SMP_OK;
}

static void star2_free(struct star2 *w)
{
    free(w->bvals);
    free(w->slope);
    free(w->order);
    free(w->tree.k);
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* Sorted distinct second coordinates (plus 1 for open boxes); returns count. */
static size_t critical_b(struct star2 *w, const double *p, size_t m, unsigned stride, int open)
{
    for (size_t i = 0; i < m; i++)
        w->bvals[i] = p[i * stride + 1];
    size_t cnt = m;
    if (open)
        w->bvals[cnt++] = 1.0;
    qsort(w->bvals, cnt, sizeof *w->bvals, cmp_double);
    size_t u = 0;
    for (size_t i = 0; i < cnt; i++)
        if (u == 0 || w->bvals[i] != w->bvals[u - 1])
            w->bvals[u++] = w->bvals[i];
    return u;
}

/* First index j with bvals[j] > y (strict) or >= y. */
static size_t first_above(const double *bv, size_t nb, double y, int strict)
{
    size_t lo = 0, hi = nb;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (strict ? bv[mid] > y : bv[mid] >= y)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* The local discrepancy w a b - k/N (open) or k/N - w a b (closed) of the
 * corner (a, b) with count k, rounded once: the product w a b exact as a
 * double-double (w = 1 at d = 2; else w b is rounded first), k/N as its
 * quotient and the exact remainder (k - q N)/N (Ogita, Rump and Oishi 2005's
 * error-free products; k, N < 2^53). */
static smpi_dd corner_value(double w, double a, double b, double k, double n, int open)
{
    double e, p = smpi_two_prod(w == 1.0 ? b : w * b, a, &e);
    double q = k / n, r = fma(-q, n, k) / n;
    smpi_dd v = smpi_dd_add(smpi_dd_add_d(smpi_dd_make(p), e), smpi_dd_neg(smpi_dd_add_d(smpi_dd_make(q), r)));
    return open ? v : smpi_dd_neg(v);
}

static int dd_below(smpi_dd a, smpi_dd b)
{
    return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}

/* The tree's best line at time a as a corner value: its count is the
 * intercept, an exact integer (open: minus the count). */
static void take_best(const struct kst *t, double w, double a, double n, int open, smpi_dd *best)
{
    double k = open ? -t->b[1] : t->b[1];
    smpi_dd v = corner_value(w, a, t->arg[1], k, n, open);
    if (dd_below(*best, v))
        *best = v;
}

/* The m points p (stride doubles apart; coordinates 0 and 1 used), sorted by
 * coordinate 0.  open: max over a, b of w a b - #{x < a, y < b}/N;
 * closed: max of #{x <= a, y <= b}/N - w a b.  The lines are kept N times
 * larger, N w b t -+ count, so that the intercepts are exact integer counts:
 * adding 1/N a point instead rounded at every step, up to N ulps (two
 * points, both at the origin, and 21 copies gave D* = 1 + 2^-51).  The
 * tree only picks the corner (its line values are a few ulps of N off:
 * Halton's 700 points came out 60 ulp from D*); the value returned is that
 * corner's, in double-double and rounded once (corner_value). */
static double star2_solve(struct star2 *s, const double *p, size_t m, unsigned stride,
                          double w, double n, int open)
{
    if (m == 0)
        return open ? w : 0.0;
    size_t nb = critical_b(s, p, m, stride, open);
    for (size_t j = 0; j < nb; j++)
        s->slope[j] = (open ? w : -w) * s->bvals[j] * n;
    s->tree.m = nb;
    s->tree.t = 0;
    kst_build(&s->tree, 1, 0, nb - 1, s->slope, s->bvals);
    smpi_dd best = {0, 0};
    for (size_t i = 0; i < m;) {
        double a = p[i * stride];
        if (open) {
            kst_max_at(&s->tree, a);
            take_best(&s->tree, w, a, n, open, &best);
        } else {
            s->tree.t = a;
            kst_heaten(&s->tree, 1, 0, nb - 1);
        }
        for (; i < m && p[i * stride] == a; i++) {
            size_t j = first_above(s->bvals, nb, p[i * stride + 1], open);
            if (j < nb)
                kst_add(&s->tree, 1, 0, nb - 1, j, nb - 1, open ? -1.0 : 1.0);
        }
        if (!open) {
            kst_max_at(&s->tree, a);
            take_best(&s->tree, w, a, n, open, &best);
        }
    }
    if (open && p[(m - 1) * stride] < 1.0) {
        kst_max_at(&s->tree, 1.0);
        take_best(&s->tree, w, 1.0, n, open, &best);
    }
    return best.hi + best.lo;
}

/* ---- Sorting points by one coordinate ------------------------------------ */
/* dst = the m points of src (stride doubles each) in increasing coordinate
 * c, ties in the order of src (key_sort is stable); 0, or -1 out of memory. */
static int sort_points(const double *src, size_t m, unsigned stride, unsigned c, double *dst,
                       struct smpi_keyed *tmp)
{
    for (size_t i = 0; i < m; i++)
        tmp[i] = (struct smpi_keyed){src[i * stride + c], i};
    if (smpi_sort_keyed(tmp, m) != 0)
        return -1;
    for (size_t i = 0; i < m; i++)
        memcpy(dst + i * stride, src + tmp[i].index * stride, stride * sizeof *dst);
    return 0;
}

/* ---- d >= 2: sweep the last coordinate, recurse -------------------------- */
/* The recursion below is one level an axis: d is bounded so that its depth
 * is (4096 frames of some 100 bytes; the sweep is O(N^(d-1)) anyway, and
 * its level storage d^2 N doubles, 128 MiB a point at d = 4096). */
#define SMPI_STAR_SWEEP_MAX_D 4096u

struct star_ctx {
    unsigned d;
    double n, inv_n;
    double *level;          /* d levels of n * d doubles: the sorted points of each */
    struct smpi_keyed *keys;
    struct star2 two;
    const struct smp_progress *progress;
    double done;            /* fraction of the top-level sweep finished */
    int stopped;
    int failed;             /* out of memory in a sort (stopped too) */
};

/* Max over boxes of the m points p (first dc coordinates free, the others
 * fixed with volume w) of the open or closed local discrepancy. */
static double star_rec(struct star_ctx *c, const double *p, size_t m, unsigned dc, double w,
                       int open, double best)
{
    double *q = c->level + (size_t)(dc - 1) * (c->two.cap * c->d);
    if (sort_points(p, m, c->d, dc == 2 ? 0 : dc - 1, q, c->keys) != 0) {
        c->failed = c->stopped = 1;
        return best;
    }
    if (dc == 2)
        return star2_solve(&c->two, q, m, c->d, w, c->n, open);
    for (size_t i = 0; i <= m && !c->stopped;) {
        double v = i < m ? q[i * c->d + dc - 1] : 1.0;
        size_t e = i;
        while (e < m && q[e * c->d + dc - 1] == v)
            e++;
        /* open: points strictly below v, volume at most w v; closed: points up
         * to v, count at most e / N.  Skip what cannot beat the best. */
        if (open && w * v > best)
            best = fmax(best, star_rec(c, q, i, dc - 1, w * v, 1, best));
        if (!open && i < m && e * c->inv_n > best)
            best = fmax(best, star_rec(c, q, e, dc - 1, w * v, 0, best));
        if (i == m || v == 1.0 || c->stopped)
            break;
        i = e;
        if (dc == c->d)
            c->done = (open ? 0.0 : 0.5) + 0.5 * (double)i / (double)m;
        /* Asked at every level, so that a time limit is kept even when one
         * subproblem is large. */
        if (c->progress && c->progress->report && c->progress->report(c->progress->ctx, c->done))
            c->stopped = 1;
    }
    return best;
}

static double star_1d(double *x, size_t n)
{
    qsort(x, n, sizeof *x, cmp_double);
    double best = 0;
    for (size_t i = 0; i < n; i++) {
        double above = (double)(i + 1) / (double)n - x[i];   /* closed [0, x_i] */
        double below = x[i] - (double)i / (double)n;         /* open [0, x_i) */
        best = fmax(best, fmax(above, below));
    }
    return best;
}

/* Threshold-accepting steps for the seed (measured: 20000 beat 2000 by a
 * third at d = 5..8, N = 100..300, and 10^5 gained nothing more; at d <= 4
 * the search is short and 2000 do), fewer for large sets so that the seed
 * stays near a tenth of a second. */
static uint64_t seed_steps(size_t n, unsigned d)
{
    double steps = 2e7 / ((double)n * d), most = d >= 5 ? 20000 : 2000;
    return steps > most ? (uint64_t)most : steps < 500 ? 500 : (uint64_t)steps;
}

static int star_by_cells(const double *x, size_t n, unsigned d,
                         const struct smp_progress *progress, double *value)
{
    struct smpi_star_grid_store s;
    int rc = smpi_star_grid_build(&s, x, n, d), stopped = 0;
    double open = 0, closed = 0;
    const struct smpi_star_grid grid = s.grid;
    /* A good corner found up front lets the decomposition drop more cells. */
    double lower = 0;
    if (rc == SMP_OK && d <= 255)   /* the seed answers progress too */
        rc = smpi_star_lower_progress(x, n, d, seed_steps(n, d), 1, progress, &lower, &stopped);
    for (int pass = 1; pass >= 0 && rc == SMP_OK && !stopped; pass--) {
        double *out = pass ? &open : &closed, seen = pass ? lower : open;
        rc = smpi_star_dem(n, d, pass, seen, &grid, progress, out, &stopped);
    }
    smpi_star_grid_free(&s);
    if (rc == SMP_OK && stopped)
        rc = SMP_ERANGE;
    *value = fmax(lower, fmax(open, closed));
    return rc;
}

int smp_star_discrepancy(const double *x, size_t n, unsigned d,
                         const struct smp_progress *progress, double *value)
{
    if (!x || n == 0 || d == 0 || !value)
        return SMP_EINVAL;
    if (d == 1) {
        double *s = malloc(n * sizeof *s);
        if (!s)
            return SMP_ENOMEM;
        memcpy(s, x, n * sizeof *s);
        *value = star_1d(s, n);
        free(s);
        return SMP_OK;
    }
    if (d >= 3 && d <= 65 && n < UINT32_MAX)
        return star_by_cells(x, n, d, progress, value);
    if (d > SMPI_STAR_SWEEP_MAX_D)   /* star_rec's recursion is d deep */
        return SMP_ENOTSUP;
    struct star_ctx c = {.d = d, .n = (double)n, .inv_n = 1.0 / (double)n, .progress = progress};
    c.level = malloc((size_t)d * n * d * sizeof *c.level);
    c.keys = malloc(n * sizeof *c.keys);
    int rc = c.level && c.keys ? star2_init(&c.two, n) : SMP_ENOMEM;
    if (rc == SMP_OK) {
        double open = star_rec(&c, x, n, d, 1.0, 1, 0.0);
        double closed = c.stopped ? 0.0 : star_rec(&c, x, n, d, 1.0, 0, 0.0);
        *value = fmax(open, closed);
        rc = c.failed ? SMP_ENOMEM : c.stopped ? SMP_ERANGE : SMP_OK;
    }
    star2_free(&c.two);
    free(c.level);
    free(c.keys);
    return rc;
}
