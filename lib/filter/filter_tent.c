/* The tent (triangle) filter: 1 - |x|/r (PBRT 7.8.1), peak 1. */
#include "filter/filter_impl.h"

static void tent_defaults(struct smp_filter *f) { f->radius = 1.0; }

/* (r - a)/r, not 1 - a/r: r - a is exact near the radius (Sterbenz), so the
 * one rounding is the division's. */
static double tent_eval(const struct smp_filter *f, double a)
{
    return (f->radius - a) / f->radius;
}

static double tent_integral(const struct smp_filter *f) { return f->radius; }

/* The tent is the box of half-width r/2 convolved with itself, over r:
 * F = r sinc^2(r nu). */
static double tent_response(const struct smp_filter *f, double nu)
{
    double s = smpi_sinc(f->radius * nu);
    return f->radius * s * s;
}

const struct smpi_filter_family smpi_filter_tent = {
    .name = "tent", .defaults = tent_defaults, .eval = tent_eval,
    .integral = tent_integral, .response = tent_response,
};
