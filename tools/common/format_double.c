/* ps_format_double: the shortest decimal that reads back to the same double.
 *
 * The digits come from Schubfach (R. Giulietti, "The Schubfach way to render
 * doubles", 2020): v = c 2^q is scaled by 10^-k, k = floor(log10 2^q), with a
 * 128-bit over-approximation g of 10^-k and "round to odd" products, so that
 * the rounding interval of v, in units of 10^k, is known exactly enough to
 * decide between the (at most) one multiple of 10 inside it and the two
 * integers around v.  The result is the shortest digit string inside the
 * interval, the closest one to v when several have that length.
 *
 * Style (the same as printf("%.*g", p, v) where p is that digit count, except
 * that integers up to 17 digits are written out): scientific, "d.ddde-05",
 * when the decimal exponent X is < -4 or > 16, otherwise plain ("0.125",
 * "0.0001", "1234.5", "100", "9007199254740992").  Exponents have a sign and
 * at least two digits, as C's.  "-0" keeps its sign; nan and inf are written
 * "nan", "inf", "-inf" (they never reach a point-set file). */
#include "common/format_double.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "common/pow10_table.h"   /* pow10_table, pow10_u64 */

/* a b = hi 2^64 + lo, from four 32-bit products: no 128-bit integer type,
 * which 32-bit targets and MSVC lack. */
