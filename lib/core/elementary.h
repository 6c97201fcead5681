/* Deterministic elementary functions: sin(pi x), cos(pi x), exp, expm1,
 * log, integer powers and roots, erf and the Bessel function J0, in double
 * (double-double where a step needs it), from +, -, *, / and sqrt, floor,
 * nearbyint, fabs, frexp, ldexp, fmod only.  Those are exact or correctly
 * rounded in IEEE 754, and the library is compiled with -ffp-contract=off
 * (and SSE2 or another strict double arithmetic, not x87's extended
 * registers), so every platform computes the same bits, which libm's sin,
 * exp, log, pow or j0 (their last bits differ between C libraries and
 * architectures) would not give: a sample generator, a discrepancy search,
 * a periodogram or a filter calling them would differ between machines.
 * The products that must be exact use Dekker's splitting (Dekker 1971, "A
 * floating-point technique for extending the available precision"), not
 * fma(), a library call on x86-64 without -mfma.  Accuracy of each below:
 * measured maxima over 10^6 to 10^7 arguments against __float128 (sin,
 * cos, exp, log, roots) or 20,000 against mpmath at 40 digits (erf, J0);
 * tests/test_elementary.c checks published values, closed forms and
 * identities.  elementary.c holds the elementary functions, erf_j0.c erf
 * and J0. */
#ifndef SMP_ELEMENTARY_H
#define SMP_ELEMENTARY_H

#include "core/dd.h"

#include <math.h>

/* a * b = p + *e exactly (Dekker's product: Veltkamp's split in two halves
 * of 26 bits, whose products are exact).  |a|, |b| below 2^995. */
static inline double smpi_mul_exact(double a, double b, double *e)
{
    double p = a * b;
    double ca = 134217729.0 * a, ah = ca - (ca - a), al = a - ah;
    double cb = 134217729.0 * b, bh = cb - (cb - b), bl = b - bh;
    *e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    return p;
}

