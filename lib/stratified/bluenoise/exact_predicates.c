/* Exact orientation and incircle signs: a floating-point filter, then exact
 * integer arithmetic when the filter cannot decide.
 *
 * Filter: Shewchuk (1997), "Adaptive precision floating-point arithmetic and
 * fast robust geometric predicates", Discrete Comput. Geom. 18:305-363,
 * section 4.  With eps = 2^-53 (the unit roundoff of double, round to
 * nearest), the determinant evaluated in double differs from the true one by
 * at most errboundA * permanent, the permanent being the same expression with
 * every product replaced by its absolute value and itself evaluated in double:
 *     orientation  errboundA = (3 + 16 eps) eps    (his ccwerrboundA)
 *     incircle     errboundA = (10 + 96 eps) eps   (his iccerrboundA).
 * The first-order coefficient bounds the relative error accumulated along
 * the expression (orientation: one rounding in each difference, one in the
 * product, one in the final difference: 3 eps); the eps^2 term covers the
 * products of those errors and the rounding of errboundA * permanent
 * itself.  Both constants are Shewchuk's as published (the errboundA of
 * orient2d and incircle in his predicates.c), not re-derived here.  When
 * |det| > bound its sign is exact.
 * The bounds assume no underflow: on the 2^-52 grid every difference is a
 * multiple of 2^-52, every product of two a multiple of 2^-104 and the
 * incircle terms multiples of 2^-208 (rounding keeps these), so every
 * nonzero intermediate is far above DBL_MIN.  They also assume each
 * operation is rounded once to double: with FLT_EVAL_METHOD != 0 (x87
 * extended precision) the filter is skipped and every call is exact.  The
 * build's -ffp-contract=off keeps the compiler from fusing a product and a
 * sum into an FMA, which the analysis does not cover.
 *
 * Exact path: v * 2^52 is an integer k with |k| < 2^54 (the domain); the
 * differences are exact in int64 (< 2^55); the incircle lifts and 2 x 2
 * minors are < 2^111, their products < 2^222 and the determinant < 2^224,
 * so a 256-bit two's complement integer holds every step. */
#include "stratified/bluenoise/exact_predicates.h"

#include <float.h>
#include <stdint.h>

#define EPS 0x1p-53
static const double orient_errbound = (3.0 + 16.0 * EPS) * EPS;
static const double incircle_errbound = (10.0 + 96.0 * EPS) * EPS;
static const int filter_on = FLT_EVAL_METHOD == 0;

/* A signed 256-bit integer, two's complement, in eight 32-bit limbs (least
 * significant first) so that a limb product plus two limbs fits uint64_t:
 * no 128-bit integers, any C11 compiler. */
struct i256 { uint32_t limb[8]; };

static struct i256 i256_from(int64_t v)
{
    struct i256 r;
    uint64_t u = (uint64_t)v;                 /* v mod 2^64, defined by C */
    uint32_t ext = v < 0 ? 0xffffffffu : 0;   /* sign extension */
    r.limb[0] = (uint32_t)u;
    r.limb[1] = (uint32_t)(u >> 32);
    for (int i = 2; i < 8; i++)
        r.limb[i] = ext;
    return r;
}

static struct i256 i256_add(struct i256 a, struct i256 b)
{
    uint64_t carry = 0;
    for (int i = 0; i < 8; i++) {
        uint64_t t = (uint64_t)a.limb[i] + b.limb[i] + carry;
        a.limb[i] = (uint32_t)t;
        carry = t >> 32;
    }
    return a;
}

/* -a = ~a + 1 (mod 2^256). */
static struct i256 i256_neg(struct i256 a)
{
    uint64_t carry = 1;
    for (int i = 0; i < 8; i++) {
        uint64_t t = (uint64_t)(uint32_t)~a.limb[i] + carry;
        a.limb[i] = (uint32_t)t;
        carry = t >> 32;
    }
    return a;
}

static struct i256 i256_sub(struct i256 a, struct i256 b)
{
    return i256_add(a, i256_neg(b));
}

/* a * b mod 2^256, schoolbook on the limbs below 2^256.  Modulo 2^256 the
 * two's complement product is the unsigned one, so it is the signed product
 * whenever that fits (always here, see the bounds above).  Each step is at
 * most (2^32-1)^2 + 2 (2^32-1) = 2^64 - 1: no overflow. */
