/* A lower bound on the star discrepancy by threshold accepting, after
 * Gnewuch, Wahlstrom and Winzen ("A new randomized algorithm to approximate
 * the star discrepancy based on threshold accepting", SIAM J. Numer. Anal.
 * 50(2), 2012), who refine Winker and Fang (SIAM J. Numer. Anal. 34, 1997).
 *
 * The local discrepancy of any anchored box is <= D*, so the best box a
 * search visits is a lower bound.  Two searches, one for open boxes
 * (vol - A/N) and one for closed boxes (A/N - vol), each of `iterations`
 * steps over the grid of critical values (per axis the points' coordinates
 * and 1):
 *  - points are drawn non-uniformly, each coordinate as u^(1/d) (GWW sec.
 *    3.1), so that the volumes of the boxes drawn are spread over [0,1]
 *    instead of crowding near 0 in high dimension; a neighbour changes mc =
 *    min(2, d) coordinates, each redrawn within k grid values either side
 *    (Winker and Fang's neighbourhood, k shrinking linearly from N/8 to 1
 *    over the run), uniformly in the transformed coordinate x^d;
 *  - every point is rounded to the grid (up for open boxes, down for
 *    closed: the count stays, the volume grows or shrinks) and snapped to a
 *    critical box (GWW sec. 3.2): a closed box shrinks to the largest
 *    coordinates of the points inside; an open box grows axis by axis, in a
 *    random order, up to the nearest point that only this axis keeps out
 *    (or 1).  The snapped box's value is the objective;
 *  - thresholds (Winker and Fang, kept by GWW): sqrt(I) random pairs of a
 *    point and a neighbour give |f(x) - f(y)|, sorted in decreasing order;
 *    stage s of sqrt(I) uses the s-th, the last stage 0; a neighbour y
 *    replaces x when f(y) >= f(x) - T_s.
 * Every value is an exact local discrepancy up to the rounding of the
 * volume, which is rounded so as to keep the bound a lower one.  The powers
 * and roots are core/elementary.h's, not libm's pow: the same search, hence
 * the same bound, on every platform. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
#include "core/hash.h"
#include "sampling.h"
#include "discrepancy/star_grid.h"

struct ta {
    const double *x;
    size_t n;
    unsigned d;
    int open;
    double down, up;           /* outward rounding factors of a volume */
    double **grid;             /* per axis, sorted distinct coordinates and 1 */
    double *vals;              /* the storage behind grid */
    size_t *count;
    double *y, *z;             /* a candidate and its snapped box */
    unsigned char *out;        /* per point, axes keeping it out of the box */
    unsigned *order;
    struct smpi_pcg32 rng;
    const struct smp_progress *progress;
    uint64_t work;             /* coordinates visited since the last report */
    int stopped;
};

static double unit(struct ta *t)
{
    uint64_t bits = smpi_pcg32_next64(&t->rng);
    return smpi_unit_from_bits(bits);
}

static size_t below(struct ta *t, size_t bound)
{
    uint64_t bits = smpi_pcg32_next64(&t->rng);
    return (size_t)smpi_bounded(bits, bound);
}

/* The grid value nearest to v from above (open) or below (closed). */
static double to_grid(const struct ta *t, unsigned k, double v)
{
    const double *g = t->grid[k];
    size_t lo = 0, hi = t->count[k];
    while (lo < hi) {   /* first index with g >= v */
        size_t mid = lo + (hi - lo) / 2;
        if (g[mid] >= v)
            hi = mid;
        else
            lo = mid + 1;
    }
    if (t->open)
        return lo < t->count[k] ? g[lo] : 1.0;
    if (lo < t->count[k] && g[lo] == v)
        return v;
    return lo > 0 ? g[lo - 1] : g[0];
}

/* Closed: shrink [0, y] to the largest coordinates of the points inside. */
static double snap_closed(struct ta *t)
{
    size_t inside = 0;
    for (unsigned k = 0; k < t->d; k++)
        t->z[k] = 0;
    for (size_t i = 0; i < t->n; i++) {
        const double *p = t->x + i * t->d;
        unsigned k = 0;
        while (k < t->d && p[k] <= t->y[k])
            k++;
        if (k < t->d)
            continue;
        inside++;
        for (k = 0; k < t->d; k++)
            t->z[k] = p[k] > t->z[k] ? p[k] : t->z[k];
    }
    double vol = 1;
    for (unsigned k = 0; k < t->d; k++)
        vol *= t->z[k];
    return (double)inside / (double)t->n - vol * t->up;
}

