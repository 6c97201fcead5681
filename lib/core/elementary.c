/* Deterministic elementary functions (see elementary.h).  The polynomial
 * coefficients are Taylor coefficients, rounded to double from 40-digit
 * values (mpmath): on the reduced ranges used the truncation errors are
 * below 2^-62 of the results, so the roundings of the evaluation are what
 * the error bounds count. */
#include "core/elementary.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define PI_HI 3.141592653589793
#define PI_LO 1.2246467991473532e-16

/* A double-double hi + lo, |lo| <= ulp(hi)/2; only what J0 needs. */
typedef struct { double hi, lo; } dd;

static dd dd_norm(double hi, double lo)
{
    dd r;
    r.hi = smpi_add_exact(hi, lo, &r.lo);
    return r;
}

static dd dd_add(dd a, dd b)
{
    double e, s = smpi_add_exact(a.hi, b.hi, &e);
    return dd_norm(s, e + (a.lo + b.lo));
}

static dd dd_mul(dd a, dd b)
{
    double e, p = smpi_mul_exact(a.hi, b.hi, &e);
    return dd_norm(p, e + (a.hi * b.lo + a.lo * b.hi));
}

/* a / d for a double d: the quotient and one correction from the exact
 * remainder. */
static dd dd_div_d(dd a, double d)
{
    double q = a.hi / d, e, p = smpi_mul_exact(q, d, &e);
    return dd_norm(q, (((a.hi - p) - e) + a.lo) / d);
}

/* sin(pi (r + rl)), |r| <= 1/4, rl a small correction to the argument:
 * pi r in double-double, the odd Taylor terms pi^(2k+1)/(2k+1)! r^(2k+1),
 * k = 1..8 (the next, at r = 1/4, is 1e-19 of the result), on top. */
static double sin_reduced(double r, double rl)
{
    double r2 = r * r;
    double p = -5.16771278004997 + r2 * (2.5501640398773455 + r2 * (-0.5992645293207921 +
               r2 * (0.08214588661112823 + r2 * (-0.0073704309457143504 + r2 * (0.00046630280576761255 +
               r2 * (-2.1915353447830217e-05 + r2 * 7.952054001475513e-07))))));
    double e, h = smpi_mul_exact(PI_HI, r, &e);
    /* d/dr sin(pi r) = pi cos(pi r): the low part of the argument through
     * the derivative, cos to 1e-3 (the term is a few ulp at most). */
    double dcos = PI_HI * rl * (1.0 - 4.934802200544679 * r2);
    return h + (((e + PI_LO * r) + dcos) + r * (r2 * p));
}

/* cos(pi r), |r| <= 1/4: 1 - (pi r)^2/2 with r^2 and that product exact,
 * then the even Taylor terms, k = 2..8 (the next is 3e-18 of the result). */
static double cos_reduced(double r)
{
    double e2, r2 = smpi_mul_exact(r, r, &e2);
    double q = 4.0587121264167685 + r2 * (-1.3352627688545895 + r2 * (0.2353306303588932 +
               r2 * (-0.02580689139001406 + r2 * (0.0019295743094039231 + r2 * (-0.0001046381049248457 +
               r2 * (4.303069587032947e-06 + r2 * -1.3878952462213771e-07))))));
    const double c2 = -4.934802200544679, c2lo = -3.1326477543698557e-16;
    double e, h = smpi_mul_exact(c2, r2, &e);
    double es, s = smpi_add_exact(1.0, h, &es);
    return s + (es + ((e + (c2 * e2 + c2lo * r2)) + r2 * r2 * q));
}

/* n odd, for an integer-valued n below 2^53 in magnitude (exact steps). */
static int is_odd(double n)
{
    double h = 0.5 * n;
    return h != floor(h);
}

double smpi_sinpi(double x)
{
    if (!(fabs(x) < 0x1p52))
        return x - x;    /* an integer (+0), or NaN for inf and NaN */
    double n = nearbyint(x), r = x - n, s;
    if (fabs(r) <= 0.25)
        s = sin_reduced(r, 0.0);
    else   /* sin(pi r) = cos(pi (1/2 - |r|)) sign r; 1/2 - |r| exact */
        s = copysign(cos_reduced(0.5 - fabs(r)), r);
    return is_odd(n) ? -s : s;
}

