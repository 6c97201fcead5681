/* The 4-term Blackman-Harris window used as a kernel (Harris 1978, the
 * "minimum 4-sample" set; the filter of Cycles and others): a smooth,
 * positive, nearly Gaussian bump that is 6e-5 at the radius. */
#include "filter/filter_impl.h"

static double bh_eval(const struct smp_filter *f, double a)
{
    return smpi_blackman_harris_window(f->p.radius, a);
}

/* int_{-r}^{r} = 2 r a0: the cosine terms integrate to zero over whole
 * periods. */
static double bh_integral(const struct smp_filter *f) { return 2.0 * f->p.radius * 0.35875; }

/* Each term a_k cos(k pi x / r) over [-r, r] transforms to
 * a_k r [sinc(2 r nu - k) + sinc(2 r nu + k)] (sinc(x) = sin(pi x)/(pi x)). */
static double bh_response(const struct smp_filter *f, double nu)
{
    static const double a[4] = { 0.35875, 0.48829, 0.14128, 0.01168 };
    double r = f->p.radius, z = 2.0 * r * nu;
    double sum = 0.0;
    for (int k = 3; k >= 0; k--)
        sum += a[k] * (smpi_sinc(z - k) + smpi_sinc(z + k));
    return r * sum;
}

const struct smpi_filter_family smpi_filter_blackman_harris = {
    .name = "blackman-harris", .defaults = { .kind = SMP_FILTER_BLACKMAN_HARRIS, .radius = 2.0 },
    .eval = bh_eval,
    .integral = bh_integral, .response = bh_response,
};