static struct i256 i256_mul(struct i256 a, struct i256 b)
{
    struct i256 r = {{0}};
    for (int i = 0; i < 8; i++) {
        uint64_t carry = 0;
        for (int j = 0; i + j < 8; j++) {
            uint64_t t = (uint64_t)a.limb[i] * b.limb[j] + r.limb[i + j] + carry;
            r.limb[i + j] = (uint32_t)t;
            carry = t >> 32;
        }
    }
    return r;
}

static int i256_sign(struct i256 a)
{
    if (a.limb[7] >> 31)
        return -1;
    for (int i = 0; i < 8; i++)
        if (a.limb[i])
            return 1;
    return 0;
}

/* v = k 2^-52 with |k| < 2^54: scaling by a power of two and converting
 * are both exact. */
static int64_t grid_units(double v)
{
    return (int64_t)(v * 0x1p52);
}

/* (p - q) in grid units, exactly, as two 256-bit integers. */
static void difference(const double p[2], const double q[2], struct i256 out[2])
{
    out[0] = i256_from(grid_units(p[0]) - grid_units(q[0]));
    out[1] = i256_from(grid_units(p[1]) - grid_units(q[1]));
}

/* u.x v.y - u.y v.x */
static struct i256 cross(const struct i256 u[2], const struct i256 v[2])
{
    return i256_sub(i256_mul(u[0], v[1]), i256_mul(u[1], v[0]));
}

/* u.x^2 + u.y^2 */
static struct i256 lift(const struct i256 u[2])
{
    return i256_add(i256_mul(u[0], u[0]), i256_mul(u[1], u[1]));
}

static double absval(double v)
{
    return v < 0 ? -v : v;
}

static int sign_of(double v)
{
    return (v > 0) - (v < 0);
}

static int orient2d_exact(const double a[2], const double b[2], const double c[2])
{
    struct i256 ba[2], ca[2];
    difference(b, a, ba);
    difference(c, a, ca);
    return i256_sign(cross(ba, ca));
}

int smpi_orient2d_sign(const double a[2], const double b[2], const double c[2])
{
    double left = (b[0] - a[0]) * (c[1] - a[1]);
    double right = (b[1] - a[1]) * (c[0] - a[0]);
    double det = left - right;
    double bound = orient_errbound * (absval(left) + absval(right));
    if (filter_on && absval(det) > bound)
        return sign_of(det);
    return orient2d_exact(a, b, c);
}

/* Expanded along the lift column: alift (b x c) + blift (c x a) + clift (a x b),
 * with a, b, c the differences from d. */
static int incircle_exact(const double a[2], const double b[2], const double c[2],
                          const double d[2])
{
    struct i256 ad[2], bd[2], cd[2];
    difference(a, d, ad);
    difference(b, d, bd);
    difference(c, d, cd);
    struct i256 det = i256_mul(lift(ad), cross(bd, cd));
    det = i256_add(det, i256_mul(lift(bd), cross(cd, ad)));
    det = i256_add(det, i256_mul(lift(cd), cross(ad, bd)));
    return i256_sign(det);
}

int smpi_incircle_sign(const double a[2], const double b[2], const double c[2],
                      const double d[2])
{
    double adx = a[0] - d[0], ady = a[1] - d[1];
    double bdx = b[0] - d[0], bdy = b[1] - d[1];
    double cdx = c[0] - d[0], cdy = c[1] - d[1];
    double bc1 = bdx * cdy, bc2 = cdx * bdy;
    double ca1 = cdx * ady, ca2 = adx * cdy;
    double ab1 = adx * bdy, ab2 = bdx * ady;
    double alift = adx * adx + ady * ady;
    double blift = bdx * bdx + bdy * bdy;
    double clift = cdx * cdx + cdy * cdy;
    double det = alift * (bc1 - bc2) + blift * (ca1 - ca2) + clift * (ab1 - ab2);
    double permanent = (absval(bc1) + absval(bc2)) * alift
                     + (absval(ca1) + absval(ca2)) * blift
                     + (absval(ab1) + absval(ab2)) * clift;
    if (filter_on && absval(det) > incircle_errbound * permanent)
        return sign_of(det);
    return incircle_exact(a, b, c, d);
}
