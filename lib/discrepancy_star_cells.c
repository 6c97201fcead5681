/* The exact star discrepancy for d >= 4 by decomposing the space of upper
 * corners into cells, after Dobkin, Eppstein and Mitchell ("Computing the
 * discrepancy with applications to supersampling patterns", ACM TOG 15(4),
 * 1996, sec. 5).
 *
 * The sup over anchored boxes is attained at a "critical" corner q, every q_k
 * a point's k-th coordinate or 1 (open boxes: raise q_k to the next such
 * value without changing the count; closed boxes: lower it).  A cell is a box
 * of such corners, index ranges [a_k, b_k] on the sorted critical values g_k
 * of each axis.  For every corner of the cell, each point is either counted
 * (inside every box of the cell), never counted, or cuts the cell (inside
 * some boxes only).  The counted points give one number; only the cutting
 * points go down the recursion, which splits the cell at the median cutting
 * coordinate of an axis in which points cut it (DEM cycle through the axes;
 * here the axis of widest volume ratio, see choose_split).  Unlike DEM the
 * last axis is not swept, so DEM's worst-case bound O(N^(1+d/2)) is not
 * kept (at worst every corner, N^d).  A cell nobody cuts is solved outright (the count
 * is constant on it, so the best corner is the largest (open) or smallest
 * (closed) one).  Open boxes [0,q) and closed [0,q] are separate passes:
 *   open:   max vol(q) - #{x < q}/N,   a point counted iff x_k < g_k[a_k] all k,
 *                                       possible iff x_k < g_k[b_k] all k;
 *   closed: max #{x <= q}/N - vol(q),  counted iff x_k <= g_k[a_k] all k,
 *                                       possible iff x_k <= g_k[b_k] all k.
 * Beyond DEM, a cell whose best possible value (largest volume less the
 * counted points, or all possible points less the smallest volume) cannot
 * beat the best corner seen so far is dropped (branch and bound): for point
 * sets of low discrepancy this prunes most cells.  Exact:
 * only provably worse cells are dropped, and each corner value is the same
 * product of coordinates the definition gives. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "star_cells.h"

struct cells {
    unsigned d;
    size_t n;
    double inv_n;
    int open;
    const double *const *g;  /* per axis, sorted distinct critical values */
    const uint32_t *rank;   /* rank[i*d + k]: index of point i's x_k in g[k] */
    uint32_t *lo, *hi;      /* the current cell, d index ranges */
    uint32_t *arena;        /* stacked lists of cutting point indices */
    size_t arena_cap, arena_top;
    double best, total, done;
    uint64_t nodes;
    const struct smp_progress *progress;
    int stopped, nomem;
};

static double corner_volume(const struct cells *c, const uint32_t *idx)
{
    double v = 1;
    for (unsigned k = 0; k < c->d; k++)
        v *= c->g[k][idx[k]];
    return v;
}

/* Whether point p is counted in every box of the cell. */
static int counted(const struct cells *c, const uint32_t *r)
{
    for (unsigned k = 0; k < c->d; k++)
        if (c->open ? r[k] >= c->lo[k] : r[k] > c->lo[k])
            return 0;
    return 1;
}

/* Whether point p can be in some box of the cell. */
static int possible(const struct cells *c, const uint32_t *r)
{
    for (unsigned k = 0; k < c->d; k++)
        if (c->open ? r[k] >= c->hi[k] : r[k] > c->hi[k])
            return 0;
    return 1;
}

static double cell_share(const struct cells *c)
{
    double s = 1;
    for (unsigned k = 0; k < c->d; k++)
        s *= (double)(c->hi[k] - c->lo[k] + 1);
    return s / c->total;
}

static int reserve(struct cells *c, size_t m)
{
    if (c->arena_top + m <= c->arena_cap)
        return 1;
    size_t cap = 2 * (c->arena_top + m);
    uint32_t *a = realloc(c->arena, cap * sizeof *a);
    if (!a) {
        c->nomem = 1;
        return 0;
    }
    c->arena = a;
    c->arena_cap = cap;
    return 1;
}

