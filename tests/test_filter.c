/* Filters: published values, closed forms, integrals and Fourier transforms
 * against quadrature written here, importance sampling, the tabulated path,
 * bad parameters and non-finite arguments. */
#define _XOPEN_SOURCE 700   /* M_PI */
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

static const char *const names[] = {
    "box", "tent", "gaussian", "mitchell", "catmull-rom", "bspline",
    "lanczos", "sinc", "blackman-harris", "cosc",
};
#define NNAMES (sizeof names / sizeof *names)

/* A family's defaults, and a filter made from parameters (the only way to
 * have one); every filter made here is freed with smp_filter_free(). */
static struct smp_filter_params params(const char *name)
{
    struct smp_filter_params p;
    assert_int_equal(smp_filter_params_default(&p, name), SMP_OK);
    return p;
}

static smp_filter *create(const struct smp_filter_params *p)
{
    smp_filter *f = NULL;
    assert_int_equal(smp_filter_create(p, &f), SMP_OK);
    assert_non_null(f);
    return f;
}

static smp_filter *make(const char *name)
{
    struct smp_filter_params p = params(name);
    return create(&p);
}

static smp_filter *reshaped(const char *name, enum smp_filter_shape shape)
{
    struct smp_filter_params p = params(name);
    p.shape = shape;
    return create(&p);
}

/* Composite Simpson in long double over [a, b] of k(x) cos(2 pi nu x) (or
 * sin), 2n panels: independent of the library's Gauss-Legendre. */
static double simpson(const smp_filter *f, double a, double b, double nu, int sine, int n)
{
    long double h = ((long double)b - a) / (2 * n), s = 0;
    for (int i = 0; i <= 2 * n; i++) {
        long double x = a + i * h;
        long double ph = 2 * 3.14159265358979323846264338327950288L * nu * x;
        long double v = smp_filter_eval(f, (double)x) * (sine ? sinl(ph) : cosl(ph));
        s += v * (i == 0 || i == 2 * n ? 1 : i % 2 ? 4 : 2);
    }
    return (double)(s * h / 3);
}

/* Mitchell & Netravali (1988): k(0) = (6 - 2B)/6, k(1) = B/6 in the units
 * where the radius is 2; Catmull-Rom k(1.5) = -1/16; cosc(1/2) = -4/pi,
 * cosc(1) = -1 (from the definition). */
static void published_values(void **state)
{
    (void)state;
    smp_filter *m = make("mitchell"), *cr = make("catmull-rom"), *bs = make("bspline");
    assert_rel(smp_filter_eval(m, 0), 8.0 / 9.0, 1e-15);
    assert_rel(smp_filter_eval(m, 1), 1.0 / 18.0, 1e-15);
    assert_rel(smp_filter_eval(cr, 0), 1.0, 1e-15);
    assert_close(smp_filter_eval(cr, 1), 0.0, 1e-17);
    assert_rel(smp_filter_eval(cr, 1.5), -0.0625, 1e-15);
    assert_rel(smp_filter_eval(bs, 0), 2.0 / 3.0, 1e-15);
    assert_rel(smp_filter_eval(bs, 1), 1.0 / 6.0, 1e-15);
    assert_close(smp_filter_eval(m, 2), 0.0, 0.0);
    smp_filter *c = make("cosc");
    assert_rel(smp_filter_eval(c, 0.5), -4.0 / M_PI, 1e-15);
    assert_rel(smp_filter_eval(c, 1.0), -1.0, 1e-15);
    assert_rel(smp_filter_eval(c, -1.0), 1.0, 1e-15);
    assert_double_eq(smp_filter_eval(c, 0.0), 0.0);
    smp_filter *s = make("sinc");
    assert_double_eq(smp_filter_eval(s, 0.0), 1.0);
    assert_double_eq(smp_filter_eval(s, 2.0), 0.0);
    assert_rel(smp_filter_eval(s, 0.5), 2.0 / M_PI, 1e-15);
    smp_filter *g = make("gaussian");
    assert_rel(smp_filter_eval(g, 0.5), exp(-0.5) - exp(-4.5), 1e-15);
    smp_filter *all[] = { m, cr, bs, c, s, g };
    for (size_t k = 0; k < sizeof all / sizeof *all; k++)
        smp_filter_free(all[k]);
}

