/* The Mitchell-Netravali family (Mitchell & Netravali, "Reconstruction
 * filters in computer graphics", SIGGRAPH 1988, eq. 8), on t = 2|x|/r in
 * [0, 2], as pbrt-v4's MitchellFilter.  Each cubic is written where it cannot
 * cancel: the inner one in t near 0 and in u = 1 - t near 1 (its value there
 * is B/6, zero for Catmull-Rom); the outer one as s^2 (B + 6C)(s - s0)/6 with
 * s = 2 - t, its double zero at the radius and its root s0 = 6C/(B + 6C)
 * factored out.  u, s and s - s0 are formed from |x| by one exact
 * subtraction (Sterbenz) and one rounding. */
#include "filter/filter_impl.h"

/* Double-double pairs for the constants, formed once by prepare. */
typedef struct { double h, l; } pair;

static pair pr(double h, double l) { pair r; r.h = smpi_add_exact(h, l, &r.l); return r; }
static pair pr_add(pair a, pair b)
{
    double e, s = smpi_add_exact(a.h, b.h, &e);
    return pr(s, e + (a.l + b.l));
}
static pair pr_mul(pair a, pair b)
{
    double e, p = smpi_mul_exact(a.h, b.h, &e);
    return pr(p, e + (a.h * b.l + a.l * b.h));
}
static pair pr_div(pair a, pair b)
{
    double q = a.h / b.h, e, p = smpi_mul_exact(q, b.h, &e);
    return pr(q, (((a.h - p) - e) + a.l - q * b.l) / b.h);
}
/* c0 + cb B + cc C, exactly but for the last rounding to a pair */
static pair lin(double c0, double cb, double cc, double b, double c)
{
    double e1, p1 = smpi_mul_exact(cb, b, &e1), e2, p2 = smpi_mul_exact(cc, c, &e2);
    return pr_add(pr_add(pr(c0, 0.0), pr(p1, e1)), pr(p2, e2));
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
    pair six = pr(6.0, 0.0), k = lin(0.0, 1.0, 6.0, b, c), half = pr(0.5 * r, 0.0);
    pair root = k.h != 0.0 ? pr_div(pr_mul(pr(r, 0.0), lin(0.0, 1.0, 3.0, b, c)), k) : pr(0.0, 0.0);
    pair q0 = pr_div(lin(6.0, -2.0, 0.0, b, c), six), b6 = pr_div(pr(b, 0.0), six);
    pair h2 = pr_mul(half, half), kk;
    if (k.h != 0.0)
        kk = pr_div(k, pr_mul(six, pr_mul(h2, half)));
    else
        kk = pr_div(pr(-c, 0.0), h2);
    double *x = f->aux;
    x[0] = root.h; x[1] = root.l; x[2] = q0.h; x[3] = q0.l;
    x[4] = pr_div(lin(-18.0, 12.0, 6.0, b, c), six).h;
    x[5] = x[10] = pr_div(lin(12.0, -9.0, -6.0, b, c), six).h;
    x[6] = b6.h; x[7] = b6.l;
    x[8] = pr_div(lin(0.0, 3.0, 6.0, b, c), six).h;
    x[9] = pr_div(lin(18.0, -15.0, -12.0, b, c), six).h;
    x[11] = kk.h; x[12] = kk.l;
    x[13] = k.h != 0.0;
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
