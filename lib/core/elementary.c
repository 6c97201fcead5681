/* Deterministic elementary functions (see elementary.h): sin(pi x) and
 * cos(pi x) in double and double-double, exp and expm1, log, integer powers
 * and roots.  log follows fdlibm (Sun, 1993): log(1+f) = f - (f^2/2 -
 * s (f^2/2 + R(s^2))) with s = f / (2 + f).  Every polynomial is a plain
 * Taylor series (coefficients pi^n/n!, 1/n!, 2/(2k+1), rounded to double
 * from 40-digit values) taken far enough that truncation is below 2^-60
 * of the result on the reduced range, so the roundings of the evaluation
 * are what the error bounds count.  Where two versions existed (the
 * samplers' core/det_math and the filters'), the one kept is the more
 * accurate against __float128: these sin(pi r) and cos(pi r) kernels
 * (5 10^6 arguments on |r| in [1/8, 1/4], where the error peaks: 0.779 /
 * 0.550 ulp, 4.2% / 0.7% misrounded, against 0.792 / 0.588 ulp, 4.3% /
 * 1.1%, for fdlibm's kernels on the double-double 2 pi t) and this exp
 * (10^6 arguments: 0.60 ulp, 0.8% misrounded, against 0.83 ulp, 6.6%). */
#include "core/elementary.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define PI_HI 3.141592653589793
#define PI_LO 1.2246467991473532e-16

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

/* |x| >= 2^52 (an integer) or not finite. */
static double cospi_huge(double x)
{
    return isfinite(x) ? (is_odd(fmod(x, 2.0)) ? -1.0 : 1.0) : x - x;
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
        return cospi_huge(x);
    double n = nearbyint(x), r = fabs(x - n), c;
    /* cos(pi r) vanishes at r = 1/2: there sin(pi (1/2 - r)), exact argument. */
    c = r <= 0.25 ? cos_reduced(r) : sin_reduced(0.5 - r, 0.0);
    return is_odd(n) ? -c : c;
}

/* The two above from one reduction, the same bits. */
void smpi_sincospi(double x, double *s, double *c)
{
    if (!(fabs(x) < 0x1p52)) {
        *s = x - x;
        *c = cospi_huge(x);
        return;
    }
    double n = nearbyint(x), r = x - n, a = fabs(r), sr, cr;
    if (a <= 0.25) {
        sr = sin_reduced(r, 0.0);
        cr = cos_reduced(a);
    } else {   /* 1/2 - |r| exact */
        sr = copysign(cos_reduced(0.5 - a), r);
        cr = sin_reduced(0.5 - a, 0.0);
    }
    int odd = is_odd(n);
    *s = odd ? -sr : sr;
    *c = odd ? -cr : cr;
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

/* cos(pi (r + rl)) as hi + *lo, |r| <= 1/4: 1 - (pi r)^2/2 with r^2 and
 * that product exact, the quartic term in double-double too, the rest of
 * the even Taylor terms (k = 3..8) in double. */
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

/* ln 2 = LN2_HI + LN2_LO, LN2_HI with 21 trailing zero bits: k LN2_HI is
 * exact for |k| < 2^21 (fdlibm's split). */
#define LN2_HI 0x1.62e42fee00000p-1
#define LN2_LO 0x1.a39ef35793c76p-33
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


double smpi_log(double x)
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

double smpi_pown(double x, unsigned n)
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

double smpi_rootn(double x, unsigned n)
{
    if (n == 1 || x == 0 || isinf(x) || isnan(x))
        return x;
    if (n == 2)
        return sqrt(x);
    /* log x carries an absolute error of about ulp(log x), which exp turns
     * into a relative one of |log x| / n ulps (several for small x); one
     * Newton step on y^n = x, whose y^n is good to about log2(n) ulps,
     * takes it below an ulp or two */
    double y = smpi_exp(smpi_log(x) / (double)n);
    double p = smpi_pown(y, n);
    if (p >= 0x1p-1022 && p <= 0x1p1023 && x >= 0x1p-1022)
        y += y * ((x / p - 1) / (double)n);
    return y;
}
