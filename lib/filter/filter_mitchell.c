/* The Mitchell-Netravali family (Mitchell & Netravali, "Reconstruction
 * filters in computer graphics", SIGGRAPH 1988, eq. 8), on t = 2|x|/r in
 * [0, 2], as pbrt-v4's MitchellFilter.  Each cubic is written where it cannot
 * cancel: the inner one in t near 0 and in u = 1 - t near 1 (its value there
 * is B/6, zero for Catmull-Rom); the outer one as s^2 (B + 6C)(s - s0)/6 with
 * s = 2 - t, its double zero at the radius and its root s0 = 6C/(B + 6C)
 * factored out.  u, s and s - s0 are formed from |x| by one exact
 * subtraction (Sterbenz) and one rounding. */
#include "filter/filter_impl.h"

/* aux: the root of the outer cubic in |x|, r (B + 3C)/(B + 6C), as hi + lo
 * (long double where the platform has more precision than double). */
static int mitchell_prepare(struct smp_filter *f)
{
    if (!isfinite(f->p.b) || !isfinite(f->p.c) || fabs(f->p.b) > 1e3 || fabs(f->p.c) > 1e3)
        return SMP_EINVAL;
    long double bb = f->p.b, cc = f->p.c;
    long double den = bb + 6.0L * cc;
    long double root = den != 0.0L ? (long double)f->p.radius * (bb + 3.0L * cc) / den : 0.0L;
    f->aux[0] = (double)root;
    f->aux[1] = (double)(root - (long double)f->aux[0]);
    return SMP_OK;
}

static smpi_ld mitchell_inner(smpi_ld b, smpi_ld c, smpi_ld t, smpi_ld u)
{
    if (t < 0.5L)   /* (12-9B-6C) t^3 + (-18+12B+6C) t^2 + (6-2B) */
        return ((12 - 9 * b - 6 * c) * t + (-18 + 12 * b + 6 * c)) * t * t + (6 - 2 * b);
    /* The same cubic about t = 1. */
    return b + u * ((3 * b + 6 * c) + u * ((18 - 15 * b - 12 * c) - (12 - 9 * b - 6 * c) * u));
}

static double mitchell_eval(const struct smp_filter *f, double a)
{
    smpi_ld r = f->p.radius, half = 0.5L * r, b = f->p.b, c = f->p.c;
    if (a < half)
        return (double)(mitchell_inner(b, c, a / half, (half - a) / half) / 6);
    smpi_ld s = (r - a) / half, k = b + 6 * c;
    /* (B + 6C) s - 6C = (B + 6C)(s - s0), s - s0 = (x0 - |x|) / (r/2). */
    smpi_ld lin = k != 0 ? k * (((smpi_ld)f->aux[0] - a) + f->aux[1]) / half : -6 * c;
    return (double)(s * s * lin / 6);
}

/* The family integrates to 1 over t in [-2, 2] for every B, C. */
static double mitchell_integral(const struct smp_filter *f) { return 0.5 * f->p.radius; }

/* int P(t) cos(b t) dt for a cubic P = p[0] + p[1] t + p[2] t^2 + p[3] t^3,
 * by parts: P sin/b + P' cos/b^2 - P'' sin/b^3 - P''' cos/b^4. */
static smpi_ld cubic_cos_antiderivative(const smpi_ld p[4], smpi_ld b, smpi_ld t)
{
    smpi_ld s = sinl(b * t), c = cosl(b * t);
    smpi_ld v = ((p[3] * t + p[2]) * t + p[1]) * t + p[0];
    smpi_ld d1 = (3 * p[3] * t + 2 * p[2]) * t + p[1], d2 = 6 * p[3] * t + 2 * p[2], d3 = 6 * p[3];
    return v * s / b + d1 * c / (b * b) - d2 * s / (b * b * b) - d3 * c / (b * b * b * b);
}

/* F(nu) = 2 int_0^r k(x) cos(2 pi nu x) dx = (r/6) sum over the two cubics
 * of int P(t) cos(pi nu r t) dt, in closed form; below pi nu r = 1 the
 * terms (up to 1/b^4) would cancel, and quadrature is used instead. */
static double mitchell_response(const struct smp_filter *f, double nu)
{
    smpi_ld b = SMP_PI_L * nu * f->p.radius, B = f->p.b, C = f->p.c;
    if (b < 1.0L)
        return smpi_filter_response_quadrature(f, nu);
    const smpi_ld inner[4] = { 6 - 2 * B, 0, -18 + 12 * B + 6 * C, 12 - 9 * B - 6 * C };
    const smpi_ld outer[4] = { 8 * B + 24 * C, -12 * B - 48 * C, 6 * B + 30 * C, -B - 6 * C };
    smpi_ld sum = cubic_cos_antiderivative(inner, b, 1) - cubic_cos_antiderivative(inner, b, 0) +
                 cubic_cos_antiderivative(outer, b, 2) - cubic_cos_antiderivative(outer, b, 1);
    return (double)(f->p.radius * sum / 6);
}

const struct smpi_filter_family smpi_filter_mitchell = {
    .name = "mitchell", .defaults = { .kind = SMP_FILTER_MITCHELL, .radius = 2.0, .b = 1.0 / 3.0, .c = 1.0 / 3.0 },
    .prepare = mitchell_prepare,
    .eval = mitchell_eval, .integral = mitchell_integral, .response = mitchell_response,
    .negative_lobes = 1,
    .breaks = { 0.5, 0.0 },
};
