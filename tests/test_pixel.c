/* The pixel samplers (smp_pixel(3)) against properties that do not come
 * from the code: per-pixel (0,k,2)-nets counted interval by interval,
 * strata hit once, the grid's centres, Halton's digit strata, values in
 * [0,1) (double and float) at the index limits, no correlation between
 * neighbouring pixels (and a negative one for the blue-noise variants), a
 * toroidal best-candidate tile, the domain tree's contract, the concentric
 * map's closed form. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

static smp_pixel_sampler *make(const char *name, uint32_t w, uint32_t h, uint32_t spp,
                               unsigned dims, uint64_t seed)
{
    struct smp_pixel_params p;
    smp_pixel_params_default(&p);
    p.width = w, p.height = h, p.spp = spp, p.dims = dims, p.seed = seed;
    smp_pixel_sampler *s = NULL;
    assert_int_equal(smp_pixel_sampler_create(name, &p, &s), SMP_OK);
    assert_non_null(s);
    return s;
}

/* Samples 0 .. 2^m-1 of pixel (px, py), dimensions (d, d+1): one in each
 * 2^-a x 2^-(m-a) box, for every a.  Returns the number of boxes missed. */
static unsigned net_misses(const smp_pixel_sampler *s, uint32_t px, uint32_t py, unsigned d,
                           unsigned m)
{
    uint64_t n = (uint64_t)1 << m;
    char *seen = malloc(n);
    unsigned miss = 0;
    for (unsigned a = 0; a <= m; a++) {
        memset(seen, 0, n);
        for (uint64_t i = 0; i < n; i++) {
            double x = smp_pixel_sample(s, px, py, i, d), y = smp_pixel_sample(s, px, py, i, d + 1);
            uint64_t bx = (uint64_t)ldexp(x, (int)a), by = (uint64_t)ldexp(y, (int)(m - a));
            seen[bx << (m - a) | by] = 1;
        }
        for (uint64_t c = 0; c < n; c++)
            miss += !seen[c];
    }
    free(seen);
    return miss;
}

static void nets_of(const char *name, uint32_t w, uint32_t h, uint32_t spp, unsigned mmax,
                    unsigned step, unsigned mfirst)
{
    /* sobol: one sequence over the image, its later dimensions not per pixel */
    unsigned dmax = strcmp(name, "sobol") ? 4 : 2;
    smp_pixel_sampler *s = make(name, w, h, spp, 6, 7);
    uint32_t pix[4][2] = { { 0, 0 }, { 1, 0 }, { w - 1, h - 1 }, { w / 2, h / 3 } };
    for (unsigned k = 0; k < 4; k++)
        for (unsigned d = 0; d < dmax; d += 2)
            for (unsigned m = mfirst; m <= mmax; m += step) {
                unsigned miss = net_misses(s, pix[k][0], pix[k][1], d, m);
                if (miss)
                    fail_msg("%s: pixel (%u,%u) dims (%u,%u), 2^%u samples: %u boxes empty", name,
                             pix[k][0], pix[k][1], d, d + 1, m, miss);
            }
    smp_pixel_sampler_free(s);
}

static void per_pixel_nets(void **state)
{
    (void)state;
    nets_of("sobol", 5, 3, 256, 8, 1, 0);
    nets_of("paddedsobol", 7, 5, 256, 9, 1, 0);
    nets_of("sobolbn", 70, 65, 256, 9, 1, 0);
    nets_of("pmj02", 7, 5, 256, 11, 1, 0);
    nets_of("pmj02bn", 70, 65, 256, 9, 1, 0);
    /* zsobol: the digits of the Morton index go in fours: 8 x 8 pixels are 6
     * bits, 64 spp 6 more; nets at even exponents and the whole pixel */
    nets_of("zsobol", 8, 8, 64, 6, 2, 0);
    nets_of("zsobol", 8, 8, 32, 5, 2, 1);
}

/* lattice, latticebn: every 2^k prefix of a pixel is a shifted rank-1
 * lattice of odd components: in each dimension one sample per stratum. */