/* The k-th smallest of v[0..m) (quickselect, three-way partition). */
static uint32_t select_nth(uint32_t *v, size_t m, size_t k)
{
    size_t l = 0, h = m;
    while (h - l > 1) {
        uint32_t piv = v[l + (h - l) / 2];
        size_t lt = l, i = l, gt = h;
        while (i < gt) {
            uint32_t t = v[i];
            if (t < piv) {
                v[i++] = v[lt];
                v[lt++] = t;
            } else if (t > piv) {
                v[i] = v[--gt];
                v[gt] = t;
            } else {
                i++;
            }
        }
        if (k < lt)
            h = lt;
        else if (k >= gt)
            l = gt;
        else
            return piv;
    }
    return v[l];
}

/* Whether some point of the list cuts the cell in axis k. */
static int cut_in(const struct cells *c, size_t list, size_t m, unsigned k)
{
    for (size_t i = 0; i < m; i++) {
        uint32_t r = c->rank[(size_t)c->arena[list + i] * c->d + k];
        if (c->open ? r >= c->lo[k] : r > c->lo[k])
            return 1;
    }
    return 0;
}

/* The axis to split and the median of the cutting ranks in it; 0 when
 * nobody cuts.  The axis is the one cut whose range spans the largest
 * volume ratio g[hi]/g[lo]: the cell's bound is its volume gap plus the
 * cutting points, and halving the widest ratio shrinks the gap most (DEM
 * cycle through the axes; this prunes sooner). */
static int choose_split(struct cells *c, size_t list, size_t m, unsigned from, unsigned *axis,
                        uint32_t *rank, uint32_t *scratch)
{
    double widest = -1;
    unsigned best_k = c->d;
    for (unsigned t = 0; t < c->d; t++) {
        unsigned k = (from + t) % c->d;
        if (c->hi[k] == c->lo[k])
            continue;
        double lo = c->g[k][c->lo[k]], hi = c->g[k][c->hi[k]];
        double ratio = lo > 0 ? hi / lo : INFINITY;
        if (ratio > widest && cut_in(c, list, m, k)) {
            widest = ratio;
            best_k = k;
        }
    }
    if (best_k == c->d)
        return 0;
    size_t cnt = 0;
    for (size_t i = 0; i < m; i++) {
        uint32_t r = c->rank[(size_t)c->arena[list + i] * c->d + best_k];
        if (c->open ? r >= c->lo[best_k] : r > c->lo[best_k])
            scratch[cnt++] = r;
    }
    *axis = best_k;
    *rank = select_nth(scratch, cnt, cnt / 2);
    return 1;
}

static void solve_cell(struct cells *c, size_t list, size_t m, size_t count, unsigned from,
                       uint32_t *scratch);

/* Filters the parent's cutting list into a new one for the current cell
 * (counting the newly counted points), then solves it. */
static void child(struct cells *c, size_t list, size_t m, size_t count, unsigned next,
                  uint32_t *scratch)
{
    if (!reserve(c, m))
        return;
    size_t mine = c->arena_top, cm = 0;
    for (size_t i = 0; i < m; i++) {
        uint32_t p = c->arena[list + i];
        const uint32_t *r = c->rank + (size_t)p * c->d;
        if (!possible(c, r))
            continue;
        if (counted(c, r))
            count++;
        else
            c->arena[mine + cm++] = p;
    }
    c->arena_top += cm;
    solve_cell(c, mine, cm, count, next, scratch);
    c->arena_top = mine;
}

static void note_progress(struct cells *c)
{
    if (!c->progress || !c->progress->report || (++c->nodes & 1023))
        return;
    double f = (c->open ? 0.0 : 0.5) + 0.5 * fmin(c->done, 1.0);
    if (c->progress->report(c->progress->ctx, f))
        c->stopped = 1;
}

/* The cell c->lo..c->hi, with `count` points counted and the m points at
 * arena[list] cutting it. */
