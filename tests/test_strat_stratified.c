/* random, grid, jitter, nrooks, cmj, hexjitter: the properties of each
 * construction, checked by brute force written here (not by the library's
 * own arithmetic): every stratum hit once, moments and chi-square, cells of
 * the hexagonal lattice, values in [0,1), determinism. */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "stratified/strata.h"

static double *make_points(const char *name, unsigned dims, uint64_t n, uint64_t seed,
                           double jitter)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.n = n;
    p.seed = seed;
    p.jitter = jitter;
    smp_sampler *s;
    assert_int_equal(smp_sampler_create(name, &p, &s), SMP_OK);
    double *xy = malloc(n * dims * sizeof *xy);
    assert_int_equal(smp_sampler_fill(s, 0, n, xy), SMP_OK);
    for (uint64_t k = 0; k < n * dims; k++)
        assert_unit(xy[k]);
    smp_sampler_free(s);
    return xy;
}

/* Every value of floor(v * cells) over the n points of dimension j appears
 * exactly once (n == cells) -- the 1-D stratification. */
static void assert_one_per_stratum(const double *pts, unsigned dims, unsigned j, uint64_t n)
{
    char *seen = calloc(n, 1);
    for (uint64_t i = 0; i < n; i++) {
        uint64_t c = (uint64_t)(pts[i * dims + j] * (double)n);
        assert_true(c < n);
        if (seen[c])
            fail_msg("dimension %u: stratum %llu of %llu hit twice", j, (unsigned long long)c,
                     (unsigned long long)n);
        seen[c] = 1;
    }
    free(seen);
}

/* Each of the nx x ny cells of dimensions (j, j+1) holds exactly one point. */
static void assert_one_per_cell(const double *pts, unsigned dims, unsigned j, uint64_t n,
                                uint64_t nx, uint64_t ny)
{
    assert_true(nx * ny == n);
    char *seen = calloc(n, 1);
    for (uint64_t i = 0; i < n; i++) {
        uint64_t cx = (uint64_t)(pts[i * dims + j] * (double)nx);
        uint64_t cy = (uint64_t)(pts[i * dims + j + 1] * (double)ny);
        if (seen[cy * nx + cx])
            fail_msg("dims %u,%u: cell (%llu,%llu) hit twice", j, j + 1, (unsigned long long)cx,
                     (unsigned long long)cy);
        seen[cy * nx + cx] = 1;
    }
    free(seen);
}

/* The most square factorisation, found independently: ny the largest
 * divisor of n not above sqrt(n), nx = n / ny. */
static void square_factors(uint64_t n, uint64_t *nx, uint64_t *ny)
{
    uint64_t best = 1;
    for (uint64_t a = 1; a * a <= n; a++)
        if (n % a == 0)
            best = a;
    *ny = best;
    *nx = n / best;
}

static const uint64_t sizes[] = { 1, 2, 7, 16, 24, 37, 100, 360, 1021, 4096 };
#define NSIZES (sizeof sizes / sizeof sizes[0])

static void random_moments_and_chi_square(void **state)
{
    (void)state;
    enum { N = 100000, D = 3, BINS = 100 };
    double *pts = make_points("random", D, N, 7, 1);
    for (unsigned j = 0; j < D; j++) {
        double sum = 0, sum2 = 0;
        unsigned bins[BINS] = { 0 };
        for (unsigned i = 0; i < N; i++) {
            double v = pts[i * D + j];
            sum += v;
            sum2 += v * v;
            bins[(unsigned)(v * BINS)]++;
        }
        double mean = sum / N, var = sum2 / N - mean * mean;
        /* 5 standard errors: sd of the mean 1/sqrt(12 N), of the variance ~ 1/sqrt(180 N) */
        assert_close(mean, 0.5, 5 / sqrt(12.0 * N));
        assert_close(var, 1.0 / 12, 5 / sqrt(180.0 * N));
        double chi2 = 0, expect = (double)N / BINS;
        for (unsigned b = 0; b < BINS; b++)
            chi2 += (bins[b] - expect) * (bins[b] - expect) / expect;
        /* 99 degrees of freedom: P(chi2 > 148.2) = 0.001 */
        if (chi2 > 148.2)
            fail_msg("dimension %u: chi-square %.1f > 148.2", j, chi2);
    }
    free(pts);
}

