/* Every kernel against a reference evaluated independently in higher
 * precision (x86 long double, 64-bit significand; 113-bit arithmetic for
 * the polynomials), on a dense grid with the neighbourhoods of 0, of the
 * radius and of every integer (the zeros of sinc): at most 4 ulp.  Each
 * reference is written in the variable that is well conditioned there
 * (r - |x| near the radius, x - round(x) near an integer), from the
 * definitions, not from the library's formulas. */
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* The references need a long double wider than double (x86's 64-bit or
 * a 113-bit one) and a 113-bit type for the polynomials: __float128 where
 * the compiler has it, else long double when it is binary128 (aarch64).
 * Where neither holds (armhf, MSVC: long double is double) the test skips:
 * a reference no more precise than the kernels could not judge 4 ulp. */
#if defined(__SIZEOF_FLOAT128__)
typedef __float128 qd;
#define HAVE_REFERENCE (LDBL_MANT_DIG >= 64)
#elif LDBL_MANT_DIG >= 113
typedef long double qd;
#define HAVE_REFERENCE 1
#else
typedef double qd;
#define HAVE_REFERENCE 0
#endif

typedef long double ld;
static const ld PI_L = 3.141592653589793238462643383279502884L;

static ld sinpi_l(ld x)
{
    ld n = nearbyintl(x);
    ld s = sinl(PI_L * (x - n));
    return fmodl(n, 2.0L) == 0.0L ? s : -s;
}

static ld sinc_l(ld x)
{
    return x == 0.0L ? 1.0L : sinpi_l(x) / (PI_L * x);
}

/* sin(pi x / d) with x - n d formed exactly in long double. */
static ld sinpi_ratio_l(double x, double d)
{
    ld n = nearbyintl((ld)x / d);
    ld s = sinl(PI_L * (((ld)x - n * (ld)d) / d));
    return fmodl(n, 2.0L) == 0.0L ? s : -s;
}

/* cos(pi a / 2r) = sin(pi (r - a) / 2r), r - a exact. */
static ld half_cos_l(double r, double a)
{
    return sinl(PI_L * ((ld)r - a) / (2.0L * r));
}

static ld i0_l(ld x)
{
    ld y = x * x / 4.0L, t = 1.0L, s = 1.0L;
    for (int k = 1; k < 2000 && t > s * 1e-25L; k++) {
        t *= y / ((ld)k * k);
        s += t;
    }
    return s;
}

/* Blackman-Harris: the Taylor coefficients of P(c) = sum a_k T_k(c) at
 * c = -1, computed here from a_k in 113 bits, in d = 1 + c = 2 cos^2. */
static ld blackman_harris_l(double r, double a)
{
    const qd a0 = (qd)35875 / 100000, a1 = (qd)48829 / 100000, a2 = (qd)14128 / 100000,
             a3 = (qd)1168 / 100000;
    /* P(c) = (a0 - a2) + (a1 - 3 a3) c + 2 a2 c^2 + 4 a3 c^3 */
    qd p0 = a0 - a2, p1 = a1 - 3 * a3, p2 = 2 * a2, p3 = 4 * a3;
    qd q0 = p0 - p1 + p2 - p3, q1 = p1 - 2 * p2 + 3 * p3, q2 = p2 - 3 * p3, q3 = p3;
    ld h = half_cos_l(r, a);
    qd d = 2 * (qd)h * h;
    return (ld)(q0 + d * (q1 + d * (q2 + d * q3)));
}

static ld window_l(const struct smp_filter_params *f, double a)
{
    double r = f->radius;
    ld h = half_cos_l(r, a);
    switch (f->window) {
    case SMP_WINDOW_HANN: return h * h;
    case SMP_WINDOW_BLACKMAN:
        /* 0.42 + 0.5 cos 2t + 0.08 cos 4t (t = pi a / 2r) with cos 2t = 2h^2 - 1
         * and cos 4t = 1 - 8h^2 + 8h^4 (h = cos t): the constants sum to 0
         * exactly in decimal, leaving h^2 (1 - 0.64) + 0.64 h^4. */
        return h * h * (0.36L + 0.64L * h * h);
    case SMP_WINDOW_KAISER:
        return i0_l(f->alpha * sqrtl(((ld)r - a) * ((ld)r + a)) / r) / i0_l(f->alpha);
    case SMP_WINDOW_BLACKMAN_HARRIS: return blackman_harris_l(r, a);
    default: return 1.0L;
    }
}

