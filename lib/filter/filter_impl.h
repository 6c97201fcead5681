/* Internal: what each filter family implements, and the accurate
 * trigonometric helpers the kernels share. */
#ifndef FILTER_IMPL_H
#define FILTER_IMPL_H

#include "sampling.h"

#include <math.h>

#define SMP_PI 3.14159265358979323846264338327950288

/* A filter: its parameters, validated, its family and the constants
 * derived from them (set once, by smp_filter_create(); nothing can change
 * the parameters afterwards). */
struct smp_filter {
    struct smp_filter_params p;
    const struct smpi_filter_family *fam;
    double aux[2];        /* mitchell: the outer cubic's root, hi + lo */
};

struct smpi_filter_family {
    const char *name;
    /* The family's defaults (kind, radius and its own parameters). */
    struct smp_filter_params defaults;
    /* Validates the family's own parameters and sets f->aux; NULL when there
     * is nothing to check or derive. */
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

extern const struct smpi_filter_family smpi_filter_box, smpi_filter_tent,
    smpi_filter_gaussian, smpi_filter_mitchell, smpi_filter_lanczos, smpi_filter_sinc,
    smpi_filter_blackman_harris, smpi_filter_cosc;

/* The family of a kind (lib/filter/filter_family.c), NULL out of range. */
const struct smpi_filter_family *smpi_filter_family_of(enum smp_filter_kind k);

/* A length or scale parameter (radius, sigma, tau): in (0, 1e6), not NaN. */
static inline int smpi_filter_scale_ok(double v)
{
    return v > 0.0 && v < 1e6;
}

/* The kernels are evaluated in long double and rounded once at the end:
 * on x86-64 (64-bit significand) that leaves each well-conditioned formula
 * within a fraction of an ulp of double; where long double is double the
 * same code is still correct, to a few ulps.  The formulas below are written
 * in the variables that are well conditioned (r - |x| near the radius,
 * x - round(x) near the integers), so the extra bits are not lost to
 * cancellation. */
typedef long double smpi_ld;
#define SMP_PI_L 3.141592653589793238462643383279502884L

/* sin(pi x) and cos(pi x) with the argument reduced exactly first: x -
 * round(x) is exact for every double, so the zeros keep relative accuracy. */
static inline smpi_ld smpi_sinpi(double x)
{
    double n = nearbyint(x);
    smpi_ld s = sinl(SMP_PI_L * (smpi_ld)(x - n));
    return fmod(n, 2.0) == 0.0 ? s : -s;
}

static inline smpi_ld smpi_cospi(double x)
{
    double n = nearbyint(x), r = fabs(x - n);
    /* cos(pi r), r in [0, 1/2], vanishes at 1/2: there sin(pi (1/2 - r)),
     * 1/2 - r exact. */
    smpi_ld c = r > 0.25 ? sinl(SMP_PI_L * (smpi_ld)(0.5 - r)) : cosl(SMP_PI_L * r);
    return fmod(n, 2.0) == 0.0 ? c : -c;
}

/* sin(pi x / d) for d > 0: x - n d (n the nearest integer to x/d) formed by
 * one fma, so it keeps its relative accuracy near every zero x = n d. */
static inline smpi_ld smpi_sinpi_ratio(double x, double d)
{
    double n = nearbyint(x / d);
    smpi_ld m = (smpi_ld)x - (smpi_ld)n * d;
    smpi_ld s = sinl(SMP_PI_L * m / d);
    return fmod(n, 2.0) == 0.0 ? s : -s;
}

/* sin(pi x) / (pi x); the series 1 - (pi x)^2/6 below 2^-20 avoids 0/0.
 * From 2^53 on every double is an integer, a zero of sin(pi x); infinity
 * (2 r nu overflowing in a frequency response) is the limit 0, not
 * sin(inf) = NaN. */
static inline smpi_ld smpi_sinc(double x)
{
    double ax = fabs(x);
    if (ax < 0x1p-20) {
        smpi_ld z = SMP_PI_L * ax;
        return 1.0L - z * z / 6.0L;
    }
    if (!(ax < 0x1p53))
        return 0.0L;
    return smpi_sinpi(ax) / (SMP_PI_L * ax);
}

/* The window w(a / r), 0 <= a <= r, for smp_window w. */
smpi_ld smpi_window_eval(const struct smp_filter *f, double a);
/* I0, the modified Bessel function of order 0 (power series). */
smpi_ld smpi_bessel_i0(smpi_ld x);
/* The 4-term Blackman-Harris window at a, 0 <= a <= r. */
smpi_ld smpi_blackman_harris_window(double r, double a);

/* Quadrature over [0, radius] (lib/filter/filter_quadrature.c): panels end
 * at the family's breakpoints and are at most a quarter of a unit wide. */
enum smpi_filter_integrand {
    SMPI_QUAD_K,          /* k(a) */
    SMPI_QUAD_COS,        /* k(a) cos(2 pi nu a) */
    SMPI_QUAD_SIN,        /* k(a) sin(2 pi nu a) */
    SMPI_QUAD_HANKEL      /* 2 pi a k(a) J0(2 pi nu a) */
};
double smpi_filter_quad_half(const struct smp_filter *f, double nu,
                             enum smpi_filter_integrand what);

/* 2 int_0^r k(x) cos(2 pi nu x) dx by quadrature, for the families whose
 * closed form loses accuracy somewhere. */
double smpi_filter_response_quadrature(const struct smp_filter *f, double nu);

#endif
