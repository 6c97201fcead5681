/* The exact star discrepancy for d >= 3 after Dobkin, Eppstein and Mitchell
 * ("Computing the discrepancy with applications to supersampling patterns",
 * ACM TOG 15(4), 1996, sec. 5): a decomposition of the first d - 1 axes of
 * the space of upper corners into cells, and in each cell a sweep of the
 * last coordinate.
 *
 * Critical corners q have every q_k a point's k-th coordinate or 1; a cell
 * is a box of them in the first e = d - 1 axes, index ranges [lo_k, hi_k]
 * on the sorted critical values g_k.  Against the cell a point is counted
 * (inside every box of the cell in those e axes), cutting (inside some) or
 * out.  With no cutting point every corner of the cell sees the same set S
 * in the first e axes, so the best corner is the largest one (open boxes)
 * or the smallest (closed), and the last coordinate is a 1-D problem over S
 * sorted by x_d: one pass.  A cell that some point cuts is split at the
 * median cutting coordinate of one axis (DEM cycle through the axes; here
 * the axis of the widest volume ratio g[hi]/g[lo], which prunes sooner).
 *
 * Every cell keeps the list of the points it can contain, sorted by x_d
 * (filtering keeps the order), so one pass over the list gives, for every
 * critical q_d at once,
 *   open:   exact values at the corners hi and lo, vol * q_d - #{x < q}/N,
 *           and the cell's bound vol(hi) q_d - #{counted, x_d < q_d}/N;
 *   closed: exact values c/N - vol * q_d, and the bound
 *           #{possible, x_d <= q_d}/N - vol(lo) q_d.
 * A cell whose bound cannot beat the best exact value seen is dropped
 * (branch and bound, beyond DEM; only provably worse cells go, so the
 * result is exact).  DEM's worst case O(N^(1+d/2)) relies on their balanced
 * cycling; this search is at worst every corner of the first d - 1 axes
 * times N, and on low-discrepancy sets the bound prunes most cells. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "discrepancy/star_grid.h"

/* A point of a cell's list: its index, its rank in the last axis, and the
 * axes (bit k) in which it is inside every box of the cell.  A split moves
 * one axis's range, so a child updates one bit: O(1) a point, not O(d). */
struct entry {
    uint32_t p, rd;
    uint64_t in;
};

struct dem {
    unsigned d, e;           /* dimension; decomposed axes 0..e-1 */
    size_t n;
    double inv_n;
    int open;
    const double *const *g;
    const size_t *count;
    const uint32_t *rank;
    uint32_t *lo, *hi;       /* the current cell, e index ranges */
    uint64_t all_in;         /* the mask of a point counted in every axis */
    struct entry *arena;     /* stacked point lists, each sorted by x_d */
    size_t arena_cap, arena_top;
    uint32_t *scratch;
    double best, total, done;
    uint64_t nodes;
    const struct smp_progress *progress;
    int stopped, nomem;
};

/* fmax without the NaN care (no NaN reaches here): a libm call otherwise. */
static inline double larger(double a, double b)
{
    return a > b ? a : b;
}

static double dem_volume(const struct dem *c, const uint32_t *idx)
{
    double v = 1;
    for (unsigned k = 0; k < c->e; k++)
        v *= c->g[k][idx[k]];
    return v;
}

/* The mask of the axes in which the ranks r are inside every box. */
static uint64_t dem_inside(const struct dem *c, const uint32_t *r)
{
    uint64_t in = 0;
    for (unsigned k = 0; k < c->e; k++)
        if (c->open ? r[k] < c->lo[k] : r[k] <= c->lo[k])
            in |= (uint64_t)1 << k;
    return in;
}

static int dem_possible(const struct dem *c, const uint32_t *r)
{
    for (unsigned k = 0; k < c->e; k++)
        if (c->open ? r[k] >= c->hi[k] : r[k] > c->hi[k])
            return 0;
    return 1;
}

/* What one pass over a cell's list finds. */
struct sweep { double exact, bound; size_t cutting; uint64_t cut_axes; };

/* Takes the entries from i on of list[i]'s rank into the counts (all of
 * them; cnt: those inside the box in every other axis; s: the others and
 * the axes they are cut in); returns the index after them. */
static size_t take_rank(const struct dem *c, const struct entry *list, size_t m, size_t i,
                        size_t *all, size_t *cnt, struct sweep *s)
{
    uint32_t j = list[i].rd;
    for (; i < m && list[i].rd == j; i++) {
        int in = list[i].in == c->all_in;
        ++*all;
        *cnt += (size_t)in;
        s->cutting += (size_t)!in;
        s->cut_axes |= ~list[i].in;
    }
    return i;
}