/* Mitchell-Netravali 1988 eq. 8 in 113 bits, on t = 2a/r and the factored
 * forms about t = 1 and t = 2 (u = 1 - t, s = 2 - t formed exactly). */
static ld mitchell_l(double bd, double cd, double r, double a)
{
    qd B = bd, C = cd, R = r, A = a;
    qd t = 2 * A / R;
    qd p3, p2, p1, p0, e, v;
    if (t < 1) {
        p3 = 12 - 9 * B - 6 * C; p2 = -18 + 12 * B + 6 * C; p1 = 0; p0 = 6 - 2 * B;
        if (t < (qd)1 / 2)
            return (ld)((p3 * t * t * t + p2 * t * t + p0) / 6);
        e = 1; v = (R / 2 - A) / (R / 2);
    } else {
        p3 = -B - 6 * C; p2 = 6 * B + 30 * C; p1 = -12 * B - 48 * C; p0 = 8 * B + 24 * C;
        e = 2; v = (R - A) / (R / 2);
    }
    /* Taylor about t = e in v = e - t: P(e) - P'(e) v + P''(e)/2 v^2 - p3 v^3,
     * the derivatives formed exactly from the coefficients. */
    qd d0 = ((p3 * e + p2) * e + p1) * e + p0;
    qd d1 = (3 * p3 * e + 2 * p2) * e + p1;
    qd d2 = 3 * p3 * e + p2;
    return (ld)((d0 + v * (-d1 + v * (d2 - p3 * v))) / 6);
}

static ld reference(const struct smp_filter_params *f, double a)
{
    double r = f->radius;
    switch (f->kind) {
    case SMP_FILTER_BOX: return 1.0L;
    case SMP_FILTER_TENT: return ((ld)r - a) / r;
    case SMP_FILTER_GAUSSIAN: {
        ld s2 = 2.0L * f->sigma * f->sigma;
        return expl(-(ld)r * r / s2) * expm1l(((ld)r - a) * ((ld)r + a) / s2);
    }
    case SMP_FILTER_MITCHELL: return mitchell_l(f->b, f->c, r, a);
    case SMP_FILTER_LANCZOS:
        return sinc_l(a) * (a == 0 ? 1.0L : sinpi_ratio_l(a, f->tau) * f->tau / (PI_L * a));
    case SMP_FILTER_SINC: return sinc_l(a) * window_l(f, a);
    case SMP_FILTER_BLACKMAN_HARRIS: return blackman_harris_l(r, a);
    case SMP_FILTER_COSC: {
        ld z = PI_L * a;
        if (z < 1.0L) {
            /* pi (z cos z - sin z)/z^2 = pi sum_k (-1)^k 2k z^(2k-1)/(2k+1)! */
            ld sum = 0.0L, p = z / 6.0L;
            for (int k = 1; k < 30; k++) {
                sum += (k % 2 ? -2.0L : 2.0L) * k * p;
                p *= z * z / ((2.0L * k + 2) * (2.0L * k + 3));
            }
            return PI_L * sum * window_l(f, a);
        }
        ld n = nearbyintl(a), cz = cosl(PI_L * (a - n)) * (fmodl(n, 2) == 0 ? 1 : -1);
        return (z * cz - sinpi_l(a)) / (z * a) * window_l(f, a);
    }
    default: return NAN;
    }
}

static double ulp_of(ld v)
{
    double d = fabs((double)v);
    if (d < DBL_MIN)
        return 0x1p-1074;
    return nextafter(d, INFINITY) - d;
}