static void lattice_strata(void **state)
{
    (void)state;
    const char *names[] = { "lattice", "latticebn" };
    for (int q = 0; q < 2; q++) {
        smp_pixel_sampler *s = make(names[q], 70, 70, 1024, 8, 2);
        char seen[1024];
        for (uint32_t px = 0; px < 70; px += 23)
            for (unsigned d = 0; d < 8; d++)
                for (unsigned k = 0; k <= 10; k++) {
                    memset(seen, 0, sizeof seen);
                    uint64_t n = (uint64_t)1 << k;
                    for (uint64_t i = 0; i < n; i++)
                        seen[(uint64_t)ldexp(smp_pixel_sample(s, px, px / 2, i, d), (int)k)]++;
                    for (uint64_t c = 0; c < n; c++)
                        if (seen[c] != 1)
                            fail_msg("%s: pixel %u dim %u 2^%u: stratum %u has %d", names[q], px, d,
                                     k, (unsigned)c, seen[c]);
                }
        smp_pixel_sampler_free(s);
    }
}

/* A back-end's values broken (e.g. the index offset not XORed) fail here. */
static void stratified_strata_hit_once(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("stratified", 9, 9, 12, 6, 3);   /* 4 x 3 strata */
    for (uint32_t px = 0; px < 9; px += 4)
        for (unsigned d = 0; d < 6; d += 2) {
            int hit[12] = { 0 };
            for (uint64_t i = 0; i < 12; i++) {
                int cx = (int)(smp_pixel_sample(s, px, 2, i, d) * 4);
                int cy = (int)(smp_pixel_sample(s, px, 2, i, d + 1) * 3);
                hit[cy * 4 + cx]++;
            }
            for (int c = 0; c < 12; c++)
                assert_int_equal(hit[c], 1);
        }
    smp_pixel_sampler_free(s);
    /* cmj: the same cells, and the 12 fine strata of each axis */
    s = make("cmj", 9, 9, 12, 4, 3);
    for (unsigned d = 0; d < 4; d += 2) {
        int hit[12] = { 0 }, fx[12] = { 0 }, fy[12] = { 0 };
        for (uint64_t i = 0; i < 12; i++) {
            double x = smp_pixel_sample(s, 4, 5, i, d), y = smp_pixel_sample(s, 4, 5, i, d + 1);
            hit[(int)(y * 3) * 4 + (int)(x * 4)]++;
            fx[(int)(x * 12)]++, fy[(int)(y * 12)]++;
        }
        for (int c = 0; c < 12; c++) {
            assert_int_equal(hit[c], 1);
            assert_int_equal(fx[c], 1);
            assert_int_equal(fy[c], 1);
        }
    }
    smp_pixel_sampler_free(s);
}

static void grid_is_the_centres(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("grid", 4, 4, 1, 4, 99);
    for (unsigned d = 0; d < 4; d++)
        assert_double_eq(smp_pixel_sample(s, 3, 1, 0, d), 0.5);
    smp_pixel_sampler_free(s);
    s = make("grid", 4, 4, 16, 2, 99);
    int hit[16] = { 0 };
    for (uint64_t i = 0; i < 16; i++) {
        double x = smp_pixel_sample(s, 2, 2, i, 0), y = smp_pixel_sample(s, 2, 2, i, 1);
        assert_double_eq(fmod(x * 4, 1.0), 0.5);
        assert_double_eq(fmod(y * 4, 1.0), 0.5);
        hit[(int)(y * 4) * 4 + (int)(x * 4)]++;
    }
    for (int c = 0; c < 16; c++)
        assert_int_equal(hit[c], 1);
    smp_pixel_sampler_free(s);
}

/* Halton's pixel samples: idx >> j advances by 3^k, odd, so the first 2^a
 * of dimension 0 cover the 2^a strata; dimension 1 the same with 3^b. */
static void halton_digit_strata(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("halton", 20, 10, 64, 4, 5);
    for (uint32_t px = 0; px < 20; px += 7) {
        int hit2[64] = { 0 }, hit3[27] = { 0 };
        for (uint64_t i = 0; i < 64; i++)
            hit2[(int)(smp_pixel_sample(s, px, 3, i, 0) * 64)]++;
        for (uint64_t i = 0; i < 27; i++)
            hit3[(int)(smp_pixel_sample(s, px, 3, i, 1) * 27)]++;
        for (int c = 0; c < 64; c++)
            assert_int_equal(hit2[c], 1);
        for (int c = 0; c < 27; c++)
            assert_int_equal(hit3[c], 1);
    }
    smp_pixel_sampler_free(s);
}

