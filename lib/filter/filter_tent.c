/* The tent (triangle) filter: 1 - |x|/r (PBRT 7.8.1), peak 1. */
#include "filter/filter_impl.h"

/* (r - a)/r, not 1 - a/r: r - a is exact near the radius (Sterbenz), so the
 * one rounding is the division's. */
static double tent_eval(const struct smp_filter *f, double a)
{
    return (f->p.radius - a) / f->p.radius;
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
