/* The sinc family: sinc(x) truncated at the radius or windowed, and Lanczos
 * sinc(x) sinc(x/tau) (PBRT 7.8.1, pbrt-v4 LanczosSincFilter).  sin(pi x) is
 * reduced exactly before the sine (smpi_sinpi), so the zeros at the integers
 * keep their relative accuracy; sin(pi x/tau) is reduced the same way. */
#include "filter/filter_impl.h"

static double sinc_eval(const struct smp_filter *f, double a)
{
    return (double)(smpi_sinc(a) * smpi_window_eval(f, a));
}

static int lanczos_prepare(struct smp_filter *f)
{
    return smpi_filter_scale_ok(f->p.tau) ? SMP_OK : SMP_EINVAL;
}

static double lanczos_eval(const struct smp_filter *f, double a)
{
    /* a/tau in long double: as a double it overflows for a subnormal tau,
     * and 2^-20 tau underflows.  Past a/tau = 2^62 (tau below 2e-13) the
     * window sinc is below 2^-63 in magnitude: 0. */
    smpi_ld q = (smpi_ld)a / f->p.tau, z = SMP_PI_L * q;
    if (!(q < 0x1p62L))
        return 0.0;
    smpi_ld win = q < 0x1p-20L ? 1.0L - z * z / 6.0L : smpi_sinpi_ratio(a, f->p.tau) / z;
    return (double)(smpi_sinc(a) * win);
}

const struct smpi_filter_family smpi_filter_sinc = {
    .name = "sinc", .defaults = { .kind = SMP_FILTER_SINC, .radius = 3.0, .window = SMP_WINDOW_NONE, .alpha = 4.0 },
    .eval = sinc_eval, .negative_lobes = 1,
};

const struct smpi_filter_family smpi_filter_lanczos = {
    .name = "lanczos", .defaults = { .kind = SMP_FILTER_LANCZOS, .radius = 3.0, .tau = 3.0 },
    .prepare = lanczos_prepare,
    .eval = lanczos_eval, .negative_lobes = 1,
};
