/* The deterministic elementary functions of lib/core/elementary.h.
 * Under the filters, against published values: J0 from Abramowitz &
 * Stegun table 9.1 (x <= 17.5; the x = 1, 2, 5 values to the table's 18
 * decimals) and beyond it, with the zeros of J0, from mpmath 1.3 besselj,
 * besseljzero at 40 digits; erf (A&S table 7.1 and mpmath), exp and expm1
 * (mpmath); sin(pi x) and cos(pi x) at the points where they are
 * algebraic, and their exact zeros and ones.  Bounds: what elementary.h
 * states (1 ulp for sinpi, cospi, exp, expm1; 3 ulp for erf; 1e-15
 * absolute for J0).
 * Under the samplers, star bounds and periodograms (sin and cos of a turn,
 * log, exp, powers, roots), against closed forms (exact quadrant values,
 * sin 30 deg = 1/2, cos 36 deg = (1 + sqrt 5)/4, log 2^k = k ln 2, exact
 * powers and roots), identities (s^2 + c^2 = 1, periodicity and symmetry
 * bit for bit, exp log x = x) and, within two ulps, the C library's
 * functions (glibc's are within an ulp; an error of ours larger than two
 * is ours). */
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "core/elementary.h"

static double ulps(double v, double ref)
{
    double u = fabs(ref) < DBL_MIN ? 0x1p-1074 : nextafter(fabs(ref), INFINITY) - fabs(ref);
    return fabs(v - ref) / u;
}

static void j0_matches_published_values(void **state)
{
    (void)state;
    static const double t[][2] = {
        { 0.5, 0.9384698072408129042284047 },  { 1, 0.7651976865579665514497175 },
        { 2, 0.2238907791412356680518275 },    { 3, -0.2600519549019334376241547 },
        { 5, -0.177596771314338304347397 },    { 8, 0.1716508071375539060908694 },
        { 10, -0.2459357644513483351977609 },  { 15, -0.01422447282678077323386427 },
        { 19.5, 0.1788538270401728929681415 }, { 20, 0.1670246643405831547273205 },
        { 20.5, 0.1150969602536747623087375 }, { 25, 0.09626678327595811617350334 },
        { 30, -0.08636798358104021133596232 }, { 50, 0.05581232766925181500475048 },
        { 100, 0.01998585030422312242422839 }, { 1000, 0.02478668615242017456133073 },
        { 1e6, 0.000331043013739873740987963 },
    };
    for (size_t i = 0; i < sizeof t / sizeof *t; i++) {
        assert_close(smpi_j0(t[i][0]), t[i][1], 1e-15);
        assert_close(smpi_j0(-t[i][0]), t[i][1], 1e-15);
    }
    assert_close(smpi_j0(0.0), 1.0, 0.0);
    /* at the zeros (rounded to double: |J0'| <= 0.52 times half an ulp) */
    static const double zeros[] = { 2.4048255576957727686, 5.5200781102863106496, 8.653727912911012217,
                                    30.634606468431975118, 93.463718781944774171 };
    for (size_t i = 0; i < sizeof zeros / sizeof *zeros; i++)
        assert_close(smpi_j0(zeros[i]), 0.0, 1e-15);
    /* continuity across the switch from the series to the expansion */
    assert_close(smpi_j0(nextafter(20.0, 0.0)), smpi_j0(20.0), 1e-15);
    assert_true(isnan(smpi_j0(NAN)));
    assert_close(smpi_j0(INFINITY), 0.0, 0.0);
}