/* The grid: uniform, geometric towards 0, the radius and every integer. */
static size_t make_grid(double r, double *g, size_t cap)
{
    size_t n = 0;
    for (int i = 0; i <= 20000 && n < cap; i++)
        g[n++] = r * i / 20000.0;
    for (int k = 1; k <= 1074 && n < cap; k += 3)
        g[n++] = ldexp(1.0, -k);
    for (int m = 1; m <= (int)floor(r) + 1; m++)
        for (int k = 1; k <= 60 && n + 2 < cap; k++) {
            double e = ldexp(m, -k);
            if (m - e >= 0 && m - e <= r) g[n++] = m - e;
            if (m + e <= r) g[n++] = m + e;
        }
    for (int k = 1; k <= 60 && n < cap; k++)
        g[n++] = r - ldexp(r, -k);
    g[n++] = nextafter(r, 0);
    g[n++] = r;
    return n;
}

/* Largest error in ulp over the grid; odd kernels are compared where the
 * terms do not cancel beyond double (see cosc_is_exempt). */
static double max_ulp(const smp_filter *f, double *worst_at, int (*exempt)(double))
{
    static double g[40000];
    const struct smp_filter_params *p = smp_filter_get_params(f);
    size_t n = make_grid(p->radius, g, sizeof g / sizeof *g - 2);
    double worst = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (exempt && exempt(g[i]))
            continue;
        ld ref = reference(p, g[i]);
        double v = smp_filter_eval(f, g[i]);
        double e = fabs((double)((ld)v - ref)) / ulp_of(ref);
        if (!(e <= worst)) {
            worst = e;
            *worst_at = g[i];
        }
        /* Symmetry, exactly. */
        double m = smp_filter_eval(f, -g[i]);
        if (p->kind == SMP_FILTER_COSC ? m != -v : m != v)
            fail_msg("%s: k(-x) != +-k(x) at %.17g", smp_filter_name(p->kind), g[i]);
    }
    return worst;
}

static int failures;

static void check_kernel(const char *name, void (*tweak)(struct smp_filter_params *), int (*exempt)(double))
{
    struct smp_filter_params p;
    smp_filter *f;
    assert_int_equal(smp_filter_params_default(&p, name), SMP_OK);
    if (tweak)
        tweak(&p);
    assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
    double at = 0, e = max_ulp(f, &at, exempt);
    smp_filter_free(f);
    printf("  %-16s window %-16s max %.2f ulp at %.17g\n", name, smp_window_name(p.window), e, at);
    if (!(e <= 4.0)) {
        printf("  ^ over 4 ulp\n");
        failures++;
    }
}

static void w_hann(struct smp_filter_params *f) { f->window = SMP_WINDOW_HANN; }
static void w_blackman(struct smp_filter_params *f) { f->window = SMP_WINDOW_BLACKMAN; }
static void w_kaiser(struct smp_filter_params *f) { f->window = SMP_WINDOW_KAISER; }
static void w_bh(struct smp_filter_params *f) { f->window = SMP_WINDOW_BLACKMAN_HARRIS; }
static void gauss_wide(struct smp_filter_params *f) { f->radius = 3.0; f->sigma = 0.7; }
static void mitchell_odd(struct smp_filter_params *f) { f->radius = 2.5; f->b = 0.2; f->c = 0.6; }
static void lanczos2(struct smp_filter_params *f) { f->radius = 2.0; f->tau = 2.0; }

/* cosc's zeros besides 0 are the roots of tan(pi x) = pi x (transcendental,
 * no exact reduction): within 1e-3 of them the relative error grows as the
 * distance shrinks, and the bound there is absolute (checked below). */
static int cosc_is_exempt(double x)
{
    static const double roots[] = { 1.4302966531242027, 2.4590240329567614, 3.4708897243470198 };
    for (size_t k = 0; k < 3; k++)
        if (fabs(x - roots[k]) < 1e-3)
            return 1;
    return 0;
}

