/* smp_cmj, the pure correlated multi-jittered pattern (Kensler 2013),
 * against its defining properties: every cell of the m x n grid holds one
 * point, every fine stratum of each axis (N = m n of them) one point
 * (N-rooks), values in [0,1); and against the cmj sampler, whose values it
 * is meant to give for the sampler's own factorisation of N. */
#include "check.h"

#include <stdlib.h>

#include "sampling.h"

/* The pattern of pair (d0, d0 + 1): each cell once, each fine column and
 * fine row once; returns how many points differ from the pair (0, 1)'s. */
static unsigned check_pattern(uint32_t m, uint32_t n, uint64_t seed, unsigned d0)
{
    uint64_t total = (uint64_t)m * n;
    unsigned char *cell = calloc(total, 1), *fx = calloc(total, 1), *fy = calloc(total, 1);
    assert_non_null(cell);
    assert_non_null(fx);
    assert_non_null(fy);
    unsigned differ = 0;
    for (uint64_t i = 0; i < total; i++) {
        double x = smp_cmj(i, m, n, seed, d0), y = smp_cmj(i, m, n, seed, d0 + 1);
        assert_unit(x);
        assert_unit(y);
        differ += x != smp_cmj(i, m, n, seed, 0);
        /* the strata by exact products of small integers with the doubles */
        uint64_t col = (uint64_t)(x * m), row = (uint64_t)(y * n);
        uint64_t kx = (uint64_t)(x * (double)total), ky = (uint64_t)(y * (double)total);
        assert_true(col < m && row < n && kx < total && ky < total);
        /* the fine stratum lies in the cell's column / row */
        assert_int_equal(kx / n, col);
        assert_int_equal(ky / m, row);
        assert_int_equal(cell[row * m + col]++, 0);
        assert_int_equal(fx[kx]++, 0);
        assert_int_equal(fy[ky]++, 0);
        /* past the pattern: the same point again */
        assert_double_eq(smp_cmj(i + total, m, n, seed, d0), x);
    }
    free(cell);
    free(fx);
    free(fy);
    return differ;
}

static void strata_and_n_rooks(void **state)
{
    (void)state;
    static const uint32_t mn[][2] = {
        { 1, 1 }, { 2, 1 }, { 1, 5 }, { 4, 4 }, { 5, 3 }, { 3, 5 }, { 8, 8 }, { 16, 9 },
        { 9, 16 }, { 32, 7 }, { 7, 32 }, { 13, 11 }, { 100, 10 }, { 10, 100 }, { 64, 64 },
        { 250, 8 }, { 1, 1000 },
    };
    static const uint64_t seeds[] = { 0, 1, 12345, UINT64_MAX };
    for (size_t t = 0; t < sizeof mn / sizeof mn[0]; t++)
        for (size_t k = 0; k < 4; k++) {
            check_pattern(mn[t][0], mn[t][1], seeds[k], 0);
            /* pair 1 is a pattern of its own */
            unsigned differ = check_pattern(mn[t][0], mn[t][1], seeds[k], 2);
            if (mn[t][0] * mn[t][1] >= 16)
                assert_true(differ > 0);
        }
}

/* Kensler's correlation: the sub-column of a point depends on its row only,
 * so within every row the points' offsets inside their cells, scaled to
 * the cell, differ by less than one sub-column -- here: the sub-column
 * index x N mod n is the same across a row's cells. */
static void correlated_within_rows(void **state)
{
    (void)state;
    uint32_t m = 12, n = 9;
    uint64_t total = (uint64_t)m * n;
    int sub_of_row[9];
    for (unsigned r = 0; r < n; r++)
        sub_of_row[r] = -1;
    for (uint64_t i = 0; i < total; i++) {
        double x = smp_cmj(i, m, n, 77, 0), y = smp_cmj(i, m, n, 77, 1);
        unsigned row = (unsigned)(y * n), sub = (unsigned)((uint64_t)(x * (double)total) % n);
        if (sub_of_row[row] < 0)
            sub_of_row[row] = (int)sub;
        assert_int_equal(sub_of_row[row], sub);
    }
}

/* n = largest divisor of N not above sqrt(N), m = N / n: the factorisation
 * the cmj sampler documents (the most balanced, m >= n). */
static void balanced(uint64_t total, uint32_t *m, uint32_t *n)
{
    uint64_t r = 1;
    for (uint64_t d = 1; d * d <= total; d++)
        if (total % d == 0)
            r = d;
    *n = (uint32_t)r;
    *m = (uint32_t)(total / r);
}

/* The same values as the sampler for the same seed, both ways of ordering
 * (fewer than 8 rows: the hashed permutation; else the Feistel rounds). */
static void agrees_with_the_sampler(void **state)
{
    (void)state;
    static const uint64_t sizes[] = { 1, 2, 7, 12, 16, 30, 49, 64, 100, 97 * 89, 1000, 65536, 123456 };
    for (size_t t = 0; t < sizeof sizes / sizeof sizes[0]; t++) {
        uint32_t m, n;
        balanced(sizes[t], &m, &n);
        for (uint64_t seed = 0; seed < 3; seed++) {
            smp_sampler *s = make_sampler("cmj", 5, sizes[t], SMP_SCRAMBLE_NONE, seed * 977);
            uint64_t step = sizes[t] > 5000 ? sizes[t] / 2000 : 1;
            for (uint64_t i = 0; i < sizes[t] + 3; i += step)
                for (unsigned d = 0; d < 5; d++)
                    assert_double_eq(smp_cmj(i, m, n, seed * 977, d), smp_sampler_value(s, i, d));
            smp_sampler_free(s);
        }
    }
}

static void degenerate_sizes(void **state)
{
    (void)state;
    assert_double_eq(smp_cmj(0, 0, 5, 1, 0), 0.0);
    assert_double_eq(smp_cmj(3, 5, 0, 1, 1), 0.0);
    /* one point: anywhere in the square */
    assert_unit(smp_cmj(0, 1, 1, 9, 0));
    /* a pattern of 2^40 points still answers */
    assert_unit(smp_cmj(UINT64_C(1) << 39, 1u << 20, 1u << 20, 3, 1));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(strata_and_n_rooks),
        cmocka_unit_test(correlated_within_rows),
        cmocka_unit_test(agrees_with_the_sampler),
        cmocka_unit_test(degenerate_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