/* Zero outside the support and at infinities, no NaN for any finite x,
 * the radius as set, continuity at the radius where the kernel is. */
static void support_and_non_finite(void **state)
{
    (void)state;
    for (size_t k = 0; k < NNAMES; k++) {
        smp_filter *f = make(names[k]);
        double r = smp_filter_radius(f);
        assert_double_eq(smp_filter_eval(f, INFINITY), 0.0);
        assert_double_eq(smp_filter_eval(f, -INFINITY), 0.0);
        assert_double_eq(smp_filter_eval(f, NAN), 0.0);
        assert_double_eq(smp_filter_eval(f, nextafter(r, INFINITY)), 0.0);
        assert_double_eq(smp_filter_eval2(f, 0.0, INFINITY), 0.0);
        double xs[] = { 1e-300, 4.9e-324, 1e-10, 0.5 * r, r, -r, 1e300, -1e300 };
        for (size_t i = 0; i < sizeof xs / sizeof *xs; i++)
            assert_false(isnan(smp_filter_eval(f, xs[i])));
        if (strcmp(names[k], "box") && strcmp(names[k], "blackman-harris") &&
            strcmp(names[k], "sinc") && strcmp(names[k], "cosc"))
            assert_close(smp_filter_eval(f, nextafter(r, 0)), 0.0, 1e-12);
        smp_filter_free(f);
    }
}

/* A Gaussian much wider than sigma: exp(-r^2/2s^2) is below the long double
 * range (r/s = 200), and k = exp(-x^2/2s^2) - that is still exp(-x^2/2s^2),
 * not 0 * inf = NaN (a bug found by test_stress_filters). */
static void wide_gaussian_is_finite(void **state)
{
    (void)state;
    struct smp_filter_params p = params("gaussian");
    p.radius = 100.0;
    smp_filter *g = create(&p);
    assert_double_eq(smp_filter_eval(g, 0.0), 1.0);
    assert_rel(smp_filter_eval(g, 1.0), exp(-2.0), 1e-15);
    assert_double_eq(smp_filter_eval(g, 50.0), 0.0);   /* exp(-5000) underflows */
    assert_double_eq(smp_filter_eval(g, 100.0), 0.0);
    assert_false(isnan(smp_filter_integral(g)));
    smp_filter_free(g);
}

/* Lanczos with a subnormal tau (accepted: tau > 0): a/tau overflows a
 * double; the kernel is a spike of width tau, 0 away from it, never NaN
 * (a bug found by test_stress_filters). */
static void narrow_lanczos_is_finite(void **state)
{
    (void)state;
    struct smp_filter_params p = params("lanczos");
    p.tau = 0x1p-1070;
    smp_filter *l = create(&p);
    assert_double_eq(smp_filter_eval(l, 0.0), 1.0);
    assert_double_eq(smp_filter_eval(l, 0.5), 0.0);
    assert_double_eq(smp_filter_eval(l, -2.5), 0.0);
    assert_double_eq(smp_filter_eval(l, 3.0), 0.0);
    assert_false(isnan(smp_filter_integral(l)));
    smp_filter_free(l);
}

/* Closed-form responses where 2 r nu overflows a double (box and tent of
 * radius 1e6, Blackman-Harris at DBL_MAX): the limit 0, not NaN (a bug
 * found by test_stress_filters). */
static void responses_at_the_largest_frequency(void **state)
{
    (void)state;
    static const char *const which[] = { "box", "tent", "blackman-harris" };
    for (size_t k = 0; k < 3; k++)
        for (int big = 0; big < 2; big++) {
            struct smp_filter_params p = params(which[k]);
            if (big)
                p.radius = 999999.5;
            smp_filter *f = create(&p);
            double F[2];
            smp_filter_response(f, DBL_MAX, F);
            assert_double_eq(F[0], 0.0);
            assert_double_eq(F[1], 0.0);
            smp_filter_response(f, -DBL_MAX, F);
            assert_double_eq(F[0], 0.0);
            smp_filter_free(f);
        }
}

/* The parameters smp_filter_create() refuses: SMP_EINVAL, nothing made
 * (*out untouched), whatever the family. */
