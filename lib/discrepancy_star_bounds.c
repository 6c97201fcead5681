/* Rigorous bounds on the star discrepancy when the exact value costs too much.
 *
 * Lower: the local discrepancy of any anchored box is a lower bound, so
 * search the grid of critical boxes (each upper corner coordinate a point's
 * coordinate or 1) by threshold accepting, after Winker and Fang 1997 and
 * Gnewuch, Wahlstrom and Winzen 2012 (neighbourhoods that shrink as the
 * search goes on, a threshold that falls to zero); the best box seen is
 * evaluated exactly.
 *
 * Upper: bracketing (Thiemard 2001): every box [0,q) lies between two boxes
 * [0,a) and [0,b] of a cover, so its local discrepancy is at most
 * max(vol(b) - A_open(a)/N, A_closed(b)/N - vol(a)).  The cover here is the
 * uniform grid of k cells per side, a and b the grid corners below and above
 * q; the counts at every grid corner come from a histogram and a d-fold
 * prefix sum.  Volumes are rounded outwards. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hash.h"
#include "sampling.h"
#include "star_cells.h"

/* max(open, closed) local discrepancy of the box with upper corner q. */
static double box_discrepancy(const double *x, size_t n, unsigned d, const double *q)
{
    size_t open = 0, closed = 0;
    double vol = 1;
    for (unsigned k = 0; k < d; k++)
        vol *= q[k];
    for (size_t i = 0; i < n; i++) {
        int in_open = 1, in_closed = 1;
        for (unsigned k = 0; k < d && in_closed; k++) {
            double v = x[i * d + k];
            in_open &= v < q[k];
            in_closed &= v <= q[k];
        }
        open += (size_t)in_open;
        closed += (size_t)in_closed;
    }
    double a = vol - (double)open / (double)n, b = (double)closed / (double)n - vol;
    return a > b ? a : b;
}

/* Snapping (Gnewuch, Wahlstrom and Winzen 2012, sec. 3.2): the closed box
 * [0, q] shrunk to the largest coordinates of the points inside it keeps its
 * count with less volume; the open box [0, q) grown in each axis up to the
 * nearest point that only that axis keeps out (or 1) gains volume.  Growing
 * all axes at once may let in a point kept out by two of them, so the grown
 * box is counted afresh: every value is a box's exact local discrepancy, a
 * valid lower bound.  tmp: d doubles. */
static double snapped_discrepancy(const double *x, size_t n, unsigned d, const double *q,
                                  double *tmp)
{
    size_t inside = 0;
    for (unsigned k = 0; k < d; k++)
        tmp[k] = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned k = 0;
        while (k < d && x[i * d + k] <= q[k])
            k++;
        if (k < d)
            continue;
        inside++;
        for (k = 0; k < d; k++)
            tmp[k] = fmax(tmp[k], x[i * d + k]);
    }
    double vol = 1;
    for (unsigned k = 0; k < d; k++)
        vol *= tmp[k];
    double best = (double)inside / (double)n - vol;
    for (unsigned k = 0; k < d; k++)
        tmp[k] = 1.0;
    for (size_t i = 0; i < n; i++) {
        unsigned out = 0, axis = 0;
        for (unsigned k = 0; k < d && out < 2; k++)
            if (!(x[i * d + k] < q[k])) {
                out++;
                axis = k;
            }
        if (out == 1)
            tmp[axis] = fmin(tmp[axis], x[i * d + axis]);
    }
    return fmax(best, box_discrepancy(x, n, d, tmp));
}

struct grid_axes {
    double *vals;   /* per axis, sorted distinct coordinates and 1 */
    size_t *count, *start;
};

static int make_axes(struct grid_axes *g, const double *x, size_t n, unsigned d)
{
    g->vals = malloc((size_t)d * (n + 1) * sizeof *g->vals);
    g->count = malloc(2 * (size_t)d * sizeof *g->count);
    if (!g->vals || !g->count)
        return SMP_ENOMEM;
    g->start = g->count + d;
    for (unsigned k = 0; k < d; k++) {
        double *v = g->vals + (size_t)k * (n + 1);
        g->count[k] = smp_star_axis_coords(x, n, d, k, v);
        g->start[k] = (size_t)k * (n + 1);
    }
    return SMP_OK;
}

/* Threshold accepting over critical boxes; returns the best value seen. */
/* A uniform integer in [0, bound). */
static size_t draw(struct smp_pcg32 *rng, size_t bound)
{
    uint64_t bits = (uint64_t)smp_pcg32_next(rng) << 32 | smp_pcg32_next(rng);
    return (size_t)smp_bounded(bits, bound);
}

static double threshold_accepting(const double *x, size_t n, unsigned d,
                                  const struct grid_axes *g, uint64_t iters, uint64_t seed,
                                  size_t *idx, size_t *cand, double *q, double *snap)
{
    struct smp_pcg32 rng;
    smp_pcg32_seed(&rng, seed, 0xd15c);
    for (unsigned k = 0; k < d; k++) {
        idx[k] = draw(&rng, g->count[k]);
        q[k] = g->vals[g->start[k] + idx[k]];
    }
    double cur = fmax(box_discrepancy(x, n, d, q), snapped_discrepancy(x, n, d, q, snap));
    double best = cur, thresh = cur / 8;
    for (uint64_t it = 0; it < iters; it++) {
        double left = 1.0 - (double)it / (double)iters;
        memcpy(cand, idx, d * sizeof *idx);
        unsigned k = (unsigned)draw(&rng, d);
        size_t reach = 1 + (size_t)(left * (double)g->count[k] / 4);
        size_t step = 1 + draw(&rng, reach);
        cand[k] = draw(&rng, 2) ? (cand[k] + step < g->count[k] ? cand[k] + step : g->count[k] - 1)
                                       : (cand[k] > step ? cand[k] - step : 0);
        for (unsigned m = 0; m < d; m++)
            q[m] = g->vals[g->start[m] + cand[m]];
        double v = fmax(box_discrepancy(x, n, d, q), snapped_discrepancy(x, n, d, q, snap));
        if (v >= cur - thresh * left) {
            memcpy(idx, cand, d * sizeof *idx);
            cur = v;
        }
        best = v > best ? v : best;
    }
    return best;
}

