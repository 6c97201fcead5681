/* bcc against the lattice's own definition: without jitter, N = 2 m^3 points
 * are exactly the BCC points of period 1/m (all three coordinates multiples
 * of 1/(2m) of one parity), distinct for every N; with jitter, every point
 * stays in its lattice point's truncated-octahedron Voronoi cell (nearest
 * lattice point by brute force on the torus) and is uniform there (the
 * fractions in an inner cube and an inner octahedron, volumes by formula);
 * bad input. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

static smp_sampler *make(uint64_t n, double jitter, uint64_t seed)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = 3;
    p.n = n;
    p.jitter = jitter;
    p.seed = seed;
    smp_sampler *s = NULL;
    assert_int_equal(smp_sampler_create("bcc", &p, &s), SMP_OK);
    return s;
}

static int cmp3(const void *a, const void *b)
{
    return memcmp(a, b, 3 * sizeof(double));
}

static void exact_lattice(void **state)
{
    (void)state;
    for (unsigned m = 1; m <= 6; m++) {
        uint64_t n = 2 * (uint64_t)m * m * m;
        smp_sampler *s = make(n, 0.0, 1);
        unsigned char *seen = calloc(8 * (size_t)m * m * m, 1);
        assert_non_null(seen);
        for (uint64_t i = 0; i < n; i++) {
            long k[3];
            for (unsigned j = 0; j < 3; j++) {
                double v = smp_sampler_value(s, i, j);
                assert_unit(v);
                double t = v * 2 * m;           /* exact for these small m */
                assert_double_eq(t, floor(t));
                k[j] = (long)t;
            }
            /* BCC: the cube corners (all even) and centres (all odd) */
            assert_int_equal(k[0] % 2, k[1] % 2);
            assert_int_equal(k[0] % 2, k[2] % 2);
            size_t id = ((size_t)k[2] * 2 * m + (size_t)k[1]) * 2 * m + (size_t)k[0];
            assert_int_equal(seen[id]++, 0);
        }
        free(seen);
        smp_sampler_free(s);
    }
}

static void any_n_distinct(void **state)
{
    (void)state;
    for (uint64_t n = 1; n <= 300; n += n < 40 ? 1 : 37) {
        smp_sampler *s = make(n, 0.0, 1);
        double *pt = malloc(3 * n * sizeof *pt);
        assert_non_null(pt);
        assert_int_equal(smp_sampler_fill(s, 0, n, pt), SMP_OK);
        for (uint64_t i = 0; i < 3 * n; i++)
            assert_unit(pt[i]);
        qsort(pt, n, 3 * sizeof *pt, cmp3);
        for (uint64_t i = 1; i < n; i++)
            assert_true(cmp3(pt + 3 * (i - 1), pt + 3 * i) != 0);
        free(pt);
        smp_sampler_free(s);
    }
}

/* The torus offset a - b scaled to cube units (period m). */
static double wrapd(double a, double b, unsigned m)
{
    double d = (a - b) * m;
    return d - m * nearbyint(d / m);
}

static void jitter_in_voronoi_cell(void **state)
{
    (void)state;
    const unsigned m = 4;
    const uint64_t n = 2 * m * m * m;
    smp_sampler *lat = make(n, 0.0, 1);
    for (uint64_t seed = 1; seed <= 8; seed++) {
        smp_sampler *s = make(n, 1.0, seed);
        for (uint64_t i = 0; i < n; i++) {
            double o[3], best = INFINITY;
            uint64_t who = n;
            /* the nearest lattice point by brute force */
            for (uint64_t q = 0; q < n; q++) {
                double d2 = 0;
                for (unsigned j = 0; j < 3; j++) {
                    double d = wrapd(smp_sampler_value(s, i, j), smp_sampler_value(lat, q, j), m);
                    d2 += d * d;
                }
                if (d2 < best - 1e-12) {
                    best = d2;
                    who = q;
                }
            }
            assert_int_equal(who, i);
            double l1 = 0;
            for (unsigned j = 0; j < 3; j++) {
                o[j] = wrapd(smp_sampler_value(s, i, j), smp_sampler_value(lat, i, j), m);
                assert_true(fabs(o[j]) <= 0.5 + 1e-12);
                l1 += fabs(o[j]);
            }
            assert_true(l1 <= 0.75 + 1e-12);
        }
        smp_sampler_free(s);
    }
    smp_sampler_free(lat);
}

/* Uniformity in the cell, on many points: P(inner cube |.| < 1/4) =
 * (1/8) / (1/2) = 1/4; P(octahedron |x|+|y|+|z| < 3/8) = (4 (3/8)^3 / 3) /
 * (1/2) = 9/64; P(x > 0) = 1/2; each within 5 binomial standard deviations. */
static void jitter_uniform_in_cell(void **state)
{
    (void)state;
    const unsigned m = 4;
    const uint64_t n = 2 * m * m * m;
    smp_sampler *lat = make(n, 0.0, 1);
    double cube = 0, oct = 0, px = 0, total = 0;
    for (uint64_t seed = 1; seed <= 800; seed++) {
        smp_sampler *s = make(n, 1.0, seed);
        for (uint64_t i = 0; i < n; i++) {
            double o[3], l1 = 0;
            for (unsigned j = 0; j < 3; j++) {
                o[j] = wrapd(smp_sampler_value(s, i, j), smp_sampler_value(lat, i, j), m);
                l1 += fabs(o[j]);
            }
            cube += fabs(o[0]) < 0.25 && fabs(o[1]) < 0.25 && fabs(o[2]) < 0.25;
            oct += l1 < 0.375;
            px += o[0] > 0;
            total++;
        }
        smp_sampler_free(s);
    }
    smp_sampler_free(lat);
    const double pr[3] = { 0.25, 9.0 / 64, 0.5 }, got[3] = { cube, oct, px };
    for (int k = 0; k < 3; k++) {
        double sd = sqrt(total * pr[k] * (1 - pr[k]));
        if (fabs(got[k] - total * pr[k]) > 5 * sd)
            fail_msg("region %d: %g of %g, expected %g", k, got[k], total, total * pr[k]);
    }
}

static void bad_input(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    smp_sampler *s = NULL;
    p.dims = 4;
    assert_int_equal(smp_sampler_create("bcc", &p, &s), SMP_ERANGE);
    p.dims = 3;
    p.n = 0;
    assert_int_equal(smp_sampler_create("bcc", &p, &s), SMP_EINVAL);
    p.n = 8;
    p.scramble = SMP_SCRAMBLE_SHIFT;
    assert_int_equal(smp_sampler_create("bcc", &p, &s), SMP_ENOTSUP);
    char out[512], err[512];
    snprintf(out, sizeof out, "%s/out", make_tmpdir());
    snprintf(err, sizeof err, "%s/err", make_tmpdir());
    const char *cli[] = { "sampgen -s bcc -d 4", "sampgen -s bcc -d 0", "sampgen -s bcc -d 3 -n 0",
                          "sampgen -s bcc -d 3 --jitter 2", "sampgen -s bcc -d 3 -n 5000000000",
                          "sampgen -s bcc -d 3 --warp disk", "sampgen -s bcc --scramble shift" };
    for (size_t k = 0; k < sizeof cli / sizeof *cli; k++) {
        int rc = run_tool(out, err, "%s", cli[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", cli[k], rc);
        assert_one_line_in(err);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_lattice),
        cmocka_unit_test(any_n_distinct),
        cmocka_unit_test(jitter_in_voronoi_cell),
        cmocka_unit_test(jitter_uniform_in_cell),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
