/* The sinc family: sinc(x) truncated at the radius or windowed, and Lanczos
 * sinc(x) sinc(x/tau) (PBRT 7.8.1, pbrt-v4 LanczosSincFilter).  sin(pi x) is
 * reduced exactly before the sine (smpi_sinpi), so the zeros at the integers
 * keep their relative accuracy; sin(pi x/tau) is reduced the same way. */
#include "filter/filter_impl.h"

static void sinc_defaults(struct smp_filter *f)
{
    f->radius = 3.0;
    f->window = SMP_WINDOW_NONE;
    f->alpha = 4.0;
}

static double sinc_eval(const struct smp_filter *f, double a)
{
    return (double)(smpi_sinc(a) * smpi_window_eval(f, a));
}

static void lanczos_defaults(struct smp_filter *f)
{
    f->radius = 3.0;
    f->tau = 3.0;
}

static int lanczos_prepare(struct smp_filter *f)
{
    return f->tau > 0.0 && f->tau < 1e6 ? SMP_OK : SMP_EINVAL;
}

static double lanczos_eval(const struct smp_filter *f, double a)
{
    /* a/tau in long double: as a double it overflows for a subnormal tau,
     * and 2^-20 tau underflows.  Past a/tau = 2^62 (tau below 2e-13) the
     * window sinc is below 2^-63 in magnitude: 0. */
    smpi_ld q = (smpi_ld)a / f->tau, z = SMP_PI_L * q;
    if (!(q < 0x1p62L))
        return 0.0;
    smpi_ld win = q < 0x1p-20L ? 1.0L - z * z / 6.0L : smpi_sinpi_ratio(a, f->tau) / z;
    return (double)(smpi_sinc(a) * win);
}

const struct smpi_filter_family smpi_filter_sinc = {
    .name = "sinc", .defaults = sinc_defaults, .eval = sinc_eval, .negative_lobes = 1,
};

const struct smpi_filter_family smpi_filter_lanczos = {
    .name = "lanczos", .defaults = lanczos_defaults, .prepare = lanczos_prepare,
    .eval = lanczos_eval, .negative_lobes = 1,
};
