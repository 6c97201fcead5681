/* Weighted splatting, separable filters by one row of weights per axis. */
#include "render/film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int film_init(struct film *fm, int w, int h, int c, const smp_filter *f,
              const smp_filter_table *tab)
{
    memset(fm, 0, sizeof *fm);
    fm->w = w;
    fm->h = h;
    fm->c = c;
    fm->f = f;
    fm->radial = smp_filter_get_params(f)->shape == SMP_FILTER_RADIAL;
    fm->tab = !fm->radial && tab ? smp_filter_table_get_view(tab) : NULL;
    fm->r = smp_filter_radius(f);
    fm->neg = smp_filter_has_negative_lobes(f);
    fm->robust = 1;
    fm->ylo = 0;
    fm->yhi = h;
    fm->nmax = (int)ceil(2.0 * fm->r) + 2;
    fm->tw = (int)ceil(2.0 * fm->r);
    fm->tlo = (int)ceil(-fm->r - 0.5);
    size_t n = (size_t)w * h;
    if (fm->tab) {
        /* Value and difference side by side: one 16-byte load per look-up,
         * the difference the one the table's interpolation forms. */
        size_t m = fm->tab->n;
        fm->tvd = malloc(sizeof(double) * 2 * (m + 1));
        if (!fm->tvd)
            return -1;
        for (size_t i = 0; i < m; i++) {
            fm->tvd[2 * i] = fm->tab->v[i];
            fm->tvd[2 * i + 1] = fm->tab->v[i + 1] - fm->tab->v[i];
        }
        /* |x| at or beyond the radius, clamped to cell n: 0, as the table. */
        fm->tvd[2 * m] = fm->tvd[2 * m + 1] = 0.0;
    }
    if (c == 1) {
        fm->acc = calloc(4 * n, sizeof(double));
        if (!fm->acc)
            return film_free(fm), -1;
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

int film_band(const struct film *fm, int ylo, int yhi, struct film *band)
{
    *band = *fm;
    band->band = 1;
    band->ylo = ylo;
    band->yhi = yhi;
    band->wx = malloc(sizeof(double) * fm->nmax);
    band->wy = malloc(sizeof(double) * fm->nmax);
    return band->wx && band->wy ? 0 : (film_free(band), -1);
}

void film_free(struct film *fm)
{
    if (fm->band) {
        free(fm->wx);
        free(fm->wy);
        memset(fm, 0, sizeof *fm);
        return;
    }
    free(fm->acc);
    free(fm->sum);
    free(fm->wsum);
    free(fm->asum);
    free(fm->awsum);
    free(fm->wx);
    free(fm->wy);
    free(fm->tvd);
    memset(fm, 0, sizeof *fm);
}

void film_add(struct film *fm, int px, int py, double w, const double *v)
{
    if (py < fm->ylo || py >= fm->yhi)
        return;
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

int film_reaches(const struct film *fm, double y)
{
    int y0, y1;
    span(y, fm->r, fm->h, &y0, &y1);
    return y0 < fm->yhi && y1 >= fm->ylo && y0 <= y1;
}

void film_splat(struct film *fm, double x, double y, const double *v)
{
    int x0, x1, y0, y1;
    span(x, fm->r, fm->w, &x0, &x1);
    span(y, fm->r, fm->h, &y0, &y1);
    y0 = y0 > fm->ylo ? y0 : fm->ylo;
    y1 = y1 < fm->yhi - 1 ? y1 : fm->yhi - 1;
    if (x0 > x1 || y0 > y1)
        return;
    if (fm->radial) {
        for (int j = y0; j <= y1; j++)
            for (int i = x0; i <= x1; i++) {
                double w = smp_filter_eval2(fm->f, i + 0.5 - x, j + 0.5 - y);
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
            fm->wx[i - x0] = smp_filter_eval(fm->f, i + 0.5 - x);
        for (int j = y0; j <= y1; j++)
            fm->wy[j - y0] = smp_filter_eval(fm->f, j + 0.5 - y);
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

/* ---- Pixel tiles.  A sample at x in [px, px + 1] reaches the pixels
 * [a, b], a = ceil(x - r - 1/2), b = floor(x + r - 1/2): at most ceil(2r)
 * of them but where a centre lies exactly at distance r (weight k(r)),
 * and a - (px + tlo) is 0 or 1 (ceil(f + c) - ceil(c) for f in [0, 1]).
 * So every sample of the pixel falls in a tile of (ceil(2r) + 1)^2 cells
 * of (sum w f, sum w), added to the film once: per sample, ceil(2r) table
 * look-ups per axis and the outer product of the two rows, in a small
 * array that stays in the first-level cache, instead of ceil(2r)^2
 * read-modify-writes spread over as many film rows. */
enum { TILE = 8 };

int film_tiles(const struct film *fm)
{
    return fm->c == 1 && fm->tab && !fm->robust && fm->tw + 1 <= TILE;
}

/* smp_filter_table_eval() on local copies of the table (the compiler
 * cannot keep them in registers across the stores to the weight rows), on
 * fm->tvd, and without branches: |x| scale clamped to n, where the pair is
 * (0, 0), so the same value below the radius and 0 from it on. */
struct tab_view {
    const double *v;
    double scale, limit;
};

static inline double tab_at(const struct tab_view *t, double d)
{
    double a = fabs(d) * t->scale;
    a = a < t->limit ? a : t->limit;
    long i = (long)a;
    double fr = a - (double)i;
    return t->v[2 * i] + fr * t->v[2 * i + 1];
}

/* One axis of a sample at x in pixel p: the weights of its pixels a, a + 1,
 * ... (zero beyond b) and its offset in the tile.  0 where film_splat()
 * would reach more than ceil(2r) pixels (both ends exactly at distance r)
 * or the offset is out of the tile (neither happens but at a few rounded
 * positions): the caller splats that sample by itself. */
static inline int tile_axis(const struct film *fm, const struct tab_view *t, int tw, double x,
                            int p, double *wt, int *off)
{
    int a = -ifloor(-(x - fm->r - 0.5)), b = ifloor(x + fm->r - 0.5);
    for (int i = 0; i < tw; i++)
        wt[i] = tab_at(t, a + i + 0.5 - x) * (double)(a + i <= b);
    *off = a - (p + fm->tlo);
    return (b - a < tw) & ((unsigned)*off <= 1u);
}

/* The outer product wy wx^T, times (v, 1), into the tile at t (rows TILE
 * cells apart). */
static inline void tile_add(double *t, int tw, const double *wx, const double *wy, double v)
{
    for (int j = 0; j < tw; j++)
        for (int i = 0; i < tw; i++) {
            double w = wy[j] * wx[i], *q = t + 2 * (TILE * j + i);
            q[0] += w * v;
            q[1] += w * 1.0;
        }
}

/* The tile of pixel (px, py) into the film, cells outside the image left
 * out (as film_splat() clamps its span). */
static void tile_flush(struct film *fm, const double *t, int px, int py)
{
    int x0 = px + fm->tlo, y0 = py + fm->tlo, n = fm->tw + 1;
    int i0 = x0 < 0 ? -x0 : 0, i1 = x0 + n > fm->w ? fm->w - x0 : n;
    int j0 = y0 < fm->ylo ? fm->ylo - y0 : 0, j1 = y0 + n > fm->yhi ? fm->yhi - y0 : n;
    for (int j = j0; j < j1; j++) {
        double *a = fm->acc + 4 * ((size_t)(y0 + j) * fm->w + x0);
        for (int i = i0; i < i1; i++) {
            a[4 * i] += t[2 * (TILE * j + i)];
            a[4 * i + 1] += t[2 * (TILE * j + i) + 1];
        }
    }
}

/* Radius 2 (Mitchell, Catmull-Rom): four weights per axis, kept in
 * registers (through arrays, the 16-byte loads of pairs of weights stored
 * 8 bytes at a time miss the store forwarding), the 4 x 4 outer product
 * written out. */
static void tile_samples4(struct film *fm, const struct tab_view *tv, double *t, int px,
                          int py, int n, const double *x, const double *y, const double *v)
{
    const double r = fm->r;
    for (int k = 0; k < n; k++) {
        int ax = -ifloor(-(x[k] - r - 0.5)), bx = ifloor(x[k] + r - 0.5);
        int ay = -ifloor(-(y[k] - r - 0.5)), by = ifloor(y[k] + r - 0.5);
        int sx = ax - (px + fm->tlo), sy = ay - (py + fm->tlo);
        /* Four pixels on each axis, as nearly always (else by itself). */
        if ((bx - ax != 3) | (by - ay != 3) | ((unsigned)sx > 1u) | ((unsigned)sy > 1u)) {
            film_splat(fm, x[k], y[k], &v[k]);
            continue;
        }
        double wx[4], wy[4];
        for (int i = 0; i < 4; i++) {
            /* The offsets as film_splat() forms them: the same weights. */
            wx[i] = tab_at(tv, ax + i + 0.5 - x[k]);
            wy[i] = tab_at(tv, ay + i + 0.5 - y[k]);
        }
        double *q = t + 2 * (TILE * sy + sx), val = v[k];
        for (int j = 0; j < 4; j++, q += 2 * TILE) {
            double a0 = wy[j] * wx[0], a1 = wy[j] * wx[1], a2 = wy[j] * wx[2], a3 = wy[j] * wx[3];
            q[0] += a0 * val; q[1] += a0;
            q[2] += a1 * val; q[3] += a1;
            q[4] += a2 * val; q[5] += a2;
            q[6] += a3 * val; q[7] += a3;
        }
    }
}

/* The samples into the tile t, any radius up to TILE - 1 cells. */
static void tile_samples(struct film *fm, const struct tab_view *tv, int tw, double *t,
                                int px, int py, int n, const double *x, const double *y,
                                const double *v)
{
    double wx[TILE], wy[TILE];
    for (int k = 0; k < n; k++) {
        int sx, sy;
        if (!(tile_axis(fm, tv, tw, x[k], px, wx, &sx) & tile_axis(fm, tv, tw, y[k], py, wy, &sy))) {
            film_splat(fm, x[k], y[k], &v[k]);
            continue;
        }
        tile_add(t + 2 * (TILE * sy + sx), tw, wx, wy, v[k]);
    }
}

void film_splat_pixel(struct film *fm, int px, int py, int n, const double *x,
                      const double *y, const double *v)
{
    if (!film_tiles(fm)) {
        for (int k = 0; k < n; k++)
            film_splat(fm, x[k], y[k], &v[k]);
        return;
    }
    double t[2 * TILE * TILE];
    const struct tab_view tv = { fm->tvd, fm->tab->scale, fm->tab->limit };
    for (int j = 0; j <= fm->tw; j++)
        for (int i = 0; i <= 2 * fm->tw + 1; i++)
            t[2 * TILE * j + i] = 0.0;
    if (fm->tw == 4)
        tile_samples4(fm, &tv, t, px, py, n, x, y, v);
    else
        tile_samples(fm, &tv, fm->tw, t, px, py, n, x, y, v);
    tile_flush(fm, t, px, py);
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
