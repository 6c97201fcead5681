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

/* q / (2 s^2) for q = qh + ql, as hi + *lo (2 s^2 formed exactly). */
static double over_2s2(double qh, double ql, double s, double *lo)
{
    double de, d = smpi_mul_exact(s, s, &de);
    d *= 2.0;
    de *= 2.0;
    double h = qh / d, pe, p = smpi_mul_exact(h, d, &pe);
    *lo = ((((qh - p) - pe) + ql) - h * de) / d;
    return h;
}

static double gaussian_eval(const struct smp_filter *f, double a)
{
    double r = f->p.radius, s = f->p.sigma;
    /* exp(-a^2/2s^2) - exp(-r^2/2s^2) as -exp(-a^2/2s^2) expm1(-(r - a)(r + a)
     * / 2s^2): no cancellation near the radius, and, the larger exponential
     * factored out, neither overflow nor 0 * inf once r^2/2s^2 exceeds the
     * exponent range (r = 100, s = 0.5).  (Found by both
     * tests/fuzz/fuzz_filter_spec.c and tests/test_stress_filters.c.)  Both
     * arguments in double-double: an exponent of 4 rounded once would be
     * 4 ulp of the result already. */
    if (s < 0x1p-450) {   /* 2 s^2 would be subnormal or 0: in units of s */
        double t = a / s, u = (r - a) / s, v = (r + a) / s;
        return -smpi_exp(-0.5 * t * t) * smpi_expm1(-0.5 * u * v);
    }
    double ae, a2 = smpi_mul_exact(a, a, &ae), al, ah = over_2s2(a2, ae, s, &al);
    double e1, d1 = smpi_add_exact(r, -a, &e1), e2, d2 = smpi_add_exact(r, a, &e2);
    double pe, p = smpi_mul_exact(d1, d2, &pe);
    pe += d1 * e2 + e1 * d2;
    double bl, bh = over_2s2(p, pe, s, &bl);
    return -smpi_exp_dd(-ah, -al) * smpi_expm1_dd(-bh, -bl);
}

/* int_{-r}^{r} = s sqrt(2 pi) erf(r / (s sqrt 2)) - 2 r E (erf within 3 ulp,
 * lib/core/elementary.h). */
static double gaussian_integral(const struct smp_filter *f)
{
    double s = f->p.sigma, r = f->p.radius;
    double e, r2 = smpi_mul_exact(r, r, &e), lo, hi = over_2s2(r2, e, s, &lo);
    return s * 2.5066282746310007 * smpi_erf(r / s * 0.7071067811865476) - 2.0 * r * smpi_exp_dd(-hi, -lo);
}

const struct smpi_filter_family smpi_filter_gaussian = {
    .name = "gaussian", .defaults = { .kind = SMP_FILTER_GAUSSIAN, .radius = 1.5, .sigma = 0.5 },
    .prepare = gaussian_prepare,
    .eval = gaussian_eval, .integral = gaussian_integral,
};
