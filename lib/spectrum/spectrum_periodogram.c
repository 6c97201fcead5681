/* Exact periodograms of point sets in 1 and 2 dimensions,
 *     P(f) = |sum_k exp(-2 pi i f . x_k)|^2 / N
 * (the power spectrum of the seed's section on Fourier analysis of samplers;
 * Ulichney 1987, Heck, Schloemer & Deussen 2013), at the frequencies of a
 * square window, with positions used exactly as given.
 *
 * 2-D: only u, v >= 0 are summed.  With C, S the cosines and sines of
 * 2 pi u x_k and C', S' those of 2 pi v y_k, the four real sums CC', SS',
 * CS', SC' give both S(u,v) = (CC'-SS') - i(CS'+SC') and
 * S(u,-v) = (CC'+SS') + i(CS'-SC'); P(-u,-v) = P(u,v) for real positions.
 * So the window costs N (res/2)^2 * 4 multiply-adds, done as one matrix
 * product of phasor tables (spectrum_kernel.c). */
#include <stdlib.h>
#include <string.h>

#include "spectrum/spectrum_impl.h"

/* The state of one band of a 2-D periodogram. */
struct pgram2 {
    unsigned res, c;        /* window size; c = res/2, the largest index offset */
    size_t nu;              /* frequency indices 0 .. c */
    size_t px0, px1, py;    /* x panels of the band [px0, px1); y panels */
    size_t ld;              /* columns of g: py * NR */
    double *xt, *yt, *g;    /* x and y phasor panels of a chunk; the product */
    double *cbuf, *sbuf;    /* one point's phasor run */
};

static void pgram2_free(struct pgram2 *p)
{
    free(p->xt);
    free(p->yt);
    free(p->g);
    free(p->cbuf);
    free(p->sbuf);
}

static int pgram2_init(struct pgram2 *p, unsigned res, unsigned band, unsigned nbands)
{
    memset(p, 0, sizeof *p);
    p->res = res;
    p->c = res / 2;
    p->nu = (size_t)p->c + 1;
    size_t pxn = (p->nu + 2) / 3;   /* 3 frequencies (cos, sin) a row panel */
    p->px0 = pxn * band / nbands;
    p->px1 = pxn * (band + 1) / nbands;
    p->py = (p->nu + 3) / 4;        /* 4 frequencies (cos, sin) a column panel */
    p->ld = p->py * SPX_NR;
    size_t nx = p->px1 - p->px0;
    p->xt = calloc(nx * SPX_KC * SPX_MR + 1, sizeof *p->xt);
    p->yt = calloc(p->py * SPX_KC * SPX_NR, sizeof *p->yt);
    p->g = calloc(nx * SPX_MR * p->ld + 1, sizeof *p->g);
    p->cbuf = malloc(p->nu * sizeof *p->cbuf);
    p->sbuf = malloc(p->nu * sizeof *p->sbuf);
    if (!p->xt || !p->yt || !p->g || !p->cbuf || !p->sbuf) {
        pgram2_free(p);
        return SMP_ENOMEM;
    }
    return SMP_OK;
}

/* Phasors of coordinate x of point k (chunk-local) for frequency indices
 * [i0, i1), written as (cos, sin) pairs into panels of `per` frequencies. */
static void fill_panels(struct pgram2 *p, double *tab, size_t per, double x, double step,
                        size_t k, size_t i0, size_t i1)
{
    if (i1 > p->nu)
        i1 = p->nu;
    if (i0 >= i1)
        return;
    smpi_phasor_run(x, step, (unsigned)i0, (unsigned)i1, p->cbuf, p->sbuf, 1);
    size_t width = 2 * per;
    for (size_t i = 0; i < i1 - i0; i++) {
        double *row = tab + ((i / per) * SPX_KC + k) * width + 2 * (i % per);
        row[0] = p->cbuf[i];
        row[1] = p->sbuf[i];
    }
}

/* Adds one chunk of points (kc <= KC, starting at pts) to the product. */
static void pgram2_chunk(struct pgram2 *p, const double *pts, size_t kc, unsigned d,
                         unsigned dx, unsigned dy, double step)
{
    for (size_t k = 0; k < kc; k++) {
        fill_panels(p, p->xt, 3, pts[k * d + dx], step, k, 3 * p->px0, 3 * p->px1);
        fill_panels(p, p->yt, 4, pts[k * d + dy], step, k, 0, p->nu);
    }
    size_t nx = p->px1 - p->px0;
    for (size_t q = 0; q < p->py; q++)
        for (size_t i = 0; i < nx; i++)
            smpi_panel_product(kc, p->xt + i * SPX_KC * SPX_MR, p->yt + q * SPX_KC * SPX_NR,
                              p->g + i * SPX_MR * p->ld + q * SPX_NR, p->ld);
}

