/* The extreme (unanchored) discrepancy: sup over all boxes [a,b) and [a,b]
 * of |volume - fraction of points inside|.
 *
 * In 1-D, with the sorted points x_1..x_N, x_0 = 0, x_(N+1) = 1 and
 * B_j = j/N - h x_j (h = 1), a closed interval [x_i, x_j] holds at least
 * j - i + 1 points and an open one (x_i, x_j) at most j - i - 1, so
 *   D = 1/N + max( max_{i<=j} B_j - B_i , max_{i<j} B_i - B_j )
 * (Niederreiter 1992, Thm. 2.7, with ties and the open ends handled by the
 * maxima).  In 2-D: every pair of y-bounds from the critical values gives a
 * slab of height h, and the same 1-D scan over the slab's points in x order
 * gives the best box in it: O(N^3). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* Best closed (count excess) or open (volume excess) interval over the m
 * sorted values xs, for a slab of height h. */
static double scan_1d(const double *xs, size_t m, double h, double inv_n, int open)
{
    if (open) {
        double best = 0, max_b = 0;           /* B_0 = 0 */
        for (size_t j = 1; j <= m + 1; j++) {
            double xj = j <= m ? xs[j - 1] : 1.0;
            double bj = (double)j * inv_n - h * xj;
            best = fmax(best, max_b - bj + inv_n);
            max_b = fmax(max_b, bj);
        }
        return best;
    }
    double best = 0, min_b = INFINITY;
    for (size_t j = 1; j <= m; j++) {
        double bj = (double)j * inv_n - h * xs[j - 1];
        min_b = fmin(min_b, bj);
        best = fmax(best, bj - min_b + inv_n);
    }
    return best;
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

struct xy { double x, y; };

static int by_x(const void *pa, const void *pb)
{
    return cmp_double(&((const struct xy *)pa)->x, &((const struct xy *)pb)->x);
}

/* Slabs: open (y0, y1) with y0 in {0} + ys, y1 in ys + {1}; closed [y0, y1]
 * with both in ys. */
static double extreme_2d(const double *x, size_t n, struct xy *p, double *ys, double *xs)
{
    double inv_n = 1.0 / (double)n, best = 0;
    for (size_t i = 0; i < n; i++) {
        p[i] = (struct xy){x[2 * i], x[2 * i + 1]};
        ys[i + 1] = x[2 * i + 1];
    }
    ys[0] = 0.0;
    ys[n + 1] = 1.0;
    qsort(p, n, sizeof *p, by_x);
    qsort(ys, n + 2, sizeof *ys, cmp_double);
    for (size_t a = 0; a < n + 2; a++)
        for (size_t b = a; b < n + 2; b++) {
            double y0 = ys[a], y1 = ys[b];
            size_t mo = 0, mc = 0;
            for (size_t i = 0; i < n; i++)   /* open slab points, then closed */
                if (p[i].y > y0 && p[i].y < y1)
                    xs[mo++] = p[i].x;
            best = fmax(best, scan_1d(xs, mo, y1 - y0, inv_n, 1));
            for (size_t i = 0; i < n; i++)
                if (p[i].y >= y0 && p[i].y <= y1)
                    xs[mc++] = p[i].x;
            best = fmax(best, scan_1d(xs, mc, y1 - y0, inv_n, 0));
        }
    return best;
}

/* |volume - fraction| never exceeds 1, but B_j - B_i + 1/N rounds up past
 * it when every point is one (j/N, 1/N rounded: 30 copies give 1 + 2^-52). */
static double at_most_one(double v)
{
    return v < 1.0 ? v : 1.0;
}

int smp_extreme_discrepancy(const double *x, size_t n, unsigned d, double *value)
{
    if (!x || n == 0 || d == 0 || !value)
        return SMP_EINVAL;
    if (d > 2)
        return SMP_ENOTSUP;
    if (d == 1) {
        double *s = malloc(n * sizeof *s);
        if (!s)
            return SMP_ENOMEM;
        memcpy(s, x, n * sizeof *s);
        qsort(s, n, sizeof *s, cmp_double);
        double inv_n = 1.0 / (double)n;
        *value = at_most_one(fmax(scan_1d(s, n, 1.0, inv_n, 1), scan_1d(s, n, 1.0, inv_n, 0)));
        free(s);
        return SMP_OK;
    }
    struct xy *p = malloc(n * sizeof *p);
    double *ys = malloc((n + 2) * sizeof *ys), *xs = malloc(n * sizeof *xs);
    int rc = p && ys && xs ? SMP_OK : SMP_ENOMEM;
    if (rc == SMP_OK)
        *value = at_most_one(extreme_2d(x, n, p, ys, xs));
    free(p);
    free(ys);
    free(xs);
    return rc;
}
