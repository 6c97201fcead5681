/* The 2-D periodogram by a type-1 non-uniform FFT: fast Gaussian gridding
 * (Dutt & Rokhlin 1993; Greengard & Lee 2004, "Accelerating the nonuniform
 * fast Fourier transform", SIAM Review 46).  Each point is spread with a
 * Gaussian onto a grid oversampled by R = 2, the grid is transformed with the
 * FFT, and each mode is divided by the Gaussian's Fourier transform:
 *     F(k) = sqrt(pi / tau) e^{k^2 tau} F_tau(k)   per axis,
 *     tau = pi m / (M^2 R (R - 1/2)),  M modes, m grid points each side.
 * The grid is real, so rows are transformed in pairs, one complex FFT for two
 * rows, and only the modes u >= 0 are kept (F(-u,-v) is conj F(u,v)).  The
 * grid is spread a strip of rows at a time, never held whole. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
#include "spectrum/spectrum_impl.h"

/* Rows spread at a time; columns transformed at a time (four cache lines of
 * the row transforms per row, so the transposing reads stay few). */
enum { STRIP = 64, COLS = 16 };

struct nufft2 {
    unsigned res, c;
    size_t nu, nf;          /* modes u in [0, c]; grid size */
    int m;                  /* grid points each side of a point */
    double tau, lambda;     /* Gaussian: exp(-lambda (grid distance)^2) */
    size_t n;
    double *sx, *sy;        /* grid coordinates of the points, in [0, nf) */
    size_t *order, *first;  /* points bucketed by grid row floor(sy) */
    size_t *cursor;
    double *strip;          /* STRIP rows of the real grid */
    double *t;              /* row transforms: nf rows x nu modes, complex */
    smp_fft *plan;
    double *line, *work;
};

/* The spreading half-width for a tolerance: from the error estimates of
 * Greengard & Lee (m = 6 for 1e-6, 12 for 1e-12 at R = 2),
 * checked against direct sums in tests/test_spectrum.c. */
static int half_width(double tol)
{
    /* ceil(-log10 tol) by core/elementary.h's log, the same on every platform;
     * the 1e-12 keeps tol = 1e-6 (just below 10^-6 once rounded) at m = 6
     * whatever the last bit of the quotient */
    int m = (int)ceil(-smpi_log(tol) / 2.302585092994045684 - 1e-12);
    return m < 2 ? 2 : m;
}

/* The least even 2,3,5-smooth number >= n. */
static size_t smooth_size(size_t n)
{
    for (size_t k = n + (n & 1);; k += 2) {
        size_t r = k;
        while (r % 2 == 0) r /= 2;
        while (r % 3 == 0) r /= 3;
        while (r % 5 == 0) r /= 5;
        if (r == 1)
            return k;
    }
}

static void nufft2_free(struct nufft2 *q)
{
    free(q->sx);
    free(q->sy);
    free(q->order);
    free(q->first);
    free(q->cursor);
    free(q->strip);
    free(q->t);
    free(q->line);
    free(q->work);
    smp_fft_free(q->plan);
}

static int nufft2_alloc(struct nufft2 *q)
{
    q->sx = malloc(q->n * sizeof *q->sx);
    q->sy = malloc(q->n * sizeof *q->sy);
    q->order = malloc(q->n * sizeof *q->order);
    q->first = calloc(q->nf + 1, sizeof *q->first);
    q->cursor = malloc(q->nf * sizeof *q->cursor);
    q->strip = malloc(STRIP * q->nf * sizeof *q->strip);
    q->t = malloc(2 * q->nf * q->nu * sizeof *q->t);
    q->line = malloc(2 * q->nf * COLS * sizeof *q->line);
    int rc = smp_fft_create(q->nf, &q->plan);
    if (rc != SMP_OK)
        return rc;
    q->work = malloc(smp_fft_work_size(q->plan) * sizeof *q->work);
    return q->sx && q->sy && q->order && q->first && q->cursor && q->strip && q->t && q->line && q->work
               ? SMP_OK : SMP_ENOMEM;
}

