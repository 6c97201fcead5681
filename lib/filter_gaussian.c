/* The Gaussian filter, pbrt style: exp(-x^2/2s^2) - exp(-r^2/2s^2), so that
 * it reaches zero at the radius (PBRT 7.8.1; pbrt-v4 GaussianFilter).
 *
 * Written as E expm1(t), E = exp(-r^2/2s^2), t = (r^2 - x^2)/2s^2, with t and
 * the exponent of E carried as double-doubles (fma products): the difference
 * of two exponentials near the radius, and the large condition number of exp
 * at x = 0, then cost one rounding each instead of several ulps. */
#include "filter_impl.h"

static void gaussian_defaults(struct smp_filter *f)
{
    f->radius = 1.5;
    f->sigma = 0.5;
}

/* aux: r^2 as hi + lo, 2 s^2 as hi (and lo in aux[4]), E. */
static int gaussian_prepare(struct smp_filter *f)
{
    if (!(f->sigma > 0.0 && f->sigma < 1e6))
        return SMP_EINVAL;
    double r = f->radius, r2 = r * r, r2lo = fma(r, r, -r2);
    double s2 = 2.0 * f->sigma * f->sigma;
    /* Exponent of E as q + qlo, q = r^2 / 2 s^2 (the remainder by fma). */
    double q = r2 / s2, qlo = (fma(-q, s2, r2) + r2lo - fma(2.0 * f->sigma, f->sigma, -s2) * q) / s2;
    f->aux[0] = r2;
    f->aux[1] = r2lo;
    f->aux[2] = s2;
    f->aux[3] = exp(-q) * (1.0 - qlo);
    f->aux[4] = fma(2.0 * f->sigma, f->sigma, -s2);
    return SMP_OK;
}

static double gaussian_eval(const struct smp_filter *f, double a)
{
    double x2 = a * a, x2lo = fma(a, a, -x2);
    /* r^2 - x^2 as hi + lo (two-sum of the high parts). */
    double d = f->aux[0] - x2, bb = d - f->aux[0];
    double dlo = (f->aux[0] - (d - bb)) + (-x2 - bb) + f->aux[1] - x2lo;
    double s2 = f->aux[2], t = d / s2;
    double tlo = (fma(-t, s2, d) + dlo - t * f->aux[4]) / s2;
    double em = expm1(t);
    return f->aux[3] * (em + (em + 1.0) * tlo);
}

/* int_{-r}^{r} = s sqrt(2 pi) erf(r / (s sqrt 2)) - 2 r E. */
static double gaussian_integral(const struct smp_filter *f)
{
    double s = f->sigma, r = f->radius;
    return s * sqrt(2.0 * SMP_PI) * erf(r / (s * 1.41421356237309504880)) - 2.0 * r * f->aux[3];
}

const struct smp_filter_family smp_filter_gaussian = {
    .name = "gaussian", .defaults = gaussian_defaults, .prepare = gaussian_prepare,
    .eval = gaussian_eval, .integral = gaussian_integral,
};
