/* Elementary functions with the same bits on every platform (det_math.h).
 * The reductions are those of fdlibm (Sun, 1993): exact quadrant reduction,
 * log(1+f) = f - (f^2/2 - s (f^2/2 + R(s^2))) with s = f / (2 + f), exp by
 * k ln 2 + r with ln 2 split so that k ln2_hi is exact; the polynomials
 * here are plain Taylor series (coefficients 1/n! and 2/(2k+1), correctly
 * rounded hexadecimal literals) taken far enough that truncation is below
 * 2^-60 relative on the reduced range. */
#include <math.h>

#include "core/det_math.h"

/* Dekker's product a * b = p + e exactly, without fma (which is exact too,
 * but a library call where the hardware has none). */
static double two_prod(double a, double b, double *e)
{
    const double split = 134217729.0;   /* 2^27 + 1 */
    double p = a * b;
    double ta = split * a, ah = ta - (ta - a), al = a - ah;
    double tb = split * b, bh = tb - (tb - b), bl = b - bh;
    *e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    return p;
}

/* sin and cos of x = xh + xl, |x| <= pi/4 (+ a rounding). */
static void kernel_sincos(double xh, double xl, double *s, double *c)
{
    double x2l, x2 = two_prod(xh, xh, &x2l);
    x2l += 2 * xh * xl;   /* x^2 = x2 + x2l to about 2^-106 */
    /* sin x = x - x^3/3! + ... + x^17/17!; the first omitted term is below
     * 2^-66 of sin x on |x| <= pi/4 */
    double ps = -0x1.5555555555555p-3 + x2 * (0x1.1111111111111p-7 +
                x2 * (-0x1.a01a01a01a01ap-13 + x2 * (0x1.71de3a556c734p-19 +
                x2 * (-0x1.ae64567f544e4p-26 + x2 * (0x1.6124613a86d09p-33 +
                x2 * (-0x1.ae7f3e733b81fp-41 + x2 * 0x1.952c77030ad4ap-49))))));
    /* sin(xh + xl) = sin xh + xl cos xh, cos xh = 1 - x^2/2 to this order */
    *s = xh + (xl * (1 - 0.5 * x2) + xh * x2 * ps);
    /* cos x = 1 - x^2/2 + x^4 (1/4! - x^2/6! + ... + x^14/18!) */
    double pc = 0x1.5555555555555p-5 + x2 * (-0x1.6c16c16c16c17p-10 +
                x2 * (0x1.a01a01a01a01ap-16 + x2 * (-0x1.27e4fb7789f5cp-22 +
                x2 * (0x1.1eed8eff8d898p-29 + x2 * (-0x1.93974a8c07c9dp-37 +
                x2 * (0x1.ae7f3e733b81fp-45 + x2 * -0x1.6827863b97d97p-53))))));
    /* 1 - x2/2 is w plus the part of it w loses (fdlibm's __kernel_cos) */
    double hz = 0.5 * x2, w = 1 - hz;
    *c = w + (((1 - w) - hz) + (x2 * x2 * pc - 0.5 * x2l));
}

void smpi_det_sincos_turn(double t, double *s, double *c)
{
    if (!isfinite(t)) {
        *s = *c = t - t;   /* NaN */
        return;
    }
    /* t = q/4 + r exactly, |r| <= 1/8: 4t is exact, so is the nearest
     * integer q, and t - q/4 loses nothing (the two are within a factor 2,
     * or q = 0) */
    double q = nearbyint(4 * t), r = t - 0.25 * q;
    int quadrant = (int)(q - 4 * floor(0.25 * q));
    /* 2 pi r as a double-double: 2 pi = P_HI + P_LO to 2^-106 */
    const double P_HI = 0x1.921fb54442d18p+2, P_LO = 0x1.1a62633145c07p-52;
    double xl, xh = two_prod(r, P_HI, &xl);
    xl += r * P_LO;
    double h = xh + xl;
    xl -= h - xh;
    double sr, cr;
    kernel_sincos(h, xl, &sr, &cr);
    switch (quadrant) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
    }
}

/* ln 2 = LN2_HI + LN2_LO, LN2_HI with 21 trailing zero bits: k LN2_HI is
 * exact for |k| < 2^21 (fdlibm's split). */
