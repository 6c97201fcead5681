/* The deterministic elementary functions of core/det_math.h against closed
 * forms (exact quadrant values, sin 30 deg = 1/2, cos 36 deg = (1 + sqrt 5)/4,
 * log 2^k = k ln 2, exact powers and roots), identities (s^2 + c^2 = 1,
 * periodicity and symmetry bit for bit, exp log x = x) and, within two
 * ulps, the C library's functions (glibc's are within an ulp; an error of
 * ours larger than two is ours). */
#include "check.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "core/det_math.h"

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

/* |a - b| within `ulps` units in the last place of b. */
static void assert_ulps(double a, double b, double ulps)
{
    double u = nextafter(fabs(b), INFINITY) - fabs(b);
    assert_close(a, b, ulps * u);
}

static void sincos_turn_closed_forms(void **state)
{
    (void)state;
    double s, c;
    static const double quarter[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    for (int q = -8; q <= 8; q++) {   /* multiples of a quarter turn: exact */
        smpi_det_sincos_turn(q * 0.25, &s, &c);
        assert_double_eq(s, quarter[(q + 8) % 4][0]);
        assert_double_eq(c, quarter[(q + 8) % 4][1]);
    }
    /* dyadic turns are exact inputs: within an ulp (the references'
     * sqrt are correctly rounded, so 1.5 ulps with the nested ones) */
    smpi_det_sincos_turn(1.0 / 8, &s, &c);
    assert_ulps(s, sqrt(0.5), 1);
    assert_ulps(c, sqrt(0.5), 1);
    smpi_det_sincos_turn(1.0 / 16, &s, &c);   /* 22.5 degrees */
    assert_ulps(s, sqrt(2 - sqrt(2.0)) / 2, 1.5);
    assert_ulps(c, sqrt(2 + sqrt(2.0)) / 2, 1.5);
    smpi_det_sincos_turn(-3.0 / 16, &s, &c);  /* -67.5 degrees */
    assert_ulps(s, -sqrt(2 + sqrt(2.0)) / 2, 1.5);
    assert_ulps(c, sqrt(2 - sqrt(2.0)) / 2, 1.5);
    /* 1/12, 1/6, 1/10, 1/5 turn round on input, by up to ulp(t)/2, which
     * moves sin and cos by up to 2 pi ulp(t)/2: about 1.2 ulps of the
     * result at 1/5 turn; with the reference's rounding, 2.5 ulps */
    smpi_det_sincos_turn(1.0 / 12, &s, &c);   /* 30 degrees */
    assert_ulps(s, 0.5, 2.5);
    assert_ulps(c, sqrt(3.0) / 2, 2.5);
    smpi_det_sincos_turn(1.0 / 6, &s, &c);    /* 60 degrees */
    assert_ulps(s, sqrt(3.0) / 2, 2.5);
    assert_ulps(c, 0.5, 2.5);
    smpi_det_sincos_turn(1.0 / 10, &s, &c);   /* 36 degrees */
    assert_ulps(c, (1 + sqrt(5.0)) / 4, 2.5);
    smpi_det_sincos_turn(1.0 / 5, &s, &c);    /* 72 degrees */
    assert_ulps(c, (sqrt(5.0) - 1) / 4, 2.5);
    smpi_det_sincos_turn(5.0 / 12, &s, &c);   /* 150 degrees */
    assert_ulps(s, 0.5, 2.5);
    assert_ulps(c, -sqrt(3.0) / 2, 2.5);
}

static void sincos_turn_identities_and_libm(void **state)
{
    (void)state;
    for (int i = 0; i < 200000; i++) {
        double t = urand() - 0.5, s, c, s2, c2;
        smpi_det_sincos_turn(t, &s, &c);
        assert_close(s * s + c * c, 1.0, 4 * 0x1p-53);
        /* the reduction is exact: whole turns and the sign change nothing */
        smpi_det_sincos_turn(t + 1024, &s2, &c2);
        double back = (t + 1024) - 1024;   /* the t that was really reduced */
        double s3, c3;
        smpi_det_sincos_turn(back, &s3, &c3);
        assert_double_eq(s2, s3);
        assert_double_eq(c2, c3);
        smpi_det_sincos_turn(-t, &s2, &c2);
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
    assert_double_eq(smpi_det_log(1), 0);
    assert_double_eq(smpi_det_exp(0), 1);
    assert_true(isinf(smpi_det_log(0)) && smpi_det_log(0) < 0);
    assert_true(isnan(smpi_det_log(-1)));
    assert_double_eq(smpi_det_exp(-800), 0);
    assert_true(isinf(smpi_det_exp(800)));
    for (int k = -1074; k <= 1023; k += 7)
        assert_ulps(smpi_det_log(ldexp(1, k)), k * LN2, 1);
    for (int k = -1020; k <= 1020; k += 5)   /* exp(k ln 2) = 2^k: ln2 rounds */
        assert_rel(smpi_det_exp(k * LN2), ldexp(1, k), (abs(k) + 2) * 0x1p-53);
    for (int i = 0; i < 200000; i++) {
        double u = urand(), x = ldexp(0.5 + 0.5 * u, (int)(urand() * 2090) - 1070);
        assert_ulps(smpi_det_log(x), log(x), 2);
        double y = (urand() - 0.5) * 1400;
        assert_ulps(smpi_det_exp(y), exp(y), 2);
        double z = (urand() - 0.5) * 2;   /* exp log z = z where log z is small */
        double e = smpi_det_exp(smpi_det_log(fabs(z) + 0.5));
        assert_rel(e, fabs(z) + 0.5, 4 * 0x1p-53);
    }
}

static void powers_and_roots(void **state)
{
    (void)state;
    assert_double_eq(smpi_det_pown(0.7, 0), 1);
    assert_double_eq(smpi_det_pown(0.5, 10), 0x1p-10);
    assert_double_eq(smpi_det_pown(3, 20), 3486784401.0);
    assert_double_eq(smpi_det_pown(-2, 5), -32);
    for (unsigned n = 1; n <= 64; n++) {
        assert_double_eq(smpi_det_rootn(0, n), 0);
        assert_double_eq(smpi_det_rootn(1, n), 1);
        assert_ulps(smpi_det_rootn(ldexp(1, -(int)(3 * n)), n), 0.125, 1);
    }
    assert_ulps(smpi_det_rootn(27, 3), 3, 1);
    assert_ulps(smpi_det_rootn(3486784401.0, 20), 3, 1);
    assert_double_eq(smpi_det_rootn(0.3, 2), sqrt(0.3));
    for (int i = 0; i < 200000; i++) {
        double u = urand();
        unsigned n = 3 + (unsigned)(urand() * 250);
        assert_ulps(smpi_det_rootn(u, n), pow(u, 1.0 / n), 3);
        /* small x: log x is large, and exp(log(x) / n) alone would be off
         * by |log x| / n ulps.  pow(x, 1.0 / n) is no reference there (1/n
         * rounds, by |log x| 2^-53 / n relative in the result); but x =
         * z^n, rounded and normal, has the n-th root z (1 + 2^-53 / n) */
        double z = ldexp(0.5 + 0.5 * urand(), -(int)(urand() * (1000.0 / n - 1)));
        assert_ulps(smpi_det_rootn(pow(z, n), n), z, 1.5);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sincos_turn_closed_forms),
        cmocka_unit_test(sincos_turn_identities_and_libm),
        cmocka_unit_test(log_and_exp),
        cmocka_unit_test(powers_and_roots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