static void erf_matches_published_values(void **state)
{
    (void)state;
    static const double t[][2] = {
        { 1e-10, 1.128379167095512573892398e-10 }, { 0.1, 0.1124629160182848922032751 },
        { 0.5, 0.5204998778130465376827467 },      { 1, 0.8427007929497148693412206 },
        { 1.5, 0.9661051464753107270669763 },      { 2, 0.9953222650189527341620693 },
        { 3, 0.9999779095030014145586272 },        { 4, 0.9999999845827420997199811 },
        { 5, 0.999999999998462540205572 },         { 5.9, 0.9999999999999999280959022 },
    };
    for (size_t i = 0; i < sizeof t / sizeof *t; i++) {
        if (!(ulps(smpi_erf(t[i][0]), t[i][1]) <= 3.0))
            fail_msg("erf(%g) = %.17g, expected %.17g", t[i][0], smpi_erf(t[i][0]), t[i][1]);
        assert_true(smpi_erf(-t[i][0]) == -smpi_erf(t[i][0]));
    }
    assert_true(smpi_erf(6.0) == 1.0 && smpi_erf(1e300) == 1.0 && smpi_erf(0.0) == 0.0);
}

static void exp_and_expm1_match_published_values(void **state)
{
    (void)state;
    static const double t[][3] = {
        { -700, 9.859676543759770856705373e-305, -1.0 },
        { -20, 2.06115362243855782796594e-9, -0.9999999979388463775614422 },
        { -1, 0.3678794411714423215955238, -0.6321205588285576784044762 },
        { -0.25, 0.7788007830714048682451703, -0.2211992169285951317548297 },
        { 1e-10, 1.000000000100000000005, 1.000000000050000000001667e-10 },
        { 0.5, 1.648721270700128146848651, 0.6487212707001281468486508 },
        { 1, 2.718281828459045235360287, 1.718281828459045235360287 },
        { 10, 22026.4657948067165169579, 22025.4657948067165169579 },
        { 700, 1.01423205473500450945533e+304, 1.01423205473500450945533e+304 },
    };
    for (size_t i = 0; i < sizeof t / sizeof *t; i++) {
        if (!(ulps(smpi_exp(t[i][0]), t[i][1]) <= 1.0))
            fail_msg("exp(%g) = %.17g, expected %.17g", t[i][0], smpi_exp(t[i][0]), t[i][1]);
        if (!(ulps(smpi_expm1(t[i][0]), t[i][2]) <= 1.0))
            fail_msg("expm1(%g) = %.17g, expected %.17g", t[i][0], smpi_expm1(t[i][0]), t[i][2]);
    }
    /* exact cases, limits, powers of two */
    assert_true(smpi_exp(0.0) == 1.0 && smpi_expm1(0.0) == 0.0);
    assert_true(smpi_expm1(1e-300) == 1e-300);
    assert_true(smpi_exp(800.0) == INFINITY && smpi_exp(-800.0) == 0.0 && smpi_expm1(-800.0) == -1.0);
    assert_true(smpi_exp(-745.0) > 0.0 && smpi_exp(-745.0) < 1e-322);   /* subnormal, not 0 */
}

/* smpi_hypot: Pythagorean triples exactly (their squares and sums are exact
 * doubles, so sqrt is the one rounding), the same scaled by powers of two
 * far beyond the squares' range (2^+-600: exact scaling), within 1 ulp of
 * a correctly rounded reference (libm's hypot, correctly rounded in glibc
 * 2.35 on) elsewhere, and the special values. */
static void hypot_exact_and_scaled(void **state)
{
    (void)state;
    static const double t[][3] = { {3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {20, 21, 29}, {119, 120, 169} };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        assert_true(smpi_hypot(t[i][0], t[i][1]) == t[i][2]);
        assert_true(smpi_hypot(-t[i][1], t[i][0]) == t[i][2]);
        assert_true(smpi_hypot(ldexp(t[i][0], 600), ldexp(t[i][1], 600)) == ldexp(t[i][2], 600));
        assert_true(smpi_hypot(ldexp(t[i][0], -600), ldexp(t[i][1], -600)) == ldexp(t[i][2], -600));
    }
    assert_true(smpi_hypot(1e308, 1e308) == hypot(1e308, 1e308));   /* no overflow */
    assert_true(smpi_hypot(0.0, 0.0) == 0.0 && smpi_hypot(-0.0, 2.5) == 2.5);
    assert_true(smpi_hypot(INFINITY, NAN) == INFINITY && isnan(smpi_hypot(NAN, 1.0)));
    uint64_t z = 0x9e3779b97f4a7c15u;
    for (int k = 0; k < 100000; k++) {
        z = z * 6364136223846793005u + 1442695040888963407u;
        double x = (double)(z >> 11) * 0x1p-53 * 8 - 4, y = (double)(z & 0xfffff) * 0x1p-18;
        assert_true(ulps(smpi_hypot(x, y), hypot(x, y)) <= 1.0);
    }
}

