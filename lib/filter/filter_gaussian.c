/* The Gaussian filter, pbrt style: exp(-x^2/2s^2) - exp(-r^2/2s^2), so that
 * it reaches zero at the radius (PBRT 7.8.1; pbrt-v4 GaussianFilter).
 * Written as -exp(-x^2/2s^2) expm1(-(r - |x|)(r + |x|) / 2s^2): the
 * difference of two exponentials near the radius becomes an expm1 of an
 * exactly formed small argument, and nothing cancels; neither factor
 * overflows, whatever r / s. */
#include "filter/filter_impl.h"

static int gaussian_prepare(struct smp_filter *f)
{
    return smpi_filter_scale_ok(f->p.sigma) ? SMP_OK : SMP_EINVAL;
}

static double gaussian_eval(const struct smp_filter *f, double a)
{
    smpi_ld r = f->p.radius, s2 = 2.0L * f->p.sigma * f->p.sigma;
    /* exp(-a^2/2s^2) - exp(-r^2/2s^2) as -exp(-a^2/2s^2) expm1(-(r - a)(r + a)
     * / 2s^2): no cancellation near the radius, and, the larger exponential
     * factored out, neither overflow nor 0 * inf once r^2/2s^2 exceeds the
     * exponent range (r = 100, s = 0.5).  (Found by both
     * tests/fuzz/fuzz_filter_spec.c and tests/test_stress_filters.c.) */
    return (double)(-expl(-(smpi_ld)a * a / s2) * expm1l(-(r - a) * (r + a) / s2));
}

/* int_{-r}^{r} = s sqrt(2 pi) erf(r / (s sqrt 2)) - 2 r E. */
static double gaussian_integral(const struct smp_filter *f)
{
    smpi_ld s = f->p.sigma, r = f->p.radius;
    return (double)(s * sqrtl(2.0L * SMP_PI_L) * erfl(r / (s * 1.414213562373095048801688724209698L)) -
                    2.0L * r * expl(-r * r / (2.0L * s * s)));
}

const struct smpi_filter_family smpi_filter_gaussian = {
    .name = "gaussian", .defaults = { .kind = SMP_FILTER_GAUSSIAN, .radius = 1.5, .sigma = 0.5 },
    .prepare = gaussian_prepare,
    .eval = gaussian_eval, .integral = gaussian_integral,
};
