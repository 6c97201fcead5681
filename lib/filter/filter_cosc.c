/* The derivative kernel of the lecture notes, cosc(x) = sinc'(x) =
 * cos(pi x)/x - sin(pi x)/(pi x^2), odd, truncated or windowed like sinc.
 * The two terms cancel catastrophically as x -> 0 (both ~1/x, the sum ~x),
 * so below pi|x| = 2 it is the series
 *   cosc(x) = pi sum_{k>=1} (-1)^k 2k z^(2k-1) / (2k+1)!,  z = pi x,
 * (from the series of z cos z - sin z, term by term), and above it the
 * direct form with the exactly reduced sinpi/cospi. */
#include "filter/filter_impl.h"

static smpi_ld cosc_series(smpi_ld z)
{
    /* term_k = (-1)^k 2k z^(2k-1)/(2k+1)!, summed smallest first. */
    smpi_ld terms[24], z2 = z * z, p = z / 6.0L;   /* z^(2k-1)/(2k+1)! at k = 1 */
    int n = 0;
    for (int k = 1; k < 24; k++) {
        terms[n++] = (k & 1 ? -2.0L : 2.0L) * k * p;
        if (p <= 0x1p-70L * z)
            break;
        p *= z2 / ((2.0L * k + 2.0L) * (2.0L * k + 3.0L));
    }
    smpi_ld s = 0.0L;
    while (n > 0)
        s += terms[--n];
    return SMP_PI_L * s;
}

static smpi_ld cosc_value(double a)
{
    smpi_ld z = SMP_PI_L * a;
    if (z < 2.0L)
        return cosc_series(z);
    return (z * smpi_cospi(a) - smpi_sinpi(a)) / (z * a);
}

static double cosc_eval(const struct smp_filter *f, double a)
{
    return (double)(cosc_value(a) * smpi_window_eval(f, a));
}

const struct smpi_filter_family smpi_filter_cosc = {
    .name = "cosc", .defaults = { .kind = SMP_FILTER_COSC, .radius = 3.0, .window = SMP_WINDOW_NONE, .alpha = 4.0 },
    .eval = cosc_eval, .odd = 1, .negative_lobes = 1,
};