/* power at index offsets (du, dv) from DC, when inside the window. */
static void add_at(const struct pgram2 *p, double *power, long du, long dv, double val)
{
    long a = (long)p->c + du, b = (long)p->c + dv;
    if (a >= 0 && a < (long)p->res && b >= 0 && b < (long)p->res)
        power[(size_t)b * p->res + (size_t)a] += val;
}

/* From the four real sums of (u, v) >= 0 to the (up to) four distinct
 * frequencies (+-u, +-v). */
static void pgram2_emit(const struct pgram2 *p, double *power, size_t n)
{
    for (size_t u = 3 * p->px0; u < 3 * p->px1 && u < p->nu; u++) {
        const double *gc = p->g + (u - 3 * p->px0) / 3 * SPX_MR * p->ld + 2 * (u % 3) * p->ld;
        const double *gs = gc + p->ld;
        for (size_t v = 0; v < p->nu; v++) {
            size_t col = v / 4 * SPX_NR + 2 * (v % 4);
            double cc = gc[col], cs = gc[col + 1], sc = gs[col], ss = gs[col + 1];
            double pp = ((cc - ss) * (cc - ss) + (cs + sc) * (cs + sc)) / (double)n;
            double pm = ((cc + ss) * (cc + ss) + (cs - sc) * (cs - sc)) / (double)n;
            long lu = (long)u, lv = (long)v;
            add_at(p, power, lu, lv, pp);
            if (u && v)
                add_at(p, power, -lu, -lv, pp);
            if (v)
                add_at(p, power, lu, -lv, pm);
            if (u)
                add_at(p, power, -lu, lv, pm);
        }
    }
}

static int args_ok(const double *pts, size_t n, unsigned d, unsigned a, unsigned b,
                   const struct smp_spectrum_window *w, const double *power)
{
    return pts && power && n > 0 && d > 0 && a < d && b < d && smpi_window_ok(w);
}

int smp_periodogram2(const double *pts, size_t n, unsigned d, unsigned dx, unsigned dy,
                     const struct smp_spectrum_window *w, unsigned band, unsigned nbands,
                     double *power)
{
    if (!args_ok(pts, n, d, dx, dy, w, power) || nbands == 0 || band >= nbands)
        return SMP_EINVAL;
    struct pgram2 p;
    int rc = pgram2_init(&p, w->res, band, nbands);
    if (rc != SMP_OK)
        return rc;
    if (p.px1 > p.px0) {
        for (size_t k0 = 0; k0 < n; k0 += SPX_KC) {
            size_t kc = n - k0 < SPX_KC ? n - k0 : SPX_KC;
            pgram2_chunk(&p, pts + k0 * d, kc, d, dx, dy, w->step);
        }
        pgram2_emit(&p, power, n);
    }
    pgram2_free(&p);
    return SMP_OK;
}

int smp_periodogram1(const double *pts, size_t n, unsigned d, unsigned dim,
                     const struct smp_spectrum_window *w, double *power)
{
    if (!args_ok(pts, n, d, dim, dim, w, power))
        return SMP_EINVAL;
    unsigned c = w->res / 2;
    size_t nu = (size_t)c + 1;
    double *cs = calloc(4 * nu, sizeof *cs);
    if (!cs)
        return SMP_ENOMEM;
    double *sc = cs + nu, *cb = cs + 2 * nu, *sb = cs + 3 * nu;
    for (size_t k = 0; k < n; k++) {
        /* the real and imaginary parts of the sum, point by point in order */
        smpi_phasor_run(pts[k * d + dim], w->step, 0, c + 1, cb, sb, 1);
        for (size_t u = 0; u < nu; u++) {
            cs[u] += cb[u];
            sc[u] += sb[u];
        }
    }
    for (size_t u = 0; u < nu; u++) {
        double pw = (cs[u] * cs[u] + sc[u] * sc[u]) / (double)n;
        if (c + u < w->res)
            power[c + u] += pw;
        if (u)
            power[c - u] += pw;
    }
    free(cs);
    return SMP_OK;
}
