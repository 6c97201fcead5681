/* The Mitchell-Netravali family (Mitchell & Netravali, "Reconstruction
 * filters in computer graphics", SIGGRAPH 1988, eq. 8), on t = 2|x|/r in
 * [0, 2], as pbrt-v4's MitchellFilter.  Each cubic is written where it cannot
 * cancel: the inner one in t near 0 and in u = 1 - t near 1 (its value there
 * is B/6, zero for Catmull-Rom); the outer one as s^2 (B + 6C)(s - s0)/6 with
 * s = 2 - t, its double zero at the radius and its root s0 = 6C/(B + 6C)
 * factored out.  u, s and s - s0 are formed from |x| by one exact
 * subtraction (Sterbenz) and one rounding. */
#include "filter/filter_impl.h"

/* Double-double pairs for the constants, formed once by prepare
 * (smpi_ddx_* of core/elementary.h). */
typedef smpi_dd pair;

static pair pr_div(pair a, pair b)
{
    double q = a.hi / b.hi, e, p = smpi_mul_exact(q, b.hi, &e);
    return smpi_ddx_make(q, (((a.hi - p) - e) + a.lo - q * b.lo) / b.hi);
}
/* c0 + cb B + cc C, exactly but for the last rounding to a pair */
static pair lin(double c0, double cb, double cc, double b, double c)
{
    double e1, p1 = smpi_mul_exact(cb, b, &e1), e2, p2 = smpi_mul_exact(cc, c, &e2);
    return smpi_ddx_add(smpi_ddx_add(smpi_ddx_make(c0, 0.0), smpi_ddx_make(p1, e1)), smpi_ddx_make(p2, e2));
}

/* aux: the root of the outer cubic in |x|, r (B + 3C)/(B + 6C), and the
 * coefficients over 6 of the three forms, in double-double where a
 * coefficient sets the result's last bits:
 *   [0,1] root; [2,3] (6 - 2B)/6; [4] (-18 + 12B + 6C)/6; [5] (12 - 9B - 6C)/6;
 *   [6,7] B/6; [8] (3B + 6C)/6; [9] (18 - 15B - 12C)/6; [10] = [5];
 *   [11,12] (B + 6C) / (6 (r/2)^3), or, when B + 6C = 0, -C / (r/2)^2. */
static int mitchell_prepare(struct smp_filter *f)
{
    double b = f->p.b, c = f->p.c, r = f->p.radius;
    if (!isfinite(b) || !isfinite(c) || fabs(b) > 1e3 || fabs(c) > 1e3)
        return SMP_EINVAL;
    pair six = smpi_ddx_make(6.0, 0.0), k = lin(0.0, 1.0, 6.0, b, c), half = smpi_ddx_make(0.5 * r, 0.0);
    pair root = k.hi != 0.0 ? pr_div(smpi_ddx_mul(smpi_ddx_make(r, 0.0), lin(0.0, 1.0, 3.0, b, c)), k) : smpi_ddx_make(0.0, 0.0);
    pair q0 = pr_div(lin(6.0, -2.0, 0.0, b, c), six), b6 = pr_div(smpi_ddx_make(b, 0.0), six);
    pair h2 = smpi_ddx_mul(half, half), kk;
    if (k.hi != 0.0)
        kk = pr_div(k, smpi_ddx_mul(six, smpi_ddx_mul(h2, half)));
    else
        kk = pr_div(smpi_ddx_make(-c, 0.0), h2);
    double *x = f->aux;
    x[0] = root.hi; x[1] = root.lo; x[2] = q0.hi; x[3] = q0.lo;
    x[4] = pr_div(lin(-18.0, 12.0, 6.0, b, c), six).hi;
    x[5] = x[10] = pr_div(lin(12.0, -9.0, -6.0, b, c), six).hi;
    x[6] = b6.hi; x[7] = b6.lo;
    x[8] = pr_div(lin(0.0, 3.0, 6.0, b, c), six).hi;
    x[9] = pr_div(lin(18.0, -15.0, -12.0, b, c), six).hi;
    x[11] = kk.hi; x[12] = kk.lo;
    x[13] = k.hi != 0.0;
    return SMP_OK;
}

