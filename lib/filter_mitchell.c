/* The Mitchell-Netravali family (Mitchell & Netravali, "Reconstruction
 * filters in computer graphics", SIGGRAPH 1988, eq. 8), on t = 2|x|/r in
 * [0, 2], as pbrt-v4's MitchellFilter.  Each cubic is written where it cannot
 * cancel: the inner one in t near 0 and in u = 1 - t near 1 (its value there
 * is B/6, zero for Catmull-Rom); the outer one as s^2 (B + 6C)(s - s0)/6 with
 * s = 2 - t, its double zero at the radius and its root s0 = 6C/(B + 6C)
 * factored out.  u, s and s - s0 are formed from |x| by one exact
 * subtraction (Sterbenz) and one rounding. */
#include "filter_impl.h"

static void mitchell_defaults(struct smp_filter *f)
{
    f->radius = 2.0;
    f->b = 1.0 / 3.0;
    f->c = 1.0 / 3.0;
}

/* aux: the root of the outer cubic in |x|, r (B + 3C)/(B + 6C), as hi + lo
 * (long double where the platform has more precision than double). */
static int mitchell_prepare(struct smp_filter *f)
{
    if (!isfinite(f->b) || !isfinite(f->c) || fabs(f->b) > 1e3 || fabs(f->c) > 1e3)
        return SMP_EINVAL;
    long double bb = f->b, cc = f->c;
    long double den = bb + 6.0L * cc;
    long double root = den != 0.0L ? (long double)f->radius * (bb + 3.0L * cc) / den : 0.0L;
    f->aux[0] = (double)root;
    f->aux[1] = (double)(root - (long double)f->aux[0]);
    return SMP_OK;
}

static smp_ld mitchell_inner(smp_ld b, smp_ld c, smp_ld t, smp_ld u)
{
    if (t < 0.5L)   /* (12-9B-6C) t^3 + (-18+12B+6C) t^2 + (6-2B) */
        return ((12 - 9 * b - 6 * c) * t + (-18 + 12 * b + 6 * c)) * t * t + (6 - 2 * b);
    /* The same cubic about t = 1. */
    return b + u * ((3 * b + 6 * c) + u * ((18 - 15 * b - 12 * c) - (12 - 9 * b - 6 * c) * u));
}

static double mitchell_eval(const struct smp_filter *f, double a)
{
    smp_ld r = f->radius, half = 0.5L * r, b = f->b, c = f->c;
    if (a < half)
        return (double)(mitchell_inner(b, c, a / half, (half - a) / half) / 6);
    smp_ld s = (r - a) / half, k = b + 6 * c;
    /* (B + 6C) s - 6C = (B + 6C)(s - s0), s - s0 = (x0 - |x|) / (r/2). */
    smp_ld lin = k != 0 ? k * (((smp_ld)f->aux[0] - a) + f->aux[1]) / half : -6 * c;
    return (double)(s * s * lin / 6);
}

/* The family integrates to 1 over t in [-2, 2] for every B, C. */
static double mitchell_integral(const struct smp_filter *f) { return 0.5 * f->radius; }

const struct smp_filter_family smp_filter_mitchell = {
    .name = "mitchell", .defaults = mitchell_defaults, .prepare = mitchell_prepare,
    .eval = mitchell_eval, .integral = mitchell_integral, .negative_lobes = 1,
    .breaks = { 0.5, 0.0 },
};
