/* pmj02: every power-of-two prefix is a (0,m,2)-net in base 2 -- one point
 * in each elementary interval of every shape -- for each pair of
 * dimensions; also values in [0,1), progressive prefixes are 1-D stratified,
 * determinism. */
#include "check.h"

#include <stdlib.h>
#include <string.h>

#include "sampling.h"

static smp_sampler *make(unsigned dims, uint64_t seed)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.seed = seed;
    smp_sampler *s;
    assert_int_equal(smp_sampler_create("pmj02", &p, &s), SMP_OK);
    return s;
}

/* Points 0 .. 2^m - 1 of dimensions (j, j+1): each of the 2^k x 2^(m-k)
 * boxes of area 2^-m holds exactly one, for every k. */
static void assert_elementary_intervals(const smp_sampler *s, unsigned j, unsigned m)
{
    uint64_t n = (uint64_t)1 << m;
    char *seen = malloc(n);
    for (unsigned k = 0; k <= m; k++) {
        memset(seen, 0, n);
        for (uint64_t i = 0; i < n; i++) {
            uint64_t a = (uint64_t)(smp_sampler_value(s, i, j) * (double)((uint64_t)1 << k));
            uint64_t b = (uint64_t)(smp_sampler_value(s, i, j + 1) * (double)((uint64_t)1 << (m - k)));
            uint64_t cell = a << (m - k) | b;
            if (seen[cell])
                fail_msg("dims %u,%u, prefix 2^%u, box 2^%u x 2^%u: (%llu,%llu) hit twice", j, j + 1,
                         m, k, m - k, (unsigned long long)a, (unsigned long long)b);
            seen[cell] = 1;
        }
    }
    free(seen);
}

static void every_prefix_every_elementary_interval(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 3; seed++) {
        smp_sampler *s = make(6, seed);
        for (unsigned j = 0; j < 6; j += 2)
            for (unsigned m = 0; m <= 12; m++)
                assert_elementary_intervals(s, j, m);
        smp_sampler_free(s);
    }
}

/* Blocks [2^m, 2^(m+1)) are nets too (the second half of each prefix). */
static void later_blocks_are_nets(void **state)
{
    (void)state;
    smp_sampler *s = make(2, 5);
    unsigned m = 8;
    uint64_t n = (uint64_t)1 << m;
    for (unsigned k = 0; k <= m; k++) {
        char seen[256] = { 0 };
        for (uint64_t i = n; i < 2 * n; i++) {
            uint64_t a = (uint64_t)(smp_sampler_value(s, i, 0) * (double)(1u << k));
            uint64_t b = (uint64_t)(smp_sampler_value(s, i, 1) * (double)(1u << (m - k)));
            assert_false(seen[a << (m - k) | b]);
            seen[a << (m - k) | b] = 1;
        }
    }
    smp_sampler_free(s);
}

static void values_in_unit_interval_and_deterministic(void **state)
{
    (void)state;
    smp_sampler *a = make(4, 9), *b = make(4, 9), *c = make(4, 10);
    unsigned same = 0;
    for (uint64_t i = 0; i < 5000; i++)
        for (unsigned j = 0; j < 4; j++) {
            assert_unit(smp_sampler_value(a, i, j));
            assert_double_eq(smp_sampler_value(a, i, j), smp_sampler_value(b, i, j));
            same += smp_sampler_value(a, i, j) == smp_sampler_value(c, i, j);
        }
    assert_true(same < 10);
    /* the last index accepted */
    assert_unit(smp_sampler_value(a, 0xffffffffu, 0));
    assert_unit(smp_sampler_value(a, 0xffffffffu, 3));
    assert_int_equal(smp_sampler_get_info(a)->max_n, (uint64_t)1 << 32);
    smp_sampler_free(a);
    smp_sampler_free(b);
    smp_sampler_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_prefix_every_elementary_interval),
        cmocka_unit_test(later_blocks_are_nets),
        cmocka_unit_test(values_in_unit_interval_and_deterministic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
