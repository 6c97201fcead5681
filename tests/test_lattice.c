/* Rank-1 lattices: the fast CBC construction against a brute-force search
 * of the directly summed figure of merit, the closed form of P_2 against its
 * dual-lattice series, the embedded vector's quality at every size, the
 * sampler's points against frac(k z / 2^m) in integers, and the shift and
 * baker's randomizations by their definitions and on an integral. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"
#include "sequence/lattice.h"

/* The weighted P_2 of the first d components, summed directly. */
static double p2(uint64_t n, unsigned d, const uint32_t *z, const double *gamma)
{
    double e2 = -1.0;
    assert_int_equal(smp_lattice_p2(n, d, z, gamma, &e2), SMP_OK);
    return e2;
}

/* Component by component, every odd candidate tried by the direct O(n d)
 * sum: the fast CBC's choice attains the minimum (equal candidates, such as
 * z and n - z, may be told apart by rounding only: the values agree to
 * the direct sum's resolution). */
static void cbc_equals_brute_force(void **state)
{
    (void)state;
    static const double weights[2][6] = {
        { 1.0, 0.25, 1.0 / 9, 1.0 / 16, 1.0 / 25, 1.0 / 36 },
        { 0.9, 0.81, 0.729, 0.6561, 0.59049, 0.531441 },
    };
    for (unsigned w = 0; w < 2; w++)
        for (unsigned m = 0; m <= 9; m++) {
            uint64_t n = UINT64_C(1) << m;
            uint32_t z[6], t[6];
            assert_int_equal(smp_lattice_cbc(n, 6, weights[w], z), SMP_OK);
            for (unsigned j = 0; j < 6; j++) {
                assert_true(z[j] % 2 == 1 && (z[j] < n || n == 1));
                double best = INFINITY;
                for (uint32_t c = 1; c < n || c == 1; c += 2) {
                    t[j] = c;
                    double e = p2(n, j + 1, t, weights[w]);
                    best = e < best ? e : best;
                }
                t[j] = z[j];
                /* P_2 = -1 + (a sum near 1): the direct sum resolves it to
                 * about 1e-15 absolute, whatever its size */
                assert_close(p2(n, j + 1, t, weights[w]), best, 1e-13);
            }
        }
}

/* P_2 is the dual-lattice sum over h != 0 with h.z = 0 mod n of
 * prod_j w_j(h_j), w_j(0) = 1, w_j(h) = gamma_j / h^2.  Summed by residue
 * classes with sum_k 1/(c + k n)^2 = pi^2 / (n^2 sin^2(pi c / n)) for
 * c != 0 mod n and 2 zeta(2) / n^2 = pi^2 / (3 n^2) over k != 0 for c = 0:
 * W_j(c) = sum_{h = c mod n} w_j(h) in closed form, and
 * P_2 = sum_{c_1 .. c_d : sum c_j z_j = 0 mod n} prod_j W_j(c_j) - 1. */
static double class_weight(uint64_t n, uint64_t c, double gamma)
{
    const double pi = 3.14159265358979323846;
    if (c == 0)
        return 1.0 + gamma * pi * pi / (3.0 * (double)(n * n));
    double s = sin(pi * (double)c / (double)n);
    return gamma * pi * pi / ((double)(n * n) * s * s);
}

static void p2_equals_dual_lattice_sum(void **state)
{
    (void)state;
    static const uint32_t zs[3][3] = { { 1, 13, 7 }, { 1, 5, 27 }, { 1, 1, 1 } };
    const double gam[3] = { 1.0, 0.5, 0.3 };
    for (uint64_t n = 1; n <= 64; n *= 2)
        for (unsigned v = 0; v < 3; v++) {
            uint32_t z[3];
            for (unsigned j = 0; j < 3; j++)
                z[j] = zs[v][j] % (uint32_t)n;
            /* c_3 is fixed by c_1 and c_2 when z_3 is odd (a unit) */
            uint64_t inv3 = 1;
            while ((inv3 * z[2]) % n != 1 % n)
                inv3 += 2;
            double sum = 0.0;
            for (uint64_t c1 = 0; c1 < n; c1++)
                for (uint64_t c2 = 0; c2 < n; c2++) {
                    uint64_t r = (c1 * z[0] + c2 * z[1]) % n;
                    uint64_t c3 = ((n - r) % n * inv3) % n;
                    sum += class_weight(n, c1, gam[0]) * class_weight(n, c2, gam[1]) *
                           class_weight(n, c3, gam[2]);
                }
            assert_rel(p2(n, 3, z, gam), sum - 1.0, 1e-11);
        }
}