static void random_has_random_access_and_seeds(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    p.dims = 2;
    smp_sampler *a, *b;
    assert_int_equal(smp_sampler_create("random", &p, &a), SMP_OK);
    p.seed = 2;
    assert_int_equal(smp_sampler_create("random", &p, &b), SMP_OK);
    /* far indices are served alone, and the seed changes them */
    uint64_t far = UINT64_MAX - 1;
    assert_unit(smp_sampler_value(a, far, 1));
    assert_true(smp_sampler_value(a, far, 1) != smp_sampler_value(b, far, 1));
    assert_true(smp_sampler_value(a, 5, 0) != smp_sampler_value(a, 5, 1));
    smp_sampler_free(a);
    smp_sampler_free(b);
}

static void grid_is_every_cell_centre(void **state)
{
    (void)state;
    for (size_t k = 0; k < NSIZES; k++) {
        uint64_t n = sizes[k], nx, ny;
        square_factors(n, &nx, &ny);
        double *pts = make_points("grid", 2, n, 1, 1);
        assert_one_per_cell(pts, 2, 0, n, nx, ny);
        for (uint64_t i = 0; i < n; i++) {
            /* at the centre: (c + 1/2) / cells, within one rounding */
            double fx = pts[2 * i] * nx, fy = pts[2 * i + 1] * ny;
            assert_close(fx - floor(fx), 0.5, 1e-9);
            assert_close(fy - floor(fy), 0.5, 1e-9);
        }
        free(pts);
    }
    /* 3-D: 60 = 5 x 4 x 3, one point per cell of the 3-D grid */
    double *pts = make_points("grid", 3, 60, 1, 1);
    char seen[60] = { 0 };
    for (unsigned i = 0; i < 60; i++) {
        unsigned c = (unsigned)(pts[3 * i] * 5) + 5 * ((unsigned)(pts[3 * i + 1] * 4) +
                                                       4 * (unsigned)(pts[3 * i + 2] * 3));
        assert_false(seen[c]);
        seen[c] = 1;
    }
    free(pts);
}

static void jitter_one_point_per_stratum(void **state)
{
    (void)state;
    for (size_t k = 0; k < NSIZES; k++) {
        uint64_t n = sizes[k], nx, ny;
        square_factors(n, &nx, &ny);
        double *pts = make_points("jitter", 5, n, 3, 1);
        assert_one_per_cell(pts, 5, 0, n, nx, ny);     /* pair (0,1) */
        assert_one_per_cell(pts, 5, 2, n, nx, ny);     /* pair (2,3) */
        assert_one_per_stratum(pts, 5, 4, n);          /* odd last dimension */
        free(pts);
    }
}

static void jitter_amplitude(void **state)
{
    (void)state;
    uint64_t n = 360, nx, ny;
    square_factors(n, &nx, &ny);
    double *pts = make_points("jitter", 2, n, 3, 0);
    for (uint64_t i = 0; i < n; i++) {
        double fx = pts[2 * i] * nx, fy = pts[2 * i + 1] * ny;
        assert_close(fx - floor(fx), 0.5, 1e-9);
        assert_close(fy - floor(fy), 0.5, 1e-9);
    }
    free(pts);
    /* A = 0.5: within a quarter cell of the centre */
    pts = make_points("jitter", 2, n, 3, 0.5);
    for (uint64_t i = 0; i < n; i++) {
        double fx = pts[2 * i] * nx;
        assert_true(fabs(fx - floor(fx) - 0.5) <= 0.25 + 1e-9);
    }
    free(pts);
}

static void nrooks_one_point_per_stratum_every_dimension(void **state)
{
    (void)state;
    for (size_t k = 0; k < NSIZES; k++) {
        double *pts = make_points("lhs", 6, sizes[k], 11, 1);
        for (unsigned j = 0; j < 6; j++)
            assert_one_per_stratum(pts, 6, j, sizes[k]);
        free(pts);
    }
}

static void cmj_strata_and_cells(void **state)
{
    (void)state;
    for (size_t k = 0; k < NSIZES; k++) {
        uint64_t n = sizes[k], nx, ny;
        square_factors(n, &nx, &ny);
        double *pts = make_points("cmj", 4, n, 5, 1);
        for (unsigned j = 0; j < 4; j++)
            assert_one_per_stratum(pts, 4, j, n);
        /* the 2-D jitter cells: nx columns (x) by ny rows (y) */
        assert_one_per_cell(pts, 4, 0, n, nx, ny);
        assert_one_per_cell(pts, 4, 2, n, nx, ny);
        free(pts);
    }
}