static int nufft2_init(struct nufft2 *q, unsigned res, double tol, size_t n)
{
    memset(q, 0, sizeof *q);
    q->res = res;
    q->c = res / 2;
    q->nu = (size_t)q->c + 1;
    q->n = n;
    q->m = half_width(tol);
    size_t modes = 2 * (size_t)q->c + 1;
    q->nf = smooth_size(2 * modes > (size_t)(4 * q->m) ? 2 * modes : (size_t)(4 * q->m));
    double r = (double)q->nf / (double)modes;
    q->tau = SPX_TWO_PI / 2 * q->m / ((double)modes * (double)modes * r * (r - 0.5));
    double h = SPX_TWO_PI / (double)q->nf;
    q->lambda = h * h / (4 * q->tau);
    return nufft2_alloc(q);
}

/* Grid coordinate of frequency-scaled position: nf * frac(step x). */
static double grid_coord(double x, double step, size_t nf)
{
    double p = step * x, e = fma(step, x, -p);
    double t = (p - floor(p)) + e;
    double s = t * (double)nf;
    if (s < 0)
        s += (double)nf;
    if (s >= (double)nf)
        s -= (double)nf;
    return s < (double)nf ? s : 0.0;
}

/* Grid coordinates, then a counting sort of the points by row. */
static void nufft2_points(struct nufft2 *q, const double *pts, unsigned d, unsigned dx,
                          unsigned dy, double step)
{
    for (size_t k = 0; k < q->n; k++) {
        q->sx[k] = grid_coord(pts[k * d + dx], step, q->nf);
        q->sy[k] = grid_coord(pts[k * d + dy], step, q->nf);
        q->first[(size_t)q->sy[k] + 1]++;
    }
    for (size_t r = 0; r < q->nf; r++)
        q->first[r + 1] += q->first[r];
    /* stable placement: a running cursor per row */
    memcpy(q->cursor, q->first, q->nf * sizeof *q->cursor);
    for (size_t k = 0; k < q->n; k++)
        q->order[q->cursor[(size_t)q->sy[k]]++] = k;
}

/* Gaussian weights exp(-lambda (j - s)^2) for grid points j = floor(s) - m + 1
 * .. floor(s) + m; returns the first j (may be negative: wrap mod nf). */
static long gauss_weights(const struct nufft2 *q, double s, double *g)
{
    long j0 = (long)floor(s) - q->m + 1;
    for (int i = 0; i < 2 * q->m; i++) {
        double dd = (double)(j0 + i) - s;
        g[i] = smpi_exp(-q->lambda * dd * dd);
    }
    return j0;
}

/* Spreads point k onto the strip rows [r0, r0 + rows). */
static void spread_point(struct nufft2 *q, size_t k, size_t r0, size_t rows)
{
    double gx[64], gy[64];
    size_t ix[64];
    long nf = (long)q->nf;
    long jx = gauss_weights(q, q->sx[k], gx), jy = gauss_weights(q, q->sy[k], gy);
    for (int j = 0; j < 2 * q->m; j++)
        ix[j] = (size_t)(((jx + j) % nf + nf) % nf);
    for (int i = 0; i < 2 * q->m; i++) {
        size_t row = (size_t)(((jy + i) % nf + nf) % nf);
        size_t local = (row + q->nf - r0) % q->nf;
        if (local >= rows)
            continue;
        double *dst = q->strip + local * q->nf;
        for (int j = 0; j < 2 * q->m; j++)
            dst[ix[j]] += gy[i] * gx[j];
    }
}

/* Transforms strip rows two at a time (real a, b as a + ib) and keeps modes
 * u in [0, c]: A_u = (Z_u + conj Z_-u)/2, B_u = (Z_u - conj Z_-u)/(2i). */
static void row_transforms(struct nufft2 *q, size_t r0, size_t rows)
{
    size_t nf = q->nf;
    for (size_t i = 0; i < rows; i += 2) {
        const double *a = q->strip + i * nf, *b = i + 1 < rows ? a + nf : NULL;
        for (size_t j = 0; j < nf; j++) {
            q->line[2 * j] = a[j];
            q->line[2 * j + 1] = b ? b[j] : 0;
        }
        smp_fft_exec(q->plan, q->line, -1, q->work);
        double *ta = q->t + 2 * (r0 + i) * q->nu, *tb = ta + 2 * q->nu;
        for (size_t u = 0; u < q->nu; u++) {
            const double *z = q->line + 2 * (u % nf), *w = q->line + 2 * ((nf - u % nf) % nf);
            ta[2 * u] = 0.5 * (z[0] + w[0]);
            ta[2 * u + 1] = 0.5 * (z[1] - w[1]);
            if (b) {
                tb[2 * u] = 0.5 * (z[1] + w[1]);
                tb[2 * u + 1] = -0.5 * (z[0] - w[0]);
            }
        }
    }
}

