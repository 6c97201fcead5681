/* ps_format_double against independent truth: strtod reads every output back
 * to the same double, and its digit count is the smallest precision p for
 * which printf("%.*g", p, v) reads back (C library conversions, not ours).
 * 10^7 random doubles (raw bit patterns, uniform [0,1), random exponents)
 * and the edge cases: zeros, subnormals, DBL_MIN/MAX, every power of 2, the
 * powers of 10, integers up to 2^53. */
#include "check.h"
#include "pointio/pointio.h"
#include "common/format_double.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Significant digits of a decimal string: no sign, exponent, point, leading
 * zeros, nor the trailing zeros of a written-out integer. */
static int significant_digits(const char *s)
{
    char d[40];
    int n = 0;
    for (const char *p = s; *p && *p != 'e'; p++)
        if (*p >= '0' && *p <= '9' && (n || *p != '0'))
            d[n++] = *p;
    if (!strchr(s, '.'))
        while (n > 1 && d[n - 1] == '0')
            n--;
    return n ? n : 1;
}

static int round_trips_at(double v, int p, char *buf)
{
    snprintf(buf, 40, "%.*g", p < 17 ? p : 17, v);   /* at most 24 characters */
    return strtod(buf, NULL) == v;
}

/* The truth, by brute force: the smallest p for which %.pg reads back. */
static int smallest_precision(double v)
{
    char b[40];
    for (int p = 1; p < 17; p++)
        if (round_trips_at(v, p, b))
            return p;
    return 17;
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* The digits and decimal exponent of a decimal string: s = D 10^E. */
static void parse_decimal(const char *s, uint64_t *D, int *E)
{
    uint64_t d = 0;
    int e = 0, frac = 0;
    const char *p = s + (*s == '-');
    for (; *p && *p != 'e'; p++) {
        if (*p == '.')
            frac = 1;
        else {
            d = d * 10 + (uint64_t)(*p - '0');
            e -= frac;
        }
    }
    if (*p == 'e')
        e += atoi(p + 1);
    while (d && d % 10 == 0) {   /* a written-out integer's zeros */
        d /= 10;
        e++;
    }
    *D = d;
    *E = e;
}

/* No decimal of fewer digits than out reads back to v: the two nearest ones
 * with one digit less are floor(D / 10) and floor(D / 10) + 1 (in units of
 * 10^(E + 1)); any shorter decimal inside v's rounding interval would put one
 * of those inside it too (the interval is convex and holds both v and out). */
static int no_shorter_reads_back(double v, const char *out)
{
    uint64_t D;
    int E;
    parse_decimal(out, &D, &E);
    if (D < 10)
        return 1;
    for (uint64_t c = D / 10; c <= D / 10 + 1; c++) {
        char s[48];
        snprintf(s, sizeof s, "%s%llue%d", v < 0 ? "-" : "", (unsigned long long)c, E + 1);
        if (c > 0 && strtod(s, NULL) == v)
            return 0;
    }
    return 1;
}

static int is_power_of_2(double v)
{
    int e;
    return fabs(frexp(v, &e)) == 0.5;
}

static long shorter_than_printf;   /* powers of 2 where ours is shorter */

/* One value, fully: reads back, nothing shorter does, and its digit count is
 * printf's smallest round-tripping precision.  The one exception: at a power
 * of 2 the rounding interval is lopsided (half as wide below), and the
 * shortest decimal may lie above v where the correctly rounded one of that
 * length, below, does not read back; then ours is shorter than printf's. */
static void check_full(double v)
{
    char out[40];
    int len = ps_format_double(v, out);
    assert_int_equal(len, (int)strlen(out));
    if (!same_bits(strtod(out, NULL), v))
        fail_msg("%.17g written as %s does not read back", v, out);
    if (!no_shorter_reads_back(v, out))
        fail_msg("%.17g written as %s: a shorter decimal reads back", v, out);
    int n = significant_digits(out), p = v == 0 ? 1 : smallest_precision(v);
    if (n < p && is_power_of_2(v))
        shorter_than_printf++;
    else if (n != p)
        fail_msg("%.17g written as %s: %d digits, printf needs %d", v, out, n, p);
}

/* One value, quickly (strtod's cost bounds this test's speed): reads back;
 * one in 4 also: nothing shorter does; one in 64 also against printf:
 * %.(n-1)g does not read back (precision only adds accuracy, so no smaller
 * one does) and %.(n)g writes the same digits. */
static void check_fast(double v, long i)
{
    char out[40], ref[40];
    ps_format_double(v, out);
    if (strtod(out, NULL) != v)
        fail_msg("%.17g written as %s does not read back", v, out);
    if (i % 4)
        return;
    if (!no_shorter_reads_back(v, out))
        fail_msg("%.17g written as %s: a shorter decimal reads back", v, out);
    if (i % 64)
        return;
    int n = significant_digits(out);
    if (n > 1 && round_trips_at(v, n - 1, ref))
        fail_msg("%.17g written as %s (%d digits), but %s reads back", v, out, n, ref);
    snprintf(ref, sizeof ref, "%.*g", n, v);
    if (strcmp(ref, out) != 0 && (strchr(ref, 'e') || strchr(ref, '.')) == (strchr(out, 'e') || strchr(out, '.')))
        fail_msg("%.17g written as %s, printf %%.%dg writes %s", v, out, n, ref);
}

static uint64_t rng = 0x9e3779b97f4a7c15u;
static uint64_t next64(void)
{
    /* splitmix64 (Steele, Lea, Flood 2014) */
    uint64_t z = (rng += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static double from_bits(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static void random_bit_patterns(void **state)
{
    (void)state;
    for (long i = 0; i < 4000000; i++) {
        double v = from_bits(next64());
        if (isfinite(v))
            check_fast(v, i);
    }
}

static void random_unit_interval(void **state)
{
    (void)state;
    for (long i = 0; i < 4000000; i++)
        check_fast((double)(next64() >> 11) * 0x1p-53, i);
}

static void random_mantissas_moderate_exponents(void **state)
{
    (void)state;
    for (long i = 0; i < 2000000; i++) {
        uint64_t u = next64();
        int e = (int)(u >> 58) - 32;   /* 2^-32 .. 2^31 */
        check_fast(ldexp(1.0 + (double)(u & ((1ull << 52) - 1)) * 0x1p-52, e), i);
    }
}

static void edge_cases(void **state)
{
    (void)state;
    static const double vals[] = {DBL_MIN, DBL_MAX, -DBL_MAX, 1 - 0x1p-53, 1 - 0x1p-52, 1 + 0x1p-52,
        5e-324, 1e-323, 1.5e-323, 0x1p-1022 - 0x1p-1074, 0x1.fffffffffffffp-1023,
        9007199254740992.0, 9007199254740991.0, 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3,
        123456789012345678.0, 1e23, 8.41e21, 5.0e-310, 2.2250738585072011e-308};
    for (size_t k = 0; k < sizeof vals / sizeof *vals; k++)
        check_full(vals[k]);
    for (int e = -1074; e <= 1023; e++) {
        double p2 = ldexp(1.0, e);
        check_full(p2);
        check_full(nextafter(p2, 0));
        check_full(nextafter(p2, INFINITY));
    }
    for (int e = -323; e <= 308; e++) {
        char s[16];
        snprintf(s, sizeof s, "1e%d", e);
        double p10 = strtod(s, NULL);
        check_full(p10);
        check_full(-p10);
        check_full(nextafter(p10, 0));
    }
    for (long i = 0; i < 20000; i++)
        check_full((double)(next64() >> (11 + i % 50)));   /* integers below 2^53 */
    for (long i = 0; i < 5000; i++)   /* subnormals, from the tiniest up */
        check_full(from_bits(next64() >> (12 + i % 52)));
    /* the lopsided-interval exception is rare: a few dozen of 2098 powers */
    print_message("powers of 2 shorter than printf's precision: %ld\n", shorter_than_printf);
    assert_true(shorter_than_printf < 100);
}

static void style(void **state)
{
    (void)state;
    static const struct { double v; const char *s; } want[] = {
        {0.0, "0"}, {-0.0, "-0"}, {0.5, "0.5"}, {0.125, "0.125"}, {-0.75, "-0.75"},
        {1e-7, "1e-07"}, {1e-5, "1e-05"}, {1.5e-5, "1.5e-05"}, {0.0001, "0.0001"},
        {0.00012, "0.00012"}, {1.0, "1"}, {100.0, "100"}, {1234.5, "1234.5"},
        {1e16, "10000000000000000"}, {1e17, "1e+17"}, {1.5e300, "1.5e+300"},
        {5e-324, "5e-324"}, {DBL_MAX, "1.7976931348623157e+308"},
        {1 - 0x1p-53, "0.9999999999999999"}, {0.1, "0.1"}, {1.0 / 3, "0.3333333333333333"},
        {9007199254740992.0, "9007199254740992"}, {INFINITY, "inf"}, {-INFINITY, "-inf"},
    };
    for (size_t k = 0; k < sizeof want / sizeof *want; k++) {
        char out[40];
        int len = ps_format_double(want[k].v, out);
        assert_string_equal(out, want[k].s);
        assert_int_equal(len, (int)strlen(want[k].s));
    }
    char out[40];
    ps_format_double(NAN, out);
    assert_non_null(strstr(out, "nan"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(style),
        cmocka_unit_test(edge_cases),
        cmocka_unit_test(random_unit_interval),
        cmocka_unit_test(random_bit_patterns),
        cmocka_unit_test(random_mantissas_moderate_exponents),
    };
    if (getenv("TEST_FILTER"))
        cmocka_set_test_filter(getenv("TEST_FILTER"));
    return cmocka_run_group_tests(tests, NULL, NULL);
}