static void refused(const struct smp_filter_params *p)
{
    smp_filter *sentinel = (smp_filter *)&sentinel, *f = sentinel;
    assert_int_equal(smp_filter_create(p, &f), SMP_EINVAL);
    assert_ptr_equal(f, sentinel);
}

static void bad_parameters_are_refused(void **state)
{
    (void)state;
    struct smp_filter_params p;
    assert_int_equal(smp_filter_params_default(&p, "nosuch"), SMP_EINVAL);
    assert_int_equal(smp_filter_params_default(&p, NULL), SMP_EINVAL);
    assert_int_equal(smp_filter_params_default(NULL, "box"), SMP_EINVAL);
    smp_filter *f = NULL;
    assert_int_equal(smp_filter_create(NULL, &f), SMP_EINVAL);
    assert_null(f);
    p = params("box");
    assert_int_equal(smp_filter_create(&p, NULL), SMP_EINVAL);
    /* The radius, for every family: <= 0, NaN, infinite, past 1e6. */
    const double radii[] = { 0.0, -0.0, -1.0, NAN, INFINITY, -INFINITY, 1e6 };
    for (size_t k = 0; k < NNAMES; k++)
        for (size_t i = 0; i < sizeof radii / sizeof *radii; i++) {
            p = params(names[k]);
            p.radius = radii[i];
            refused(&p);
        }
    /* Each family's own parameters; windows, kinds and shapes out of their
     * enumerations; Kaiser's alpha. */
    enum field { SIGMA, TAU, B, C, WINDOW, KAISER_ALPHA, KIND, SHAPE };
    static const struct { const char *name; enum field field; double value; } bad[] = {
        { "gaussian", SIGMA, 0.0 }, { "gaussian", SIGMA, -0.5 }, { "gaussian", SIGMA, NAN },
        { "gaussian", SIGMA, INFINITY }, { "gaussian", SIGMA, 1e6 },
        { "lanczos", TAU, 0.0 }, { "lanczos", TAU, -1.0 }, { "lanczos", TAU, NAN },
        { "lanczos", TAU, INFINITY }, { "lanczos", TAU, 1e6 },
        { "catmull-rom", B, NAN }, { "catmull-rom", B, INFINITY }, { "catmull-rom", B, 1000.5 },
        { "mitchell", C, -INFINITY }, { "mitchell", C, NAN }, { "mitchell", C, -1e300 },
        { "sinc", WINDOW, SMP_WINDOW_COUNT }, { "cosc", WINDOW, -1 },
        { "cosc", KAISER_ALPHA, -1.0 }, { "sinc", KAISER_ALPHA, 100.5 }, { "sinc", KAISER_ALPHA, NAN },
        { "box", KIND, SMP_FILTER_KIND_COUNT }, { "box", KIND, -1 }, { "tent", SHAPE, 2 },
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        p = params(bad[i].name);
        double v = bad[i].value;
        switch (bad[i].field) {
        case SIGMA: p.sigma = v; break;
        case TAU: p.tau = v; break;
        case B: p.b = v; break;
        case C: p.c = v; break;
        case WINDOW: p.window = (enum smp_window)(int)v; break;
        case KAISER_ALPHA: p.window = SMP_WINDOW_KAISER; p.alpha = v; break;
        case KIND: p.kind = (enum smp_filter_kind)(int)v; break;
        case SHAPE: p.shape = (enum smp_filter_shape)(int)v; break;
        }
        refused(&p);
    }
    /* The limits themselves are accepted. */
    p = params("cosc");
    p.window = SMP_WINDOW_KAISER;
    p.alpha = 100.0;
    f = create(&p);
    smp_filter_free(f);
    p = params("mitchell");
    p.b = p.c = -1000.0;
    f = create(&p);
    smp_filter_free(f);
    assert_int_equal(smp_window_from_name("kaiser"), SMP_WINDOW_KAISER);
    assert_int_equal(smp_window_from_name("nope"), -1);
}