static void sinpi_cospi_at_algebraic_points(void **state)
{
    (void)state;
    /* sin(pi/6) = 1/2, sin(pi/4) = sqrt(2)/2, sin(pi/3) = sqrt(3)/2, and
     * with period 2, odd symmetry and the shift by 1/2 to cos. */
    const double h2 = 0.70710678118654752440, h3 = 0.86602540378443864676;
    /* 1/6 and 1/3 are rounded (by 2^-55 of themselves: 0.2 ulp of the
     * value), so only at n = 0; n + 1/4 is exact for every n. */
    assert_true(ulps(smpi_sinpi(1.0 / 6.0), 0.5) <= 1.0);
    assert_true(ulps(smpi_cospi(1.0 / 3.0), 0.5) <= 1.0);
    assert_true(ulps(smpi_cospi(1.0 / 6.0), h3) <= 1.0);
    assert_true(ulps(smpi_sinpi(1.0 / 3.0), h3) <= 1.0);
    for (int n = -6; n <= 6; n++) {
        double sg = (n & 1) ? -1.0 : 1.0;
        assert_true(ulps(smpi_sinpi(n + 0.25), sg * h2) <= 1.0);
        assert_true(ulps(smpi_cospi(n + 0.25), sg * h2) <= 1.0);
        assert_true(ulps(smpi_sinpi(n - 0.25), -sg * h2) <= 1.0);
        assert_true(smpi_sinpi(n) == 0.0);
        assert_true(smpi_cospi(n + 0.5) == 0.0);
        assert_true(smpi_sinpi(n + 0.5) == sg && smpi_cospi(n) == sg);
    }
    /* near a zero: sin(pi (n + e)) = (-1)^n pi e (1 - (pi e)^2/6), e exact */
    for (int k = 20; k <= 50; k += 5) {   /* 3 + 2^-k exact; (pi e)^4/120 negligible */
        /* pi e as hi + lo (pi's two parts times a power of two: exact) */
        double e = ldexp(1.0, -k), pe = 3.141592653589793 * e, pl = 1.2246467991473532e-16 * e;
        double ref = pe + (pl - pe * (pe * pe / 6.0));
        assert_true(ulps(smpi_sinpi(3.0 + e), -ref) <= 1.0);
        assert_true(ulps(smpi_cospi(2.5 + e), -ref) <= 1.0);
    }
    assert_true(smpi_sinpi(0x1p60) == 0.0 && smpi_cospi(0x1p60) == 1.0);
    assert_true(isnan(smpi_sinpi(INFINITY)) && isnan(smpi_cospi(NAN)));
    /* the double-double forms: sin^2 + cos^2 = 1 to the 2^-60 elementary.h
     * states (a double sin and cos would leave 2^-53) */
    for (double x = 0.013; x < 2.0; x += 0.0731) {
        double sl, s = smpi_sinpi2(x, &sl), cl, c = smpi_cospi2(x, &cl);
        double e1, p1 = smpi_mul_exact(s, s, &e1), e2, p2 = smpi_mul_exact(c, c, &e2);
        e1 += 2.0 * s * sl;
        e2 += 2.0 * c * cl;
        double f, t = smpi_add_exact(p1, p2, &f);
        assert_close((t - 1.0) + (f + e1 + e2), 0.0, 0x1p-60);
    }
}

static const double PI = 3.14159265358979323846;
static const double LN2 = 0.69314718055994530942;

static uint64_t rng_state = 0x853c49e6748fea9bu;
static double urand(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}

/* |a - b| within n units in the last place of b. */
static void assert_ulps(double a, double b, double n)
{
    if (!(ulps(a, b) <= n))
        fail_msg("%.17g is %.3g ulp from %.17g (bound %g)", a, ulps(a, b), b, n);
}

