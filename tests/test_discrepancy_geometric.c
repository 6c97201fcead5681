/* Nearest-neighbour measures against the O(N^2) search written here. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"

static void brute(const double *x, size_t n, unsigned d, int torus, double *mn, double *mean)
{
    *mn = INFINITY;
    double sum = 0;
    for (size_t i = 0; i < n; i++) {
        double best = INFINITY;
        for (size_t j = 0; j < n; j++) {
            if (j == i) continue;
            double r = 0;
            for (unsigned k = 0; k < d; k++) {
                double g = fabs(x[i * d + k] - x[j * d + k]);
                if (torus && 1 - g < g) g = 1 - g;
                r += g * g;
            }
            best = fmin(best, r);
        }
        *mn = fmin(*mn, sqrt(best));
        sum += sqrt(best);
    }
    *mean = sum / (double)n;
}

static void kd_tree_equals_brute_force(void **state)
{
    (void)state;
    static double x[6 * 500];
    srand(31);
    for (int trial = 0; trial < 120; trial++) {
        unsigned d = 1 + (unsigned)trial % 6;
        size_t n = 2 + (size_t)rand() % 500;
        int grid = trial % 5 == 0, torus = trial / 6 % 2;
        for (size_t i = 0; i < n * d; i++)
            x[i] = grid ? (rand() % 6) / 5.0 : rand() / (RAND_MAX + 1.0);
        double mn, mean, bmn, bmean, both_mn, both_mean;
        brute(x, n, d, torus, &bmn, &bmean);
        assert_int_equal(smp_min_distance(x, n, d, torus, &mn), SMP_OK);
        assert_int_equal(smp_mean_nn_distance(x, n, d, torus, &mean), SMP_OK);
        assert_int_equal(smp_nn_stats(x, n, d, torus, &both_mn, &both_mean), SMP_OK);
        assert_double_eq(mn, bmn);
        assert_close(mean, bmean, 1e-15 * (1 + bmean));
        assert_double_eq(both_mn, mn);
        assert_double_eq(both_mean, mean);
    }
}

/* On the torus the points 0.02 and 0.98 are 0.04 apart; in the plane 0.96. */
static void torus_wraps(void **state)
{
    (void)state;
    static const double x[4] = {0.02, 0.5, 0.98, 0.5};
    double a, b;
    assert_int_equal(smp_min_distance(x, 2, 2, 1, &a), SMP_OK);
    assert_int_equal(smp_min_distance(x, 2, 2, 0, &b), SMP_OK);
    assert_close(a, 0.04, 1e-15);
    assert_close(b, 0.96, 1e-15);
    assert_int_equal(smp_min_distance(x, 1, 2, 0, &a), SMP_EINVAL);
}

/* A hexagonal lattice of n points per unit area has nearest spacing
 * sqrt(2 / (sqrt(3) n)): 8 x 8 rows spaced s apart, rows s sqrt(3)/2 apart. */
static void hexagonal_spacing(void **state)
{
    (void)state;
    double s = smp_hex_spacing(64);
    assert_rel(64 * s * s * sqrt(3.0) / 2, 1.0, 1e-15);
}

/* A "parallel for" that runs the tasks last first, counting them: any
 * order must give the same bits. */
static void reversed_run(void *ctx, size_t count, void (*task)(void *, size_t), void *arg)
{
    *(size_t *)ctx = count;
    for (size_t k = count; k-- > 0;)
        task(arg, k);
}

/* The searches split into tasks give the brute force's bits, whatever the
 * order the tasks run in. */
static void parallel_equals_brute_force(void **state)
{
    (void)state;
    static double x[4 * 3000];
    srand(77);
    for (int trial = 0; trial < 8; trial++) {
        unsigned d = 1 + (unsigned)trial % 4;
        size_t n = 100 + (size_t)rand() % 2900, tasks = 0;
        int torus = trial % 2;
        for (size_t i = 0; i < n * d; i++)
            x[i] = rand() / (RAND_MAX + 1.0);
        struct smp_parallel par = {reversed_run, &tasks};
        double mn, mean, bmn, bmean;
        brute(x, n, d, torus, &bmn, &bmean);
        assert_int_equal(smp_nn_stats_parallel(x, n, d, torus, &par, &mn, &mean), SMP_OK);
        assert_true(tasks > 1);
        assert_double_eq(mn, bmn);
        assert_close(mean, bmean, 1e-15 * (1 + bmean));
        double smn, smean;
        assert_int_equal(smp_nn_stats(x, n, d, torus, &smn, &smean), SMP_OK);
        assert_double_eq(mean, smean);
        assert_double_eq(mn, smn);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(kd_tree_equals_brute_force),
        cmocka_unit_test(parallel_equals_brute_force),
        cmocka_unit_test(torus_wraps),
        cmocka_unit_test(hexagonal_spacing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
