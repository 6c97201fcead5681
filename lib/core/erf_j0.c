/* erf and the Bessel function J0 from the deterministic elementary
 * functions (see elementary.h): series and continued fractions in double
 * and double-double, on smpi_exp_dd and smpi_sincospi. */
#include "core/elementary.h"

#include <math.h>

/* A double-double hi + lo (smpi_ddx_* of elementary.h). */
typedef smpi_dd dd;

/* a / d for a double d: the quotient and one correction from the exact
 * remainder. */
static dd dd_div_d(dd a, double d)
{
    double q = a.hi / d, e, p = smpi_mul_exact(q, d, &e);
    return smpi_ddx_make(q, (((a.hi - p) - e) + a.lo) / d);
}

double smpi_erf(double x)
{
    if (isnan(x))
        return x;
    double a = fabs(x);
    if (a >= 6.0)
        return copysign(1.0, x);
    double e2, a2 = smpi_mul_exact(a, a, &e2);
    double w = smpi_exp_dd(-a2, -e2);
    if (a >= 1.0) {
        /* 1 - erfc(a), erfc(a) = e^(-a^2)/sqrt(pi) / (a + (1/2)/(a + 1/(a +
         * (3/2)/(a + ...)))) (A&S 7.1.14), the fraction evaluated from its
         * 300th level back; erfc < 0.16 here, so its few ulps are far
         * below one of the result. */
        double f = a;
        for (int n = 300; n >= 1; n--)
            f = a + 0.5 * n / f;
        return copysign(1.0 - w * 0.5641895835477563 / f, x);
    }
    /* sum_n 2^n a^(2n+1) / (2n+1)!!, term by term, compensated (Kahan). */
    double g = 2.0 * a2, term = a, sum = a, comp = 0.0;
    for (int n = 1; n < 200 && term > sum * 0x1p-60; n++) {
        term *= g / (2 * n + 1);
        double y = term - comp, t = sum + y;
        comp = (t - sum) - y;
        sum = t;
    }
    /* 2/sqrt(pi) as hi + lo: its rounding would be an ulp of its own. */
    double ce, c = smpi_mul_exact(1.1283791670955126, sum, &ce);
    double v = (c + (ce + 1.533545961316588e-17 * sum)) * w;
    return copysign(v, x);
}

/* J0 by its power series sum_k (-x^2/4)^k / (k!)^2 in double-double: the
 * largest term, near k = x/2, is below 8e6 for x < 20, 2^-104 of it is far
 * below 1e-17. */
static double j0_series(double x)
{
    double e, h = smpi_mul_exact(x, x, &e);
    dd y = smpi_ddx_make(0.25 * h, 0.25 * e), term = { 1.0, 0.0 }, sum = term;
    for (int k = 1; k < 200; k++) {
        term = dd_div_d(smpi_ddx_mul(term, y), -(double)k * k);
        sum = smpi_ddx_add(sum, term);
        if (2.0 * k > x && fabs(term.hi) < 1e-22)
            break;
    }
    return sum.hi + sum.lo;
}

/* J0(x) = sqrt(2 / (pi x)) (P cos chi - Q sin chi), chi = x - pi/4, with
 * P = sum_k (-1)^k b_2k, Q = sum_k (-1)^(k+1) b_(2k+1),
 * b_m = prod_{j<=m} (2j-1)^2 / (m! (8x)^m) (A&S 9.2.5, 9.2.9-10 at nu = 0),
 * summed up to the smallest term (below 1e-17 from x = 20 on). */
static double j0_asymptotic(double x)
{
    double p = 1.0, q = 0.0, b = 1.0;
    for (int m = 1; m < 100; m++) {
        double nb = b * ((2.0 * m - 1) * (2.0 * m - 1)) / (8.0 * m * x);
        if (!(nb < b) || nb < 1e-19)
            break;
        b = nb;
        switch (m & 3) {
        case 1: q -= b; break;
        case 2: p -= b; break;
        case 3: q += b; break;
        default: p += b; break;
        }
    }
    /* chi / (pi/2) = x (2/pi) - 1/2 = k + f, |f| <= 1/2, in double-double:
     * x 2/pi exact (Dekker) plus x times the low part of 2/pi. */
    double tl, th = smpi_mul_exact(x, 0.6366197723675814, &tl);
    tl += x * -3.935735335036497e-17;
    double k1 = nearbyint(th), g = ((th - k1) + tl) - 0.5;
    double k2 = nearbyint(g), f = g - k2;
    double m1 = k1 - 4.0 * floor(k1 * 0.25), m2 = k2 - 4.0 * floor(k2 * 0.25);
    int quadrant = (int)(m1 + m2) & 3;
    /* cos and sin of (pi/2) f, f/2 in [-1/4, 1/4] */
    double c, s, cc, sc;
    smpi_sincospi(0.5 * f, &s, &c);
    switch (quadrant) {   /* cos and sin of chi = (pi/2)(quadrant + f) */
    case 0: cc = c; sc = s; break;
    case 1: cc = -s; sc = c; break;
    case 2: cc = -c; sc = -s; break;
    default: cc = s; sc = -c; break;
    }
    return sqrt(0.6366197723675814 / x) * (p * cc - q * sc);
}

double smpi_j0(double x)
{
    double a = fabs(x);
    if (isnan(a))
        return a;
    if (a < 20.0)
        return j0_series(a);
    if (!(a < HUGE_VAL))
        return 0.0;
    return j0_asymptotic(a);
}