static uint64_t mul_64x64(uint64_t a, uint64_t b, uint64_t *lo)
{
    uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    *lo = (mid << 32) | (p00 & 0xffffffffu);
    return p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

/* The number of bits of f > 0 (a binary search: no __builtin_clzll). */
static int bit_length(uint64_t f)
{
    int n = 1;
    for (int step = 32; step > 0; step /= 2)
        if (f >> step) {
            f >>= step;
            n += step;
        }
    return n;
}

/* floor(q log10 2), floor(log10(3/4 2^q)), floor(p log2 10): exact over the
 * ranges used here (|q| <= 1100, |p| <= 330; checked by brute force when the
 * constants were chosen). */
static int floor_log10_pow2(int q) { return (q * 1262611) >> 22; }
static int floor_log10_three_quarters_pow2(int q) { return (q * 1262611 - 524031) >> 22; }
static int floor_log2_pow10(int p) { return (p * 1741647) >> 19; }

/* floor(g cp / 2^128), its lowest bit set when the rest is not (nearly) zero. */
static uint64_t round_to_odd(const uint64_t g[2], uint64_t cp)
{
    uint64_t xlo, xhi = mul_64x64(g[1], cp, &xlo);
    uint64_t ylo, yhi = mul_64x64(g[0], cp, &ylo);
    (void)xlo;
    ylo += xhi;   /* y = g[0] cp + floor(g[1] cp / 2^64) < 2^128 */
    yhi += ylo < xhi;
    return yhi | (ylo > 1);
}

struct decimal {
    uint64_t f;   /* digits, no trailing zeros */
    int e;        /* v = f 10^e */
};

static struct decimal trim(uint64_t f, int e)
{
    while (f % 10 == 0) {
        f /= 10;
        e++;
    }
    return (struct decimal){f, e};
}

/* Schubfach for a finite, nonzero double of significand c and exponent q. */
static struct decimal schubfach(uint64_t c, int q, int lower_closer)
{
    int even = (c & 1) == 0;
    uint64_t cbl = 4 * c - 2 + (uint64_t)lower_closer, cb = 4 * c, cbr = 4 * c + 2;
    int k = lower_closer ? floor_log10_three_quarters_pow2(q) : floor_log10_pow2(q);
    int h = q + floor_log2_pow10(-k) + 1;
    const uint64_t *g = pow10_table[-k - POW10_P_MIN];
    uint64_t vbl = round_to_odd(g, cbl << h), vb = round_to_odd(g, cb << h);
    uint64_t vbr = round_to_odd(g, cbr << h);
    uint64_t lower = vbl + !even, upper = vbr - !even;
    uint64_t s = vb >> 2;
    if (s >= 10) {
        /* the one multiple of 10 (in these units) the interval may hold */
        uint64_t sp = s / 10;
        int up_in = lower <= 40 * sp, wp_in = 40 * sp + 40 <= upper;
        if (up_in != wp_in)
            return trim(sp + (uint64_t)wp_in, k + 1);
    }
    int u_in = lower <= 4 * s, w_in = 4 * s + 4 <= upper;
    if (u_in != w_in)
        return trim(s + (uint64_t)w_in, k);
    /* both s and s + 1 inside: the closer, ties to even */
    uint64_t mid = 4 * s + 2;
    int round_up = vb > mid || (vb == mid && (s & 1));
    return trim(s + (uint64_t)round_up, k);
}

static struct decimal to_decimal(uint64_t bits)
{
    uint64_t m = bits & ((UINT64_C(1) << 52) - 1);
    int be = (int)(bits >> 52 & 0x7ff);
    if (be == 0)
        return schubfach(m, -1074, 0);
    uint64_t c = m | UINT64_C(1) << 52;
    int q = be - 1075;
    /* integers below 2^53 are their own shortest form */
    if (q <= 0 && q >= -52 && (c & ((UINT64_C(1) << -q) - 1)) == 0)
        return trim(c >> -q, 0);
    return schubfach(c, q, m == 0 && be > 1);
}

static const char two_digits[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Decimal digits of f > 0: t = floor(bits log10 2) (1233 / 4096 ~ log10 2)
 * digits or t + 1, since 10^(t-1) < 2^(bits-1) <= f < 2^bits < 10^(t+1). */
static int digit_count(uint64_t f)
{
    int bits = bit_length(f);
    int n = (bits * 1233) >> 12;
    return n + (f >= pow10_u64[n]);
}

/* The m digits of a 32-bit value into out[0..m-1], two at a time. */
static void put_digits32(char *out, uint32_t v, int m)
{
    char *p = out + m;
    while (m >= 2) {
        p -= 2;
        memcpy(p, two_digits + 2 * (v % 100), 2);
        v /= 100;
        m -= 2;
    }
    if (m)
        *--p = (char)('0' + v);
}

/* The n digits of f into out[0..n-1]: the last 8 and the rest apart, in
 * 32-bit arithmetic (f < 10^17). */
static void put_digits(char *out, uint64_t f, int n)
{
    if (n <= 8) {
        put_digits32(out, (uint32_t)f, n);
        return;
    }
    put_digits32(out, (uint32_t)(f / 100000000), n - 8);
    put_digits32(out + n - 8, (uint32_t)(f % 100000000), 8);
}

/* Exponent "e+XX" / "e-XXX" at p; returns its length. */
static int put_exponent(char *p, int x)
{
    unsigned a = (unsigned)(x < 0 ? -x : x);
    p[0] = 'e';
    p[1] = x < 0 ? '-' : '+';
    if (a >= 100) {
        p[2] = (char)('0' + a / 100);
        memcpy(p + 3, two_digits + 2 * (a % 100), 2);
        return 5;
    }
    memcpy(p + 2, two_digits + 2 * a, 2);
    return 4;
}

/* d[.ddd]e+XX: the digits written one place to the right, the first moved
 * back in front of the point. */
static int put_scientific(char *p, uint64_t f, int n, int x)
{
    put_digits(p + 1, f, n);
    p[0] = p[1];
    int len = 1;
    if (n > 1) {
        p[1] = '.';
        len = n + 1;
    }
    return len + put_exponent(p + len, x);
}

/* Plain notation for a decimal exponent x in [-4, 16]. */
static int put_plain(char *p, uint64_t f, int n, int x)
{
    if (x < 0) {
        memcpy(p, "0.00000", 8);   /* "0." and -x - 1 zeros */
        put_digits(p + 1 - x, f, n);
        return 1 - x + n;
    }
    if (n <= x + 1) {
        put_digits(p, f, n);
        memset(p + n, '0', (size_t)(x + 1 - n));
        return x + 1;
    }
    /* the integer part and the fraction apart, the point between */
    uint64_t scale = pow10_u64[n - x - 1];
    put_digits(p, f / scale, x + 1);
    p[x + 1] = '.';
    put_digits(p + x + 2, f % scale, n - x - 1);
    return n + 1;
}

int ps_format_double(double v, char *buf)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    char *p = buf;
    if (bits >> 63)
        *p++ = '-';
    if (!isfinite(v)) {
        memcpy(p, isnan(v) ? "nan" : "inf", 4);
        return (int)(p - buf) + 3;
    }
    if ((bits << 1) == 0) {
        memcpy(p, "0", 2);
        return (int)(p - buf) + 1;
    }
    struct decimal d = to_decimal(bits & ~(UINT64_C(1) << 63));
    int n = digit_count(d.f), x = d.e + n - 1;
    p += (x < -4 || x > 16) ? put_scientific(p, d.f, n, x) : put_plain(p, d.f, n, x);
    *p = '\0';
    return (int)(p - buf);
}