/* Hexagonal lattice in lattice units: w columns sqrt(3) apart, h rows 2
 * apart, odd columns raised by 1, periodic.  Each point's nearest centre
 * (toroidal, brute force) must be a different centre. */
static void hexjitter_one_point_per_hexagon(void **state)
{
    (void)state;
    static const struct { uint64_t n, w, h; } cases[] = {
        { 2, 2, 1 }, { 12, 4, 3 }, { 60, 10, 6 }, { 120, 12, 10 }, { 1000, 40, 25 }
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        uint64_t n = cases[c].n, w = cases[c].w, h = cases[c].h;
        double *pts = make_points("hexjitter", 2, n, 9, 1);
        double px = w * sqrt(3.0), py = 2.0 * h;
        char *seen = calloc(n, 1);
        for (uint64_t i = 0; i < n; i++) {
            double x = pts[2 * i] * px, y = pts[2 * i + 1] * py, best = 1e300;
            uint64_t arg = 0;
            for (uint64_t k = 0; k < n; k++) {
                double cx = sqrt(3.0) * (double)(k % w), cy = 2.0 * (double)(k / w) + (double)(k % w % 2);
                double dx = fabs(x - cx), dy = fabs(y - cy);
                dx = fmin(dx, px - dx);
                dy = fmin(dy, py - dy);
                if (dx * dx + dy * dy < best) {
                    best = dx * dx + dy * dy;
                    arg = k;
                }
            }
            /* inside the hexagon: at most the circumradius 2/sqrt(3) away */
            assert_true(best <= 4.0 / 3.0 + 1e-9);
            if (seen[arg])
                fail_msg("N=%llu: hexagon %llu holds two points", (unsigned long long)n,
                         (unsigned long long)arg);
            seen[arg] = 1;
        }
        free(seen);
        free(pts);
    }
    /* odd N still gives N points in [0,1) */
    free(make_points("hexjitter", 2, 45, 9, 1));
}

/* A = 0 gives the lattice centres themselves. */
static void hexjitter_centres(void **state)
{
    (void)state;
    double *pts = make_points("hexjitter", 2, 12, 9, 0);
    for (unsigned i = 0; i < 12; i++) {
        unsigned c = i % 4, r = i / 4;
        assert_close(pts[2 * i], c / 4.0, 1e-12);
        assert_close(pts[2 * i + 1], (2.0 * r + c % 2) / 6.0, 1e-12);
    }
    free(pts);
}

static void permute_is_a_bijection(void **state)
{
    (void)state;
    static const uint64_t ns[] = { 1, 2, 3, 5, 64, 1000, 4097 };
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        char *seen = calloc(ns[k], 1);
        for (uint64_t i = 0; i < ns[k]; i++) {
            uint64_t v = smp_permute(i, ns[k], 42);
            assert_true(v < ns[k]);
            assert_false(seen[v]);
            seen[v] = 1;
        }
        free(seen);
    }
    /* not the identity, and the seed matters */
    unsigned moved = 0, differ = 0;
    for (uint64_t i = 0; i < 1000; i++) {
        moved += smp_permute(i, 1000, 1) != i;
        differ += smp_permute(i, 1000, 1) != smp_permute(i, 1000, 2);
    }
    assert_true(moved > 900 && differ > 900);
}

/* The last stratum with the largest offset: (cells - 1 + (1 - 2^-53)) /
 * cells rounds to 1 for cells = 2^40; the value must stay below 1. */
