/* kronecker against closed forms: phi_d the root of x^(d+1) = x + 1
 * (phi_1 the golden ratio, phi_2 the plastic number), R_1 = frac(i / phi),
 * R_2 = frac(i / p, i / p^2), exact integer truth for dyadic generators at
 * large i, the shift, the batch path, and bad input (library and sampgen). */
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"

static smp_sampler *make(unsigned dims, const double *alpha, enum smp_scramble scr)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.alpha = alpha;
    p.scramble = scr;
    p.seed = 7;
    smp_sampler *s = NULL;
    assert_int_equal(smp_sampler_create("kronecker", &p, &s), SMP_OK);
    return s;
}

/* distance on the circle R/Z */
static long double circ(long double a, long double b)
{
    long double d = fabsl(a - b);
    d -= floorl(d);
    return d < 0.5L ? d : 1.0L - d;
}

static void phi_closed_forms(void **state)
{
    (void)state;
    assert_close(smp_kronecker_phi(1), 1.6180339887498948482, 2.3e-16);
    assert_close(smp_kronecker_phi(2), 1.3247179572447460260, 2.3e-16);
    assert_close(smp_kronecker_phi(3), 1.2207440846057594754, 2.3e-16);
    assert_double_eq(smp_kronecker_phi(0), 0.0);
    /* every d: the root of x^(d+1) - x - 1, the residual in long double within
     * the derivative times an ulp of x */
    for (unsigned d = 1; d <= 1024; d++) {
        long double x = smp_kronecker_phi(d), xd = powl(x, (long double)d);
        long double f = xd * x - x - 1, fp = (d + 1) * xd - 1;
        if (fabsl(f) > fp * 2.3e-16L)
            fail_msg("d=%u: phi=%.17g residual %Lg", d, (double)x, f);
    }
}

static void r1_is_golden(void **state)
{
    (void)state;
    /* The reference needs a long double wider than double (x86's 64 bits,
     * aarch64's 113); where it is double (armhf) it could not judge 2^-52. */
    if (LDBL_MANT_DIG < 64)
        skip();
    smp_sampler *s = make(1, NULL, SMP_SCRAMBLE_NONE);
    const long double g = 0.6180339887498948482045868343656381177203L;   /* 1/phi = phi - 1 */
    assert_double_eq(smp_sampler_value(s, 0, 0), 0.0);
    for (uint64_t i = 1; i < 2000000; i += 1 + i / 7) {
        long double want = i * g - floorl(i * g);
        double got = smp_sampler_value(s, i, 0);
        assert_unit(got);
        /* the 64-bit generator within 2^-63 of 1/phi, then one truncation */
        if (circ(got, want) > (long double)i * 0x1p-63L + 0x1p-52L)
            fail_msg("i=%llu: %.17g vs %.17Lg", (unsigned long long)i, got, want);
    }
    smp_sampler_free(s);
}

static void r2_is_plastic(void **state)
{
    (void)state;
    if (LDBL_MANT_DIG < 64)   /* as r1_is_golden: no wider reference (armhf) */
        skip();
    smp_sampler *s = make(2, NULL, SMP_SCRAMBLE_NONE);
    const long double p = 1.3247179572447460259609088544780973407344L;
    const long double a[2] = { 1 / p, 1 / (p * p) };
    for (uint64_t i = 0; i < 100000; i += 3)
        for (unsigned j = 0; j < 2; j++) {
            long double want = i * a[j] - floorl(i * a[j]);
            if (circ(smp_sampler_value(s, i, j), want) > (long double)i * 0x1p-62L + 0x1p-52L)
                fail_msg("i=%llu dim %u", (unsigned long long)i, j);
        }
    smp_sampler_free(s);
}

/* A 53-bit generator M 2^-53: i alpha mod 1 is (i M mod 2^53) 2^-53
 * exactly, at any i (the products in double would keep few bits). */