static const double LN2_HI = 0x1.62e42fee00000p-1, LN2_LO = 0x1.a39ef35793c76p-33;

double smpi_det_log(double x)
{
    if (!(x > 0))
        return x == 0 ? -HUGE_VAL : (x - x) / (x - x);
    if (isinf(x))
        return x;
    int e;
    double m = frexp(x, &e);   /* x = m 2^e, m in [1/2, 1), exact */
    if (m < 0x1.6a09e667f3bcdp-1) {   /* sqrt(1/2): m in [sqrt(1/2), sqrt 2) */
        m *= 2;
        e--;
    }
    double f = m - 1;   /* exact (Sterbenz) */
    double s = f / (2 + f), z = s * s;
    /* R = 2 atanh(s)/s - 2 = sum 2 z^k / (2k + 1), k = 1..11: the first
     * omitted term is below 2^-66 for |s| <= 0.1716 */
    double R = z * (0x1.5555555555555p-1 + z * (0x1.999999999999ap-2 +
               z * (0x1.2492492492492p-2 + z * (0x1.c71c71c71c71cp-3 +
               z * (0x1.745d1745d1746p-3 + z * (0x1.3b13b13b13b14p-3 +
               z * (0x1.1111111111111p-3 + z * (0x1.e1e1e1e1e1e1ep-4 +
               z * (0x1.af286bca1af28p-4 + z * (0x1.8618618618618p-4 +
               z * 0x1.642c8590b2164p-4))))))))));
    double hfsq = 0.5 * f * f, k = (double)e;
    return k * LN2_HI + (f - ((hfsq - (s * (hfsq + R) + k * LN2_LO))));
}

double smpi_det_exp(double x)
{
    if (isnan(x))
        return x;
    if (x > 709.8)
        return HUGE_VAL;
    if (x < -745.2)
        return 0;
    /* x = k ln 2 + r, |r| <= ln2 / 2 (+ a rounding) */
    double k = nearbyint(x * 0x1.71547652b82fep+0);
    double hi = x - k * LN2_HI, lo = k * LN2_LO, r = hi - lo;
    double rl = (hi - r) - lo;   /* r + rl = hi - lo to 2^-106 */
    /* exp r - 1 - r = r^2 (1/2! + r/3! + ... + r^11/13!): the first omitted
     * term is below 2^-57 of exp r on |r| <= 0.35 */
    double p = 0x1.0000000000000p-1 + r * (0x1.5555555555555p-3 +
               r * (0x1.5555555555555p-5 + r * (0x1.1111111111111p-7 +
               r * (0x1.6c16c16c16c17p-10 + r * (0x1.a01a01a01a01ap-13 +
               r * (0x1.a01a01a01a01ap-16 + r * (0x1.71de3a556c734p-19 +
               r * (0x1.27e4fb7789f5cp-22 + r * (0x1.ae64567f544e4p-26 +
               r * (0x1.1eed8eff8d898p-29 + r * 0x1.6124613a86d09p-33))))))))));
    /* exp(r + rl) = exp r (1 + rl) */
    double y = 1 + (r + (rl * (1 + r) + r * r * p));
    return ldexp(y, (int)k);   /* exact unless the result is subnormal */
}

double smpi_det_pown(double x, unsigned n)
{
    double y = 1;
    while (n) {
        if (n & 1)
            y *= x;
        n >>= 1;
        if (n)
            x *= x;
    }
    return y;
}

double smpi_det_rootn(double x, unsigned n)
{
    if (n == 1 || x == 0 || isinf(x) || isnan(x))
        return x;
    if (n == 2)
        return sqrt(x);
    /* log x carries an absolute error of about ulp(log x), which exp turns
     * into a relative one of |log x| / n ulps (several for small x); one
     * Newton step on y^n = x, whose y^n is good to about log2(n) ulps,
     * takes it below an ulp or two */
    double y = smpi_det_exp(smpi_det_log(x) / (double)n);
    double p = smpi_det_pown(y, n);
    if (p >= 0x1p-1022 && p <= 0x1p1023 && x >= 0x1p-1022)
        y += y * ((x / p - 1) / (double)n);
    return y;
}
