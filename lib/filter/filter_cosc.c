/* The derivative kernel of the lecture notes, cosc(x) = sinc'(x) =
 * cos(pi x)/x - sin(pi x)/(pi x^2), odd, truncated or windowed like sinc.
 * The two terms cancel catastrophically as x -> 0 (both ~1/x, the sum ~x),
 * so below pi|x| = 2 it is the series
 *   cosc(x) = pi sum_{k>=1} (-1)^k 2k z^(2k-1) / (2k+1)!,  z = pi x,
 * (from the series of z cos z - sin z, term by term), and above it the
 * direct form with the exactly reduced sinpi/cospi, both to 2^-60, and
 * z cos(pi x) in double-double. */
#include "filter/filter_impl.h"

/* pi sum_k (-1)^k 2k z^(2k-1)/(2k+1)! = -pi^2 a (1/3 - sum_{k>=2} ...):
 * written in a, z = pi a, the first term pi^2 a / 3 in double-double. */
static double cosc_series(double a)
{
    double zl, z = smpi_pi_times(a, &zl), z2 = z * z;
    /* terms k >= 2, smallest first: (-1)^k 2k z^(2k-2)/(2k+1)! (over pi z) */
    double terms[24], p = z2 / 120.0;   /* z^(2k-2)/(2k+1)! at k = 2 */
    int n = 0;
    for (int k = 2; k < 24; k++) {
        terms[n++] = (k & 1 ? -2.0 : 2.0) * k * p;
        if (p <= 0x1p-60)
            break;
        p *= z2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    }
    double s = 0.0;
    while (n > 0)
        s += terms[--n];
    /* pi z (-1/3 + s): -pi z / 3 with pi z exact to double-double */
    double e1, pz = smpi_mul_exact(3.141592653589793, z, &e1);
    e1 += 3.141592653589793 * zl + 1.2246467991473532e-16 * z;
    double lead = -pz / 3.0, le, lp = smpi_mul_exact(lead, 3.0, &le);
    double lead_lo = ((-pz - lp) - le - e1) / 3.0;
    return lead + (lead_lo + pz * s);
}

static double cosc_value(double a)
{
    if (SMP_PI * a < 2.0)
        return cosc_series(a);
    /* z cos(pi a) - sin(pi a) from sin and cos to 2^-60 and the product in
     * double-double: near the zeros of cosc the two cancel, by a factor of
     * 100 at 1e-3 from one. */
    double zl, z = smpi_pi_times(a, &zl), cl, c = smpi_cospi2(a, &cl), sl, s = smpi_sinpi2(a, &sl);
    double e, p = smpi_mul_exact(z, c, &e);
    e += zl * c + z * cl;
    double t, n = smpi_add_exact(p, -s, &t);
    n += t + (e - sl);
    double de, d = smpi_mul_exact(z, a, &de);
    de += zl * a;
    double v = n / d;
    return v - v * (de / d);
}

static double cosc_eval(const struct smp_filter *f, double a)
{
    return cosc_value(a) * smpi_window_eval(f, a);
}

const struct smpi_filter_family smpi_filter_cosc = {
    .name = "cosc", .defaults = { .kind = SMP_FILTER_COSC, .radius = 3.0, .window = SMP_WINDOW_NONE, .alpha = 4.0 },
    .eval = cosc_eval, .odd = 1, .negative_lobes = 1,
};
