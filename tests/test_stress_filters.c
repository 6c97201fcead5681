/* Stress tests of every reconstruction filter (issue #8) at the arguments
 * where kernels break: +0 and -0, subnormals, +-radius and the doubles next
 * to it on either side, huge |x| (1e300, DBL_MAX, inf) and NaN (0, as
 * documented in smp_filter(3)); finite everywhere, symmetric bit for bit,
 * exactly zero outside the support, continuous at the edge where the
 * kernel vanishes there; the integrals against quadrature written here, the
 * table against the integral, the importance sampler at u = 0 and 1 - 2^-53.
 * Ordinary arguments are covered by test_filter.c and test_filter_accuracy.c. */
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sampling.h"

typedef long double ld;

/* Every family, every window, and a few extreme radii.  edge_zero: the
 * kernel tends to 0 at the radius (so it is continuous there): tent,
 * gaussian (pbrt's subtracted form), Mitchell-Netravali (k(2) = 0), Lanczos
 * and sinc at an integer radius (sinc(3) = 0), cosc under Hann and Blackman
 * (windows zero at the edge); not box, not Blackman-Harris (6e-5 there),
 * not the plain or Kaiser-windowed cosc (cos(3 pi)/3). */
struct config {
    const char *name;
    int window;          /* -1: the family's default */
    double radius;       /* 0: the family's default */
    int edge_zero;
    double param;        /* gaussian sigma, lanczos tau (0: default; r/3 for sigma) */
};

static const struct config configs[] = {
    { "box", -1, 0, 0, 0 },            { "tent", -1, 0, 1, 0 },
    { "gaussian", -1, 0, 1, 0 },       { "mitchell", -1, 0, 1, 0 },
    { "catmull-rom", -1, 0, 1, 0 },    { "bspline", -1, 0, 1, 0 },
    { "lanczos", -1, 0, 1, 0 },        { "blackman-harris", -1, 0, 0, 0 },
    { "sinc", SMP_WINDOW_NONE, 0, 1, 0 },     { "sinc", SMP_WINDOW_HANN, 0, 1, 0 },
    { "sinc", SMP_WINDOW_BLACKMAN, 0, 1, 0 }, { "sinc", SMP_WINDOW_KAISER, 0, 1, 0 },
    { "sinc", SMP_WINDOW_BLACKMAN_HARRIS, 0, 1, 0 },
    { "cosc", SMP_WINDOW_NONE, 0, 0, 0 },     { "cosc", SMP_WINDOW_HANN, 0, 1, 0 },
    { "cosc", SMP_WINDOW_BLACKMAN, 0, 1, 0 }, { "cosc", SMP_WINDOW_KAISER, 0, 0, 0 },
    { "cosc", SMP_WINDOW_BLACKMAN_HARRIS, 0, 0, 0 },
    /* extreme radii: the smallest normal scale and the largest accepted */
    { "box", -1, 1e-300, 0, 0 },       { "tent", -1, 1e-300, 1, 0 },
    { "tent", -1, 999999.5, 1, 0 },    { "mitchell", -1, 1e-300, 1, 0 },
    { "blackman-harris", -1, 1e-300, 0, 0 }, { "box", -1, 999999.5, 0, 0 },
    { "gaussian", -1, 1e-3, 1, 0 },    { "blackman-harris", -1, 999999.5, 0, 0 },
    /* parameters at the ends of their ranges: r / sigma = 200 (exp(-r^2/2s^2)
     * far below the long double range), a subnormal Lanczos tau */
    { "gaussian", -1, 100, 1, 0.5 },   { "gaussian", -1, 999999.5, 1, 0.5 },
    { "lanczos", -1, 0, 1, 0x1p-1070 },
    /* scales whose squares underflow (the double kernels form 2 s^2 and
     * (2r)^2, which the long double ones did not need to avoid) */
    { "gaussian", -1, 1.5, 1, 1e-200 }, { "gaussian", -1, 1e-300, 1, 1e-300 },
    { "sinc", SMP_WINDOW_KAISER, 1e-300, 0, 0 }, { "sinc", SMP_WINDOW_HANN, 1e-300, 1, 0 },
};
#define NCONFIGS (sizeof configs / sizeof configs[0])