/* The smallest g in 0..k with x k < g (open) or x k <= g (closed), decided
 * exactly by the sign of fma(x, k, -g). */
static size_t grid_index(double x, unsigned k, int open)
{
    double g = floor(x * k);
    while (g > 0 && (open ? fma(x, k, -(g - 1)) < 0 : fma(x, k, -(g - 1)) <= 0))
        g--;
    while (open ? !(fma(x, k, -g) < 0) : !(fma(x, k, -g) <= 0))
        g++;
    return (size_t)g;
}

/* counts[c] = number of points with every coordinate below (open) or at most
 * (closed) the grid corner c / k, for every corner c in {0..k}^d. */
static void corner_counts(const double *x, size_t n, unsigned d, unsigned k, int open,
                          uint32_t *counts, size_t corners)
{
    memset(counts, 0, corners * sizeof *counts);
    for (size_t i = 0; i < n; i++) {
        size_t c = 0;
        for (unsigned m = d; m-- > 0;) {
            size_t gi = grid_index(x[i * d + m], k, open);
            if (gi > k) { c = corners; break; }
            c = c * (k + 1) + gi;
        }
        if (c < corners)
            counts[c]++;
    }
    size_t stride = 1;
    for (unsigned m = 0; m < d; m++, stride *= k + 1)
        for (size_t c = 0; c < corners; c++)
            if ((c / stride) % (k + 1) > 0)
                counts[c] += counts[c - stride];
}

static double grid_upper(const double *x, size_t n, unsigned d, unsigned k, uint32_t *op,
                         uint32_t *cl, size_t corners)
{
    corner_counts(x, n, d, k, 1, op, corners);
    corner_counts(x, n, d, k, 0, cl, corners);
    const double up = 1 + 4.0 * d * 0x1p-53, down = 1 - 4.0 * d * 0x1p-53;
    double best = 0;
    for (size_t c = 0; c < corners; c++) {   /* c: the lower corner a of a cell */
        size_t r = c, b = 0, stride = 1;
        double va = 1, vb = 1;
        int inside = 1;
        for (unsigned m = 0; m < d; m++, stride *= k + 1) {
            size_t g = r % (k + 1);
            r /= k + 1;
            if (g == k) { inside = 0; break; }
            va *= (double)g / k;
            vb *= (double)(g + 1) / k;
            b += stride;
        }
        if (!inside)
            continue;
        double u1 = vb * up - (double)op[c] / (double)n;
        double u2 = (double)cl[c + b] / (double)n - va * down;
        best = fmax(best, fmax(u1, u2));
    }
    return best * up;
}

/* The adaptive bracketing: three cells per search step (a step evaluates
 * three boxes, a cell is one count, both O(N d));
 * the tighter of the two upper bounds and the larger lower one are kept. */
static int refine(const double *x, size_t n, unsigned d, uint64_t steps, double *lower,
                  double *upper)
{
    struct smp_star_grid_store s;
    int rc = smp_star_grid_build(&s, x, n, d);
    if (rc == SMP_ERANGE) {   /* more than 2^32 points: the grid bound alone */
        smp_star_grid_free(&s);
        return SMP_OK;
    }
    double lo, hi;
    size_t budget = steps > ((size_t)1 << 24) ? (size_t)1 << 26 : (size_t)steps * 3;
    if (rc == SMP_OK)
        rc = smp_star_refine(n, d, &s.grid, budget, &lo, &hi);
    smp_star_grid_free(&s);
    if (rc == SMP_OK) {
        *lower = fmax(*lower, lo);
        *upper = fmin(*upper, hi);
    }
    return rc;
}

int smp_star_bounds(const double *x, size_t n, unsigned d, uint64_t iterations,
                    uint64_t seed, unsigned cells, double *lower, double *upper)
{
    if (!x || n == 0 || d == 0 || !lower || !upper || cells == 0)
        return SMP_EINVAL;
    size_t corners = 1;
    for (unsigned m = 0; m < d; m++) {
        if (corners > ((size_t)1 << 28) / (cells + 1))
            return SMP_ERANGE;
        corners *= cells + 1;
    }
    struct grid_axes g = {0};
    size_t *idx = malloc(2 * (size_t)d * sizeof *idx);
    double *q = malloc(2 * (size_t)d * sizeof *q);
    uint32_t *cnt = malloc(2 * corners * sizeof *cnt);
    int rc = idx && q && cnt ? make_axes(&g, x, n, d) : SMP_ENOMEM;
    if (rc == SMP_OK) {
        *lower = threshold_accepting(x, n, d, &g, iterations, seed, idx, idx + d, q, q + d);
        *upper = grid_upper(x, n, d, cells, cnt, cnt + corners, corners);
        rc = refine(x, n, d, iterations, lower, upper);
        if (*upper < *lower)   /* only by rounding: keep the bracket */
            *upper = *lower;
    }
    free(g.vals);
    free(g.count);
    free(idx);
    free(q);
    free(cnt);
    return rc;
}
