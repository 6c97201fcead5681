/* Internal: what each filter family implements, and the accurate
 * trigonometric helpers the kernels share. */
#ifndef FILTER_IMPL_H
#define FILTER_IMPL_H

#include "sampling.h"

#include <math.h>

#define SMP_PI 3.14159265358979323846264338327950288

struct smp_filter_family {
    const char *name;
    /* Fills the defaults (radius and the family's parameters). */
    void (*defaults)(struct smp_filter *f);
    /* Validates and sets f->aux; NULL when there is nothing to derive. */
    int (*prepare)(struct smp_filter *f);
    /* The kernel at a = |x|, 0 <= a <= radius (odd kernels: at x > 0). */
    double (*eval)(const struct smp_filter *f, double a);
    /* Closed-form 1-D integral, or NULL (quadrature). */
    double (*integral)(const struct smp_filter *f);
    /* Closed-form real frequency response, or NULL (quadrature). */
    double (*response)(const struct smp_filter *f, double nu);
    int odd;              /* k(-x) = -k(x) */
    int negative_lobes;   /* can be negative (for parameters that allow it) */
    /* Breakpoints of the piecewise definition in units of the radius (t in
     * (0,1)), where quadrature panels must end; 0-terminated. */
    double breaks[2];
};

extern const struct smp_filter_family smp_filter_box, smp_filter_tent,
    smp_filter_gaussian, smp_filter_mitchell, smp_filter_lanczos, smp_filter_sinc,
    smp_filter_blackman_harris, smp_filter_cosc;

/* sin(pi x) and cos(pi x) with the argument reduced exactly first, so the
 * zeros at the integers (and half-integers) are kept to full relative
 * accuracy: x - round(x) is exact for every double. */
static inline double smp_sinpi(double x)
{
    double n = nearbyint(x), r = x - n;
    double s = sin(SMP_PI * r);
    return fmod(n, 2.0) == 0.0 ? s : -s;
}

static inline double smp_cospi(double x)
{
    double n = nearbyint(x), r = x - n;
    /* cos(pi r) for |r| <= 1/2 has no zero inside but at +-1/2, where it is
     * sin(pi (1/2 - |r|)) and 1/2 - |r| is exact. */
    double ar = fabs(r);
    double c = ar > 0.25 ? sin(SMP_PI * (0.5 - ar)) : cos(SMP_PI * ar);
    return fmod(n, 2.0) == 0.0 ? c : -c;
}

/* sin(pi x / d) for d > 0, reduced with one fma: x - n d is rounded once,
 * so it keeps its relative accuracy near every zero x = n d. */
static inline double smp_sinpi_ratio(double x, double d)
{
    double n = nearbyint(x / d);
    double r = fma(-n, d, x) / d;
    double s = sin(SMP_PI * r);
    return fmod(n, 2.0) == 0.0 ? s : -s;
}

/* sinc(x) = sin(pi x)/(pi x), 1 at 0; the series below 2^-12 where
 * sin(pi x) would lose nothing but the division is cheaper to avoid. */
static inline double smp_sinc(double x)
{
    double ax = fabs(x);
    if (ax < 0x1p-12) {
        double z = SMP_PI * ax;
        return 1.0 - z * z / 6.0;
    }
    return smp_sinpi(ax) / (SMP_PI * ax);
}

/* The window w(a / r), 0 <= a <= r, for smp_window w. */
double smp_window_eval(const struct smp_filter *f, double a);
/* I0, the modified Bessel function of order 0 (power series). */
double smp_bessel_i0(double x);
/* The 4-term Blackman-Harris window on s = (r - a)/r in [0,1]. */
double smp_blackman_harris_window(double r, double a);

/* Gauss-Legendre quadrature of g over [a, b] in `panels` equal panels. */
double smp_quad_gl(double (*g)(const void *ctx, double x), const void *ctx,
                   double a, double b, unsigned panels);

#endif