static void solve_cell(struct cells *c, size_t list, size_t m, size_t count, unsigned from,
                       uint32_t *scratch)
{
    if (c->stopped || c->nomem)
        return;
    double vlo = corner_volume(c, c->lo), vhi = corner_volume(c, c->hi);
    double fc = (double)count * c->inv_n, fp = (double)(count + m) * c->inv_n;
    /* Two corners whose values are known exactly. */
    double here = c->open ? fmax(vhi - fp, vlo - fc) : fmax(fc - vlo, fp - vhi);
    if (here > c->best)
        c->best = here;
    double bound = c->open ? vhi - fc : fp - vlo;
    unsigned axis;
    uint32_t r;
    if (m == 0 || bound <= c->best || !choose_split(c, list, m, from, &axis, &r, scratch)) {
        c->done += cell_share(c);
        note_progress(c);
        return;
    }
    note_progress(c);
    /* open: [lo, r] (the median point leaves) and [r+1, hi] (it stops cutting
     * in this axis); closed: [lo, r-1] and [r, hi]. */
    uint32_t lo = c->lo[axis], hi = c->hi[axis], cut = c->open ? r : r - 1;
    unsigned next = (axis + 1) % c->d;
    /* the half with the larger volume first for open boxes, the smaller for
     * closed ones: the likelier home of a good corner raises best sooner */
    int upper_first = c->open;
    for (int t = 0; t < 2; t++) {
        int upper = t == 0 ? upper_first : !upper_first;
        c->lo[axis] = upper ? cut + 1 : lo;
        c->hi[axis] = upper ? hi : cut;
        child(c, list, m, count, next, scratch);
    }
    c->lo[axis] = lo;
    c->hi[axis] = hi;
}

int smp_star_cells(const double *x, size_t n, unsigned d, int open, double best,
                   const struct smp_star_grid *grid, const struct smp_progress *progress,
                   double *value, int *stopped)
{
    struct cells c = {.d = d, .n = n, .inv_n = 1.0 / (double)n, .open = open, .g = grid->g,
                      .rank = grid->rank, .best = best, .progress = progress, .total = 1};
    (void)x;
    c.lo = calloc(2 * (size_t)d, sizeof *c.lo);
    uint32_t *scratch = malloc((n + 1) * sizeof *scratch);
    c.arena_cap = 4 * n + 16;
    c.arena = malloc(c.arena_cap * sizeof *c.arena);
    int rc = SMP_ENOMEM;
    if (c.lo && scratch && c.arena) {
        c.hi = c.lo + d;
        for (unsigned k = 0; k < d; k++) {
            c.hi[k] = (uint32_t)(grid->count[k] - 1);
            c.total *= (double)grid->count[k];
        }
        for (size_t i = 0; i < n; i++)
            c.arena[i] = (uint32_t)i;
        c.arena_top = n;
        /* at the whole grid no point is counted for open boxes: lo is the
         * smallest value; closed: those at the smallest corner are */
        size_t count = 0, m = 0;
        for (size_t i = 0; i < n; i++) {
            const uint32_t *r = c.rank + i * d;
            if (counted(&c, r))
                count++;
            else
                c.arena[m++] = (uint32_t)i;
        }
        c.arena_top = m;
        solve_cell(&c, 0, m, count, 0, scratch);
        rc = c.nomem ? SMP_ENOMEM : SMP_OK;
        *value = c.best;
        *stopped = c.stopped;
    }
    free(c.lo);
    free(scratch);
    free(c.arena);
    return rc;
}

