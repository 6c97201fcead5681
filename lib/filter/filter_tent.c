/* The tent (triangle) filter: 1 - |x|/r (PBRT 7.8.1), peak 1. */
#include "core/dd.h"
#include "filter/filter_impl.h"

/* 1 - a/r to within a hair of half an ulp (smp_filter(3)).  From r/2 on,
 * r - a is exact (Sterbenz) and (r - a)/r rounds once.  Below, the value is
 * in (1/2, 1] and (r - a)/r would round twice (1.2 ulp at r = 2.5, a =
 * 0.30000000000000004): the quotient q = a/r with its remainder (a - q r)/r,
 * exact by fma before its division, then 1 - q exactly as a sum and an
 * error (Knuth's two-sum), the small parts added last, one rounding of a
 * value good to about 2^-105.  (The remainder's own rounding, 2^-107, is
 * why not this way near the radius, where the value is tiny.) */
static double tent_eval(const struct smp_filter *f, double a)
{
    double r = f->p.radius;
    if (a >= 0.5 * r)
        return (r - a) / r;
    double q = a / r, ql = fma(-q, r, a) / r, e;
    double s = smpi_two_sum(1.0, -q, &e);
    return s + (e - ql);
}

static double tent_integral(const struct smp_filter *f) { return f->p.radius; }

/* The tent is the box of half-width r/2 convolved with itself, over r:
 * F = r sinc^2(r nu). */
static double tent_response(const struct smp_filter *f, double nu)
{
    double s = smpi_sinc(f->p.radius * nu);
    return f->p.radius * s * s;
}

const struct smpi_filter_family smpi_filter_tent = {
    .name = "tent", .defaults = { .kind = SMP_FILTER_TENT, .radius = 1.0 },
    .eval = tent_eval,
    .integral = tent_integral, .response = tent_response,
};