static void exact_at_large_i(void **state)
{
    (void)state;
    const uint64_t M[2] = { UINT64_C(0x1234567890abcd), UINT64_C(0x0fedcba9876543) };
    const double alpha[2] = { (double)M[0] * 0x1p-53, (double)M[1] * 0x1p-53 };
    smp_sampler *s = make(2, alpha, SMP_SCRAMBLE_NONE);
    const uint64_t is[] = { 1, 2, 3, 1000003, UINT64_C(1) << 40, (UINT64_C(1) << 52) + 12345,
                            UINT64_C(0xdeadbeefcafe), UINT64_MAX };
    for (size_t k = 0; k < sizeof is / sizeof *is; k++)
        for (unsigned j = 0; j < 2; j++) {
            uint64_t frac = (is[k] * M[j]) & ((UINT64_C(1) << 53) - 1);
            assert_double_eq(smp_sampler_value(s, is[k], j), (double)frac * 0x1p-53);
        }
    /* a generator that is a plain double comes back at i = 1 */
    const double a3[3] = { 0.3, 0.1, 1e-3 };
    smp_sampler *t = make(3, a3, SMP_SCRAMBLE_NONE);
    for (unsigned j = 0; j < 3; j++)
        assert_double_eq(smp_sampler_value(t, 1, j), a3[j]);
    smp_sampler_free(t);
    smp_sampler_free(s);
}

static void shift_and_fill(void **state)
{
    (void)state;
    smp_sampler *s = make(5, NULL, SMP_SCRAMBLE_NONE), *r = make(5, NULL, SMP_SCRAMBLE_SHIFT);
    double shift[5];
    for (unsigned j = 0; j < 5; j++)
        shift[j] = smp_sampler_value(r, 0, j);
    double *buf = malloc(5 * 300 * sizeof *buf);
    assert_non_null(buf);
    assert_int_equal(smp_sampler_fill(r, 1000, 300, buf), SMP_OK);
    for (uint64_t i = 0; i < 300; i++)
        for (unsigned j = 0; j < 5; j++) {
            double v = buf[i * 5 + j];
            assert_double_eq(v, smp_sampler_value(r, 1000 + i, j));
            /* the shifted point is the plain one plus the same offset mod 1 */
            long double d = circ(v, (long double)smp_sampler_value(s, 1000 + i, j) + shift[j]);
            assert_true(d < 0x1p-51L);
        }
    free(buf);
    smp_sampler_free(s);
    smp_sampler_free(r);
}

static void bad_input(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    smp_sampler *s = NULL;
    const double bad[][2] = { { 0.0, 0.5 }, { 0.5, 1.0 }, { -0.25, 0.5 }, { 0.5, NAN }, { 2, 0.5 } };
    p.dims = 2;
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        p.alpha = bad[k];
        assert_int_equal(smp_sampler_create("kronecker", &p, &s), SMP_EINVAL);
        assert_null(s);
    }
    p.alpha = NULL;
    p.dims = 1025;
    assert_int_equal(smp_sampler_create("kronecker", &p, &s), SMP_ERANGE);
    p.dims = 2;
    p.scramble = SMP_SCRAMBLE_OWEN;
    assert_int_equal(smp_sampler_create("kronecker", &p, &s), SMP_ENOTSUP);

    char out[512], err[512];
    snprintf(out, sizeof out, "%s/out", make_tmpdir());
    snprintf(err, sizeof err, "%s/err", make_tmpdir());
    const char *cli[] = {
        "sampgen -s kronecker -d 2 --alpha 0.5", "sampgen -s kronecker -d 1 --alpha 0",
        "sampgen -s kronecker -d 1 --alpha 1", "sampgen -s kronecker -d 2 --alpha 0.5,,0.25",
        "sampgen -s kronecker -d 1 --alpha x", "sampgen -s kronecker -d 2 --alpha 0.5,",
        "sampgen -s kronecker -d 1025", "sampgen -s kronecker -d 0",
        "sampgen -s halton -d 1 --alpha 0.5", "sampgen -s kronecker --scramble owen",
    };
    for (size_t k = 0; k < sizeof cli / sizeof *cli; k++) {
        int rc = run_tool(out, err, "%s", cli[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", cli[k], rc);
        assert_one_line_in(err);
    }
    assert_int_equal(run_tool(out, err, "sampgen -s rd -d 2 --alpha 0.5,0.25 -n 3"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(phi_closed_forms), cmocka_unit_test(r1_is_golden),
        cmocka_unit_test(r2_is_plastic),    cmocka_unit_test(exact_at_large_i),
        cmocka_unit_test(shift_and_fill),   cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