/* No filter can be used stale: the derived constants are computed by
 * smp_filter_create(), the only way to have a filter, and the parameters
 * the caller keeps are a copy.  Catmull-Rom (B = 0, C = 1/2, radius 2) made
 * from the Mitchell defaults with C changed is k(1.5) = -1/16 (Mitchell &
 * Netravali 1988, eq. 8: (-B - 6C) t^3 + (6B + 30C) t^2 + (-12B - 48C) t +
 * (8B + 24C), over 6, at t = 1.5), not the -0.0446 the Mitchell root gave
 * when the old value struct was changed and not prepared again. */
static void a_filter_is_never_stale(void **state)
{
    (void)state;
    struct smp_filter_params p = params("mitchell");
    p.b = 0.0;
    p.c = 0.5;
    smp_filter *cr = create(&p);
    assert_rel(smp_filter_eval(cr, 1.5), -0.0625, 1e-15);
    assert_rel(smp_filter_eval(cr, -1.5), -0.0625, 1e-15);
    /* The caller's parameters changed after: the filter does not see it. */
    p.c = 1.0 / 3.0;
    assert_rel(smp_filter_eval(cr, 1.5), -0.0625, 1e-15);
    /* The parameters read back are the ones it was made from. */
    const struct smp_filter_params *q = smp_filter_get_params(cr);
    assert_int_equal(q->kind, SMP_FILTER_MITCHELL);
    assert_int_equal(q->shape, SMP_FILTER_SEPARABLE);
    assert_double_eq(q->radius, 2.0);
    assert_double_eq(q->b, 0.0);
    assert_double_eq(q->c, 0.5);
    assert_true(smp_filter_has_negative_lobes(cr));
    /* The preset by name is the same kernel. */
    smp_filter *named = make("catmull-rom");
    assert_double_eq(smp_filter_eval(named, 1.5), smp_filter_eval(cr, 1.5));
    /* A sampler and a table keep what they need: the filter may go first. */
    smp_filter_sampler *s;
    smp_filter_table *t;
    assert_int_equal(smp_filter_sampler_create(cr, 0, &s), SMP_OK);
    assert_int_equal(smp_filter_table_create(cr, 1e-9, &t), SMP_OK);
    smp_filter_free(cr);
    smp_filter_free(named);
    assert_close(smp_filter_table_eval(smp_filter_table_get_view(t), 1.5), -0.0625, 1e-9);
    double x, w = smp_filter_sample1(s, 0.5, &x);
    assert_true(fabs(x) <= 2.0 && isfinite(w));
    smp_filter_sampler_free(s);
    smp_filter_table_free(t);
}

/* Every _free takes NULL; the defaults by name are the documented ones. */
static void free_null_and_defaults(void **state)
{
    (void)state;
    smp_filter_free(NULL);
    smp_filter_sampler_free(NULL);
    smp_filter_table_free(NULL);
    static const struct { const char *name; enum smp_filter_kind kind; double radius; } d[] = {
        { "box", SMP_FILTER_BOX, 0.5 }, { "tent", SMP_FILTER_TENT, 1.0 },
        { "triangle", SMP_FILTER_TENT, 1.0 }, { "gaussian", SMP_FILTER_GAUSSIAN, 1.5 },
        { "mitchell", SMP_FILTER_MITCHELL, 2.0 }, { "catmull-rom", SMP_FILTER_MITCHELL, 2.0 },
        { "bspline", SMP_FILTER_MITCHELL, 2.0 }, { "lanczos", SMP_FILTER_LANCZOS, 3.0 },
        { "sinc", SMP_FILTER_SINC, 3.0 }, { "blackman-harris", SMP_FILTER_BLACKMAN_HARRIS, 2.0 },
        { "cosc", SMP_FILTER_COSC, 3.0 },
    };
    for (size_t k = 0; k < sizeof d / sizeof *d; k++) {
        struct smp_filter_params p = params(d[k].name);
        assert_int_equal(p.kind, d[k].kind);
        assert_int_equal(p.shape, SMP_FILTER_SEPARABLE);
        assert_int_equal(p.window, SMP_WINDOW_NONE);
        assert_double_eq(p.radius, d[k].radius);
        smp_filter *f = create(&p);
        assert_double_eq(smp_filter_radius(f), d[k].radius);
        smp_filter_free(f);
    }
    struct smp_filter_params g = params("gaussian"), m = params("mitchell"), l = params("lanczos");
    assert_double_eq(g.sigma, 0.5);
    assert_double_eq(m.b, 1.0 / 3.0);
    assert_double_eq(m.c, 1.0 / 3.0);
    assert_double_eq(l.tau, 3.0);
    assert_string_equal(smp_filter_name(SMP_FILTER_TENT), "tent");
    assert_string_equal(smp_filter_name(SMP_FILTER_BLACKMAN_HARRIS), "blackman-harris");
    assert_null(smp_filter_name(SMP_FILTER_KIND_COUNT));
}