/* a + b = s + *e exactly (Knuth's TwoSum). */
static inline double smpi_add_exact(double a, double b, double *e)
{
    double s = a + b, bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* sqrt(x^2 + y^2), the same bits on every platform (libm's hypot differs
 * by an ulp between glibc's x86-64 and aarch64 builds): the two squares
 * and their sum rounded as written, one sqrt; arguments beyond 2^+-500
 * scaled by a power of two first, which is exact, so nothing overflows or
 * underflows.  Within 1 ulp. */
static inline double smpi_hypot(double x, double y)
{
    double ax = fabs(x), ay = fabs(y), m = ax > ay ? ax : ay;
    if (isinf(ax) || isinf(ay))
        return INFINITY;
    if (!(m > 0x1p-500 && m < 0x1p500)) {
        if (!(m > 0))
            return m + (ax + ay);      /* 0, or NaN */
        int e;
        frexp(m, &e);
        ax = ldexp(ax, -e);
        ay = ldexp(ay, -e);
        return ldexp(sqrt(ax * ax + ay * ay), e);
    }
    return sqrt(ax * ax + ay * ay);
}

/* Double-double hi + lo (|lo| <= ulp(hi)/2) on the exact operations above:
 * the pair renormalised, a sum and a product, each with one error term
 * (Dekker 1971).  For the constants and series that J0 and Mitchell's
 * prepare need; core/dd.h's smpi_dd_* are the fma-based set the
 * discrepancy sums use. */
static inline smpi_dd smpi_ddx_make(double hi, double lo)
{
    smpi_dd r;
    r.hi = smpi_add_exact(hi, lo, &r.lo);
    return r;
}

static inline smpi_dd smpi_ddx_add(smpi_dd a, smpi_dd b)
{
    double e, s = smpi_add_exact(a.hi, b.hi, &e);
    return smpi_ddx_make(s, e + (a.lo + b.lo));
}

static inline smpi_dd smpi_ddx_mul(smpi_dd a, smpi_dd b)
{
    double e, p = smpi_mul_exact(a.hi, b.hi, &e);
    return smpi_ddx_make(p, e + (a.hi * b.lo + a.lo * b.hi));
}

/* sin(pi x), cos(pi x): the argument reduced exactly (x - nearbyint(x)),
 * then Taylor polynomials on [-1/4, 1/4] with the leading product in
 * double-double: within 1 ulp (measured 0.78 ulp; the cos polynomial
 * alone 0.55), every zero and one exact, odd and even bit for bit.  From
 * 2^52 on every double is an integer.  sin and cos of t turns are
 * smpi_sincospi(2 t) (2 t is exact): both from one reduction, the same
 * bits as smpi_sinpi and smpi_cospi. */
double smpi_sinpi(double x);
double smpi_cospi(double x);
void smpi_sincospi(double x, double *s, double *c);
/* sin(pi (xh + xl)) for |xh| <= 1/4 and |xl| <= 2^-50 |xh|: the reduced
 * argument of a double-double. */
double smpi_sinpi_dd(double xh, double xl);

/* sin(pi (xh + xl)) for 0 <= xh <= 1/2, |xl| <= 2^-50 xh (a window's
 * argument, formed in double-double), as hi + *lo to about 2^-60 of itself
 * (the first two Taylor terms in double-double): for the windows' powers
 * and cosc's cancelling difference. */
double smpi_sinpi_half(double xh, double xl, double *lo);
/* sin(pi x), cos(pi x) as hi + *lo, to about 2^-60 of themselves. */
double smpi_sinpi2(double x, double *lo);
double smpi_cospi2(double x, double *lo);

/* exp(xh + xl) and expm1(xh + xl), |xl| <= 2^-50 |xh| (xl = 0 for a double):
 * Cody-Waite reduction by ln 2 (Cody and Waite 1980, "Software manual for
 * the elementary functions"), a degree-14 Taylor polynomial on |r| <= 0.35,
 * the sums in double-double; within 1 ulp (exp measured 0.60 ulp, 0.73
 * in the subnormal range), overflowing to inf, underflowing to 0. */
double smpi_exp_dd(double xh, double xl);
double smpi_expm1_dd(double xh, double xl);
static inline double smpi_exp(double x) { return smpi_exp_dd(x, 0.0); }
static inline double smpi_expm1(double x) { return smpi_expm1_dd(x, 0.0); }

/* log x for finite x > 0 (subnormals too); -inf at 0, NaN below: fdlibm's
 * reduction to m in [sqrt(1/2), sqrt 2), Taylor series of atanh to s^23.
 * Within 1 ulp (measured 0.70). */
double smpi_log(double x);

/* x^n for an integer n >= 0, by repeated squaring (x^0 = 1). */
double smpi_pown(double x, unsigned n);

/* The n-th root of x >= 0, n >= 1: x for n = 1, sqrt for n = 2, else
 * exp(log(x) / n) and a Newton step; 0 at 0.  Within 3 ulp. */
double smpi_rootn(double x, unsigned n);

/* erf(x): erf(x) = 2/sqrt(pi) e^(-x^2) sum_n 2^n x^(2n+1) / (1 3 ... (2n+1))
 * (Abramowitz & Stegun 7.1.6), positive terms, nothing cancels; 1 from
 * x = 6 on (erfc(6) = 2e-17), below 1 the series, above it 1 - erfc by
 * its continued fraction (A&S 7.1.14).  Within 3 ulp (measured 2.4).  For
 * integrals, not inner loops: up to ~110 terms. */
double smpi_erf(double x);

/* J0, the Bessel function of the first kind of order 0: the power series
 * in double-double below x = 20 (A&S 9.1.10), above it Hankel's asymptotic
 * expansion (A&S 9.2.5, 9.2.9-10) with the phase x - pi/4 reduced in
 * double-double.  Absolute error below 1e-15 (measured 8e-17 on [0, 40]
 * and [0, 1e4]). */
double smpi_j0(double x);

#endif