/* Open boxes: the count of x_d < g_d[j] is constant between two critical
 * values, so each value is taken just below a point's x_d (at j = its rank)
 * and at q_d = 1. */
static struct sweep sweep_open(const struct dem *c, const struct entry *list, size_t m)
{
    const double *gd = c->g[c->e];
    uint32_t top = (uint32_t)(c->count[c->e] - 1);
    double vhi = dem_volume(c, c->hi), vlo = dem_volume(c, c->lo);
    struct sweep s = {-INFINITY, -INFINITY, 0, 0};
    size_t all = 0, cnt = 0;
    for (size_t i = 0; i <= m;) {
        uint32_t j = i < m ? list[i].rd : top;
        double q = gd[j];
        s.exact = larger(s.exact, larger(vhi * q - (double)all * c->inv_n, vlo * q - (double)cnt * c->inv_n));
        s.bound = larger(s.bound, vhi * q - (double)cnt * c->inv_n);
        if (i == m)
            break;
        i = take_rank(c, list, m, i, &all, &cnt, &s);
        if (i == m && j == top)
            break;
    }
    s.cut_axes &= c->all_in;
    return s;
}

/* Closed boxes: the count of x_d <= q_d jumps at a point's x_d, where the
 * volume is smallest for that count. */
static struct sweep sweep_closed(const struct dem *c, const struct entry *list, size_t m)
{
    const double *gd = c->g[c->e];
    double vhi = dem_volume(c, c->hi), vlo = dem_volume(c, c->lo);
    struct sweep s = {0, 0, 0, 0};
    size_t all = 0, cnt = 0;
    for (size_t i = 0; i < m;) {
        uint32_t j = list[i].rd;
        i = take_rank(c, list, m, i, &all, &cnt, &s);
        double q = gd[j];
        s.exact = larger(s.exact, larger((double)cnt * c->inv_n - vlo * q, (double)all * c->inv_n - vhi * q));
        s.bound = larger(s.bound, (double)all * c->inv_n - vlo * q);
    }
    s.cut_axes &= c->all_in;
    return s;
}

static int dem_reserve(struct dem *c, size_t m)
{
    if (c->arena_top + m <= c->arena_cap)
        return 1;
    size_t cap = 2 * (c->arena_top + m);
    struct entry *a = realloc(c->arena, cap * sizeof *a);
    if (!a) {
        c->nomem = 1;
        return 0;
    }
    c->arena = a;
    c->arena_cap = cap;
    return 1;
}

/* The split: of the axes some point cuts, the one of widest volume ratio,
 * at the median rank of the points cutting in it. */
static void dem_split(struct dem *c, size_t list, size_t m, uint64_t cut_axes, unsigned *axis,
                      uint32_t *at)
{
    double widest = -1;
    unsigned best_k = 0;
    for (unsigned k = 0; k < c->e; k++) {
        if (!(cut_axes >> k & 1))
            continue;
        double lo = c->g[k][c->lo[k]], ratio = lo > 0 ? c->g[k][c->hi[k]] / lo : INFINITY;
        if (ratio > widest) {
            widest = ratio;
            best_k = k;
        }
    }
    size_t cnt = 0;
    for (size_t i = 0; i < m; i++)
        if (!(c->arena[list + i].in >> best_k & 1))
            c->scratch[cnt++] = c->rank[(size_t)c->arena[list + i].p * c->d + best_k];
    *axis = best_k;
    *at = smpi_star_select(c->scratch, cnt, cnt / 2);
}

static double dem_share(const struct dem *c)
{
    double s = 1;
    for (unsigned k = 0; k < c->e; k++)
        s *= (double)(c->hi[k] - c->lo[k] + 1);
    return s / c->total;
}

static void dem_progress(struct dem *c)
{
    if (!c->progress || !c->progress->report || (++c->nodes & 255))
        return;
    double f = (c->open ? 0.0 : 0.5) + 0.5 * fmin(c->done, 1.0);
    if (c->progress->report(c->progress->ctx, f))
        c->stopped = 1;
}

static void dem_cell(struct dem *c, size_t list, size_t m);

/* The current cell's list: the parent's points it can still contain, the
 * cell differing from the parent in `axis` only. */