/* The filter of a configuration in a shape; freed by the caller. */
static smp_filter *make_shaped(const struct config *c, enum smp_filter_shape shape)
{
    struct smp_filter_params p;
    assert_int_equal(smp_filter_params_default(&p, c->name), SMP_OK);
    p.shape = shape;
    if (c->window >= 0)
        p.window = (enum smp_window)c->window;
    if (c->radius > 0) {
        p.radius = c->radius;
        if (p.kind == SMP_FILTER_GAUSSIAN)
            p.sigma = c->param > 0 ? c->param : c->radius / 3;
    }
    if (c->param > 0 && p.kind == SMP_FILTER_LANCZOS)
        p.tau = c->param;
    smp_filter *f = NULL;
    assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
    return f;
}

static smp_filter *make(const struct config *c)
{
    return make_shaped(c, SMP_FILTER_SEPARABLE);
}

/* A spike far narrower than any grid (the subnormal tau): no quadrature,
 * table or sampler resolves it, and none claims to (max_error says so). */
static int is_spike(const struct config *c)
{
    return c->param > 0 && c->param < 1e-100;
}

static int is_odd(const smp_filter *f)
{
    return smp_filter_get_params(f)->kind == SMP_FILTER_COSC;
}

static void describe(const struct config *c, char *buf, size_t n)
{
    snprintf(buf, n, "%s window %d radius %g", c->name, c->window, c->radius);
}

/* k(-x) is k(x) (or -k(x) for odd kernels) bit for bit, both finite. */
static void assert_symmetric_at(const smp_filter *f, double x, const char *what)
{
    double p = smp_filter_eval(f, x), m = smp_filter_eval(f, -x);
    if (!isfinite(p) || !isfinite(m) || (is_odd(f) ? m != -p : m != p))
        fail_msg("%s: k(%a) = %a, k(-x) = %a", what, x, p, m);
}

static void assert_zero_at(const smp_filter *f, double x, const char *what)
{
    double v = smp_filter_eval(f, x);
    if (v != 0.0)
        fail_msg("%s: k(%a) = %a outside the support", what, x, v);
    if (smp_filter_eval2(f, x, 0.0) != 0.0 || smp_filter_eval2(f, 0.0, x) != 0.0)
        fail_msg("%s: 2-D k at (%a, 0) not zero", what, x);
}

/* Near 0: +0 and -0, the subnormals, DBL_MIN; all within 1e-15 of k(0)
 * (every kernel is continuous at 0; k(0) = 0 for the odd one). */
static void at_zero_and_subnormals(void **state)
{
    (void)state;
    static const double tiny[] = { 0.0, 0x1p-1074, 0x1p-1060, 0x1.fffffffffffffp-1023, DBL_MIN,
                                   1e-300, 1e-200, 1e-20 };
    char what[96];
    for (size_t c = 0; c < NCONFIGS; c++) {
        if (configs[c].radius < 1e-200 || is_spike(&configs[c]))
            continue;   /* there 1e-200 is not small */
        smp_filter *f = make(&configs[c]), *fr = make_shaped(&configs[c], SMP_FILTER_RADIAL);
        describe(&configs[c], what, sizeof what);
        double k0 = smp_filter_eval(f, 0.0);
        assert_true(isfinite(k0));
        assert_true(smp_filter_eval(f, -0.0) == k0);
        if (is_odd(f))
            assert_true(k0 == 0.0);
        for (size_t i = 0; i < sizeof tiny / sizeof tiny[0]; i++) {
            assert_symmetric_at(f, tiny[i], what);
            if (fabs(smp_filter_eval(f, tiny[i]) - k0) > 1e-15)
                fail_msg("%s: k(%a) = %a, k(0) = %a", what, tiny[i], smp_filter_eval(f, tiny[i]), k0);
            for (int shape = 0; shape < 2; shape++) {
                double v = smp_filter_eval2(shape ? fr : f, tiny[i], -tiny[i]);
                assert_true(isfinite(v));
            }
        }
        smp_filter_free(f);
        smp_filter_free(fr);
    }
}

/* At the radius: +-r and the doubles next to it.  Inside (r and the double
 * below): finite and symmetric; outside (the double above, 2r, 1e300,
 * DBL_MAX, inf): exactly zero in 1-D and 2-D; the value at r is the limit
 * from inside (continuity within the support) and is 0 where edge_zero. */
