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

static double mitchell_inner(double b, double c, double t, double u)
{
    if (t < 0.5)   /* (12-9B-6C) t^3 + (-18+12B+6C) t^2 + (6-2B) */
        return ((12.0 - 9.0 * b - 6.0 * c) * t + (-18.0 + 12.0 * b + 6.0 * c)) * t * t + (6.0 - 2.0 * b);
    /* The same cubic about t = 1. */
    return b + u * ((3.0 * b + 6.0 * c) + u * ((18.0 - 15.0 * b - 12.0 * c) - (12.0 - 9.0 * b - 6.0 * c) * u));
}

static double mitchell_eval(const struct smp_filter *f, double a)
{
    double r = f->radius, half = 0.5 * r;
    if (a < half)
        return mitchell_inner(f->b, f->c, a / half, (half - a) / half) / 6.0;
    double s = (r - a) / half;
    double k = f->b + 6.0 * f->c;
    /* (B + 6C) s - 6C = (B + 6C)(s - s0), s - s0 = (x0 - |x|) / (r/2). */
    double lin = k != 0.0 ? k * (((f->aux[0] - a) + f->aux[1]) / half) : -6.0 * f->c;
    return s * s * lin / 6.0;
}

/* The family integrates to 1 over t in [-2, 2] for every B, C. */
static double mitchell_integral(const struct smp_filter *f) { return 0.5 * f->radius; }

const struct smp_filter_family smp_filter_mitchell = {
    .name = "mitchell", .defaults = mitchell_defaults, .prepare = mitchell_prepare,
    .eval = mitchell_eval, .integral = mitchell_integral, .negative_lobes = 1,
    .breaks = { 0.5, 0.0 },
};
