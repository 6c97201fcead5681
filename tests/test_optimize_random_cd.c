/* smp_optimize_random_cd against truth: the centred L2 discrepancy written
 * out here from Hickernell's closed form (1998, eq. 5.1c), summed in
 * double over every pair;
 * the report's "after" must equal it for the optimised set, "before" for the
 * set given; a Latin hypercube stays one (every stratum of every dimension
 * hit once); more proposals (the same seed: the same proposals first) never
 * end higher; the discrepancy goes down on a random Latin hypercube. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"

static double cd2_brute(const double *x, size_t n, unsigned d)
{
    double s1 = 0, s2 = 0;
    for (size_t i = 0; i < n; i++) {
        double g = 1;
        for (unsigned k = 0; k < d; k++) {
            double z = fabs(x[i * d + k] - 0.5);
            g *= 1 + 0.5 * z - 0.5 * z * z;
        }
        s1 += g;
        for (size_t j = 0; j < n; j++) {
            double c = 1;
            for (unsigned k = 0; k < d; k++)
                c *= 1 + 0.5 * fabs(x[i * d + k] - 0.5) + 0.5 * fabs(x[j * d + k] - 0.5) -
                     0.5 * fabs(x[i * d + k] - x[j * d + k]);
            s2 += c;
        }
    }
    return pow(13.0 / 12.0, d) - 2.0 / (double)n * s1 + s2 / ((double)n * (double)n);
}

static uint64_t sm_state;

static uint64_t sm_next(void)
{
    uint64_t z = (sm_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* A random Latin hypercube: per dimension a random permutation of the n
 * strata, a uniform point in each. */
static double *lhs(size_t n, unsigned d)
{
    double *x = malloc(n * d * sizeof *x);
    size_t *perm = malloc(n * sizeof *perm);
    assert_non_null(x);
    for (unsigned k = 0; k < d; k++) {
        for (size_t i = 0; i < n; i++)
            perm[i] = i;
        for (size_t i = n - 1; i > 0; i--) {
            size_t j = (size_t)(sm_next() % (i + 1)), t = perm[i];
            perm[i] = perm[j];
            perm[j] = t;
        }
        for (size_t i = 0; i < n; i++)
            x[i * d + k] = ((double)perm[i] + (double)(sm_next() >> 11) * 0x1p-53) / (double)n;
    }
    free(perm);
    return x;
}

static void assert_latin(const double *x, size_t n, unsigned d)
{
    char *hit = calloc(n, 1);
    for (unsigned k = 0; k < d; k++) {
        for (size_t i = 0; i < n; i++)
            hit[i] = 0;
        for (size_t i = 0; i < n; i++) {
            size_t s = (size_t)(x[i * d + k] * (double)n);
            assert_true(s < n);
            assert_int_equal(hit[s], 0);
            hit[s] = 1;
        }
    }
    free(hit);
}

static void test_against_brute(void **state)
{
    (void)state;
    static const unsigned dims[] = { 2, 3, 5, 8 };
    for (int t = 0; t < 4; t++) {
        size_t n = 60;
        unsigned d = dims[t];
        sm_state = 100 + d;
        double *x = lhs(n, d);
        double before = cd2_brute(x, n, d);
        struct smp_optimize_report rep;
        assert_int_equal(smp_optimize_random_cd(x, n, d, 5000, 42, &rep), SMP_OK);
        double after = cd2_brute(x, n, d);
        /* the brute force in plain double loses about n^2 eps / CD^2
         * (~1e-9) to cancellation; the library's own L2 function
         * (double-double sums, within 1e-12) checks the running value
         * closer */
        assert_rel(rep.before, before, 1e-8);
        assert_rel(rep.after, after, 1e-8);
        double lib;
        assert_int_equal(smp_l2_discrepancy(SMP_L2_CENTERED, x, n, d, SMP_L2_PAIRS, NULL, &lib, NULL),
                         SMP_OK);
        assert_rel(rep.after, lib, 1e-11);
        assert_true(after < before);
        assert_true(rep.kept > 0 && rep.kept <= rep.tried);
        assert_latin(x, n, d);
        free(x);
    }
}

/* The same seed proposes the same swaps first: a longer run never ends
 * higher, and each run's report matches the brute force. */
static void test_never_increases(void **state)
{
    (void)state;
    size_t n = 40;
    unsigned d = 4;
    double last = INFINITY;
    for (uint64_t iters = 1; iters <= 4096; iters *= 4) {
        sm_state = 7;
        double *x = lhs(n, d);
        struct smp_optimize_report rep;
        assert_int_equal(smp_optimize_random_cd(x, n, d, iters, 9, &rep), SMP_OK);
        double after = cd2_brute(x, n, d);
        assert_true(after <= rep.before * (1 + 1e-12));
        assert_true(after <= last * (1 + 1e-12));
        assert_rel(rep.after, after, 1e-8);
        last = after;
        free(x);
    }
}

static void test_errors(void **state)
{
    (void)state;
    double x[4] = { 0.1, 0.2, 0.3, 0.4 };
    assert_int_equal(smp_optimize_random_cd(x, 1, 2, 0, 1, NULL), SMP_EINVAL);
    assert_int_equal(smp_optimize_random_cd(x, 2, 0, 0, 1, NULL), SMP_EINVAL);
    assert_int_equal(smp_optimize_random_cd(NULL, 2, 2, 0, 1, NULL), SMP_EINVAL);
    assert_int_equal(smp_optimize_random_cd(x, 2, 2, 0, 1, NULL), SMP_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_against_brute),
        cmocka_unit_test(test_never_increases),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
