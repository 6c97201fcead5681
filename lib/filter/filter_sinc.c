/* The sinc family: sinc(x) truncated at the radius or windowed, and Lanczos
 * sinc(x) sinc(x/tau) (PBRT 7.8.1, pbrt-v4 LanczosSincFilter).  sin(pi x) is
 * reduced exactly before the sine (smpi_sinpi), so the zeros at the integers
 * keep their relative accuracy; sin(pi x/tau) is reduced the same way. */
#include "filter/filter_impl.h"

static double sinc_eval(const struct smp_filter *f, double a)
{
    return smpi_sinc(a) * smpi_window_eval(f, a);
}

static int lanczos_prepare(struct smp_filter *f)
{
    return smpi_filter_scale_ok(f->p.tau) ? SMP_OK : SMP_EINVAL;
}

static double lanczos_eval(const struct smp_filter *f, double a)
{
    /* sinc(a) sinc(a/tau) = sin(pi a) sin(pi a/tau) tau / (pi a)^2: one
     * division by (pi a)^2, formed in double-double.  a/tau overflows for a
     * subnormal tau: past a/tau = 2^62 (tau below 2e-13) the window sinc is
     * below 2^-63 in magnitude, 0; below a/tau = 2^-20 the window is its
     * series. */
    double tau = f->p.tau, q = a / tau;
    if (!(q < 0x1p62))
        return 0.0;
    if (q < 0x1p-20) {
        double z = SMP_PI * q;
        return smpi_sinc(a) * (1.0 - z * z / 6.0);
    }
    if (a < 0x1p-20)   /* tau < 1: sinc(a) is its series, the window not */
        return smpi_sinc(a) * (smpi_sinpi_ratio(a, tau) / (SMP_PI * q));
    double zl, zh = smpi_pi_times(a, &zl);
    double e, d = smpi_mul_exact(zh, zh, &e);
    e += 2.0 * zh * zl;
    double num = smpi_sinpi(a) * smpi_sinpi_ratio(a, tau) * tau;
    double v = num / d;
    return v - v * (e / d);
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