/* The embedded vector's residues mod 2^m are nearly as good as the plain
 * CBC rule of that size, for every m, in its first four dimensions. */
static void embedded_table_is_good_at_every_size(void **state)
{
    (void)state;
    double gam[4];
    for (unsigned j = 0; j < 4; j++)
        gam[j] = 1.0 / ((j + 1.0) * (j + 1.0));
    for (unsigned m = 3; m <= 14; m++) {
        uint64_t n = UINT64_C(1) << m;
        uint32_t zt[4], zc[4];
        for (unsigned j = 0; j < 4; j++)
            zt[j] = smpi_lattice_z[j] & (uint32_t)(n - 1);
        assert_int_equal(smp_lattice_cbc(n, 4, gam, zc), SMP_OK);
        double et = p2(n, 4, zt, gam), ec = p2(n, 4, zc, gam);
        assert_true(et >= ec * (1 - 1e-12));
        assert_true(et <= 2.0 * ec);
    }
    for (unsigned j = 0; j < SMPI_LATTICE_MAX_DIMS; j++)
        assert_true(smpi_lattice_z[j] % 2 == 1 && smpi_lattice_z[j] < (UINT32_C(1) << SMPI_LATTICE_M_HI));
}

/* The committed table is what its generator's construction gives
 * (scripts/gen_lattice_table.c), for the first three dimensions. */
static void table_is_the_construction(void **state)
{
    (void)state;
    double gam[3] = { 1.0, 0.25, 1.0 / 9 };
    uint32_t z[3];
    assert_int_equal(smp_lattice_cbc_embedded(SMPI_LATTICE_M_LO, SMPI_LATTICE_M_HI, 3, gam, z), SMP_OK);
    for (unsigned j = 0; j < 3; j++)
        assert_int_equal(z[j], smpi_lattice_z[j]);
}

/* The first 2^m points are {k z / 2^m}: dimension 0 (z_0 = 1) names k, each
 * k once, and every coordinate is (k z_j mod 2^m) / 2^m in integers. */
static void prefixes_are_the_lattice(void **state)
{
    (void)state;
    const unsigned d = 8;
    smp_sampler *s = make_sampler("lattice", d, 0, SMP_SCRAMBLE_NONE, 0);
    assert_int_equal(smpi_lattice_z[0], 1);
    for (unsigned m = 0; m <= 12; m++) {
        uint64_t n = UINT64_C(1) << m;
        char *seen = calloc(n, 1);
        for (uint64_t i = 0; i < n; i++) {
            double x0 = smp_sampler_value(s, i, 0);
            uint64_t k = (uint64_t)(x0 * (double)n);
            assert_double_eq((double)k / (double)n, x0);
            assert_false(seen[k]);
            seen[k] = 1;
            for (unsigned j = 1; j < d; j++)
                assert_double_eq(smp_sampler_value(s, i, j),
                                 (double)((k * smpi_lattice_z[j]) % n) / (double)n);
        }
        free(seen);
    }
    smp_sampler_free(s);
}

/* shift: every coordinate moves by the same u_j mod 1; baker: the tent
 * 1 - |2y - 1| of the shifted value (to the last bits of a 64-bit fraction).
 * Different seeds, different shifts. */
