/* The sampler registry and the generic sampler object. */
#include "check.h"

#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* Every entry is complete, names are unique, and each one can be created
 * with its defaults and gives values in [0,1) for every dimension. */
static void every_entry_works(void **state)
{
    (void)state;
    size_t count = smp_sampler_list_count();
    assert_true(count >= 1);
    for (size_t k = 0; k < count; k++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(k);
        assert_non_null(in->name);
        assert_non_null(in->summary);
        assert_true(in->max_dims >= 1);
        assert_true(in->scrambles != 0);
        for (size_t m = 0; m < k; m++)
            assert_string_not_equal(in->name, smp_sampler_list_at(m)->name);
        assert_ptr_equal(smp_sampler_find(in->name), in);
        struct smp_params p;
        smp_params_default(&p);
        p.dims = in->max_dims < 3 ? in->max_dims : 3;
        p.n = 64;
        for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(s)))
                continue;
            p.scramble = (enum smp_scramble)s;
            smp_sampler *smp;
            assert_int_equal(smp_sampler_create(in->name, &p, &smp), SMP_OK);
            double buf[64 * 3];
            assert_int_equal(smp_sampler_fill(smp, 0, 64, buf), SMP_OK);
            for (unsigned i = 0; i < 64; i++)
                for (unsigned j = 0; j < p.dims; j++) {
                    assert_unit(buf[i * p.dims + j]);
                    assert_double_eq(buf[i * p.dims + j], smp_sampler_value(smp, i, j));
                }
            smp_sampler_free(smp);
        }
    }
    assert_null(smp_sampler_list_at(count));
}

static void bad_parameters_are_refused(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    smp_sampler *s = (smp_sampler *)1;
    assert_int_equal(smp_sampler_create("no-such-sampler", &p, &s), SMP_EINVAL);
    assert_null(s);
    p.dims = 0;
    assert_int_equal(smp_sampler_create("vdc", &p, &s), SMP_EINVAL);
    p.dims = 2;
    assert_int_equal(smp_sampler_create("vdc", &p, &s), SMP_ERANGE);
    p.dims = 1;
    p.scramble = SMP_SCRAMBLE_COUNT;
    assert_int_equal(smp_sampler_create("vdc", &p, &s), SMP_EINVAL);
    p.scramble = SMP_SCRAMBLE_NONE;
    p.jitter = 1.5;
    assert_int_equal(smp_sampler_create("vdc", &p, &s), SMP_EINVAL);
}

static void scramble_names_round_trip(void **state)
{
    (void)state;
    for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++)
        assert_int_equal(smp_scramble_from_name(smp_scramble_name((enum smp_scramble)s)), s);
    assert_int_equal(smp_scramble_from_name("bogus"), -1);
    assert_null(smp_scramble_name(SMP_SCRAMBLE_COUNT));
    assert_string_equal(smp_strerror(SMP_OK), "success");
}

/* The family handles: one per registry entry, in the registry's order, the
 * same entry (not a copy), and the same sampler as the name gives. */
static void family_handles_are_the_registry(void **state)
{
    (void)state;
    const struct smp_family *const handles[] = {
        &smp_family_vdc, &smp_family_halton, &smp_family_halton_zaremba,
        &smp_family_hammersley, &smp_family_hammersley_zaremba, &smp_family_sobol,
        &smp_family_zerotwo, &smp_family_kronecker, &smp_family_lattice, &smp_family_random, &smp_family_grid,
        &smp_family_jitter, &smp_family_nrooks, &smp_family_cmj, &smp_family_hexjitter,
        &smp_family_bcc, &smp_family_pmj02,
        &smp_family_poisson, &smp_family_bridson, &smp_family_bestcandidate,
    };
    size_t count = sizeof handles / sizeof handles[0];
    assert_int_equal(smp_sampler_list_count(), count);
    for (size_t k = 0; k < count; k++) {
        const struct smp_sampler_info *in = smp_family_info(handles[k]);
        assert_ptr_equal(in, smp_sampler_list_at(k));
        struct smp_params p;
        smp_params_default(&p);
        p.dims = in->max_dims < 2 ? in->max_dims : 2;
        p.n = 100;
        p.seed = 5;
        p.scramble = (in->scrambles & SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_OWEN)) ? SMP_SCRAMBLE_OWEN
                                                                          : SMP_SCRAMBLE_NONE;
        smp_sampler *a, *b;
        assert_int_equal(smp_sampler_create(in->name, &p, &a), SMP_OK);
        assert_int_equal(smp_sampler_create_family(handles[k], &p, &b), SMP_OK);
        assert_ptr_equal(smp_sampler_get_info(b), in);
        assert_int_equal(smp_sampler_count(a), smp_sampler_count(b));
        double x[200], y[200];
        assert_int_equal(smp_sampler_fill(a, 0, 100, x), SMP_OK);
        assert_int_equal(smp_sampler_fill(b, 0, 100, y), SMP_OK);
        assert_memory_equal(x, y, 100 * p.dims * sizeof(double));
        smp_sampler_free(a);
        smp_sampler_free(b);
    }
    /* errors: *out NULL, as by name */
    struct smp_params p;
    smp_params_default(&p);
    smp_sampler *s = (smp_sampler *)1;
    assert_int_equal(smp_sampler_create_family(NULL, &p, &s), SMP_EINVAL);
    assert_null(s);
    s = (smp_sampler *)1;
    assert_int_equal(smp_sampler_create(NULL, &p, &s), SMP_EINVAL);
    assert_null(s);
    p.dims = 2;
    s = (smp_sampler *)1;
    assert_int_equal(smp_sampler_create_family(&smp_family_vdc, &p, &s), SMP_ERANGE);
    assert_null(s);
    p.dims = smp_family_info(&smp_family_sobol)->max_dims + 1;
    assert_int_equal(smp_sampler_create_family(&smp_family_sobol, &p, &s), SMP_ERANGE);
    assert_null(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_entry_works),
        cmocka_unit_test(bad_parameters_are_refused),
        cmocka_unit_test(scramble_names_round_trip),
        cmocka_unit_test(family_handles_are_the_registry),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
