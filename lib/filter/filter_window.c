/* Windows for the truncated sinc and cosc (Harris, "On the use of windows
 * for harmonic analysis with the discrete Fourier transform", Proc. IEEE
 * 1978), on a/r.  Each is written in S = cos(pi a / 2r) = sin(pi (r - a)/2r),
 * whose argument is exact near the radius, so the windows that vanish there
 * keep their relative accuracy:  Hann = S^2; Blackman 0.42 + 0.5 cos + 0.08
 * cos 2 = S^2 (0.36 + 0.64 S^2) (the constants sum to zero in decimal). */
#include "filter/filter_impl.h"

#include <string.h>

smpi_ld smpi_bessel_i0(smpi_ld x)
{
    /* I0(x) = sum_k (x^2/4)^k / (k!)^2: positive terms, no cancellation. */
    smpi_ld y = 0.25L * x * x, term = 1.0L, sum = 1.0L;
    for (int k = 1; k < 1000 && term > sum * 0x1p-66L; k++) {
        term *= y / ((smpi_ld)k * k);
        sum += term;
    }
    return sum;
}

static smpi_ld half_cos(double r, double a)
{
    return sinl(SMP_PI_L * ((smpi_ld)r - a) / (2.0L * r));
}

/* Blackman-Harris, 4 terms a0..a3 = 0.35875 0.48829 0.14128 0.01168:
 * a0 + a1 cos(pi a/r) + a2 cos(2 pi a/r) + a3 cos(3 pi a/r) is a cubic P in
 * c = cos(pi a/r); expanded about c = -1 in d = 1 + c = 2 S^2 every
 * coefficient is positive (P(-1), P'(-1), P''(-1)/2, P'''/6, worked in exact
 * decimals), so nothing cancels near the radius, where P = 6e-5. */
smpi_ld smpi_blackman_harris_window(double r, double a)
{
    smpi_ld s = half_cos(r, a), d = 2.0L * s * s;
    return 0.00006L + d * (0.02829L + d * (0.1424L + d * 0.04672L));
}

smpi_ld smpi_window_eval(const struct smp_filter *f, double a)
{
    double r = f->p.radius;
    smpi_ld s;
    switch (f->p.window) {
    case SMP_WINDOW_HANN:
        s = half_cos(r, a);
        return s * s;
    case SMP_WINDOW_BLACKMAN:
        s = half_cos(r, a);
        s *= s;
        return s * (0.36L + 0.64L * s);
    case SMP_WINDOW_KAISER:
        /* I0(alpha sqrt(1 - (a/r)^2)) / I0(alpha), with 1 - (a/r)^2 as
         * (r - a)(r + a) / r^2, exact-argument at the radius. */
        return smpi_bessel_i0(f->p.alpha * sqrtl(((smpi_ld)r - a) * ((smpi_ld)r + a)) / r) /
               smpi_bessel_i0(f->p.alpha);
    case SMP_WINDOW_BLACKMAN_HARRIS:
        return smpi_blackman_harris_window(r, a);
    default:
        return 1.0L;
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