double smpi_cospi(double x)
{
    if (!(fabs(x) < 0x1p52))
        return isfinite(x) ? (is_odd(fmod(x, 2.0)) ? -1.0 : 1.0) : x - x;
    double n = nearbyint(x), r = fabs(x - n), c;
    /* cos(pi r) vanishes at r = 1/2: there sin(pi (1/2 - r)), exact argument. */
    c = r <= 0.25 ? cos_reduced(r) : sin_reduced(0.5 - r, 0.0);
    return is_odd(n) ? -c : c;
}

double smpi_sinpi_dd(double xh, double xl)
{
    return sin_reduced(xh, xl);
}

/* sin(pi (r + rl)) as hi + *lo, |r| <= 1/4, to about 2^-62 of itself:
 * pi r and the cubic term -pi^3/6 r^3 in double-double, the rest (below
 * 0.003 of the result) in double. */
static double sin_reduced_dd(double r, double rl, double *lo)
{
    double e2, r2 = smpi_mul_exact(r, r, &e2);
    double ue, u = smpi_mul_exact(r, r2, &ue);    /* r^3 = u + ue */
    ue += r * e2;
    double p5 = 2.5501640398773455 + r2 * (-0.5992645293207921 + r2 * (0.08214588661112823 +
                r2 * (-0.0073704309457143504 + r2 * (0.00046630280576761255 +
                r2 * (-2.1915353447830217e-05 + r2 * 7.952054001475513e-07)))));
    const double s3 = -5.16771278004997, s3lo = 2.2665622825789447e-16;
    double e, h = smpi_mul_exact(PI_HI, r, &e);
    double p3e, p3 = smpi_mul_exact(s3, u, &p3e);
    p3e += s3 * ue + s3lo * u;
    double dcos = PI_HI * rl * (1.0 - 4.934802200544679 * r2);
    double se, s = smpi_add_exact(h, p3, &se);
    double t = se + ((e + PI_LO * r) + (p3e + dcos) + u * r2 * p5);
    return smpi_add_exact(s, t, lo);
}

/* cos(pi (r + rl)) as hi + *lo, |r| <= 1/4: as cos_reduced, the quartic
 * term in double-double too. */
static double cos_reduced_dd(double r, double rl, double *lo)
{
    double e2, r2 = smpi_mul_exact(r, r, &e2);
    double fe, r4 = smpi_mul_exact(r2, r2, &fe);
    fe += 2.0 * r2 * e2;
    double q = -1.3352627688545895 + r2 * (0.2353306303588932 +
               r2 * (-0.02580689139001406 + r2 * (0.0019295743094039231 + r2 * (-0.0001046381049248457 +
               r2 * (4.303069587032947e-06 + r2 * -1.3878952462213771e-07)))));
    const double c2 = -4.934802200544679, c2lo = -3.1326477543698557e-16;
    const double c4 = 4.0587121264167685, c4lo = -2.6602000824298645e-16;
    double e, h = smpi_mul_exact(c2, r2, &e);
    e += c2 * e2 + c2lo * r2;
    double e4, h4 = smpi_mul_exact(c4, r4, &e4);
    e4 += c4 * fe + c4lo * r4;
    double es, s = smpi_add_exact(1.0, h, &es);
    double e5, s2 = smpi_add_exact(s, h4, &e5);
    /* d/dr cos(pi r) = -pi sin(pi r) ~ -pi^2 r */
    double t = (es + e5) + ((e + e4) + r4 * r2 * q) - 9.869604401089358 * r * rl;
    return smpi_add_exact(s2, t, lo);
}

double smpi_sinpi_half(double xh, double xl, double *lo)
{
    if (xh <= 0.25)
        return sin_reduced_dd(xh, xl, lo);
    /* sin(pi x) = cos(pi t), t = 1/2 - x (exact) - xl */
    return cos_reduced_dd(0.5 - xh, -xl, lo);
}

double smpi_sinpi2(double x, double *lo)
{
    *lo = 0.0;
    if (!(fabs(x) < 0x1p52))
        return x - x;
    double n = nearbyint(x), r = x - n, s, sl;
    if (fabs(r) <= 0.25) {
        s = sin_reduced_dd(r, 0.0, &sl);
    } else {
        s = cos_reduced_dd(0.5 - fabs(r), 0.0, &sl);
        if (r < 0.0) { s = -s; sl = -sl; }
    }
    if (is_odd(n)) { s = -s; sl = -sl; }
    *lo = sl;
    return s;
}

