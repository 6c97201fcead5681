/* Internal: what each filter family implements, and the accurate
 * trigonometric helpers the kernels share. */
#ifndef FILTER_IMPL_H
#define FILTER_IMPL_H

#include "sampling.h"

#include <math.h>

#include "core/elementary.h"

#define SMP_PI 3.14159265358979323846264338327950288

/* A filter: its parameters, validated, its family and the constants
 * derived from them (set once, by smp_filter_create(); nothing can change
 * the parameters afterwards). */
struct smp_filter {
    struct smp_filter_params p;
    const struct smpi_filter_family *fam;
    double aux[14];       /* mitchell: the outer cubic's root (hi, lo), its coefficients */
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

/* The kernels are evaluated in double, from the deterministic elementary
 * functions of lib/core/elementary.h (no libm transcendental: the same
 * bits on every platform), double-double where a step would lose more than
 * an ulp.  The formulas below are written in the variables that are well
 * conditioned (r - |x| near the radius, x - round(x) near the integers). */

/* sin(pi x / d) for d > 0: m = x - n d (n the nearest integer to x/d)
 * exactly (Dekker's product, then a subtraction that cancels exactly), and
 * m / d as a double-double, so the zeros x = n d keep their relative
 * accuracy. */
static inline double smpi_sinpi_ratio(double x, double d)
{
    double n = nearbyint(x / d), e, p = smpi_mul_exact(n, d, &e);
    double m = (x - p) - e, ql;
    /* m in [-d/2, d/2] up to rounding of x / d: the quotient and its
     * remainder (exact) over d. */
    double qh = m / d, pe, pq = smpi_mul_exact(qh, d, &pe);
    ql = (((x - p) - pq) - (e + pe)) / d;
    double s;
    if (fabs(qh) <= 0.25)
        s = smpi_sinpi_dd(qh, ql);
    else
        s = smpi_sinpi(qh + ql);
    return fmod(n, 2.0) == 0.0 ? s : -s;
}

/* pi x as hi + *lo (pi in double-double, the product exact). */
static inline double smpi_pi_times(double x, double *lo)
{
    double e, h = smpi_mul_exact(3.141592653589793, x, &e);
    *lo = e + 1.2246467991473532e-16 * x;
    return h;
}

/* sin(pi x) / (pi x); the series 1 - (pi x)^2/6 below 2^-20 avoids 0/0.
 * From 2^52 on every double is an integer, a zero of sin(pi x); infinity
 * (2 r nu overflowing in a frequency response) is the limit 0, not NaN. */
static inline double smpi_sinc(double x)
{
    double ax = fabs(x);
    if (ax < 0x1p-20) {
        double z = SMP_PI * ax;
        return 1.0 - z * z / 6.0;
    }
    if (!(ax < 0x1p52))
        return 0.0;
    double lo, hi = smpi_pi_times(ax, &lo);
    /* s / (hi + lo): the quotient, corrected by its exact remainder */
    double s = smpi_sinpi(ax), q = s / hi, e, p = smpi_mul_exact(q, hi, &e);
    return q + (((s - p) - e) - q * lo) / hi;
}

/* The window w(a / r), 0 <= a <= r, for smp_window w. */
double smpi_window_eval(const struct smp_filter *f, double a);
/* The 4-term Blackman-Harris window at a, 0 <= a <= r. */
double smpi_blackman_harris_window(double r, double a);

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