static void values_in_unit_interval(void **state)
{
    (void)state;
    for (size_t k = 0; k < smp_pixel_list_count(); k++) {
        const char *name = smp_pixel_list_at(k)->name;
        smp_pixel_sampler *s = make(name, 33, 17, 24, 7, 11);
        uint64_t top = smp_pixel_sampler_max_index(s);
        uint64_t idx[] = { 0, 1, 23, top - 1, top / 2, top > 2 ? top - 2 : 0 };
        for (size_t j = 0; j < sizeof idx / sizeof idx[0]; j++)
            for (unsigned d = 0; d < 9; d++)
                for (uint32_t px = 0; px < 33; px += 16) {
                    double v = smp_pixel_sample(s, px, 16, idx[j], d);
                    float f = smp_pixel_sample_float(s, px, 16, idx[j], d);
                    assert_unit(v);
                    if (!(f >= 0.0f && f < 1.0f))
                        fail_msg("%s: float %.9g", name, (double)f);
                    /* the float is the double's top 24 bits */
                    assert_true(fabs((double)f - v) < 0x1p-24);
                }
        smp_pixel_sampler_free(s);
    }
}

/* The correlation coefficient of dimension d of sample i in pixel (x, y)
 * and in (x + 1, y), over a 96 x 96 image. */
static double neighbour_correlation(const smp_pixel_sampler *s, uint64_t i, unsigned d)
{
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    unsigned n = 0;
    for (uint32_t y = 0; y < 96; y++)
        for (uint32_t x = 0; x + 1 < 96; x++) {
            double a = smp_pixel_sample(s, x, y, i, d), b = smp_pixel_sample(s, x + 1, y, i, d);
            sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, n++;
        }
    double ma = sa / n, mb = sb / n;
    return (sab / n - ma * mb) / sqrt((saa / n - ma * ma) * (sbb / n - mb * mb));
}

static void neighbours_uncorrelated(void **state)
{
    (void)state;
    for (size_t k = 0; k < smp_pixel_list_count(); k++) {
        const struct smp_pixel_info *in = smp_pixel_list_at(k);
        if (!strcmp(in->name, "grid"))
            continue;   /* the same centres everywhere, by definition */
        smp_pixel_sampler *s = make(in->name, 96, 96, 16, 4, 21);
        for (uint64_t i = 0; i < 16; i += 5)
            for (unsigned d = 0; d < 4; d += 3) {
                double r = neighbour_correlation(s, i, d);
                /* 9120 pairs: a standard deviation of about 0.0105 */
                /* sobol and halton: one sequence over the image, whose points
                 * spread over neighbouring pixels in the later dimensions
                 * (about -0.19): not positively correlated is what holds */
                int global = !strcmp(in->name, "sobol") || !strcmp(in->name, "halton");
                /* zsobol's blue noise is in its squares of pixels, whose
                 * samples together are nets: not pairwise, so near 0 */
                int bn = in->blue_noise && strcmp(in->name, "zsobol");
                int bad = bn ? !(r < -0.1)
                        : global && d >= 2 ? !(r < 0.05) : !(fabs(r) < 0.05);
                if (bad)
                    fail_msg("%s: sample %u dim %u: correlation %.4f", in->name, (unsigned)i, d, r);
            }
        smp_pixel_sampler_free(s);
    }
}

/* On the torus, min distance of the tile; rotated per pixel, every pixel's
 * pattern has the same one, well above a random set's. */
static double torus_min_dist(const smp_pixel_sampler *s, uint32_t px, uint32_t n)
{
    double best = 1.0;
    for (uint64_t i = 0; i < n; i++)
        for (uint64_t j = i + 1; j < n; j++) {
            double dx = fabs(smp_pixel_sample(s, px, 0, i, 0) - smp_pixel_sample(s, px, 0, j, 0));
            double dy = fabs(smp_pixel_sample(s, px, 0, i, 1) - smp_pixel_sample(s, px, 0, j, 1));
            dx = dx < 0.5 ? dx : 1 - dx, dy = dy < 0.5 ? dy : 1 - dy;
            best = fmin(best, sqrt(dx * dx + dy * dy));
        }
    return best;
}