double smpi_cospi2(double x, double *lo)
{
    *lo = 0.0;
    if (!(fabs(x) < 0x1p52))
        return isfinite(x) ? (is_odd(fmod(x, 2.0)) ? -1.0 : 1.0) : x - x;
    double n = nearbyint(x), r = fabs(x - n), c, cl;
    c = r <= 0.25 ? cos_reduced_dd(r, 0.0, &cl) : sin_reduced_dd(0.5 - r, 0.0, &cl);
    if (is_odd(n)) { c = -c; cl = -cl; }
    *lo = cl;
    return c;
}

/* 2^k for -1022 <= k <= 1023, from its bits. */
static double pow2i(int k)
{
    uint64_t b = (uint64_t)(k + 1023) << 52;
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

/* v 2^k, v in [1/2, 4): exact in the normal range; below it rounded once
 * (the first factor is exact). */
static double scale2(double v, int k)
{
    if (k > 1023)
        return v * pow2i(1023) * pow2i(k - 1023 < 1023 ? k - 1023 : 1023);
    if (k < -1020)
        return v * pow2i(k + 600) * pow2i(-600);
    return v * pow2i(k);
}

#define LN2_HI 6.93147180369123816490e-01   /* 32 bits: k LN2_HI exact for |k| < 2^21 */
#define LN2_LO 1.90821492927058770002e-10
#define INV_LN2 1.44269504088896338700e+00

/* x = k ln2 + r: k, and expm1(r) as eh + el. */
static int exp_reduce(double xh, double xl, double *eh, double *el)
{
    double k = nearbyint(xh * INV_LN2);
    double rh = xh - k * LN2_HI;            /* exact (Sterbenz) */
    double rl = xl - k * LN2_LO;
    double re, r = smpi_add_exact(rh, rl, &re);
    /* expm1(r) = r + r^2 (1/2 + r/6 + ... + r^12/14!) (the next term is
     * 4e-18 r at |r| = ln2 / 2), and the low part re through the
     * derivative e^r = 1 + r + ... */
    double q = 0.5 + r * (0.16666666666666666 + r * (0.041666666666666664 + r * (0.008333333333333333 +
               r * (0.001388888888888889 + r * (0.0001984126984126984 + r * (2.48015873015873e-05 +
               r * (2.7557319223985893e-06 + r * (2.755731922398589e-07 + r * (2.505210838544172e-08 +
               r * (2.08767569878681e-09 + r * (1.6059043836821613e-10 + r * 1.1470745597729725e-11)))))))))));
    double e2, r2 = smpi_mul_exact(r, r, &e2);
    double t = re * (1.0 + r) + (e2 * 0.5 + r2 * q);
    *eh = smpi_add_exact(r, t, el);
    return (int)k;
}

double smpi_exp_dd(double xh, double xl)
{
    if (isnan(xh))
        return xh;
    if (xh > 709.8)
        return HUGE_VAL;
    if (xh < -745.2)
        return 0.0;
    double eh, el;
    int k = exp_reduce(xh, xl, &eh, &el);
    double e, s = smpi_add_exact(1.0, eh, &e);
    return scale2(s + (e + el), k);
}

double smpi_expm1_dd(double xh, double xl)
{
    if (isnan(xh) || xh == 0.0)   /* expm1(-0) = -0 */
        return xh;
    if (xh > 40.0 || xh < -40.0)     /* 1 is below half an ulp of one side */
        return smpi_exp_dd(xh, xl) - 1.0;
    double eh, el;
    int k = exp_reduce(xh, xl, &eh, &el);
    if (k == 0)
        return eh + el;
    /* e^x - 1 = (2^k - 1) + 2^k expm1(r); 2^k - 1 exact for |k| <= 58. */
    double p = pow2i(k), e, s = smpi_add_exact(p - 1.0, p * eh, &e);
    return s + (e + p * el);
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
    dd y = dd_norm(0.25 * h, 0.25 * e), term = { 1.0, 0.0 }, sum = term;
    for (int k = 1; k < 200; k++) {
        term = dd_div_d(dd_mul(term, y), -(double)k * k);
        sum = dd_add(sum, term);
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
    double c = cos_reduced(0.5 * f), s = sin_reduced(0.5 * f, 0.0), cc, sc;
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