static double mitchell_eval(const struct smp_filter *f, double a)
{
    const double *x = f->aux;
    double r = f->p.radius, half = 0.5 * r;
    if (a < 0.5 * half) {   /* t < 1/2: (6-2B) + (-18+12B+6C) t^2 + (12-9B-6C) t^3 */
        double t = a / half;
        return x[2] + (x[3] + t * t * (x[4] + x[5] * t));
    }
    if (a < half) {         /* the same cubic about t = 1, u = 1 - t */
        double u = (half - a) / half;
        return x[6] + (x[7] + u * (x[8] + u * (x[9] - x[10] * u)));
    }
    /* (B + 6C)/6 s^2 (s - s0), s = (r - |x|)/(r/2), s - s0 = (x0 - |x|)/(r/2):
     * K w^2 (x0 - |x|), w = r - |x| exact (Sterbenz), the products exact. */
    double w = r - a;
    if (half < 0x1p-300) {   /* (r/2)^3 would underflow: the plain form in s */
        double s = w / half, k = f->p.b + 6.0 * f->p.c;
        return k != 0.0 ? k / 6.0 * s * s * (((x[0] - a) + x[1]) / half) : -f->p.c * s * s;
    }
    double we, w2 = smpi_mul_exact(w, w, &we);
    double m = w2, me = we;
    if (x[13] != 0.0) {
        double dh = x[0] - a, dl = x[1];   /* x0 - |x|, its first part exact */
        m = smpi_mul_exact(w2, dh, &me);
        me += we * dh + w2 * dl;
    }
    double e, p = smpi_mul_exact(x[11], m, &e);
    return p + (e + (x[11] * me + x[12] * m));
}

/* The family integrates to 1 over t in [-2, 2] for every B, C. */
static double mitchell_integral(const struct smp_filter *f) { return 0.5 * f->p.radius; }

/* int P(t) cos(b t) dt for a cubic P = p[0] + p[1] t + p[2] t^2 + p[3] t^3,
 * by parts: P sin/b + P' cos/b^2 - P'' sin/b^3 - P''' cos/b^4. */
static double cubic_cos_antiderivative(const double p[4], double nr, double t)
{
    /* b t = pi nu r t: sin and cos of pi (nu r t), reduced exactly */
    double b = SMP_PI * nr, s = smpi_sinpi(nr * t), c = smpi_cospi(nr * t);
    double v = ((p[3] * t + p[2]) * t + p[1]) * t + p[0];
    double d1 = (3 * p[3] * t + 2 * p[2]) * t + p[1], d2 = 6 * p[3] * t + 2 * p[2], d3 = 6 * p[3];
    return v * s / b + d1 * c / (b * b) - d2 * s / (b * b * b) - d3 * c / (b * b * b * b);
}

/* F(nu) = 2 int_0^r k(x) cos(2 pi nu x) dx = (r/6) sum over the two cubics
 * of int P(t) cos(pi nu r t) dt, in closed form; below pi nu r = 1 the
 * terms (up to 1/b^4) would cancel, and quadrature is used instead. */
static double mitchell_response(const struct smp_filter *f, double nu)
{
    double nr = nu * f->p.radius, b = SMP_PI * nr, B = f->p.b, C = f->p.c;
    if (b < 1.0)
        return smpi_filter_response_quadrature(f, nu);
    if (!(nr < 0x1p60))   /* |F| below r 2^-115: 0, and nr t may overflow */
        return 0.0;
    const double inner[4] = { 6 - 2 * B, 0, -18 + 12 * B + 6 * C, 12 - 9 * B - 6 * C };
    const double outer[4] = { 8 * B + 24 * C, -12 * B - 48 * C, 6 * B + 30 * C, -B - 6 * C };
    double sum = cubic_cos_antiderivative(inner, nr, 1) - cubic_cos_antiderivative(inner, nr, 0) +
                 cubic_cos_antiderivative(outer, nr, 2) - cubic_cos_antiderivative(outer, nr, 1);
    return f->p.radius * sum / 6;
}

const struct smpi_filter_family smpi_filter_mitchell = {
    .name = "mitchell", .defaults = { .kind = SMP_FILTER_MITCHELL, .radius = 2.0, .b = 1.0 / 3.0, .c = 1.0 / 3.0 },
    .prepare = mitchell_prepare,
    .eval = mitchell_eval, .integral = mitchell_integral, .response = mitchell_response,
    .negative_lobes = 1,
    .breaks = { 0.5, 0.0 },
};
