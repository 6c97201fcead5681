/* smp_sampler_value() and smp_sampler_fill() at and past their limits, for
 * every registry entry and every randomization it takes.
 *
 * The contract (sampling.h, smp_sampler(3)):
 *  - every value lies in [0,1), for any index and any dim;
 *  - a dim at or past the sampler's dimensions is padding: the random
 *    sampler's value (i, dim) for the same seed, an independent uniform
 *    value (as pbrt-v4's samplers pad);
 *  - smp_sampler_fill() takes ranges inside [0, count) only (SMP_ERANGE
 *    past it).
 * The truths are those statements: the unit interval, the random sampler
 * (another family, its own formula), and uniformity and independence of
 * the padding measured on 2^14 points (the mean of a uniform within 5
 * standard errors, the correlation with a coordinate of the set within 5
 * of its standard errors, 1/sqrt(2^14)). */
#include "check.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* The random sampler's value (i, dim) for seed: the documented padding. */
static double random_value(uint64_t seed, uint64_t i, unsigned dim)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dim + 1;
    p.seed = seed;
    smp_sampler *r;
    assert_int_equal(smp_sampler_create("random", &p, &r), SMP_OK);
    double v = smp_sampler_value(r, i, dim);
    smp_sampler_free(r);
    return v;
}

static void check_one(const struct smp_sampler_info *in, const struct smp_params *p)
{
    smp_sampler *s;
    int rc = smp_sampler_create(in->name, p, &s);
    if (rc != SMP_OK)
        fail_msg("%s -d %u -n %llu --scramble %s: %s", in->name, p->dims,
                 (unsigned long long)p->n, smp_scramble_name(p->scramble), smp_strerror(rc));
    uint64_t count = smp_sampler_count(s);
    assert_true(count >= 1);
    const uint64_t idx[] = { 0, 1, count - 1, count, count + 1, in->max_n - 1, in->max_n,
                             UINT64_MAX - 1, UINT64_MAX, UINT64_C(1) << 32, UINT64_C(1) << 53 };
    const unsigned past[] = { p->dims, p->dims + 1, p->dims + 7, in->max_dims, UINT_MAX - 1,
                              UINT_MAX };
    for (size_t a = 0; a < sizeof idx / sizeof idx[0]; a++) {
        uint64_t i = idx[a];
        for (unsigned j = 0; j < p->dims; j++) {
            double v = smp_sampler_value(s, i, j);
            if (!(v >= 0.0 && v < 1.0))
                fail_msg("%s -d %u -n %llu --scramble %s: value(%llu, %u) = %.17g", in->name,
                         p->dims, (unsigned long long)p->n, smp_scramble_name(p->scramble),
                         (unsigned long long)i, j, v);
        }
        for (size_t b = 0; b < sizeof past / sizeof past[0]; b++) {
            unsigned j = past[b];
            if (j < p->dims)
                continue;
            double v = smp_sampler_value(s, i, j);
            if (!(v >= 0.0 && v < 1.0))
                fail_msg("%s -d %u: value(%llu, %u) = %.17g, outside [0,1)", in->name, p->dims,
                         (unsigned long long)i, j, v);
            /* the padding is the random sampler's value where one exists */
            if (j < smp_sampler_find("random")->max_dims && (b < 3 || a < 3))
                assert_double_eq(v, random_value(p->seed, i, j));
        }
    }
    /* fill: inside [0, count), the last point alone; nothing past it */
    double buf[64];
    if (p->dims <= 64) {
        assert_int_equal(smp_sampler_fill(s, count - 1, 1, buf), SMP_OK);
        for (unsigned j = 0; j < p->dims; j++) {
            assert_unit(buf[j]);
            assert_double_eq(buf[j], smp_sampler_value(s, count - 1, j));
        }
    }
    assert_int_equal(smp_sampler_fill(s, count, 1, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, UINT64_MAX, 1, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, count - 1, 2, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, 1, count, buf), SMP_ERANGE);
    assert_int_equal(smp_sampler_fill(s, 1, UINT64_MAX, buf), SMP_ERANGE);
    smp_sampler_free(s);
}

/* Every entry, every randomization, a few dimension counts (1, a pair, an
 * odd count, the maximum where it is small) and set sizes (1, prime, 100). */
static void every_sampler_at_its_limits(void **state)
{
    (void)state;
    size_t checked = 0;
    for (size_t k = 0; k < smp_sampler_list_count(); k++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(k);
        unsigned dl[4], nd = 0;
        if (in->kind == SMP_KIND_WHOLE_SET) {
            dl[nd++] = 2;
        } else {
            dl[nd++] = 1;
            if (in->max_dims >= 2)
                dl[nd++] = 2;
            if (in->max_dims >= 5)
                dl[nd++] = 5;
            if (in->max_dims > 5 && in->max_dims <= 64)
                dl[nd++] = in->max_dims;
        }
        const uint64_t nl[] = { 1, 7, 100 };
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;
            for (unsigned j = 0; j < nd; j++)
                for (size_t m = 0; m < 3; m++) {
                    struct smp_params p;
                    smp_params_default(&p);
                    p.dims = dl[j];
                    p.n = in->kind == SMP_KIND_WHOLE_SET ? 48 : nl[m];
                    p.seed = 11 + m;
                    p.scramble = (enum smp_scramble)sc;
                    if (in->kind == SMP_KIND_WHOLE_SET && m > 0)
                        continue;
                    check_one(in, &p);
                    checked++;
                }
        }
    }
    print_message("sampler edges: %zu samplers checked\n", checked);
    assert_true(checked >= 100);
}

/* The padding is uniform and independent of the set: on the grid (whose
 * coordinates are fixed cell centres) and on jitter, 2^14 points. */
static void padding_is_uniform_and_independent(void **state)
{
    (void)state;
    const char *names[] = { "grid", "jitter", "halton", "sobol" };
    const size_t n = 1u << 14;
    for (size_t k = 0; k < 4; k++) {
        smp_sampler *s = make_sampler(names[k], 2, n, 0, 5);
        double sum = 0, sxy = 0, sx = 0, sxx = 0, syy = 0;
        for (size_t i = 0; i < n; i++) {
            double x = smp_sampler_value(s, i, 0), y = smp_sampler_value(s, i, 2);
            sum += y;
            sx += x;
            sxx += x * x;
            syy += y * y;
            sxy += x * y;
        }
        double mean = sum / (double)n, se = sqrt(1.0 / 12.0 / (double)n);
        assert_true(fabs(mean - 0.5) < 5 * se);
        double cov = sxy / (double)n - (sx / (double)n) * mean;
        double vx = sxx / (double)n - (sx / (double)n) * (sx / (double)n);
        double vy = syy / (double)n - mean * mean;
        double corr = cov / sqrt(vx * vy);
        assert_true(fabs(corr) < 5.0 / sqrt((double)n));
        /* and two padded dimensions are not the same sequence */
        assert_true(smp_sampler_value(s, 3, 2) != smp_sampler_value(s, 3, 3));
        smp_sampler_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_sampler_at_its_limits),
        cmocka_unit_test(padding_is_uniform_and_independent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