static void at_the_radius_and_beyond(void **state)
{
    (void)state;
    char what[96];
    for (size_t c = 0; c < NCONFIGS; c++) {
        smp_filter *f = make(&configs[c]);
        describe(&configs[c], what, sizeof what);
        double r = smp_filter_radius(f);
        double in = nextafter(r, 0.0), in2 = nextafter(in, 0.0), out = nextafter(r, INFINITY);
        assert_symmetric_at(f, r, what);
        assert_symmetric_at(f, in, what);
        assert_symmetric_at(f, in2, what);
        double kr = smp_filter_eval(f, r), kin = smp_filter_eval(f, in);
        double scale = fmax(1.0, fabs(smp_filter_eval(f, 0.5 * r)));
        if (fabs(kr - kin) > 1e-12 * scale)
            fail_msg("%s: k(r) = %a but k(r - ulp) = %a", what, kr, kin);
        if (configs[c].edge_zero && fabs(kr) > 1e-12 * scale)
            fail_msg("%s: k(r) = %a, not 0", what, kr);
        if (!configs[c].edge_zero && kr == 0.0)
            fail_msg("%s: k(r) = 0 (the test's edge_zero is wrong)", what);
        const double beyond[] = { out, nextafter(out, INFINITY), 2 * r, r + 1, 1e300, DBL_MAX, INFINITY };
        for (size_t i = 0; i < sizeof beyond / sizeof beyond[0]; i++) {
            assert_zero_at(f, beyond[i], what);
            assert_zero_at(f, -beyond[i], what);
        }
        smp_filter_free(f);
        /* radial: the circle r and just outside it */
        f = make_shaped(&configs[c], SMP_FILTER_RADIAL);
        assert_true(isfinite(smp_filter_eval2(f, in, 0.0)));
        assert_true(smp_filter_eval2(f, out, 0.0) == 0.0);
        assert_true(smp_filter_eval2(f, r, r) == 0.0);
        assert_true(smp_filter_eval2(f, DBL_MAX, DBL_MAX) == 0.0);   /* hypot, no overflow to NaN */
        assert_true(smp_filter_eval2(f, -INFINITY, 0.0) == 0.0);
        smp_filter_free(f);
    }
}

/* NaN: documented as outside the support, 0, in every form. */
static void nan_is_zero(void **state)
{
    (void)state;
    const double nans[] = { NAN, -NAN };
    for (size_t c = 0; c < NCONFIGS; c++) {
        smp_filter *fs[2] = { make(&configs[c]), make_shaped(&configs[c], SMP_FILTER_RADIAL) };
        for (size_t i = 0; i < 2; i++)
            for (int shape = 0; shape < 2; shape++) {
                const smp_filter *f = fs[shape];
                assert_true(smp_filter_eval(f, nans[i]) == 0.0);
                assert_true(smp_filter_eval2(f, nans[i], 0.0) == 0.0);
                assert_true(smp_filter_eval2(f, 0.0, nans[i]) == 0.0);
                assert_true(smp_filter_eval2(f, nans[i], INFINITY) == 0.0);
                assert_true(smp_filter_eval2(f, INFINITY, nans[i]) == 0.0);
            }
        double out[2] = { 1, 1 };
        smp_filter_response(fs[0], NAN, out);
        assert_true(out[0] == 0.0 && out[1] == 0.0);
        smp_filter_response(fs[0], INFINITY, out);
        assert_true(out[0] == 0.0 && out[1] == 0.0);
        smp_filter_free(fs[0]);
        smp_filter_free(fs[1]);
    }
}

/* A dense sweep of (0, r] and its mirror: finite, symmetric bit for bit. */
static void symmetric_and_finite_everywhere(void **state)
{
    (void)state;
    char what[96];
    for (size_t c = 0; c < NCONFIGS; c++) {
        smp_filter *f = make(&configs[c]);
        describe(&configs[c], what, sizeof what);
        double r = smp_filter_radius(f);
        for (int i = 1; i <= 20000; i++)
            assert_symmetric_at(f, r * i / 20000.0, what);
        for (double x = 1.0; x < r; x += 1.0) {   /* the integers: sinc's zeros */
            assert_symmetric_at(f, x, what);
            assert_symmetric_at(f, nextafter(x, 0), what);
            assert_symmetric_at(f, nextafter(x, INFINITY), what);
            if (x > 50)
                break;
        }
        smp_filter_free(f);
    }
}

/* Simpson in long double over [lo, hi] of k(a) a^p. */
static ld simpson(const smp_filter *f, double lo, double hi, int p, int panels)
{
    ld h = ((ld)hi - lo) / panels, s = 0;
    for (int i = 0; i <= panels; i++) {
        double a = (double)(lo + i * h);
        ld w = i == 0 || i == panels ? 1 : i % 2 ? 4 : 2;
        s += w * smp_filter_eval(f, a) * (p ? (ld)a : 1.0L);
    }
    return s * h / 3;
}