static void randomizations_by_definition(void **state)
{
    (void)state;
    const unsigned d = 5;
    smp_sampler *plain = make_sampler("lattice", d, 0, SMP_SCRAMBLE_NONE, 0);
    smp_sampler *sh = make_sampler("lattice", d, 0, SMP_SCRAMBLE_SHIFT, 42);
    smp_sampler *bk = make_sampler("lattice", d, 0, SMP_SCRAMBLE_BAKER, 42);
    smp_sampler *other = make_sampler("lattice", d, 0, SMP_SCRAMBLE_SHIFT, 43);
    for (unsigned j = 0; j < d; j++) {
        double u = smp_sampler_value(sh, 0, j);   /* point 0 is the origin, shifted */
        assert_true(u != smp_sampler_value(other, 0, j));
        for (uint64_t i = 0; i < 300; i++) {
            double x = smp_sampler_value(plain, i, j), y = smp_sampler_value(sh, i, j);
            double want = x + u >= 1.0 ? x + u - 1.0 : x + u;
            assert_close(y, want, 0x1p-52);
            double b = smp_sampler_value(bk, i, j);
            assert_unit(b);
            assert_close(b, 1.0 - fabs(2.0 * y - 1.0), 0x1p-51);
        }
    }
    smp_sampler_free(plain);
    smp_sampler_free(sh);
    smp_sampler_free(bk);
    smp_sampler_free(other);
}

/* Hickernell (2002): the baker's transform makes a lattice rule integrate a
 * smooth non-periodic integrand at the O(n^-2) rate of periodic ones, where
 * the shifted rule has O(n^-1).  f = prod_j x_j^2 over 2-D, integral 1/9. */
static void baker_integrates_at_the_periodic_rate(void **state)
{
    (void)state;
    const uint64_t n = 4096;
    for (uint64_t seed = 1; seed <= 4; seed++) {
        smp_sampler *sh = make_sampler("lattice", 2, 0, SMP_SCRAMBLE_SHIFT, seed);
        smp_sampler *bk = make_sampler("lattice", 2, 0, SMP_SCRAMBLE_BAKER, seed);
        double qs = 0.0, qb = 0.0;
        for (uint64_t i = 0; i < n; i++) {
            double a = smp_sampler_value(sh, i, 0), b = smp_sampler_value(sh, i, 1);
            double c = smp_sampler_value(bk, i, 0), e = smp_sampler_value(bk, i, 1);
            qs += a * a * b * b;
            qb += c * c * e * e;
        }
        qs /= (double)n;
        qb /= (double)n;
        /* baker: within a few / n^2; the bound on shift is only 1/n */
        assert_true(fabs(qb - 1.0 / 9) < 50.0 / ((double)n * (double)n));
        assert_true(fabs(qs - 1.0 / 9) < 2.0 / (double)n);
        smp_sampler_free(sh);
        smp_sampler_free(bk);
    }
}

static void bad_arguments(void **state)
{
    (void)state;
    double g[2] = { 1.0, 0.5 }, bad[2] = { 1.0, 0.0 };
    uint32_t z[2];
    double e2;
    assert_int_equal(smp_lattice_cbc(3, 2, g, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc(0, 2, g, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc(UINT64_C(1) << 27, 2, g, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc(16, 0, g, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc(16, 2, bad, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc(16, 2, NULL, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_cbc_embedded(5, 4, 2, g, z), SMP_EINVAL);
    assert_int_equal(smp_lattice_p2(0, 2, z, g, &e2), SMP_EINVAL);
    const struct smp_sampler_info *in = smp_sampler_find("lattice");
    assert_non_null(in);
    assert_int_equal(in->max_dims, SMPI_LATTICE_MAX_DIMS);
    struct smp_params p;
    smp_params_default(&p);
    p.dims = 2;
    p.scramble = SMP_SCRAMBLE_OWEN;
    smp_sampler *s = NULL;
    assert_int_equal(smp_sampler_create("lattice", &p, &s), SMP_ENOTSUP);
    assert_int_equal(smp_scramble_from_name("baker"), SMP_SCRAMBLE_BAKER);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cbc_equals_brute_force),
        cmocka_unit_test(p2_equals_dual_lattice_sum),
        cmocka_unit_test(embedded_table_is_good_at_every_size),
        cmocka_unit_test(table_is_the_construction),
        cmocka_unit_test(prefixes_are_the_lattice),
        cmocka_unit_test(randomizations_by_definition),
        cmocka_unit_test(baker_integrates_at_the_periodic_rate),
        cmocka_unit_test(bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