static void bestcandidate_tile_toroidal(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("bestcandidate", 8, 1, 256, 2, 4);
    double d0 = torus_min_dist(s, 0, 256);
    /* hexagonal packing gives sqrt(2 / (sqrt 3 N)) = 0.0672; Mitchell's
     * best candidate reaches about half of it; random points ~0.002 */
    assert_true(d0 > 0.3 * 0.0672);
    for (uint32_t px = 1; px < 8; px++)
        assert_close(torus_min_dist(s, px, 256), d0, 1e-12);
    smp_pixel_sampler_free(s);
}

static void domain_tree(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("paddedsobol", 16, 16, 64, 8, 1);
    struct smp_pixel_domain root = smp_pixel_domain_root(s, 3, 4, 17);
    double v[4], c[4], c2[4];
    smp_pixel_draw(&root, 4, v);
    for (unsigned d = 0; d < 4; d++)
        assert_double_eq(v[d], smp_pixel_sample(s, 3, 4, 17, d));
    /* a child's pixel samples are a net too; the same key, the same child */
    char seen[64] = { 0 };
    for (uint64_t i = 0; i < 64; i++) {
        struct smp_pixel_domain r = smp_pixel_domain_root(s, 3, 4, i);
        struct smp_pixel_domain ch = smp_pixel_domain_new(&r, 42), ch2 = smp_pixel_domain_new(&r, 42);
        smp_pixel_draw(&ch, 4, c);
        smp_pixel_draw(&ch2, 4, c2);
        assert_memory_equal(c, c2, sizeof c);
        seen[(int)(c[0] * 8) * 8 + (int)(c[1] * 8)]++;
    }
    for (int k = 0; k < 64; k++)
        assert_int_equal(seen[k], 1);
    /* child and root, and two siblings, uncorrelated over the pixels */
    double m[3][5] = { { 0 } };   /* pairs (root, child), (child, sibling) */
    for (uint32_t y = 0; y < 16; y++)
        for (uint32_t x = 0; x < 16; x++) {
            struct smp_pixel_domain r = smp_pixel_domain_root(s, x, y, 5);
            struct smp_pixel_domain a = smp_pixel_domain_new(&r, 1), b = smp_pixel_domain_new(&r, 2);
            smp_pixel_draw(&r, 1, v);
            smp_pixel_draw(&a, 1, c);
            smp_pixel_draw(&b, 1, c2);
            double pr[2][2] = { { v[0], c[0] }, { c[0], c2[0] } };
            for (int k = 0; k < 2; k++) {
                m[k][0] += pr[k][0], m[k][1] += pr[k][1], m[k][2] += pr[k][0] * pr[k][0];
                m[k][3] += pr[k][1] * pr[k][1], m[k][4] += pr[k][0] * pr[k][1];
            }
        }
    for (int k = 0; k < 2; k++) {
        double n = 256, ma = m[k][0] / n, mb = m[k][1] / n;
        double r = (m[k][4] / n - ma * mb) / sqrt((m[k][2] / n - ma * ma) * (m[k][3] / n - mb * mb));
        assert_true(fabs(r) < 0.2);   /* 256 pixels: sd 0.0625 */
    }
    smp_pixel_sampler_free(s);
}

static void camera_sample(void **state)
{
    (void)state;
    smp_pixel_sampler *s = make("grid", 4, 4, 1, 5, 0);
    struct smp_camera_sample cs;
    smp_pixel_camera_sample(s, NULL, 2, 3, 0, &cs);
    /* the grid's centre: film at the pixel centre, lens at the disk's centre */
    assert_double_eq(cs.film[0], 2.5);
    assert_double_eq(cs.film[1], 3.5);
    assert_double_eq(cs.lens[0], 0.0);
    assert_double_eq(cs.lens[1], 0.0);
    assert_double_eq(cs.time, 0.5);
    assert_double_eq(cs.weight, 1.0);
    smp_pixel_sampler_free(s);
    /* the concentric map keeps the square's rings: |lens| = max(|2u-1|) */
    s = make("independent", 4, 4, 1, 5, 0);
    struct smp_filter_params fp;
    assert_int_equal(smp_filter_params_default(&fp, "mitchell"), SMP_OK);
    smp_filter *f;
    smp_filter_sampler *fs;
    assert_int_equal(smp_filter_create(&fp, &f), SMP_OK);
    assert_int_equal(smp_filter_sampler_create(f, 0, &fs), SMP_OK);
    double rad = smp_filter_radius(f);
    for (uint64_t i = 0; i < 2000; i++) {
        smp_pixel_camera_sample(s, fs, 1, 2, i, &cs);
        double a = fabs(2 * smp_pixel_sample(s, 1, 2, i, 2) - 1);
        double b = fabs(2 * smp_pixel_sample(s, 1, 2, i, 3) - 1);
        assert_close(hypot(cs.lens[0], cs.lens[1]), fmax(a, b), 1e-15);
        assert_true(fabs(cs.film[0] - 1.5) <= rad && fabs(cs.film[1] - 2.5) <= rad);
        assert_true(isfinite(cs.weight) && cs.weight != 0.0);
    }
    smp_filter_sampler_free(fs);
    smp_filter_free(f);
    smp_pixel_sampler_free(s);
}