/* Panels split at r/2 (Mitchell's break) and ending at r. */
static ld half_integral(const smp_filter *f, int p)
{
    double r = smp_filter_radius(f);
    int panels = 20000;
    return simpson(f, 0, r / 2, p, panels) + simpson(f, r / 2, r, p, panels);
}

/* The 1-D integral (2 int_0^r; 0 for the odd kernel), the radial 2-D
 * integral 2 pi int_0^r k(a) a da and the separable one (its square), and
 * F(0) from the frequency response: all the same numbers. */
static void integrals_agree(void **state)
{
    (void)state;
    char what[96];
    for (size_t c = 0; c < NCONFIGS; c++) {
        if (configs[c].radius > 1e3 || is_spike(&configs[c]))
            continue;   /* quadrature capped at 10^6 panels there: its own accuracy */
        smp_filter *f = make(&configs[c]);
        describe(&configs[c], what, sizeof what);
        double r = smp_filter_radius(f);
        double i1 = smp_filter_integral(f);
        ld ref = is_odd(f) ? 0.0L : 2 * half_integral(f, 0);
        if (!(fabsl(i1 - ref) <= 1e-12L * fmaxl(2 * r, fabsl(ref))))
            fail_msg("%s: integral %.17g, Simpson %.17Lg", what, i1, ref);
        double F[2];
        smp_filter_response(f, 0.0, F);
        assert_close(F[0], i1, 1e-12 * fmax(2 * r, fabs(i1)));
        assert_close(F[1], 0.0, 1e-12 * 2 * r);
        smp_filter_response(f, -0.0, F);
        assert_close(F[0], i1, 1e-12 * fmax(2 * r, fabs(i1)));
        smp_filter_response(f, 0x1p-1074, F);
        assert_close(F[0], i1, 1e-12 * fmax(2 * r, fabs(i1)));
        assert_close(smp_filter_integral2(f), i1 * i1, 1e-12 * fmax(4 * r * r, i1 * i1));
        int odd = is_odd(f);
        smp_filter_free(f);
        if (odd)
            continue;   /* a radial odd kernel is not a thing */
        f = make_shaped(&configs[c], SMP_FILTER_RADIAL);
        ld rad = 2 * 3.141592653589793238462643383279502884L * half_integral(f, 1);
        double i2 = smp_filter_integral2(f), rd = (double)rad;   /* r = 1e-300: r^2 is 0 in double */
        if (!(fabs(i2 - rd) <= 1e-11 * fmax(r * r, fabs(rd))))
            fail_msg("%s: radial integral %.17g, Simpson %.17Lg", what, i2, rad);
        smp_filter_free(f);
    }
}

/* The frequency response at huge frequencies: finite, bounded by int |k|
 * (closed forms; the quadrature ones once, it is slow there). */
static void response_at_huge_frequencies(void **state)
{
    (void)state;
    static const double nus[] = { 1e15, 1e300, DBL_MAX, -DBL_MAX };
    for (size_t c = 0; c < NCONFIGS; c++) {
        smp_filter *f = make(&configs[c]);
        enum smp_filter_kind kind = smp_filter_get_params(f)->kind;
        if (kind != SMP_FILTER_BOX && kind != SMP_FILTER_TENT &&
            kind != SMP_FILTER_BLACKMAN_HARRIS && kind != SMP_FILTER_MITCHELL) {
            smp_filter_free(f);
            continue;
        }
        double bound = 2 * smp_filter_radius(f) * fmax(1.0, fabs(smp_filter_eval(f, 0.0))) * 1.5;
        for (size_t i = 0; i < sizeof nus / sizeof nus[0]; i++) {
            double F[2];
            smp_filter_response(f, nus[i], F);
            if (!(isfinite(F[0]) && isfinite(F[1]) && fabs(F[0]) <= bound && fabs(F[1]) <= bound))
                fail_msg("%s: F(%g) = %g + %gi", configs[c].name, nus[i], F[0], F[1]);
            smp_filter_response2(f, nus[i], nus[i], F);
            assert_true(isfinite(F[0]) && isfinite(F[1]));
        }
        smp_filter_free(f);
    }
}

/* The table at the same hard arguments: zero outside, at NaN and the
 * infinities, the integral of its interpolant (trapezoids over its nodes)
 * within 2r max_error of the kernel's integral. */