/* Open: grow [0, y) one axis at a time, in random order, up to the smallest
 * coordinate of the points only that axis keeps out (or 1).  out[i] counts
 * the axes keeping point i out; a point that growing passes loses one. */
static double snap_open(struct ta *t)
{
    size_t inside = 0;
    for (size_t i = 0; i < t->n; i++) {
        unsigned c = 0;
        for (unsigned k = 0; k < t->d; k++)
            c += !(t->x[i * t->d + k] < t->y[k]);
        t->out[i] = (unsigned char)c;
        inside += c == 0;
    }
    memcpy(t->z, t->y, t->d * sizeof *t->z);
    for (unsigned k = 0; k < t->d; k++)
        t->order[k] = k;
    for (unsigned k = t->d; k > 1; k--) {   /* Fisher-Yates */
        unsigned j = (unsigned)below(t, k), s = t->order[k - 1];
        t->order[k - 1] = t->order[j];
        t->order[j] = s;
    }
    for (unsigned s = 0; s < t->d; s++) {
        unsigned k = t->order[s];
        double b = 1.0, zk = t->z[k];
        for (size_t i = 0; i < t->n; i++) {
            double v = t->x[i * t->d + k];
            if (t->out[i] == 1 && !(v < zk) && v < b)
                b = v;
        }
        for (size_t i = 0; i < t->n; i++) {
            double v = t->x[i * t->d + k];
            t->out[i] -= (unsigned char)(!(v < zk) && v < b);
        }
        t->z[k] = b;
    }
    double vol = 1;
    for (unsigned k = 0; k < t->d; k++)
        vol *= t->z[k];
    return vol * t->down - (double)inside / (double)t->n;
}

static double objective(struct ta *t)
{
    return t->open ? snap_open(t) : snap_closed(t);
}

/* A random grid point, coordinates u^(1/d) (GWW's non-uniform sampling). */
static void random_point(struct ta *t, double *x)
{
    for (unsigned k = 0; k < t->d; k++)
        x[k] = to_grid(t, k, smpi_rootn(unit(t), t->d));
}