/* Integrals: closed forms (box 2r, tent r, mitchell r/2, cosc 0) and every
 * kernel against Simpson to 1e-12. */
static void integrals(void **state)
{
    (void)state;
    smp_filter *b = make("box"), *t = make("tent"), *m = make("mitchell");
    assert_rel(smp_filter_integral(b), 1.0, 1e-15);
    assert_rel(smp_filter_integral(t), 1.0, 1e-15);
    assert_rel(smp_filter_integral(m), 1.0, 1e-15);
    smp_filter_free(b);
    smp_filter_free(t);
    smp_filter_free(m);
    for (size_t k = 0; k < NNAMES; k++) {
        smp_filter *f = make(names[k]);
        double r = smp_filter_radius(f);
        /* Simpson per smooth piece: mitchell breaks at r/2. */
        double ref = simpson(f, -r, -r / 2, 0, 0, 20000) + simpson(f, -r / 2, r / 2, 0, 0, 40000) +
                     simpson(f, r / 2, r, 0, 0, 20000);
        if (!strcmp(names[k], "box"))
            ref = 2 * r;   /* Simpson sees the jump at the ends */
        assert_close(smp_filter_integral(f), ref, 1e-12);
        smp_filter_free(f);
    }
    /* 2-D: separable is the square; radial against polar Simpson. */
    smp_filter *g = make("gaussian");
    double i1 = smp_filter_integral(g);
    assert_close(smp_filter_integral2(g), i1 * i1, 1e-14);
    smp_filter_free(g);
    g = reshaped("gaussian", SMP_FILTER_RADIAL);
    /* 2 pi int_0^r k(rho) rho d rho, closed form for the pbrt Gaussian:
     * 2 pi s^2 (1 - E) - pi r^2 E. */
    double s2 = 0.25, E = exp(-1.5 * 1.5 / (2 * s2));
    assert_close(smp_filter_integral2(g), 2 * M_PI * s2 * (1 - E) - M_PI * 2.25 * E, 1e-12);
    smp_filter_free(g);
}

/* Frequency responses: analytic box and tent, quadrature for the others,
 * all against Simpson; cosc's is imaginary. */
static void frequency_responses(void **state)
{
    (void)state;
    const double nus[] = { 0.0, 0.1, 0.37, 0.5, 1.3, 2.5 };
    for (size_t k = 0; k < NNAMES; k++) {
        smp_filter *f = make(names[k]);
        double r = smp_filter_radius(f);
        for (size_t i = 0; i < sizeof nus / sizeof *nus; i++) {
            double out[2];
            smp_filter_response(f, nus[i], out);
            int odd = !strcmp(names[k], "cosc");
            double ref = simpson(f, -r, -r / 2, nus[i], odd, 20000) +
                         simpson(f, -r / 2, r / 2, nus[i], odd, 40000) +
                         simpson(f, r / 2, r, nus[i], odd, 20000);
            if (!strcmp(names[k], "box"))
                ref = sin(2 * M_PI * nus[i] * r) / (M_PI * (nus[i] ? nus[i] : 1)) + (nus[i] ? 0 : 2 * r - sin(2 * M_PI * r) / M_PI);
            if (odd) {
                assert_close(out[0], 0.0, 0.0);
                assert_close(out[1], -ref, 1e-10);
            } else {
                assert_close(out[0], ref, 1e-10);
                assert_close(out[1], 0.0, 0.0);
            }
        }
        smp_filter_free(f);
    }
    /* The box's transform is sin(2 pi nu r)/(pi nu), exactly. */
    smp_filter *b = make("box");
    double out[2];
    smp_filter_response(b, 0.8, out);
    assert_rel(out[0], sin(2 * M_PI * 0.8 * 0.5) / (M_PI * 0.8), 1e-14);
    smp_filter_free(b);
}