static void table_agrees_at_the_extremes(void **state)
{
    (void)state;
    char what[96];
    for (size_t c = 0; c < NCONFIGS; c++) {
        if (!strcmp(configs[c].name, "cosc") || configs[c].radius > 1e3 || is_spike(&configs[c]))
            continue;   /* cosc's table is odd: test_filter.c's odd_table */
        smp_filter *f = make(&configs[c]);
        describe(&configs[c], what, sizeof what);
        smp_filter_table *tab;
        int rc = smp_filter_table_create(f, 1e-6, &tab);
        if (rc == SMP_ERANGE) {
            smp_filter_free(f);
            continue;   /* too many cells for this tolerance: refused, documented */
        }
        assert_int_equal(rc, SMP_OK);
        const struct smp_filter_table_view *t = smp_filter_table_get_view(tab);
        double r = t->radius;
        const double zeros[] = { nextafter(r, INFINITY), 2 * r, 1e300, DBL_MAX, INFINITY, NAN };
        for (size_t i = 0; i < sizeof zeros / sizeof zeros[0]; i++) {
            assert_true(smp_filter_table_eval(t, zeros[i]) == 0.0);
            assert_true(smp_filter_table_eval(t, -zeros[i]) == 0.0);
        }
        const double inside[] = { 0.0, -0.0, 0x1p-1074, 1e-300, 0.5 * r };
        for (size_t i = 0; i < sizeof inside / sizeof inside[0]; i++) {
            double v = smp_filter_table_eval(t, inside[i]);
            assert_true(v == smp_filter_table_eval(t, -inside[i]));
            assert_close(v, smp_filter_eval(f, inside[i]), 1.01 * t->max_error + 1e-15);
        }
        ld trap = 0;
        for (size_t i = 0; i < t->n; i++)
            trap += 0.5L * ((ld)t->v[i] + t->v[i + 1]) / t->scale;
        double i1 = smp_filter_integral(f);
        if (!(fabsl(2 * trap - i1) <= 2 * r * t->max_error * 1.01 + 1e-13 * 2 * r))
            fail_msg("%s: table integral %.17Lg, kernel %.17g (max error %g)", what, 2 * trap, i1, t->max_error);
        smp_filter_table_free(tab);
        smp_filter_free(f);
    }
}

/* Importance sampling at the ends of [0,1): offsets inside the support,
 * finite weights, in 1-D and 2-D, both shapes. */
static void sampler_at_the_ends_of_the_unit_interval(void **state)
{
    (void)state;
    static const double us[] = { 0.0, 0x1p-1074, 0x1p-53, 0.5, 0x1.fffffffffffffp-1 };
    for (size_t c = 0; c < NCONFIGS; c++) {
        if (configs[c].radius > 10 || (configs[c].radius > 0 && configs[c].radius < 1e-200))
            continue;   /* 64 r^2 cells of kernel integrals: keep it small */
        for (int shape = 0; shape < 2; shape++) {
            if (shape && !strcmp(configs[c].name, "cosc"))
                continue;
            smp_filter *f = make_shaped(&configs[c], shape ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE);
            smp_filter_sampler *s;
            assert_int_equal(smp_filter_sampler_create(f, 8, &s), SMP_OK);
            double r = smp_filter_radius(f);
            smp_filter_free(f);   /* the sampler keeps its own copy */
            for (size_t i = 0; i < sizeof us / sizeof us[0]; i++)
                for (size_t j = 0; j < sizeof us / sizeof us[0]; j++) {
                    double x = NAN, y = NAN;
                    double w = smp_filter_sample(s, us[i], us[j], &x, &y);
                    if (!(isfinite(w) && fabs(x) <= r && fabs(y) <= r))
                        fail_msg("%s: u (%a, %a) -> (%a, %a) weight %a", configs[c].name, us[i], us[j], x, y, w);
                }
            for (size_t i = 0; i < sizeof us / sizeof us[0]; i++) {
                double x = NAN, w = smp_filter_sample1(s, us[i], &x);
                assert_true(isfinite(w) && fabs(x) <= r);
            }
            smp_filter_sampler_free(s);
        }
    }
}

int main(int argc, char **argv)
{
    if (argc > 1)
        cmocka_set_test_filter(argv[1]);   /* one test by name, for timing */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(at_zero_and_subnormals),
        cmocka_unit_test(at_the_radius_and_beyond),
        cmocka_unit_test(nan_is_zero),
        cmocka_unit_test(symmetric_and_finite_everywhere),
        cmocka_unit_test(integrals_agree),
        cmocka_unit_test(response_at_huge_frequencies),
        cmocka_unit_test(table_agrees_at_the_extremes),
        cmocka_unit_test(sampler_at_the_ends_of_the_unit_interval),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
