/* Weighted splatting, separable filters by one row of weights per axis. */
#include "render/film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    fm->wscale = 1.0;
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
                double w = smp_filter_eval2(fm->f, i + 0.5 - x, j + 0.5 - y) * fm->wscale;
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
            double wy = fm->wy[j - y0] * fm->wscale, *a = fm->acc + 4 * ((size_t)j * fm->w);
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
            film_add(fm, i, j, fm->wy[j - y0] * fm->wscale * fm->wx[i - x0], v);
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
    int odd;                  /* the table's: k(-x) = -k(x) */
};

static inline double tab_at(const struct tab_view *t, double d)
{
    double a = fabs(d) * t->scale;
    a = a < t->limit ? a : t->limit;
    long i = (long)a;
    double fr = a - (double)i;
    double k = t->v[2 * i] + fr * t->v[2 * i + 1];
    return t->odd && d < 0 ? -k : k;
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

/* The tile: two planes of TILE x TILE cells, sum w f at t[TILE j + i] and
 * sum w TILE^2 cells further on, so that a row of weights adds to each
 * plane in whole vectors. */
enum { PLANE = TILE * TILE };

/* The outer product wy wx^T, times (v, 1), into the tile at t (rows TILE
 * cells apart). */
static inline void tile_add(double *t, int tw, const double *wx, const double *wy, double v)
{
    for (int j = 0; j < tw; j++)
        for (int i = 0; i < tw; i++) {
            double w = wy[j] * wx[i];
            t[TILE * j + i] += w * v;
            t[PLANE + TILE * j + i] += w * 1.0;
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
            a[4 * i] += t[TILE * j + i];
            a[4 * i + 1] += t[PLANE + TILE * j + i];
        }
    }
}

#if defined(__SSE2__)
/* Two look-ups of tab_at() side by side: the same operations lane by lane
 * (|d| by the sign mask, min as the ternary, truncation as the cast), so
 * the same bits; an odd table's sign by d's sign bit, flipped in (the
 * negation: -0 where tab_at() gives -0.0 too, only at d < 0 with k = 0,
 * which adds as 0), an even one's mask 0. */
static inline __m128d tab_at2(const struct tab_view *t, __m128d d)
{
    __m128d sg = _mm_and_pd(d, _mm_set1_pd(t->odd ? -0.0 : 0.0));
    __m128d a = _mm_mul_pd(_mm_andnot_pd(_mm_set1_pd(-0.0), d), _mm_set1_pd(t->scale));
    a = _mm_min_pd(a, _mm_set1_pd(t->limit));
    __m128i i = _mm_cvttpd_epi32(a);   /* a <= n <= 2^24: fits an int */
    __m128d fr = _mm_sub_pd(a, _mm_cvtepi32_pd(i));
    int i0 = _mm_cvtsi128_si32(i), i1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(i, 1));
    __m128d p0 = _mm_loadu_pd(t->v + 2 * i0), p1 = _mm_loadu_pd(t->v + 2 * i1);
    __m128d k = _mm_add_pd(_mm_unpacklo_pd(p0, p1), _mm_mul_pd(fr, _mm_unpackhi_pd(p0, p1)));
    return _mm_xor_pd(k, sg);
}

/* ifloor() on two lanes, into the low two ints: truncation, less one
 * where that rounded up (the all-ones mask is -1). */
static inline __m128i vfloor(__m128d v)
{
    __m128i i = _mm_cvttpd_epi32(v);
    __m128i lt = _mm_castpd_si128(_mm_cmplt_pd(v, _mm_cvtepi32_pd(i)));
    return _mm_add_epi32(i, _mm_shuffle_epi32(lt, _MM_SHUFFLE(3, 3, 2, 0)));
}

/* The four weights of one axis, pixels a .. a + 3 at offsets
 * (a + i) + 1/2 - x as film_splat() forms them ((a + i) + 1/2 is exact). */
static inline void axis4(const struct tab_view *t, int a, double x, __m128d *w01, __m128d *w23)
{
    __m128d h = _mm_set1_pd(0.5), xv = _mm_set1_pd(x);
    __m128d c01 = _mm_cvtepi32_pd(_mm_set_epi32(0, 0, a + 1, a));
    __m128d c23 = _mm_cvtepi32_pd(_mm_set_epi32(0, 0, a + 3, a + 2));
    *w01 = tab_at2(t, _mm_sub_pd(_mm_add_pd(c01, h), xv));
    *w23 = tab_at2(t, _mm_sub_pd(_mm_add_pd(c23, h), xv));
}
#endif

