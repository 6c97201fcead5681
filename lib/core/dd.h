/* Double-double arithmetic: a value hi + lo with |lo| <= ulp(hi)/2, from the
 * error-free transformations of Knuth (TwoSum), Dekker (Fast2Sum) and the
 * FMA product (Ogita, Rump and Oishi 2005, "Accurate sum and dot product").
 * Internal to the library. */
#ifndef SMP_DD_H
#define SMP_DD_H

#include <math.h>

typedef struct { double hi, lo; } smpi_dd;

/* a + b = s + e exactly (Knuth, branch-free). */
static inline double smpi_two_sum(double a, double b, double *e)
{
    double s = a + b, bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* a + b = s + e exactly when |a| >= |b| (Dekker). */
static inline double smpi_fast_two_sum(double a, double b, double *e)
{
    double s = a + b;
    *e = b - (s - a);
    return s;
}

/* a * b = p + e exactly (one FMA). */
static inline double smpi_two_prod(double a, double b, double *e)
{
    double p = a * b;
    *e = fma(a, b, -p);
    return p;
}

static inline smpi_dd smpi_dd_add(smpi_dd a, smpi_dd b)
{
    double e, f, s = smpi_two_sum(a.hi, b.hi, &e);
    double t = smpi_two_sum(a.lo, b.lo, &f);
    e += t;
    s = smpi_fast_two_sum(s, e, &e);
    e += f;
    smpi_dd r;
    r.hi = smpi_fast_two_sum(s, e, &r.lo);
    return r;
}

/* a + b for a and b of one sign (or zero): one TwoSum of the highs, the lows
 * added plainly (Hida, Li and Bailey 2001, QD's "sloppy" add).  Nothing
 * cancels, so the result keeps about 2^-104 of itself; with opposite signs
 * it would not (use smpi_dd_add). */
static inline smpi_dd smpi_dd_add_same_sign(smpi_dd a, smpi_dd b)
{
    double e, s = smpi_two_sum(a.hi, b.hi, &e);
    e += a.lo + b.lo;
    smpi_dd r;
    r.hi = smpi_fast_two_sum(s, e, &r.lo);
    return r;
}

static inline smpi_dd smpi_dd_add_d(smpi_dd a, double b)
{
    double e, s = smpi_two_sum(a.hi, b, &e);
    e += a.lo;
    smpi_dd r;
    r.hi = smpi_fast_two_sum(s, e, &r.lo);
    return r;
}

static inline smpi_dd smpi_dd_mul(smpi_dd a, smpi_dd b)
{
    double e, p = smpi_two_prod(a.hi, b.hi, &e);
    e += a.hi * b.lo + a.lo * b.hi;
    smpi_dd r;
    r.hi = smpi_fast_two_sum(p, e, &r.lo);
    return r;
}

static inline smpi_dd smpi_dd_mul_d(smpi_dd a, double b)
{
    double e, p = smpi_two_prod(a.hi, b, &e);
    e += a.lo * b;
    smpi_dd r;
    r.hi = smpi_fast_two_sum(p, e, &r.lo);
    return r;
}

static inline smpi_dd smpi_dd_make(double hi) { smpi_dd r = {hi, 0.0}; return r; }
static inline smpi_dd smpi_dd_neg(smpi_dd a) { smpi_dd r = {-a.hi, -a.lo}; return r; }

/* pi: the double nearest pi and the double nearest what it leaves out
 * (pi - 3.141592653589793 = 1.2246467991473531772e-16...). */
static inline smpi_dd smpi_dd_pi(void)
{
    smpi_dd r = {3.141592653589793, 1.2246467991473532e-16};
    return r;
}

/* pi^2, as smpi_dd_mul(pi, pi). */
static inline smpi_dd smpi_dd_pi_squared(void)
{
    return smpi_dd_mul(smpi_dd_pi(), smpi_dd_pi());
}

/* p / q as a double-double, for small integers p, q (exact constants). */
static inline smpi_dd smpi_dd_ratio(double p, double q)
{
    smpi_dd r;
    r.hi = p / q;
    r.lo = fma(-r.hi, q, p) / q;
    return r;
}

/* a / b, one Newton correction: relative error about 2^-104. */
static inline smpi_dd smpi_dd_div(smpi_dd a, smpi_dd b)
{
    double q1 = a.hi / b.hi;
    smpi_dd r = smpi_dd_add(a, smpi_dd_neg(smpi_dd_mul_d(b, q1)));
    double q2 = r.hi / b.hi;
    smpi_dd out;
    out.hi = smpi_fast_two_sum(q1, q2, &out.lo);
    return out;
}

static inline smpi_dd smpi_dd_pow(smpi_dd a, unsigned n)
{
    smpi_dd r = smpi_dd_make(1.0);
    while (n--)
        r = smpi_dd_mul(r, a);
    return r;
}

#endif