static void extremes_stay_below_one(void **state)
{
    (void)state;
    uint64_t cells = (uint64_t)1 << 40;
    assert_unit(smpi_stratum_value(cells - 1, SMP_ONE_MINUS_EPSILON, cells));
    assert_unit(smpi_stratum_value(0, 0, 1));
    assert_double_eq(smpi_jitter_offset(1.0, ~(uint64_t)0), SMP_ONE_MINUS_EPSILON);
    assert_double_eq(smpi_jitter_offset(0.0, ~(uint64_t)0), 0.5);
    /* the largest N accepted, the last index */
    const char *names[] = { "jitter", "nrooks", "cmj", "grid" };
    for (size_t k = 0; k < 4; k++) {
        struct smp_params p;
        smp_params_default(&p);
        p.n = cells;
        p.dims = 3;
        smp_sampler *s;
        assert_int_equal(smp_sampler_create(names[k], &p, &s), SMP_OK);
        for (unsigned j = 0; j < 3; j++) {
            assert_unit(smp_sampler_value(s, cells - 1, j));
            assert_unit(smp_sampler_value(s, 0, j));
        }
        smp_sampler_free(s);
        p.n = cells + 1;
        assert_int_equal(smp_sampler_create(names[k], &p, &s), SMP_ERANGE);
    }
}

/* Indices past N wrap (and terminate: cycle walking from outside [0,N)
 * could otherwise circle for ever). */
static void indices_past_n_wrap(void **state)
{
    (void)state;
    const char *names[] = { "jitter", "nrooks", "cmj", "grid", "hexjitter" };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        struct smp_params p;
        smp_params_default(&p);
        p.n = 100;
        smp_sampler *s;
        assert_int_equal(smp_sampler_create(names[k], &p, &s), SMP_OK);
        for (uint64_t i = 0; i < 100; i++)
            for (unsigned j = 0; j < 2; j++) {
                assert_double_eq(smp_sampler_value(s, i + 100, j), smp_sampler_value(s, i, j));
                assert_unit(smp_sampler_value(s, i + ((uint64_t)1 << 40), j));
            }
        smp_sampler_free(s);
    }
}

static void deterministic_and_seeded(void **state)
{
    (void)state;
    const char *names[] = { "random", "jitter", "nrooks", "cmj", "hexjitter", "grid" };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        double *a = make_points(names[k], 2, 100, 17, 1), *b = make_points(names[k], 2, 100, 17, 1);
        double *c = make_points(names[k], 2, 100, 18, 1);
        assert_memory_equal(a, b, 200 * sizeof *a);
        if (strcmp(names[k], "grid") != 0)
            assert_memory_not_equal(a, c, 200 * sizeof *a);
        free(a);
        free(b);
        free(c);
    }
}

static void registry_describes_them(void **state)
{
    (void)state;
    static const struct { const char *name; enum smp_kind kind; int needs_n, progressive; } t[] = {
        { "random", SMP_KIND_SEQUENCE, 0, 1 }, { "grid", SMP_KIND_SEQUENCE, 1, 0 },
        { "jitter", SMP_KIND_SEQUENCE, 1, 0 }, { "nrooks", SMP_KIND_SEQUENCE, 1, 0 },
        { "lhs", SMP_KIND_SEQUENCE, 1, 0 }, { "cmj", SMP_KIND_SEQUENCE, 1, 0 },
        { "hexjitter", SMP_KIND_SEQUENCE, 1, 0 }, { "pmj02", SMP_KIND_SEQUENCE, 0, 1 },
        { "poisson", SMP_KIND_WHOLE_SET, 1, 0 }, { "bridson", SMP_KIND_WHOLE_SET, 1, 0 },
        { "bestcandidate", SMP_KIND_WHOLE_SET, 1, 1 },
    };
    for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
        const struct smp_sampler_info *in = smp_sampler_find(t[k].name);
        assert_non_null(in);
        assert_int_equal(in->kind, t[k].kind);
        assert_int_equal(in->needs_n, t[k].needs_n);
        assert_int_equal(in->progressive, t[k].progressive);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_moments_and_chi_square),
        cmocka_unit_test(random_has_random_access_and_seeds),
        cmocka_unit_test(grid_is_every_cell_centre),
        cmocka_unit_test(jitter_one_point_per_stratum),
        cmocka_unit_test(jitter_amplitude),
        cmocka_unit_test(nrooks_one_point_per_stratum_every_dimension),
        cmocka_unit_test(cmj_strata_and_cells),
        cmocka_unit_test(hexjitter_one_point_per_hexagon),
        cmocka_unit_test(hexjitter_centres),
        cmocka_unit_test(permute_is_a_bijection),
        cmocka_unit_test(extremes_stay_below_one),
        cmocka_unit_test(indices_past_n_wrap),
        cmocka_unit_test(deterministic_and_seeded),
        cmocka_unit_test(registry_describes_them),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
