/* Double-double arithmetic: a value hi + lo with |lo| <= ulp(hi)/2, from the
 * error-free transformations of Knuth (TwoSum), Dekker (Fast2Sum) and the
 * FMA product (Ogita, Rump and Oishi 2005, "Accurate sum and dot product").
 * Internal to the library. */
#ifndef SMP_DD_H
#define SMP_DD_H

#include <math.h>

typedef struct { double hi, lo; } smp_dd;

/* a + b = s + e exactly (Knuth, branch-free). */
static inline double smp_two_sum(double a, double b, double *e)
{
    double s = a + b, bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* a + b = s + e exactly when |a| >= |b| (Dekker). */
static inline double smp_fast_two_sum(double a, double b, double *e)
{
    double s = a + b;
    *e = b - (s - a);
    return s;
}

/* a * b = p + e exactly (one FMA). */
static inline double smp_two_prod(double a, double b, double *e)
{
    double p = a * b;
    *e = fma(a, b, -p);
    return p;
}

static inline smp_dd smp_dd_add(smp_dd a, smp_dd b)
{
    double e, f, s = smp_two_sum(a.hi, b.hi, &e);
    double t = smp_two_sum(a.lo, b.lo, &f);
    e += t;
    s = smp_fast_two_sum(s, e, &e);
    e += f;
    smp_dd r;
    r.hi = smp_fast_two_sum(s, e, &r.lo);
    return r;
}

/* a + b for a and b of one sign (or zero): one TwoSum of the highs, the lows
 * added plainly (Hida, Li and Bailey 2001, QD's "sloppy" add).  Nothing
 * cancels, so the result keeps about 2^-104 of itself; with opposite signs
 * it would not (use smp_dd_add). */
static inline smp_dd smp_dd_add_same_sign(smp_dd a, smp_dd b)
{
    double e, s = smp_two_sum(a.hi, b.hi, &e);
    e += a.lo + b.lo;
    smp_dd r;
    r.hi = smp_fast_two_sum(s, e, &r.lo);
    return r;
}

static inline smp_dd smp_dd_add_d(smp_dd a, double b)
{
    double e, s = smp_two_sum(a.hi, b, &e);
    e += a.lo;
    smp_dd r;
    r.hi = smp_fast_two_sum(s, e, &r.lo);
    return r;
}

static inline smp_dd smp_dd_mul(smp_dd a, smp_dd b)
{
    double e, p = smp_two_prod(a.hi, b.hi, &e);
    e += a.hi * b.lo + a.lo * b.hi;
    smp_dd r;
    r.hi = smp_fast_two_sum(p, e, &r.lo);
    return r;
}

static inline smp_dd smp_dd_mul_d(smp_dd a, double b)
{
    double e, p = smp_two_prod(a.hi, b, &e);
    e += a.lo * b;
    smp_dd r;
    r.hi = smp_fast_two_sum(p, e, &r.lo);
    return r;
}

static inline smp_dd smp_dd_make(double hi) { smp_dd r = {hi, 0.0}; return r; }
static inline smp_dd smp_dd_neg(smp_dd a) { smp_dd r = {-a.hi, -a.lo}; return r; }

/* p / q as a double-double, for small integers p, q (exact constants). */
static inline smp_dd smp_dd_ratio(double p, double q)
{
    smp_dd r;
    r.hi = p / q;
    r.lo = fma(-r.hi, q, p) / q;
    return r;
}

/* a / b, one Newton correction: relative error about 2^-104. */
static inline smp_dd smp_dd_div(smp_dd a, smp_dd b)
{
    double q1 = a.hi / b.hi;
    smp_dd r = smp_dd_add(a, smp_dd_neg(smp_dd_mul_d(b, q1)));
    double q2 = r.hi / b.hi;
    smp_dd out;
    out.hi = smp_fast_two_sum(q1, q2, &out.lo);
    return out;
}

static inline smp_dd smp_dd_pow(smp_dd a, unsigned n)
{
    smp_dd r = smp_dd_make(1.0);
    while (n--)
        r = smp_dd_mul(r, a);
    return r;
}

#endif