static void dem_child(struct dem *c, size_t list, size_t m, unsigned axis)
{
    if (!dem_reserve(c, m))
        return;
    size_t mine = c->arena_top, cm = 0;
    uint32_t lo = c->lo[axis], hi = c->hi[axis];
    uint64_t bit = (uint64_t)1 << axis;
    for (size_t i = 0; i < m; i++) {
        struct entry t = c->arena[list + i];
        uint32_t r = c->rank[(size_t)t.p * c->d + axis];
        if (c->open ? r >= hi : r > hi)
            continue;
        t.in = (c->open ? r < lo : r <= lo) ? t.in | bit : t.in & ~bit;
        c->arena[mine + cm++] = t;
    }
    c->arena_top += cm;
    dem_cell(c, mine, cm);
    c->arena_top = mine;
}

/* The cell c->lo..c->hi with the m points at arena[list] (sorted by x_d). */
static void dem_cell(struct dem *c, size_t list, size_t m)
{
    if (c->stopped || c->nomem)
        return;
    const struct entry *l = c->arena + list;
    struct sweep s = c->open ? sweep_open(c, l, m) : sweep_closed(c, l, m);
    c->best = larger(c->best, s.exact);
    if (s.cutting == 0 || s.bound <= c->best) {
        c->done += dem_share(c);
        dem_progress(c);
        return;
    }
    dem_progress(c);
    unsigned axis;
    uint32_t at;
    dem_split(c, list, m, s.cut_axes, &axis, &at);
    /* open: [lo, at] (the median point leaves) and [at+1, hi] (it is
     * counted in this axis); closed: [lo, at-1] and [at, hi]. */
    uint32_t lo = c->lo[axis], hi = c->hi[axis], cut = c->open ? at : at - 1;
    for (int t = 0; t < 2; t++) {
        int upper = t == 0 ? c->open : !c->open;   /* the likelier half first */
        c->lo[axis] = upper ? cut + 1 : lo;
        c->hi[axis] = upper ? hi : cut;
        dem_child(c, list, m, axis);
    }
    c->lo[axis] = lo;
    c->hi[axis] = hi;
}

/* The points 0..n-1 in increasing rank of the last axis (counting sort). */
static int sort_by_last(const struct smpi_star_grid *grid, size_t n, unsigned d,
                        struct entry *out)
{
    size_t buckets = grid->count[d - 1] + 1;
    size_t *start = calloc(buckets, sizeof *start);
    if (!start)
        return SMP_ENOMEM;
    for (size_t i = 0; i < n; i++)
        start[grid->rank[i * d + d - 1] + 1]++;
    for (size_t b = 1; b < buckets; b++)
        start[b] += start[b - 1];
    for (size_t i = 0; i < n; i++)
        out[start[grid->rank[i * d + d - 1]]++] =
            (struct entry){(uint32_t)i, grid->rank[i * d + d - 1], 0};
    free(start);
    return SMP_OK;
}

int smpi_star_dem(size_t n, unsigned d, int open, double best, const struct smpi_star_grid *grid,
                 const struct smp_progress *progress, double *value, int *stopped)
{
    if (d < 2 || d > 65)   /* one bit an axis of the first d - 1 */
        return SMP_EINVAL;
    struct dem c = {.d = d, .e = d - 1, .n = n, .inv_n = 1.0 / (double)n, .open = open,
                    .g = grid->g, .count = grid->count, .rank = grid->rank, .best = best,
                    .progress = progress, .total = 1};
    c.lo = calloc(2 * (size_t)d, sizeof *c.lo);
    c.scratch = malloc((n + 1) * sizeof *c.scratch);
    c.arena_cap = 4 * n + 16;
    c.arena = malloc(c.arena_cap * sizeof *c.arena);
    int rc = c.lo && c.scratch && c.arena ? sort_by_last(grid, n, d, c.arena) : SMP_ENOMEM;
    if (rc == SMP_OK) {
        c.hi = c.lo + c.e;
        for (unsigned k = 0; k < c.e; k++) {
            c.hi[k] = (uint32_t)(grid->count[k] - 1);
            c.total *= (double)grid->count[k];
        }
        c.all_in = c.e == 64 ? ~(uint64_t)0 : ((uint64_t)1 << c.e) - 1;
        size_t m = 0;   /* the points some corner can contain */
        for (size_t i = 0; i < n; i++) {
            const uint32_t *r = c.rank + (size_t)c.arena[i].p * d;
            if (dem_possible(&c, r)) {
                c.arena[m] = c.arena[i];
                c.arena[m++].in = dem_inside(&c, r);
            }
        }
        c.arena_top = m;
        dem_cell(&c, 0, m);
        rc = c.nomem ? SMP_ENOMEM : SMP_OK;
        *value = c.best;
        *stopped = c.stopped;
    }
    free(c.lo);
    free(c.scratch);
    free(c.arena);
    return rc;
}
