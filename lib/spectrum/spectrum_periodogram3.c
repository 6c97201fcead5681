/* The exact 3-D periodogram, one plane of the third frequency w >= 0 at a
 * time, as the same panel product as in 2-D: rows are cos/sin(2 pi u x_k),
 * u >= 0; columns the real and imaginary parts of
 * B_k(v) = exp(-2 pi i (v y_k + w z_k)) for every v.  With the sums
 * Cr, Ci, Sr, Si of the four products,
 *     S(u, v, w) = (Cr + Si) + i (Ci - Sr),  S(-u, v, w) = (Cr - Si) + i (Ci + Sr),
 * and P(-u,-v,-w) = P(u,v,w) gives the planes w < 0. */
#include <stdlib.h>
#include <string.h>

#include "spectrum/spectrum_impl.h"

struct pgram3 {
    unsigned res, c;
    size_t nu, nv;          /* u in [0, c]; v in [-c, c] */
    size_t px, py, ld;      /* row panels, column panels, columns of g */
    double *xt, *yt, *g, *cb, *sb;
};

static void pgram3_free(struct pgram3 *p)
{
    free(p->xt);
    free(p->yt);
    free(p->g);
    free(p->cb);
    free(p->sb);
}

static int pgram3_init(struct pgram3 *p, unsigned res)
{
    memset(p, 0, sizeof *p);
    p->res = res;
    p->c = res / 2;
    p->nu = (size_t)p->c + 1;
    p->nv = 2 * (size_t)p->c + 1;
    p->px = (p->nu + 2) / 3;
    p->py = (p->nv + 3) / 4;
    p->ld = p->py * SPX_NR;
    p->xt = calloc(p->px * SPX_KC * SPX_MR, sizeof *p->xt);
    p->yt = calloc(p->py * SPX_KC * SPX_NR, sizeof *p->yt);
    p->g = malloc(p->px * SPX_MR * p->ld * sizeof *p->g);
    p->cb = malloc(p->nu * sizeof *p->cb);
    p->sb = malloc(p->nu * sizeof *p->sb);
    if (!p->xt || !p->yt || !p->g || !p->cb || !p->sb) {
        pgram3_free(p);
        return SMP_ENOMEM;
    }
    return SMP_OK;
}

/* Tables of one point (chunk-local index k) for the plane w. */
static void pgram3_point(struct pgram3 *p, const double *x, const unsigned dims[3], double step,
                         unsigned w, size_t k)
{
    smpi_phasor_run(x[dims[0]], step, 0, (unsigned)p->nu, p->cb, p->sb, 1);
    for (size_t u = 0; u < p->nu; u++) {
        double *row = p->xt + ((u / 3) * SPX_KC + k) * SPX_MR + 2 * (u % 3);
        row[0] = p->cb[u];
        row[1] = p->sb[u];
    }
    double cz, sz;
    smpi_sincos_turns((double)w * step, x[dims[2]], &cz, &sz);
    smpi_phasor_run(x[dims[1]], step, 0, (unsigned)p->nu, p->cb, p->sb, 1);
    for (size_t iv = 0; iv < p->nv; iv++) {
        long v = (long)iv - (long)p->c;
        size_t av = (size_t)(v < 0 ? -v : v);
        double br = p->cb[av], bi = v < 0 ? p->sb[av] : -p->sb[av];
        double *col = p->yt + ((iv / 4) * SPX_KC + k) * SPX_NR + 2 * (iv % 4);
        col[0] = br * cz + bi * sz;    /* (br + i bi)(cz - i sz) */
        col[1] = bi * cz - br * sz;
    }
}

static void add3(const struct pgram3 *p, double *power, long u, long v, long w, double val)
{
    long c = (long)p->c, r = (long)p->res;
    long a = c + u, b = c + v, e = c + w;
    if (a >= 0 && a < r && b >= 0 && b < r && e >= 0 && e < r)
        power[((size_t)e * p->res + (size_t)b) * p->res + (size_t)a] += val;
}

static void pgram3_emit(const struct pgram3 *p, double *power, size_t n, long w)
{
    for (size_t u = 0; u < p->nu; u++) {
        const double *gc = p->g + (u / 3) * SPX_MR * p->ld + 2 * (u % 3) * p->ld, *gs = gc + p->ld;
        for (size_t iv = 0; iv < p->nv; iv++) {
            size_t col = iv / 4 * SPX_NR + 2 * (iv % 4);
            double cr = gc[col], ci = gc[col + 1], sr = gs[col], si = gs[col + 1];
            double pp = ((cr + si) * (cr + si) + (ci - sr) * (ci - sr)) / (double)n;
            double pm = ((cr - si) * (cr - si) + (ci + sr) * (ci + sr)) / (double)n;
            long lu = (long)u, v = (long)iv - (long)p->c;
            add3(p, power, lu, v, w, pp);
            if (u)
                add3(p, power, -lu, v, w, pm);
            if (w) {
                add3(p, power, -lu, -v, -w, pp);
                if (u)
                    add3(p, power, lu, -v, -w, pm);
            }
        }
    }
}

static void pgram3_plane(struct pgram3 *p, const double *pts, size_t n, unsigned d,
                         const unsigned dims[3], double step, unsigned w)
{
    memset(p->g, 0, p->px * SPX_MR * p->ld * sizeof *p->g);
    for (size_t k0 = 0; k0 < n; k0 += SPX_KC) {
        size_t kc = n - k0 < SPX_KC ? n - k0 : SPX_KC;
        for (size_t k = 0; k < kc; k++)
            pgram3_point(p, pts + (k0 + k) * d, dims, step, w, k);
        for (size_t q = 0; q < p->py; q++)
            for (size_t i = 0; i < p->px; i++)
                smpi_panel_product(kc, p->xt + i * SPX_KC * SPX_MR, p->yt + q * SPX_KC * SPX_NR,
                                  p->g + i * SPX_MR * p->ld + q * SPX_NR, p->ld);
    }
}

int smp_periodogram3(const double *pts, size_t n, unsigned d, const unsigned dims[3],
                     const struct smp_spectrum_window *w, unsigned band, unsigned nbands,
                     double *power)
{
    if (!pts || !power || !dims || n == 0 || d == 0 || dims[0] >= d || dims[1] >= d ||
        dims[2] >= d || !smpi_window_ok(w) || nbands == 0 || band >= nbands)
        return SMP_EINVAL;
    struct pgram3 p;
    int rc = pgram3_init(&p, w->res);
    if (rc != SMP_OK)
        return rc;
    size_t w0 = p.nu * band / nbands, w1 = p.nu * (band + 1) / nbands;
    for (size_t pw = w0; pw < w1; pw++) {
        pgram3_plane(&p, pts, n, d, dims, w->step, (unsigned)pw);
        pgram3_emit(&p, power, n, (long)pw);
    }
    pgram3_free(&p);
    return SMP_OK;
}
