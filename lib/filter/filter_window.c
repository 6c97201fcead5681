/* Windows for the truncated sinc and cosc (Harris, "On the use of windows
 * for harmonic analysis with the discrete Fourier transform", Proc. IEEE
 * 1978), on a/r.  Each is written in S = cos(pi a / 2r) = sin(pi (r - a)/2r),
 * whose argument is exact near the radius, so the windows that vanish there
 * keep their relative accuracy:  Hann = S^2; Blackman 0.42 + 0.5 cos + 0.08
 * cos 2 = S^2 (0.36 + 0.64 S^2) (the constants sum to zero in decimal). */
#include "filter/filter_impl.h"

#include <string.h>

/* I0(z) from y = z^2/4 given as yh + yl, in double-double (Kaiser's window,
 * whose argument is formed without its square root). */
static double bessel_i0_y(double yh, double yl)
{
    double th = 1.0, tl = 0.0, sh = 1.0, sl = 0.0;
    for (int k = 1; k < 1000 && th > sh * 0x1p-106; k++) {
        double e, p = smpi_mul_exact(th, yh, &e);
        e += th * yl + tl * yh;
        double kk = (double)k * k, q = (p + e) / kk, pe, pq = smpi_mul_exact(q, kk, &pe);
        double ql = (((p - pq) - pe) + e) / kk;
        th = smpi_add_exact(q, ql, &tl);
        double se, s = smpi_add_exact(sh, th, &se);
        sh = smpi_add_exact(s, se + (sl + tl), &sl);
    }
    return sh + sl;
}

/* S^2 = sin^2(pi (r - a) / 2r) as hi + *lo: r - a exact as a
 * double-double (Knuth) and its quotient by 2r too (the argument rounded
 * once would cost up to 8 ulp of the Blackman-Harris window: r - a is
 * inexact below a = r/2), S to 2^-60 and its square by Dekker. */
static double half_cos_squared(double r, double a, double *lo)
{
    double xl, xh = smpi_add_exact(r, -a, &xl), d = 2.0 * r;
    double qh = xh / d, pe, p = smpi_mul_exact(qh, d, &pe);
    double ql = (((xh - p) - pe) + xl) / d, sl, s = smpi_sinpi_half(qh, ql, &sl);
    double e, s2 = smpi_mul_exact(s, s, &e);
    e += 2.0 * s * sl;
    return smpi_add_exact(s2, e, lo);
}

/* c + x y for double-doubles x = xh + xl, y = yh + yl, c = ch + cl, as
 * hi + *lo (one step of a Horner scheme in double-double). */
static double dd_fma(double ch, double cl, double xh, double xl, double yh, double yl, double *lo)
{
    double e, p = smpi_mul_exact(xh, yh, &e);
    e += xh * yl + xl * yh;
    double f, s = smpi_add_exact(ch, p, &f);
    return smpi_add_exact(s, f + (e + cl), lo);
}

/* Blackman-Harris, 4 terms a0..a3 = 0.35875 0.48829 0.14128 0.01168:
 * a0 + a1 cos(pi a/r) + a2 cos(2 pi a/r) + a3 cos(3 pi a/r) is a cubic P in
 * c = cos(pi a/r); expanded about c = -1 in d = 1 + c = 2 S^2 every
 * coefficient is positive (P(-1), P'(-1), P''(-1)/2, P'''/6, worked in exact
 * decimals), so nothing cancels near the radius, where P = 6e-5.  In
 * double-double throughout (the decimal constants as hi + lo, from mpmath):
 * the constants rounded once each would be 3 ulp of P already. */
double smpi_blackman_harris_window(double r, double a)
{
    double dl, d = half_cos_squared(r, a, &dl);
    d *= 2.0;
    dl *= 2.0;
    double l, h = dd_fma(0.1424, 1.1990408665951691e-18, d, dl, 0.04672, 2.3581137043038323e-18, &l);
    h = dd_fma(0.02829, 8.248957072964913e-19, d, dl, h, l, &l);
    h = dd_fma(6e-05, -1.5200514458246772e-21, d, dl, h, l, &l);
    return h + l;
}

double smpi_window_eval(const struct smp_filter *f, double a)
{
    double r = f->p.radius, s, sl, h, l;
    switch (f->p.window) {
    case SMP_WINDOW_HANN:
        s = half_cos_squared(r, a, &sl);
        return s + sl;
    case SMP_WINDOW_BLACKMAN:
        /* S^2 (0.36 + 0.64 S^2), the decimals as hi + lo */
        s = half_cos_squared(r, a, &sl);
        h = dd_fma(0.36, 1.3322676295501878e-17, 0.64, -1.3322676295501878e-17, s, sl, &l);
        h = dd_fma(0.0, 0.0, s, sl, h, l, &l);
        return h + l;
    case SMP_WINDOW_KAISER: {
        /* I0(alpha sqrt(1 - (a/r)^2)) / I0(alpha) from y = alpha^2 (r - a)
         * (r + a) / 4r^2 in double-double: exact-argument at the radius, no
         * square root. */
        double e1, d1 = smpi_add_exact(r, -a, &e1), e2, d2 = smpi_add_exact(r, a, &e2);
        double pe, p = smpi_mul_exact(d1, d2, &pe);
        pe += d1 * e2 + e1 * d2;
        double al = f->p.alpha, ae, a2 = smpi_mul_exact(al, al, &ae);
        if (r < 0x1p-400)   /* (2r)^2 would underflow: in units of r, rounded */
            return bessel_i0_y(0.25 * a2 * ((r - a) / r) * ((r + a) / r), 0.0) / bessel_i0_y(0.25 * a2, 0.25 * ae);
        double qe, q = smpi_mul_exact(p, a2, &qe);
        qe += pe * a2 + p * ae;
        double r2e, r2 = smpi_mul_exact(2.0 * r, 2.0 * r, &r2e);
        double yh = q / r2, ye, yq = smpi_mul_exact(yh, r2, &ye);
        double yl = (((q - yq) - ye) + qe - yh * r2e) / r2;
        return bessel_i0_y(yh, yl) / bessel_i0_y(0.25 * a2, 0.25 * ae);
    }
    case SMP_WINDOW_BLACKMAN_HARRIS:
        return smpi_blackman_harris_window(r, a);
    default:
        return 1.0;
    }
}
static const char *const window_names[SMP_WINDOW_COUNT] = {
    "none", "hann", "blackman", "kaiser", "blackman-harris",
};

const char *smp_window_name(enum smp_window w)
{
    return (unsigned)w < SMP_WINDOW_COUNT ? window_names[w] : NULL;
}

int smp_window_from_name(const char *name)
{
    for (int k = 0; name && k < SMP_WINDOW_COUNT; k++)
        if (!strcmp(name, window_names[k]))
            return k;
    return -1;
}
