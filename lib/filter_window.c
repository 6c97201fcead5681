/* Windows for the truncated sinc and cosc (Harris, "On the use of windows
 * for harmonic analysis with the discrete Fourier transform", Proc. IEEE
 * 1978), on a/r.  Each is written in S = sin(pi (r - a) / 2r), which is
 * exact-argument near the radius, so the windows that vanish there keep their
 * relative accuracy:  Hann = cos^2(pi a/2r) = S^2; Blackman 0.42 + 0.5 cos +
 * 0.08 cos 2 = S^2 (0.36 + 0.64 S^2). */
#include "filter_impl.h"

#include <string.h>

double smp_bessel_i0(double x)
{
    /* I0(x) = sum_k (x^2/4)^k / (k!)^2: positive terms, no cancellation. */
    double y = 0.25 * x * x, term = 1.0, sum = 1.0;
    for (int k = 1; k < 500 && term > sum * 0x1p-60; k++) {
        term *= y / ((double)k * (double)k);
        sum += term;
    }
    return sum;
}

/* Blackman-Harris, 4 terms a0..a3 = 0.35875 0.48829 0.14128 0.01168:
 * a0 + a1 cos(pi a/r) + a2 cos(2 pi a/r) + a3 cos(3 pi a/r), expanded in
 * d = 1 + cos(pi a/r) = 2 S^2, where every coefficient is positive (worked in
 * exact decimals: P(-1), P'(-1), P''(-1)/2, P'''/6 of the cubic in cos). */
double smp_blackman_harris_window(double r, double a)
{
    double s = smp_sinpi((r - a) / (2.0 * r));
    double d = 2.0 * s * s;
    return 0.00006 + d * (0.02829 + d * (0.1424 + d * 0.04672));
}

double smp_window_eval(const struct smp_filter *f, double a)
{
    double r = f->radius, s;
    switch (f->window) {
    case SMP_WINDOW_HANN:
        s = smp_sinpi((r - a) / (2.0 * r));
        return s * s;
    case SMP_WINDOW_BLACKMAN:
        s = smp_sinpi((r - a) / (2.0 * r));
        s *= s;
        return s * (0.36 + 0.64 * s);
    case SMP_WINDOW_KAISER:
        /* I0(alpha sqrt(1 - (a/r)^2)) / I0(alpha), the root's argument as
         * (r - a)(r + a) / r^2 so that it vanishes exactly at the radius. */
        return smp_bessel_i0(f->alpha * sqrt((r - a) * (r + a)) / r) / f->aux[5];
    case SMP_WINDOW_BLACKMAN_HARRIS:
        return smp_blackman_harris_window(r, a);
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