void smp_star_grid_free(struct smp_star_grid_store *s)
{
    free(s->vals);
    free(s->g);
    free(s->count);
    free(s->rank);
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

size_t smp_star_axis_coords(const double *x, size_t n, unsigned d, unsigned k, double *v)
{
    for (size_t i = 0; i < n; i++)
        v[i] = x[i * d + k];
    v[n] = 1.0;
    qsort(v, n + 1, sizeof *v, cmp_double);
    size_t u = 0;
    for (size_t i = 0; i <= n; i++)
        if (u == 0 || v[i] != v[u - 1])
            v[u++] = v[i];
    return u;
}

/* The index of the first value >= y in the sorted v[0..u). */
static size_t lower_index(const double *v, size_t u, double y)
{
    size_t lo = 0, hi = u;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (v[mid] >= y)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

int smp_star_grid_build(struct smp_star_grid_store *s, const double *x, size_t n, unsigned d)
{
    *s = (struct smp_star_grid_store){0};
    if (n >= UINT32_MAX)
        return SMP_ERANGE;
    s->vals = malloc((size_t)d * (n + 1) * sizeof *s->vals);
    s->g = malloc(d * sizeof *s->g);
    s->count = malloc(d * sizeof *s->count);
    s->rank = malloc(n * d * sizeof *s->rank);
    if (!s->vals || !s->g || !s->count || !s->rank)
        return SMP_ENOMEM;
    for (unsigned k = 0; k < d; k++) {
        double *v = s->vals + (size_t)k * (n + 1);
        size_t u = smp_star_axis_coords(x, n, d, k, v);
        s->g[k] = v;
        s->count[k] = u;
        for (size_t i = 0; i < n; i++)
            s->rank[i * d + k] = (uint32_t)lower_index(v, u, x[i * d + k]);
    }
    s->grid = (struct smp_star_grid){s->g, s->count, s->rank};
    return SMP_OK;
}

/* ---- Best-first refinement: bounds when the exact search costs too much --
 * Thiemard's bracketing ("An algorithm to compute bounds for the star
 * discrepancy", J. Complexity 17, 2001) covers the unit cube by boxes [a, b]
 * and bounds every anchored box with upper corner in [a, b] by
 * max(vol(b) - A_open(a)/N, A_closed(b)/N - vol(a)); his cover is refined
 * where the volume gap is large.  The cells above are such a cover of the
 * critical corners, with the bracket tightened by the points that cannot cut
 * them; here the cell of the largest bound is refined first (where needed),
 * every cell's counts from a scan of all N points (O(N d)), until `budget`
 * cells are counted or the best bound is reached (then the value is exact).
 * Upper bound: the largest bound left, its volume rounded outwards. */
struct pending {
    double bound;
    size_t slot;            /* index of its 2d ranges in the range store */
    int open;
};

struct refine {
    struct cells c;
    struct pending *heap;
    uint32_t *ranges;
    size_t size, cap, used, budget;
    double settled;         /* the largest bound of a cell solved outright */
    double up, down;        /* outward rounding of a product of d factors */
};

static void heap_push(struct refine *r, struct pending p)
{
    size_t i = r->size++;
    while (i > 0 && r->heap[(i - 1) / 2].bound < p.bound) {
        r->heap[i] = r->heap[(i - 1) / 2];
        i = (i - 1) / 2;
    }
    r->heap[i] = p;
}

static struct pending heap_pop(struct refine *r)
{
    struct pending top = r->heap[0], last = r->heap[--r->size];
    size_t i = 0;
    for (;;) {
        size_t ch = 2 * i + 1;
        if (ch >= r->size)
            break;
        if (ch + 1 < r->size && r->heap[ch + 1].bound > r->heap[ch].bound)
            ch++;
        if (r->heap[ch].bound <= last.bound)
            break;
        r->heap[i] = r->heap[ch];
        i = ch;
    }
    if (r->size > 0)
        r->heap[i] = last;
    return top;
}

/* Counts the current cell c.lo..c.hi from all points, raises best by its two
 * exact corners, and queues it (cutting points left) by its bound.  The
 * cutting points are left in the arena for a split. */
static size_t count_cell(struct refine *r, size_t *count)
{
    struct cells *c = &r->c;
    size_t m = 0;
    *count = 0;
    for (size_t i = 0; i < c->n; i++) {
        const uint32_t *rk = c->rank + i * c->d;
        if (!possible(c, rk))
            continue;
        if (counted(c, rk))
            ++*count;
        else
            c->arena[m++] = (uint32_t)i;
    }
    r->used++;
    return m;
}

static void visit_cell(struct refine *r)
{
    struct cells *c = &r->c;
    size_t count, m = count_cell(r, &count);
    double vlo = corner_volume(c, c->lo), vhi = corner_volume(c, c->hi);
    double fc = (double)count * c->inv_n, fp = (double)(count + m) * c->inv_n;
    double here = c->open ? fmax(vhi - fp, vlo - fc) : fmax(fc - vlo, fp - vhi);
    c->best = fmax(c->best, here);
    double bound = c->open ? vhi * r->up - fc : fp - vlo * r->down;
    if (m == 0 || r->size == r->cap) {   /* nobody cuts (or no room): keep its bound */
        r->settled = fmax(r->settled, bound);
        return;
    }
    if (bound <= c->best)
        return;
    /* range slots are recycled: the free ones are kept past the heap's end */
    struct pending p = {bound, r->ranges[(size_t)2 * c->d * r->cap + r->size], c->open};
    memcpy(r->ranges + p.slot * 2 * c->d, c->lo, 2 * (size_t)c->d * sizeof *c->lo);
    heap_push(r, p);
}

static void refine_step(struct refine *r, uint32_t *scratch)
{
    struct cells *c = &r->c;
    struct pending p = heap_pop(r);
    size_t slot = p.slot;
    memcpy(c->lo, r->ranges + slot * 2 * c->d, 2 * (size_t)c->d * sizeof *c->lo);
    r->ranges[(size_t)2 * c->d * r->cap + r->size] = (uint32_t)slot;   /* free it */
    c->open = p.open;
    size_t count, m = count_cell(r, &count);
    unsigned axis;
    uint32_t rk;
    if (m == 0 || !choose_split(c, 0, m, 0, &axis, &rk, scratch))
        return;
    uint32_t lo = c->lo[axis], hi = c->hi[axis], cut = c->open ? rk : rk - 1;
    for (int t = 0; t < 2; t++) {
        c->lo[axis] = t ? cut + 1 : lo;
        c->hi[axis] = t ? hi : cut;
        visit_cell(r);
    }
}

int smp_star_refine(size_t n, unsigned d, const struct smp_star_grid *grid, size_t budget,
                    double *lower, double *upper)
{
    struct refine r = {.c = {.d = d, .n = n, .inv_n = 1.0 / (double)n, .g = grid->g,
                             .rank = grid->rank, .best = 0, .total = 1},
                       .budget = budget, .cap = budget + 2,
                       .up = 1 + 4.0 * d * 0x1p-53, .down = 1 - 4.0 * d * 0x1p-53};
    r.c.lo = calloc(2 * (size_t)d, sizeof *r.c.lo);
    r.c.arena = malloc(n * sizeof *r.c.arena);
    uint32_t *scratch = malloc(n * sizeof *scratch);
    r.heap = malloc(r.cap * sizeof *r.heap);
    r.ranges = malloc(r.cap * (2 * (size_t)d + 1) * sizeof *r.ranges);
    int rc = SMP_ENOMEM;
    if (r.c.lo && r.c.arena && scratch && r.heap && r.ranges) {
        r.c.hi = r.c.lo + d;
        for (size_t s = 0; s < r.cap; s++)   /* the free list of range slots */
            r.ranges[(size_t)2 * d * r.cap + s] = (uint32_t)s;
        for (int open = 1; open >= 0; open--) {
            r.c.open = open;
            for (unsigned k = 0; k < d; k++) {
                r.c.lo[k] = 0;
                r.c.hi[k] = (uint32_t)(grid->count[k] - 1);
            }
            visit_cell(&r);
        }
        while (r.size > 0 && r.used < r.budget && r.heap[0].bound > r.c.best)
            refine_step(&r, scratch);
        *lower = r.c.best;
        double top = r.size > 0 ? r.heap[0].bound : 0.0;
        *upper = fmax(fmax(r.c.best, r.settled), top);
        rc = SMP_OK;
    }
    free(r.c.lo);
    free(r.c.arena);
    free(scratch);
    free(r.heap);
    free(r.ranges);
    return rc;
}