static void kernels_within_4_ulp(void **state)
{
    (void)state;
    if (!HAVE_REFERENCE)
        skip();
    check_kernel("box", NULL, NULL);
    check_kernel("tent", NULL, NULL);
    check_kernel("gaussian", NULL, NULL);
    check_kernel("gaussian", gauss_wide, NULL);
    check_kernel("mitchell", NULL, NULL);
    check_kernel("mitchell", mitchell_odd, NULL);
    check_kernel("catmull-rom", NULL, NULL);
    check_kernel("bspline", NULL, NULL);
    check_kernel("lanczos", NULL, NULL);
    check_kernel("lanczos", lanczos2, NULL);
    check_kernel("sinc", NULL, NULL);
    check_kernel("sinc", w_hann, NULL);
    check_kernel("sinc", w_blackman, NULL);
    check_kernel("sinc", w_kaiser, NULL);
    check_kernel("sinc", w_bh, NULL);
    check_kernel("blackman-harris", NULL, NULL);
    check_kernel("cosc", NULL, cosc_is_exempt);
    check_kernel("cosc", w_hann, cosc_is_exempt);
    assert_int_equal(failures, 0);
}

/* Near cosc's transcendental zeros: within a few ulp of the terms. */
static void cosc_near_its_zeros_is_absolutely_accurate(void **state)
{
    (void)state;
    if (!HAVE_REFERENCE)
        skip();
    struct smp_filter_params p;
    smp_filter *f;
    assert_int_equal(smp_filter_params_default(&p, "cosc"), SMP_OK);
    assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
    for (double x = 1.4292; x <= p.radius; x += 1.37e-6) {
        if (!cosc_is_exempt(x))
            continue;
        ld ref = reference(&p, x);
        assert_close(smp_filter_eval(f, x), (double)ref, 8.0 * DBL_EPSILON);
    }
    smp_filter_free(f);
}


/* The tent within half an ulp (plus 2^-40 of one, the reference's margin)
 * of 1 - a/r = (r - a)/r, at every radius: r - a exactly as a sum and an
 * error (Knuth's two-sum), divided in double-double (quotient, then the
 * exact remainder's), about 2^-100 relative; the error is taken in
 * double-double too.  Radii 1, 2.5, 0.3, 1/3, 7.1, 1e5 and random ones,
 * 4000 arguments each over [0, r], the ends and 0.30000000000000004 (1.2
 * ulp at r = 2.5 before). */
static double tent_error_ulp(const smp_filter *f, double r, double a)
{
    double v = smp_filter_eval(f, a);
    double sh = r - a, bb = sh - r, sl = (r - (sh - bb)) + (-a - bb);
    double qh = sh / r, ql = (fma(-qh, r, sh) + sl) / r;
    double eh = v - qh, el = eh - ql;   /* v - qh is exact near qh (Sterbenz) */
    if (qh == 0)
        return v == 0 ? 0 : INFINITY;
    double u = nextafter(qh, INFINITY) - qh;
    return fabs(el) / u;
}

static void tent_is_correctly_rounded(void **state)
{
    (void)state;
    double radii[16] = {1.0, 2.5, 0.3, 1.0 / 3.0, 7.1, 1e5};
    srand(17);
    for (int k = 6; k < 16; k++)
        radii[k] = 0.05 + 20.0 * rand() / RAND_MAX;
    double worst = 0;
    for (int k = 0; k < 16; k++) {
        struct smp_filter_params p;
        smp_filter *f;
        assert_int_equal(smp_filter_params_default(&p, "tent"), SMP_OK);
        p.radius = radii[k];
        assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
        double r = smp_filter_get_params(f)->radius;
        for (int i = 0; i <= 4002; i++) {
            double a = i == 4001 ? 0.30000000000000004 : i == 4002 ? nextafter(r, 0)
                     : r * (i + (double)rand() / RAND_MAX) / 4001.0;
            if (a > r)
                continue;
            double e = tent_error_ulp(f, r, a);
            if (e > worst)
                print_message("tent r = %.17g at %.17g: %.3f ulp\n", r, a, e);
            worst = fmax(worst, e);
        }
        smp_filter_free(f);
    }
    assert_true(worst <= 0.5 + 0x1p-40);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(kernels_within_4_ulp),
        cmocka_unit_test(cosc_near_its_zeros_is_absolutely_accurate),
        cmocka_unit_test(tent_is_correctly_rounded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