/* sin and cos of t turns, as the samplers and the periodograms take them:
 * sin(pi 2t) and cos(pi 2t), 2t exact. */
static void sincos_turn(double t, double *s, double *c)
{
    smpi_sincospi(2 * t, s, c);
}

static void sincos_turn_closed_forms(void **state)
{
    (void)state;
    double s, c;
    static const double quarter[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    for (int q = -8; q <= 8; q++) {   /* multiples of a quarter turn: exact */
        sincos_turn(q * 0.25, &s, &c);
        assert_double_eq(s, quarter[(q + 8) % 4][0]);
        assert_double_eq(c, quarter[(q + 8) % 4][1]);
    }
    /* dyadic turns are exact inputs: within an ulp (the references'
     * sqrt are correctly rounded, so 1.5 ulps with the nested ones) */
    sincos_turn(1.0 / 8, &s, &c);
    assert_ulps(s, sqrt(0.5), 1);
    assert_ulps(c, sqrt(0.5), 1);
    sincos_turn(1.0 / 16, &s, &c);   /* 22.5 degrees */
    assert_ulps(s, sqrt(2 - sqrt(2.0)) / 2, 1.5);
    assert_ulps(c, sqrt(2 + sqrt(2.0)) / 2, 1.5);
    sincos_turn(-3.0 / 16, &s, &c);  /* -67.5 degrees */
    assert_ulps(s, -sqrt(2 + sqrt(2.0)) / 2, 1.5);
    assert_ulps(c, sqrt(2 - sqrt(2.0)) / 2, 1.5);
    /* 1/12, 1/6, 1/10, 1/5 turn round on input, by up to ulp(t)/2, which
     * moves sin and cos by up to 2 pi ulp(t)/2: about 1.2 ulps of the
     * result at 1/5 turn; with the reference's rounding, 2.5 ulps */
    sincos_turn(1.0 / 12, &s, &c);   /* 30 degrees */
    assert_ulps(s, 0.5, 2.5);
    assert_ulps(c, sqrt(3.0) / 2, 2.5);
    sincos_turn(1.0 / 6, &s, &c);    /* 60 degrees */
    assert_ulps(s, sqrt(3.0) / 2, 2.5);
    assert_ulps(c, 0.5, 2.5);
    sincos_turn(1.0 / 10, &s, &c);   /* 36 degrees */
    assert_ulps(c, (1 + sqrt(5.0)) / 4, 2.5);
    sincos_turn(1.0 / 5, &s, &c);    /* 72 degrees */
    assert_ulps(c, (sqrt(5.0) - 1) / 4, 2.5);
    sincos_turn(5.0 / 12, &s, &c);   /* 150 degrees */
    assert_ulps(s, 0.5, 2.5);
    assert_ulps(c, -sqrt(3.0) / 2, 2.5);
}

static void sincos_turn_identities_and_libm(void **state)
{
    (void)state;
    for (int i = 0; i < 200000; i++) {
        double t = urand() - 0.5, s, c, s2, c2;
        sincos_turn(t, &s, &c);
        assert_close(s * s + c * c, 1.0, 4 * 0x1p-53);
        /* the reduction is exact: whole turns and the sign change nothing */
        sincos_turn(t + 1024, &s2, &c2);
        double back = (t + 1024) - 1024;   /* the t that was really reduced */
        double s3, c3;
        sincos_turn(back, &s3, &c3);
        assert_double_eq(s2, s3);
        assert_double_eq(c2, c3);
        sincos_turn(-t, &s2, &c2);
        assert_double_eq(s2, -s);
        assert_double_eq(c2, c);
        /* within an eighth turn, 2 pi t rounds by half an ulp at most, so
         * libm's sin(2 pi t) is within about 1.5 ulps of the truth */
        if (fabs(t) <= 0.125 && fabs(t) > 1e-3) {
            assert_ulps(s, sin(2 * PI * t), 2.5);
            assert_ulps(c, cos(2 * PI * t), 2.5);
        }
    }
}

static void log_and_exp(void **state)
{
    (void)state;
    assert_double_eq(smpi_log(1), 0);
    assert_double_eq(smpi_exp(0), 1);
    assert_true(isinf(smpi_log(0)) && smpi_log(0) < 0);
    assert_true(isnan(smpi_log(-1)));
    assert_double_eq(smpi_exp(-800), 0);
    assert_true(isinf(smpi_exp(800)));
    for (int k = -1074; k <= 1023; k += 7)
        assert_ulps(smpi_log(ldexp(1, k)), k * LN2, 1);
    for (int k = -1020; k <= 1020; k += 5)   /* exp(k ln 2) = 2^k: ln2 rounds */
        assert_rel(smpi_exp(k * LN2), ldexp(1, k), (abs(k) + 2) * 0x1p-53);
    for (int i = 0; i < 200000; i++) {
        double u = urand(), x = ldexp(0.5 + 0.5 * u, (int)(urand() * 2090) - 1070);
        assert_ulps(smpi_log(x), log(x), 2);
        double y = (urand() - 0.5) * 1400;
        assert_ulps(smpi_exp(y), exp(y), 2);
        double z = (urand() - 0.5) * 2;   /* exp log z = z where log z is small */
        double e = smpi_exp(smpi_log(fabs(z) + 0.5));
        assert_rel(e, fabs(z) + 0.5, 4 * 0x1p-53);
    }
}

static void powers_and_roots(void **state)
{
    (void)state;
    assert_double_eq(smpi_pown(0.7, 0), 1);
    assert_double_eq(smpi_pown(0.5, 10), 0x1p-10);
    assert_double_eq(smpi_pown(3, 20), 3486784401.0);
    assert_double_eq(smpi_pown(-2, 5), -32);
    for (unsigned n = 1; n <= 64; n++) {
        assert_double_eq(smpi_rootn(0, n), 0);
        assert_double_eq(smpi_rootn(1, n), 1);
        assert_ulps(smpi_rootn(ldexp(1, -(int)(3 * n)), n), 0.125, 1);
    }
    assert_ulps(smpi_rootn(27, 3), 3, 1);
    assert_ulps(smpi_rootn(3486784401.0, 20), 3, 1);
    assert_double_eq(smpi_rootn(0.3, 2), sqrt(0.3));
    for (int i = 0; i < 200000; i++) {
        double u = urand();
        unsigned n = 3 + (unsigned)(urand() * 250);
        assert_ulps(smpi_rootn(u, n), pow(u, 1.0 / n), 3);
        /* small x: log x is large, and exp(log(x) / n) alone would be off
         * by |log x| / n ulps.  pow(x, 1.0 / n) is no reference there (1/n
         * rounds, by |log x| 2^-53 / n relative in the result); but x =
         * z^n, rounded and normal, has the n-th root z (1 + 2^-53 / n) */
        double z = ldexp(0.5 + 0.5 * urand(), -(int)(urand() * (1000.0 / n - 1)));
        assert_ulps(smpi_rootn(pow(z, n), n), z, 1.5);
    }
}

/* smpi_sincospi is smpi_sinpi and smpi_cospi from one reduction: the same
 * bits. */
static void sincospi_is_sinpi_and_cospi(void **state)
{
    (void)state;
    for (int i = 0; i < 100000; i++) {
        double x = (urand() - 0.5) * ldexp(1, (int)(urand() * 60) - 20), s, c;
        smpi_sincospi(x, &s, &c);
        assert_true(s == smpi_sinpi(x) && c == smpi_cospi(x));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(j0_matches_published_values),
        cmocka_unit_test(erf_matches_published_values),
        cmocka_unit_test(exp_and_expm1_match_published_values),
        cmocka_unit_test(hypot_exact_and_scaled),
        cmocka_unit_test(sinpi_cospi_at_algebraic_points),
        cmocka_unit_test(sincos_turn_closed_forms),
        cmocka_unit_test(sincos_turn_identities_and_libm),
        cmocka_unit_test(sincospi_is_sinpi_and_cospi),
        cmocka_unit_test(log_and_exp),
        cmocka_unit_test(powers_and_roots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
