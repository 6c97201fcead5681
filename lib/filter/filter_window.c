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

/* sin(pi (r - a) / 2r), r - a exact as a double-double (Knuth) and its
 * quotient by 2r too: the argument rounded once would cost up to 8 ulp of
 * the Blackman-Harris window (r - a is inexact below a = r/2). */
static double half_cos(double r, double a)
{
    double xl, xh = smpi_add_exact(r, -a, &xl), d = 2.0 * r;
    double qh = xh / d, pe, p = smpi_mul_exact(qh, d, &pe);
    double ql = (((xh - p) - pe) + xl) / d, lo;
    return smpi_sinpi_half(qh, ql, &lo);
}

/* Blackman-Harris, 4 terms a0..a3 = 0.35875 0.48829 0.14128 0.01168:
 * a0 + a1 cos(pi a/r) + a2 cos(2 pi a/r) + a3 cos(3 pi a/r) is a cubic P in
 * c = cos(pi a/r); expanded about c = -1 in d = 1 + c = 2 S^2 every
 * coefficient is positive (P(-1), P'(-1), P''(-1)/2, P'''/6, worked in exact
 * decimals), so nothing cancels near the radius, where P = 6e-5.  S^2 is
 * kept exact (Dekker) and the last step of the Horner scheme compensated. */
double smpi_blackman_harris_window(double r, double a)
{
    double s = half_cos(r, a), e, s2 = smpi_mul_exact(s, s, &e);
    double d = 2.0 * s2, dl = 2.0 * e;
    double inner = 0.1424 + d * 0.04672;
    double q = 0.02829 + d * inner;
    double ph, pl = 0.0;
    ph = smpi_mul_exact(d, q, &pl);
    pl += dl * q;
    double t, v = smpi_add_exact(0.00006, ph, &t);
    return v + (t + pl);
}

double smpi_window_eval(const struct smp_filter *f, double a)
{
    double r = f->p.radius, s;
    switch (f->p.window) {
    case SMP_WINDOW_HANN:
        s = half_cos(r, a);
        return s * s;
    case SMP_WINDOW_BLACKMAN:
        s = half_cos(r, a);
        s *= s;
        return s * (0.36 + 0.64 * s);
    case SMP_WINDOW_KAISER: {
        /* I0(alpha sqrt(1 - (a/r)^2)) / I0(alpha) from y = alpha^2 (r - a)
         * (r + a) / 4r^2 in double-double: exact-argument at the radius, no
         * square root. */
        double e1, d1 = smpi_add_exact(r, -a, &e1), e2, d2 = smpi_add_exact(r, a, &e2);
        double pe, p = smpi_mul_exact(d1, d2, &pe);
        pe += d1 * e2 + e1 * d2;
        double al = f->p.alpha, ae, a2 = smpi_mul_exact(al, al, &ae);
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