/* Radial 2-D transform against a direct polar double integral of
 * k(rho) cos(2 pi q rho cos theta) (no Bessel function here). */
static void radial_response(void **state)
{
    (void)state;
    smp_filter *f = reshaped("mitchell", SMP_FILTER_RADIAL);
    double radius = smp_filter_radius(f);
    const double qs[] = { 0.0, 0.2, 0.45 };
    for (size_t i = 0; i < 3; i++) {
        int nr = 1000, nt = 200;
        long double s = 0;
        for (int a = 0; a < nr; a++) {
            double rho = (a + 0.5) * radius / nr;
            long double inner = 0;
            for (int b = 0; b < nt; b++) {
                double th = (b + 0.5) * 2 * M_PI / nt;
                inner += cosl(2 * M_PI * qs[i] * rho * cos(th));
            }
            s += smp_filter_eval(f, rho) * rho * inner * (2 * M_PI / nt);
        }
        double ref = (double)(s * radius / nr), out[2];
        smp_filter_response2(f, qs[i] * 0.6, qs[i] * 0.8, out);
        assert_close(out[0], ref, 2e-6);
    }
    smp_filter_free(f);
    /* Separable 2-D is the product of the 1-D transforms. */
    smp_filter *t = make("tent");
    double a[2], b[2], c[2];
    smp_filter_response(t, 0.3, a);
    smp_filter_response(t, 0.7, b);
    smp_filter_response2(t, 0.3, 0.7, c);
    assert_rel(c[0], a[0] * b[0], 1e-15);
    smp_filter_free(t);
}

/* Importance sampling: E[w] = int k and E[w x^2] = int k x^2 (stratified u),
 * samples in the support, constant weight for the box. */
static void importance_sampling(void **state)
{
    (void)state;
    const char *which[] = { "box", "gaussian", "mitchell", "lanczos" };
    for (int shape = 0; shape < 2; shape++)
        for (size_t k = 0; k < 4; k++) {
            smp_filter *f = reshaped(which[k], shape ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE);
            double radius = smp_filter_radius(f);
            smp_filter_sampler *s;
            assert_int_equal(smp_filter_sampler_create(f, 0, &s), SMP_OK);
            int n = 1000;
            long double sw = 0, sx2 = 0;
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    double x, y, w = smp_filter_sample(s, (i + 0.5) / n, (j + 0.5) / n, &x, &y);
                    assert_true(fabs(x) <= radius && fabs(y) <= radius);
                    sw += w;
                    sx2 += w * x * x;
                    if (k == 0 && !shape)
                        assert_rel(w, 1.0, 1e-12);
                }
            double I = smp_filter_integral2(f);
            assert_close((double)(sw / ((long double)n * n)), I, 1e-2 * fabs(I) + 1e-4);
            /* int k(x) k(y) x^2 (separable), by the 1-D Simpson here. */
            if (!shape) {
                double r = radius, i2 = 0, h = 2 * r / 20000;
                for (int q = 0; q <= 20000; q++) {
                    double x = -r + q * h;
                    i2 += smp_filter_eval(f, x) * x * x * (q == 0 || q == 20000 ? 1 : q % 2 ? 4 : 2);
                }
                i2 *= h / 3 * smp_filter_integral(f);
                assert_close((double)(sx2 / ((long double)n * n)), i2, 1e-2 * fabs(i2) + 5e-3);
            }
            /* 1-D, finely stratified: E[w] = int k to 1e-4. */
            if (!shape) {
                long double s1 = 0;
                for (int i = 0; i < 200000; i++) {
                    double x;
                    s1 += smp_filter_sample1(s, (i + 0.5) / 200000, &x);
                }
                assert_close((double)(s1 / 200000), smp_filter_integral(f), 1e-4);
            }
            smp_filter_sampler_free(s);
            smp_filter_free(f);
        }
}

/* The table: measured error below what was asked, checked here on a grid
 * of its own; its size grows as the tolerance shrinks. */