static void errors(void **state)
{
    (void)state;
    struct smp_pixel_params p;
    smp_pixel_params_default(&p);
    smp_pixel_sampler *s = (smp_pixel_sampler *)&p;
    assert_int_equal(smp_pixel_sampler_create("nosuch", &p, &s), SMP_EINVAL);
    assert_null(s);
    p.spp = 0;
    assert_int_equal(smp_pixel_sampler_create("sobol", &p, &s), SMP_EINVAL);
    p.spp = 4, p.width = 1u << 17;
    assert_int_equal(smp_pixel_sampler_create("sobol", &p, &s), SMP_ERANGE);
    assert_null(s);
    assert_non_null(smp_pixel_find("pmj02bn"));
    assert_null(smp_pixel_find("pmj"));
}

/* sampgen --pixel: the grid's centres as text, the library's values for
 * another back-end (read back exactly), usage errors with status 2. */
static void sampgen_pixel(void **state)
{
    (void)state;
    const char *dir = make_tmpdir();
    char out[600], err[600];
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    assert_int_equal(run_tool(out, err, "sampgen --pixel 2,1 --image 4x4 -s grid -n 4 -d 2"), 0);
    FILE *f = fopen(out, "r");
    double x, y;
    double want[4][2] = { { 0.25, 0.25 }, { 0.75, 0.25 }, { 0.25, 0.75 }, { 0.75, 0.75 } };
    for (int k = 0; k < 4; k++) {
        assert_int_equal(fscanf(f, "%lf %lf", &x, &y), 2);
        assert_double_eq(x, want[k][0]);
        assert_double_eq(y, want[k][1]);
    }
    fclose(f);
    assert_int_equal(run_tool(out, err, "sampgen --pixel 5,6 --image 9x9 -s pmj02 -n 8 -d 3 --seed 4 --start 3"), 0);
    smp_pixel_sampler *s = make("pmj02", 9, 9, 8, 3, 4);
    f = fopen(out, "r");
    for (uint64_t i = 0; i < 8; i++)
        for (unsigned d = 0; d < 3; d++) {
            assert_int_equal(fscanf(f, "%lf", &x), 1);
            assert_double_eq(x, smp_pixel_sample(s, 5, 6, 3 + i, d));
        }
    fclose(f);
    smp_pixel_sampler_free(s);
    assert_int_equal(run_tool(out, err, "sampgen --pixel 9,1 --image 4x4 -s grid"), 2);
    assert_int_equal(run_tool(out, err, "sampgen --pixel 1,1 -s nosuch"), 2);
    assert_int_equal(run_tool(out, err, "sampgen --pixel x -s grid"), 2);
    cleanup_tmpdir();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(per_pixel_nets),
        cmocka_unit_test(stratified_strata_hit_once),
        cmocka_unit_test(lattice_strata),
        cmocka_unit_test(grid_is_the_centres),
        cmocka_unit_test(halton_digit_strata),
        cmocka_unit_test(values_in_unit_interval),
        cmocka_unit_test(neighbours_uncorrelated),
        cmocka_unit_test(bestcandidate_tile_toroidal),
        cmocka_unit_test(domain_tree),
        cmocka_unit_test(camera_sample),
        cmocka_unit_test(errors),
        cmocka_unit_test(sampgen_pixel),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