static void spread_and_transform_rows(struct nufft2 *q)
{
    size_t nf = q->nf, span = STRIP + 2 * (size_t)q->m;
    for (size_t r0 = 0; r0 < nf; r0 += STRIP) {
        size_t rows = nf - r0 < STRIP ? nf - r0 : STRIP;
        memset(q->strip, 0, rows * nf * sizeof *q->strip);
        /* every bucket row whose points reach the strip, each once */
        size_t nb = span >= nf ? nf : rows + 2 * (size_t)q->m;
        size_t b0 = span >= nf ? 0 : (r0 + nf - (size_t)q->m) % nf;
        for (size_t bi = 0; bi < nb; bi++) {
            size_t b = (b0 + bi) % nf;
            for (size_t o = q->first[b]; o < q->first[b + 1]; o++)
                spread_point(q, q->order[o], r0, rows);
        }
        row_transforms(q, r0, rows);
    }
}

/* The Gaussian's deconvolution for mode k, with the 1/nf of F_tau. */
static double deconv(const struct nufft2 *q, long k)
{
    return sqrt(SPX_TWO_PI / 2 / q->tau) * smpi_exp((double)k * (double)k * q->tau) / (double)q->nf;
}

static void emit(const struct nufft2 *q, double *power, long u, long v, double val)
{
    long a = (long)q->c + u, b = (long)q->c + v;
    if (a >= 0 && a < (long)q->res && b >= 0 && b < (long)q->res)
        power[(size_t)b * q->res + (size_t)a] += val;
}

/* Column transforms of modes u, COLS at a time, deconvolution, power at (u, v) and (-u, -v). */
static void column_transforms(struct nufft2 *q, const double *dk, double *power)
{
    size_t nf = q->nf;
    long c = (long)q->c;
    for (size_t u0 = 0; u0 < q->nu; u0 += COLS) {
        size_t nc = q->nu - u0 < COLS ? q->nu - u0 : COLS;
        for (size_t r = 0; r < nf; r++)
            for (size_t j = 0; j < nc; j++) {
                q->line[2 * (j * nf + r)] = q->t[2 * (r * q->nu + u0 + j)];
                q->line[2 * (j * nf + r) + 1] = q->t[2 * (r * q->nu + u0 + j) + 1];
            }
        for (size_t j = 0; j < nc; j++) {
            size_t u = u0 + j;
            double *line = q->line + 2 * j * nf;
            smp_fft_exec(q->plan, line, -1, q->work);
            for (long v = -c; v <= c; v++) {
                const double *z = line + 2 * (size_t)((v % (long)nf + (long)nf) % (long)nf);
                double f = dk[u] * dk[labs(v)];
                double pw = f * f * (z[0] * z[0] + z[1] * z[1]) / (double)q->n;
                emit(q, power, (long)u, v, pw);
                if (u)
                    emit(q, power, -(long)u, -v, pw);
            }
        }
    }
}

int smp_periodogram2_nufft(const double *pts, size_t n, unsigned d, unsigned dx, unsigned dy,
                           const struct smp_spectrum_window *w, double tol, double *power)
{
    if (!pts || !power || n == 0 || d == 0 || dx >= d || dy >= d || !smpi_window_ok(w) ||
        !(tol >= 1e-13 && tol <= 1e-2))
        return SMP_EINVAL;
    struct nufft2 q;
    int rc = nufft2_init(&q, w->res, tol, n);
    if (rc == SMP_OK) {
        nufft2_points(&q, pts, d, dx, dy, w->step);
        spread_and_transform_rows(&q);
        double *dk = malloc(q.nu * sizeof *dk);
        if (dk) {
            for (size_t k = 0; k < q.nu; k++)
                dk[k] = deconv(&q, (long)k);
            column_transforms(&q, dk, power);
        }
        rc = dk ? SMP_OK : SMP_ENOMEM;
        free(dk);
    }
    nufft2_free(&q);
    return rc;
}