/* The index of the grid value v of axis k. */
static size_t grid_index(const struct ta *t, unsigned k, double v)
{
    size_t lo = 0, hi = t->count[k] - 1;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (t->grid[k][mid] >= v)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* y = a neighbour of x: mc coordinates each redrawn within the window of
 * `reach` grid values either side (Winker and Fang's neighbourhood), not
 * uniformly over the grid values but uniformly in x^d and rounded to the
 * grid (GWW's non-uniform sampling). */
static void neighbour(struct ta *t, const double *x, size_t reach)
{
    memcpy(t->y, x, t->d * sizeof *x);
    unsigned mc = t->d < 2 ? t->d : 2, first = t->d;
    for (unsigned c = 0; c < mc; c++) {
        unsigned k = (unsigned)below(t, t->d);
        if (k == first)
            k = (k + 1) % t->d;
        first = k;
        const double *g = t->grid[k];
        size_t i = grid_index(t, k, x[k]), top = t->count[k] - 1;
        size_t first_i = i > reach ? i - reach : 0, last_i = i + reach < top ? i + reach : top;
        /* the interval whose rounding gives grid values first_i..last_i */
        double lo = t->open ? (first_i > 0 ? g[first_i - 1] : 0.0) : g[first_i];
        double hi = t->open ? g[last_i] : (last_i < top ? g[last_i + 1] : 1.0);
        lo = smpi_pown(lo, t->d);
        hi = smpi_pown(hi, t->d);
        t->y[k] = to_grid(t, k, smpi_rootn(lo + (hi - lo) * unit(t), t->d));
    }
}

/* Winker and Fang's thresholds: sorted |f(x) - f(y)| of random pairs. */
static int cmp_desc(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a < b) - (a > b);
}

static void thresholds(struct ta *t, double *th, size_t stages, double *x, size_t r)
{
    for (size_t s = 0; s < stages; s++) {
        random_point(t, x);
        memcpy(t->y, x, t->d * sizeof *x);
        double fx = objective(t);
        neighbour(t, x, r);
        th[s] = fabs(objective(t) - fx);
    }
    qsort(th, stages, sizeof *th, cmp_desc);
    th[stages - 1] = 0;
}

/* One search of `iters` steps; returns the best value seen. */
static double search(struct ta *t, uint64_t iters, double *x, double *th)
{
    size_t stages = (size_t)ceil(sqrt((double)iters));
    double r0 = fmax(1.0, (double)t->n / 8.0);
    thresholds(t, th, stages, x, (size_t)r0);
    random_point(t, x);
    memcpy(t->y, x, t->d * sizeof *x);
    double cur = objective(t), best = cur;
    for (uint64_t it = 0; it < iters && !t->stopped; it++) {
        /* a step costs some n d, and a power or root per coordinate moved
         * (counted as 64): asked about every 2^18 */
        t->work += ((uint64_t)t->n + 64) * t->d;
        if (t->work >= (1u << 18) && t->progress && t->progress->report) {
            t->work = 0;
            if (t->progress->report(t->progress->ctx, (double)it / (double)iters))
                t->stopped = 1;
        }
        double frac = (double)it / (double)iters;
        neighbour(t, x, (size_t)(1.0 + (r0 - 1.0) * (1.0 - frac)));
        double v = objective(t);
        best = v > best ? v : best;
        size_t s = (size_t)(frac * (double)stages);
        if (v >= cur - th[s < stages ? s : stages - 1]) {
            memcpy(x, t->y, t->d * sizeof *x);
            cur = v;
        }
    }
    return best;
}

static int ta_init(struct ta *t, const double *x, size_t n, unsigned d)
{
    *t = (struct ta){.x = x, .n = n, .d = d,
                     .down = 1 - 4.0 * d * 0x1p-53, .up = 1 + 4.0 * d * 0x1p-53};
    t->grid = malloc(d * sizeof *t->grid);
    t->count = malloc(d * sizeof *t->count);
    double *vals = t->vals = malloc((size_t)d * (n + 1) * sizeof *vals);
    t->y = malloc(2 * (size_t)d * sizeof *t->y);
    t->out = malloc(n);
    t->order = malloc(d * sizeof *t->order);
    if (!t->grid || !t->count || !vals || !t->y || !t->out || !t->order)
        return SMP_ENOMEM;
    t->z = t->y + d;
    for (unsigned k = 0; k < d; k++) {
        t->grid[k] = vals + (size_t)k * (n + 1);
        t->count[k] = smpi_star_axis_coords(x, n, d, k, t->grid[k]);
    }
    return SMP_OK;
}

static void ta_free(struct ta *t)
{
    free(t->vals);
    free(t->grid);
    free(t->count);
    free(t->y);
    free(t->out);
    free(t->order);
}

int smpi_star_lower_progress(const double *x, size_t n, unsigned d, uint64_t iterations,
                             uint64_t seed, const struct smp_progress *progress, double *lower,
                             int *stopped)
{
    if (!x || n == 0 || d == 0 || d > 255 || !lower || iterations == 0)
        return SMP_EINVAL;
    struct ta t;
    int rc = ta_init(&t, x, n, d);
    t.progress = progress;
    size_t stages = (size_t)ceil(sqrt((double)iterations));
    double *cur = malloc(d * sizeof *cur), *th = malloc(stages * sizeof *th);
    if (rc == SMP_OK && cur && th) {
        double best = 0;
        for (int open = 1; open >= 0 && !t.stopped; open--) {
            t.open = open;
            smpi_pcg32_seed(&t.rng, seed, 0xd15c0 + (uint64_t)open);
            double v = search(&t, iterations, cur, th);
            best = v > best ? v : best;
        }
        *lower = best;
    } else if (rc == SMP_OK) {
        rc = SMP_ENOMEM;
    }
    free(cur);
    free(th);
    ta_free(&t);
    *stopped = t.stopped;
    return rc;
}

int smp_star_lower(const double *x, size_t n, unsigned d, uint64_t iterations, uint64_t seed,
                   double *lower)
{
    int stopped;
    return smpi_star_lower_progress(x, n, d, iterations, seed, NULL, lower, &stopped);
}
