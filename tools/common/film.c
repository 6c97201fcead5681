/* Weighted splatting, separable filters by one row of weights per axis. */
#include "film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int film_init(struct film *fm, int w, int h, int c, const struct smp_filter *f,
              const struct smp_filter_table *tab)
{
    memset(fm, 0, sizeof *fm);
    fm->w = w;
    fm->h = h;
    fm->c = c;
    fm->f = *f;
    fm->tab = f->shape == SMP_FILTER_SEPARABLE ? tab : NULL;
    fm->r = smp_filter_radius(f);
    fm->neg = smp_filter_has_negative_lobes(f);
    fm->robust = 1;
    fm->nmax = (int)ceil(2.0 * fm->r) + 2;
    size_t n = (size_t)w * h;
    if (c == 1) {
        fm->acc = calloc(4 * n, sizeof(double));
        if (!fm->acc)
            return -1;
        fm->wx = malloc(sizeof(double) * fm->nmax);
        fm->wy = malloc(sizeof(double) * fm->nmax);
        return fm->wx && fm->wy ? 0 : (film_free(fm), -1);
    }
    fm->sum = calloc(n * c, sizeof(double));
    fm->wsum = calloc(n, sizeof(double));
    fm->wx = malloc(sizeof(double) * fm->nmax);
    fm->wy = malloc(sizeof(double) * fm->nmax);
    if (fm->neg) {
        fm->asum = calloc(n * c, sizeof(double));
        fm->awsum = calloc(n, sizeof(double));
    }
    if (!fm->sum || !fm->wsum || !fm->wx || !fm->wy || (fm->neg && (!fm->asum || !fm->awsum))) {
        film_free(fm);
        return -1;
    }
    return 0;
}

void film_free(struct film *fm)
{
    free(fm->acc);
    free(fm->sum);
    free(fm->wsum);
    free(fm->asum);
    free(fm->awsum);
    free(fm->wx);
    free(fm->wy);
    memset(fm, 0, sizeof *fm);
}

void film_add(struct film *fm, int px, int py, double w, const double *v)
{
    size_t p = (size_t)py * fm->w + px;
    if (fm->c == 1) {
        double *a = fm->acc + 4 * p;
        a[0] += w * v[0];
        a[1] += w;
        a[2] += fabs(w) * v[0];
        a[3] += fabs(w);
        return;
    }
    for (int k = 0; k < fm->c; k++)
        fm->sum[p * fm->c + k] += w * v[k];
    fm->wsum[p] += w;
    if (fm->neg) {
        double aw = fabs(w);
        for (int k = 0; k < fm->c; k++)
            fm->asum[p * fm->c + k] += aw * v[k];
        fm->awsum[p] += aw;
    }
}

/* floor() without a libm call (the x86-64 baseline has no roundsd). */
static inline int ifloor(double v)
{
    int i = (int)v;
    return i - (v < (double)i);
}

/* The pixels whose centres i + 1/2 lie within r of x: [lo, hi], clamped
 * (x is within the image, so the casts cannot overflow). */
static void span(double x, double r, int n, int *lo, int *hi)
{
    int a = -ifloor(-(x - r - 0.5)), b = ifloor(x + r - 0.5);
    *lo = a < 0 ? 0 : a;
    *hi = b > n - 1 ? n - 1 : b;
}

void film_splat(struct film *fm, double x, double y, const double *v)
{
    int x0, x1, y0, y1;
    span(x, fm->r, fm->w, &x0, &x1);
    span(y, fm->r, fm->h, &y0, &y1);
    if (x0 > x1 || y0 > y1)
        return;
    if (fm->f.shape == SMP_FILTER_RADIAL) {
        for (int j = y0; j <= y1; j++)
            for (int i = x0; i <= x1; i++) {
                double w = smp_filter_eval2(&fm->f, i + 0.5 - x, j + 0.5 - y);
                if (w != 0.0)
                    film_add(fm, i, j, w, v);
            }
        return;
    }
    if (fm->tab) {
        for (int i = x0; i <= x1; i++)
            fm->wx[i - x0] = smp_filter_table_eval(fm->tab, i + 0.5 - x);
        for (int j = y0; j <= y1; j++)
            fm->wy[j - y0] = smp_filter_table_eval(fm->tab, j + 0.5 - y);
    } else {
        for (int i = x0; i <= x1; i++)
            fm->wx[i - x0] = smp_filter_eval(&fm->f, i + 0.5 - x);
        for (int j = y0; j <= y1; j++)
            fm->wy[j - y0] = smp_filter_eval(&fm->f, j + 0.5 - y);
    }
    if (fm->c == 1) {
        /* The common case, kept tight: one value, the four sums of a pixel
         * side by side (w f, w, |w| f, |w|). */
        double val = v[0];
        const double *wx = fm->wx - x0;
        for (int j = y0; j <= y1; j++) {
            double wy = fm->wy[j - y0], *a = fm->acc + 4 * ((size_t)j * fm->w);
            if (fm->robust)
                for (int i = x0; i <= x1; i++) {
                    /* One multiply-add per sum, in a shape the vectoriser
                     * turns into two 2-wide operations. */
                    double w = wy * wx[i], aw = fabs(w);
                    double *q = a + 4 * i;
                    q[0] += w * val;
                    q[1] += w * 1.0;
                    q[2] += aw * val;
                    q[3] += aw * 1.0;
                }
            else
                for (int i = x0; i <= x1; i++) {
                    double w = wy * wx[i], *q = a + 4 * i;
                    q[0] += w * val;
                    q[1] += w * 1.0;
                }
        }
        return;
    }
    for (int j = y0; j <= y1; j++)
        for (int i = x0; i <= x1; i++)
            film_add(fm, i, j, fm->wy[j - y0] * fm->wx[i - x0], v);
}

long film_resolve(const struct film *fm, struct image *out)
{
    long fallback = 0;
    for (size_t p = 0; p < (size_t)fm->w * fm->h; p++) {
        for (int k = 0; k < fm->c; k++) {
            double s, ws, as, aws;
            if (fm->c == 1) {
                const double *a = fm->acc + 4 * p;
                s = a[0]; ws = a[1]; as = a[2]; aws = a[3];
            } else {
                s = fm->sum[p * fm->c + k];
                ws = fm->wsum[p];
                as = fm->neg ? fm->asum[p * fm->c + k] : s;
                aws = fm->neg ? fm->awsum[p] : ws;
            }
            int use_abs = aws > 0.0 && !(ws > 0.1 * aws);
            fallback += use_abs && k == 0;
            out->px[p * fm->c + k] = (float)(use_abs ? as / aws : ws != 0.0 ? s / ws : 0.0);
        }
    }
    return fallback;
}