static void tabulated_fast_path(void **state)
{
    (void)state;
    const char *which[] = { "gaussian", "mitchell", "lanczos", "tent", "blackman-harris" };
    for (size_t k = 0; k < 5; k++) {
        smp_filter *f = make(which[k]);
        double r = smp_filter_radius(f);
        size_t prev = 0;
        for (double tol = 1e-3; tol >= 1e-7; tol /= 100) {
            smp_filter_table *t;
            assert_int_equal(smp_filter_table_create(f, tol, &t), SMP_OK);
            const struct smp_filter_table_view *tv = smp_filter_table_get_view(t);
            assert_true(tv->max_error <= tol);
            assert_true(tv->n >= prev);
            assert_double_eq(tv->radius, r);
            prev = tv->n;
            for (int i = 0; i < 100000; i++) {
                double x = -r + 2 * r * (i + 0.37) / 100000;
                assert_close(smp_filter_table_eval(tv, x), smp_filter_eval(f, x), tol * 1.01);
            }
            smp_filter_table_free(t);
        }
        smp_filter_free(f);
    }
}

/* The odd table (cosc): within tol of the kernel on both sides, the sign
 * of x applied (exactly antisymmetric), 0 at 0, and at the closed form
 * cos(pi x)/x - sin(pi x)/(pi x^2): -1 at x = 1, -4/pi at x = 1/2. */
static void odd_table(void **state)
{
    (void)state;
    smp_filter *c = make("cosc"), *m = make("mitchell");
    double r = smp_filter_radius(c);
    for (double tol = 1e-3; tol >= 1e-7; tol /= 100) {
        smp_filter_table *t = NULL;
        assert_int_equal(smp_filter_table_create(c, tol, &t), SMP_OK);
        const struct smp_filter_table_view *tv = smp_filter_table_get_view(t);
        assert_int_equal(tv->odd, 1);
        assert_true(tv->max_error <= tol);
        double worst = 0.0;
        for (int i = 0; i < 100000; i++) {
            double x = r * (i + 0.37) / 100000, k = smp_filter_eval(c, x);
            double p = smp_filter_table_eval(tv, x), q = smp_filter_table_eval(tv, -x);
            worst = fmax(worst, fmax(fabs(p - k), fabs(q + k)));
            assert_true(q == -p);
            if (fabs(k) > 2 * tol)   /* the sign right on both sides */
                assert_true((p > 0) == (k > 0) && (q > 0) == (k < 0));
        }
        assert_true(worst <= tol * 1.01);
        assert_true(smp_filter_table_eval(tv, 0.0) == 0.0);
        assert_true(smp_filter_table_eval(tv, -0.0) == 0.0);
        assert_close(smp_filter_table_eval(tv, 1.0), -1.0, tol);
        assert_close(smp_filter_table_eval(tv, -1.0), 1.0, tol);
        assert_close(smp_filter_table_eval(tv, 0.5), -4.0 / M_PI, tol);
        assert_close(smp_filter_table_eval(tv, -0.5), 4.0 / M_PI, tol);
        assert_true(smp_filter_table_eval(tv, r) == 0.0 && smp_filter_table_eval(tv, -r) == 0.0);
        smp_filter_table_free(t);
    }
    smp_filter_table *t = NULL;
    assert_int_equal(smp_filter_table_create(m, 1e-6, &t), SMP_OK);
    assert_int_equal(smp_filter_table_get_view(t)->odd, 0);
    smp_filter_table_free(t);
    smp_filter_free(m);
    smp_filter_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(published_values),
        cmocka_unit_test(support_and_non_finite),
        cmocka_unit_test(wide_gaussian_is_finite),
        cmocka_unit_test(narrow_lanczos_is_finite),
        cmocka_unit_test(responses_at_the_largest_frequency),
        cmocka_unit_test(bad_parameters_are_refused),
        cmocka_unit_test(a_filter_is_never_stale),
        cmocka_unit_test(free_null_and_defaults),
        cmocka_unit_test(integrals),
        cmocka_unit_test(frequency_responses),
        cmocka_unit_test(radial_response),
        cmocka_unit_test(importance_sampling),
        cmocka_unit_test(tabulated_fast_path),
        cmocka_unit_test(odd_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