/* Radius 2 (Mitchell, Catmull-Rom): four weights per axis, kept in
 * registers, the 4 x 4 outer product written out; with SSE2, two weights
 * and two cells a vector (the products and sums as the scalar ones, in
 * the same order per cell: the same bits). */
static void tile_samples4(struct film *fm, const struct tab_view *tv, double *t, int px,
                          int py, int n, const double *x, const double *y, const double *v)
{
    const double r = fm->r;
    for (int k = 0; k < n; k++) {
#if defined(__SSE2__)
        /* span()'s ends for x and y side by side: ceil(x - r - 1/2) and
         * floor(x + r - 1/2), the same operations as ifloor() per lane. */
        __m128d xy = _mm_set_pd(y[k], x[k]), rv = _mm_set1_pd(r), h = _mm_set1_pd(0.5);
        __m128i ai = vfloor(_mm_sub_pd(_mm_setzero_pd(), _mm_sub_pd(_mm_sub_pd(xy, rv), h)));
        __m128i bi = vfloor(_mm_sub_pd(_mm_add_pd(xy, rv), h));
        int ax = -_mm_cvtsi128_si32(ai), ay = -_mm_cvtsi128_si32(_mm_shuffle_epi32(ai, 1));
        int bx = _mm_cvtsi128_si32(bi), by = _mm_cvtsi128_si32(_mm_shuffle_epi32(bi, 1));
#else
        int ax = -ifloor(-(x[k] - r - 0.5)), bx = ifloor(x[k] + r - 0.5);
        int ay = -ifloor(-(y[k] - r - 0.5)), by = ifloor(y[k] + r - 0.5);
#endif
        int sx = ax - (px + fm->tlo), sy = ay - (py + fm->tlo);
        /* Four pixels on each axis, as nearly always (else by itself). */
        if ((bx - ax != 3) | (by - ay != 3) | ((unsigned)sx > 1u) | ((unsigned)sy > 1u)) {
            film_splat(fm, x[k], y[k], &v[k]);
            continue;
        }
        double *q = t + TILE * sy + sx;
#if defined(__SSE2__)
        __m128d x01, x23, y01, y23, val = _mm_set1_pd(v[k]);
        axis4(tv, ax, x[k], &x01, &x23);
        axis4(tv, ay, y[k], &y01, &y23);
        double wy[4];
        _mm_storeu_pd(wy, y01);
        _mm_storeu_pd(wy + 2, y23);
        for (int j = 0; j < 4; j++, q += TILE) {
            __m128d b = _mm_set1_pd(wy[j]);
            __m128d a01 = _mm_mul_pd(b, x01), a23 = _mm_mul_pd(b, x23);
            _mm_storeu_pd(q, _mm_add_pd(_mm_loadu_pd(q), _mm_mul_pd(a01, val)));
            _mm_storeu_pd(q + 2, _mm_add_pd(_mm_loadu_pd(q + 2), _mm_mul_pd(a23, val)));
            _mm_storeu_pd(q + PLANE, _mm_add_pd(_mm_loadu_pd(q + PLANE), a01));
            _mm_storeu_pd(q + PLANE + 2, _mm_add_pd(_mm_loadu_pd(q + PLANE + 2), a23));
        }
#else
        double wx[4], wy[4];
        for (int i = 0; i < 4; i++) {
            /* The offsets as film_splat() forms them: the same weights. */
            wx[i] = tab_at(tv, ax + i + 0.5 - x[k]);
            wy[i] = tab_at(tv, ay + i + 0.5 - y[k]);
        }
        double val = v[k];
        for (int j = 0; j < 4; j++, q += TILE)
            for (int i = 0; i < 4; i++) {
                double a = wy[j] * wx[i];
                q[i] += a * val;
                q[PLANE + i] += a;
            }
#endif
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
        tile_add(t + TILE * sy + sx, tw, wx, wy, v[k]);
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
    double t[2 * PLANE];
    const struct tab_view tv = { fm->tvd, fm->tab->scale, fm->tab->limit, fm->tab->odd };
    /* Rows 0 .. tw, cells 0 .. tw of both planes (TILE = 8 cells a row:
     * whole rows, which the compiler writes as a few vector stores). */
    for (int j = 0; j <= fm->tw; j++)
        for (int i = 0; i < TILE; i++)
            t[TILE * j + i] = t[PLANE + TILE * j + i] = 0.0;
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
