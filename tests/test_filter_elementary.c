/* The deterministic elementary functions under the filters
 * (lib/core/elementary.h) against published values: J0 from Abramowitz &
 * Stegun table 9.1 (x <= 17.5; the x = 1, 2, 5 values to the table's 18
 * decimals) and beyond it, with the zeros of J0, from mpmath 1.3 besselj,
 * besseljzero at 40 digits; erf (A&S table 7.1 and mpmath), exp and expm1
 * (mpmath); sin(pi x) and cos(pi x) at the points where they are
 * algebraic, and their exact zeros and ones.  Bounds: what elementary.h
 * states (1 ulp for sinpi, cospi, exp, expm1; 3 ulp for erf; 1e-15
 * absolute for J0). */
#include "check.h"

#include <float.h>
#include <math.h>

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(j0_matches_published_values),
        cmocka_unit_test(erf_matches_published_values),
        cmocka_unit_test(exp_and_expm1_match_published_values),
        cmocka_unit_test(sinpi_cospi_at_algebraic_points),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
