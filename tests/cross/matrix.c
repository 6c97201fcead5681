/* The cross-architecture matrix (make test-cross): a fixed set of the
 * library's outputs, one per line as "what<TAB>value", doubles in C99 hex
 * (%a, exact: two lines are equal iff the bits are).  Built natively and for
 * each cross target; tests/cross/compare.sh requires the files to be equal
 * byte for byte.  The library promises the same bits on every IEEE-754
 * binary64 platform (-ffp-contract=off, no x87, no long double in results):
 * this program is that promise's check, not a test of correctness (the unit
 * tests are).  It links the library only and does its own arithmetic in
 * plain double (+, -, *, /: correctly rounded everywhere), never libm, so
 * that a difference is the library's.
 *
 * Lines are grouped by the first word of "what" (sampler, seq, strat,
 * discrepancy, filter, spectrum, recon, warp, pixel) for compare.sh's
 * summary. */
#include "sampling.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void put(const char *what, double v) { printf("%s\t%a\n", what, v); }
static void put_u(const char *what, uint64_t v) { printf("%s\t%" PRIu64 "\n", what, v); }
static void put_rc(const char *what, int rc) { printf("%s rc\t%d\n", what, rc); }

/* ---- Samplers: every registry entry, every randomization it takes ------- */

/* Indices: the first few, the last of a power of two, and far ones (the
 * digit loops past 2^32 and near the sampler's limit). */
static void sampler_points(const char *name, const char *scr, unsigned dims, const smp_sampler *s,
                           const struct smp_sampler_info *info)
{
    uint64_t count = smp_sampler_count(s);
    uint64_t idx[10];
    size_t ni = 0;
    idx[ni++] = 0;
    idx[ni++] = 1;
    idx[ni++] = 2;
    idx[ni++] = 7;
    if (info->kind == SMP_KIND_SEQUENCE && !info->needs_n) {
        idx[ni++] = 1023;
        idx[ni++] = 1000003;
        if (info->max_n > ((uint64_t)1 << 33)) idx[ni++] = ((uint64_t)1 << 32) + 5;
        if (info->max_n > ((uint64_t)1 << 41)) idx[ni++] = ((uint64_t)1 << 40) + 12345;
        if (info->max_n > 1) idx[ni++] = info->max_n - 1;
    } else if (count > 0) {
        idx[ni++] = count - 1;
    }
    unsigned dsel[3] = {0, dims > 1 ? 1 : 0, dims - 1};
    char what[160];
    for (size_t a = 0; a < ni; a++) {
        if (count > 0 && idx[a] >= count) continue;
        for (unsigned b = 0; b < 3; b++) {
            if (b > 0 && dsel[b] == dsel[b - 1]) continue;
            snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u i=%" PRIu64 " dim=%u",
                     name, scr, dims, idx[a], dsel[b]);
            put(what, smp_sampler_value(s, idx[a], dsel[b]));
        }
    }
    /* The fill path, whose SIMD conversions differ by platform. */
    uint64_t start = count > 0 && count < 4 ? 0 : (info->kind == SMP_KIND_SEQUENCE ? 123 : 0);
    uint64_t m = count > 0 && count - start < 4 ? count - start : 4;
    double *buf = malloc((size_t)(m * dims) * sizeof *buf);
    if (!buf) { fprintf(stderr, "matrix: out of memory\n"); exit(2); }
    snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u fill", name, scr, dims);
    int rc = smp_sampler_fill(s, start, m, buf);
    put_rc(what, rc);
    for (uint64_t k = 0; rc == SMP_OK && k < m * dims; k++) {
        if (k % dims >= 4 && k % dims != dims - 1) continue;   /* a few dimensions */
        snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u fill i=%" PRIu64 " dim=%" PRIu64,
                 name, scr, dims, start + k / dims, k % dims);
        put(what, buf[k]);
    }
    free(buf);
}

static void samplers(void)
{
    static const unsigned dims_try[] = {1, 2, 3, 5, 16, 100, 1000};
    char what[160];
    for (size_t k = 0; k < smp_sampler_list_count(); k++) {
        const struct smp_sampler_info *info = smp_sampler_list_at(k);
        int whole = info->kind == SMP_KIND_WHOLE_SET;
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (sc != SMP_SCRAMBLE_NONE && !(info->scrambles & SMP_SCRAMBLE_BIT(sc))) continue;
            for (size_t di = 0; di < sizeof dims_try / sizeof dims_try[0]; di++) {
                unsigned dims = dims_try[di];
                if (dims > info->max_dims) continue;
                /* Whole sets are built at once: small ones, few dimensions. */
                if (whole && dims > 3) continue;
                struct smp_params p;
                smp_params_default(&p);
                p.dims = dims;
                p.n = whole ? 64 : (info->needs_n ? 4096 : 0);
                if (p.n > info->max_n) p.n = info->max_n;
                p.seed = 0x5eed5eedULL + k;
                p.scramble = (enum smp_scramble)sc;
                smp_sampler *s = NULL;
                int rc = smp_sampler_create(info->name, &p, &s);
                snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u create", info->name,
                         smp_scramble_name((enum smp_scramble)sc), dims);
                put_rc(what, rc);
                if (rc != SMP_OK) continue;
                snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u count", info->name,
                         smp_scramble_name((enum smp_scramble)sc), dims);
                put_u(what, smp_sampler_count(s));
                sampler_points(info->name, smp_scramble_name((enum smp_scramble)sc), dims, s, info);
                if (dims == 2) {
                    double xy[2];
                    snprintf(what, sizeof what, "sampler %s scramble=%s tile", info->name,
                             smp_scramble_name((enum smp_scramble)sc));
                    rc = smp_tile_point(s, 0.25, -3, 7, 5, xy);
                    put_rc(what, rc);
                    if (rc == SMP_OK) {
                        printf("%s x\t%a\n%s y\t%a\n", what, xy[0], what, xy[1]);
                    }
                }
                smp_sampler_free(s);
            }
        }
    }
}

/* kronecker with its own generators (sampgen --alpha): every randomization
 * it takes, at 1, 3 and 5 dimensions. */
static void kronecker_alpha(void)
{
    static const double alpha[5] = {0.41421356237309503, 0.7548776662466927, 0.5698402909980532,
                                    0.1234567890123, 0.987654321};
    const struct smp_sampler_info *info = smp_sampler_find("kronecker");
    char what[160], name[64];
    if (!info) return;
    for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
        if (sc != SMP_SCRAMBLE_NONE && !(info->scrambles & SMP_SCRAMBLE_BIT(sc))) continue;
        for (unsigned dims = 1; dims <= 5; dims += 2) {
            struct smp_params p;
            smp_params_default(&p);
            p.dims = dims;
            p.seed = 0xa1fa;
            p.scramble = (enum smp_scramble)sc;
            p.alpha = alpha;
            smp_sampler *s = NULL;
            int rc = smp_sampler_create("kronecker", &p, &s);
            snprintf(name, sizeof name, "kronecker/alpha");
            snprintf(what, sizeof what, "sampler %s scramble=%s dims=%u create", name,
                     smp_scramble_name((enum smp_scramble)sc), dims);
            put_rc(what, rc);
            if (rc != SMP_OK) continue;
            sampler_points(name, smp_scramble_name((enum smp_scramble)sc), dims, s, info);
            smp_sampler_free(s);
        }
    }
}

/* ---- Warps (sampgen --warp) and the spherical cap discrepancy ------------ */

/* Forward and inverse on a grid of u, the ends included (u = 0, 1 - 2^-53);
 * the cap discrepancy (discrep -m capstar) of warped Sobol' points. */
static void warps(void)
{
    static const double us[] = {0.0, 0x1p-53, 0.1, 0.25, 0.3, 0.5, 0.7, 0.75, 0.9, 0x1.fffffffffffffp-1};
    enum { NU = sizeof us / sizeof us[0] };
    char what[200];
    for (int w = 0; w < SMP_WARP_COUNT; w++) {
        const char *name = smp_warp_name((enum smp_warp)w);
        unsigned d = smp_warp_dims((enum smp_warp)w);
        for (size_t a = 0; a < NU; a++) {
            for (size_t b = 0; b < NU; b++) {
                double u[2] = {us[a], us[b]}, p[3] = {0, 0, 0}, v[2] = {0, 0};
                smp_warp((enum smp_warp)w, u, p);
                smp_warp_inverse((enum smp_warp)w, p, v);
                snprintf(what, sizeof what, "warp %s u=%a,%a", name, u[0], u[1]);
                for (unsigned k = 0; k < d; k++) printf("%s p%u\t%a\n", what, k, p[k]);
                printf("%s inverse u0\t%a\n%s inverse u1\t%a\n", what, v[0], what, v[1]);
            }
        }
    }
    /* The cap discrepancy of 128 Owen-scrambled Sobol' points warped to the
     * sphere, at K = 8 and at the default K = 0 (48). */
    enum { N = 128 };
    struct smp_params p;
    smp_params_default(&p);
    p.dims = 2;
    p.seed = 5;
    p.scramble = SMP_SCRAMBLE_OWEN;
    smp_sampler *s = NULL;
    double *u = malloc(2 * N * sizeof *u), *x = malloc(3 * N * sizeof *x);
    if (!u || !x || smp_sampler_create("sobol", &p, &s) != SMP_OK ||
        smp_sampler_fill(s, 0, N, u) != SMP_OK) {
        fprintf(stderr, "matrix: cannot make the sphere points\n");
        exit(2);
    }
    smp_sampler_free(s);
    for (size_t k = 0; k < N; k++) smp_warp_sphere(u + 2 * k, x + 3 * k);
    unsigned ks[] = {8, 0};
    for (size_t a = 0; a < 2; a++) {
        double lo = 0, up = 0;
        snprintf(what, sizeof what, "warp capdiscrepancy sobol/owen/sphere n=%d k=%u", N, ks[a]);
        put_rc(what, smp_cap_discrepancy(x, N, ks[a], &lo, &up));
        printf("%s lower\t%a\n%s upper\t%a\n", what, lo, what, up);
    }
    free(u);
    free(x);
}

/* ---- Pixel samplers (sampgen --pixel, recon --sampler) ------------------- */

/* Every back-end on a 8 x 6 image, 16 samples a pixel, 8 dimensions: values
 * (double and float), the domain tree's draws, and the camera samples recon
 * takes, through no filter and through a Mitchell filter's sampler. */
static void pixels(void)
{
    struct smp_filter_params fp;
    smp_filter *f = NULL;
    smp_filter_sampler *fs = NULL;
    if (smp_filter_params_default(&fp, "mitchell") != SMP_OK || smp_filter_create(&fp, &f) != SMP_OK ||
        smp_filter_sampler_create(f, 8, &fs) != SMP_OK) {
        fprintf(stderr, "matrix: cannot make the pixel filter\n");
        exit(2);
    }
    static const uint32_t at[][2] = {{0, 0}, {3, 2}, {7, 5}, {1, 4}};
    char what[200];
    for (size_t k = 0; k < smp_pixel_list_count(); k++) {
        const struct smp_pixel_info *info = smp_pixel_list_at(k);
        struct smp_pixel_params p;
        smp_pixel_params_default(&p);
        p.width = 8, p.height = 6, p.spp = 16, p.dims = 8, p.seed = 0x9e3779b9ULL + k;
        smp_pixel_sampler *s = NULL;
        int rc = smp_pixel_sampler_create(info->name, &p, &s);
        snprintf(what, sizeof what, "pixel %s create", info->name);
        put_rc(what, rc);
        if (rc != SMP_OK) continue;
        uint64_t maxi = smp_pixel_sampler_max_index(s);
        snprintf(what, sizeof what, "pixel %s max_index", info->name);
        put_u(what, maxi);
        uint64_t idx[6] = {0, 1, 5, 15, 16, 1000003};
        for (size_t a = 0; a < sizeof at / sizeof at[0]; a++) {
            for (size_t b = 0; b < 6; b++) {
                if (idx[b] >= maxi) continue;
                for (unsigned dim = 0; dim < 8; dim++) {
                    snprintf(what, sizeof what, "pixel %s px=%u,%u i=%" PRIu64 " dim=%u", info->name,
                             at[a][0], at[a][1], idx[b], dim);
                    put(what, smp_pixel_sample(s, at[a][0], at[a][1], idx[b], dim));
                    printf("%s float\t%a\n", what,
                           (double)smp_pixel_sample_float(s, at[a][0], at[a][1], idx[b], dim));
                }
                struct smp_pixel_domain root = smp_pixel_domain_root(s, at[a][0], at[a][1], idx[b]);
                struct smp_pixel_domain child = smp_pixel_domain_new(&root, 77);
                double dv[4];
                float fv[4];
                smp_pixel_draw(&root, 4, dv);
                smp_pixel_draw_float(&child, 4, fv);
                snprintf(what, sizeof what, "pixel %s px=%u,%u i=%" PRIu64 " draw", info->name,
                         at[a][0], at[a][1], idx[b]);
                for (int c = 0; c < 4; c++) printf("%s root %d\t%a\n", what, c, dv[c]);
                for (int c = 0; c < 4; c++) printf("%s child float %d\t%a\n", what, c, (double)fv[c]);
                smp_pixel_draw(&child, 4, dv);
                for (int c = 0; c < 4; c++) printf("%s child %d\t%a\n", what, c, dv[c]);
                for (int withf = 0; withf < 2; withf++) {
                    struct smp_camera_sample cs;
                    smp_pixel_camera_sample(s, withf ? fs : NULL, at[a][0], at[a][1], idx[b], &cs);
                    snprintf(what, sizeof what, "pixel %s px=%u,%u i=%" PRIu64 " camera %s", info->name,
                             at[a][0], at[a][1], idx[b], withf ? "mitchell" : "box");
                    printf("%s film\t%a %a\n%s lens\t%a %a\n%s time\t%a\n%s weight\t%a\n", what,
                           cs.film[0], cs.film[1], what, cs.lens[0], cs.lens[1], what, cs.time, what,
                           cs.weight);
                }
            }
        }
        smp_pixel_sampler_free(s);
    }
    smp_filter_sampler_free(fs);
    smp_filter_free(f);
}

/* ---- The sequences' building blocks ------------------------------------- */

static void sequence_parts(void)
{
    char what[160];
    unsigned bases[] = {2, 3, 5, 7, 97, smp_prime(999), smp_prime(smp_prime_count() - 1)};
    uint64_t is[] = {0, 1, 12345, 1000000007ULL, ((uint64_t)1 << 53) + 3, UINT64_MAX};
    for (size_t b = 0; b < sizeof bases / sizeof bases[0]; b++) {
        uint16_t perm[65536];
        unsigned base = bases[b];
        if (base > 65536) continue;
        smp_digit_permutation(base, 42, 3, perm);
        for (size_t a = 0; a < sizeof is / sizeof is[0]; a++) {
            snprintf(what, sizeof what, "seq radical_inverse b=%u i=%" PRIu64, base, is[a]);
            put(what, smp_radical_inverse(base, is[a]));
            snprintf(what, sizeof what, "seq scrambled_radical_inverse b=%u i=%" PRIu64, base, is[a]);
            put(what, smp_scrambled_radical_inverse(base, is[a], perm));
            snprintf(what, sizeof what, "seq folded_radical_inverse b=%u i=%" PRIu64, base, is[a]);
            put(what, smp_folded_radical_inverse(base, is[a]));
            snprintf(what, sizeof what, "seq owen_radical_inverse b=%u i=%" PRIu64, base, is[a]);
            put(what, smp_owen_radical_inverse(base, is[a], 0xabcdef12345ULL));
        }
        snprintf(what, sizeof what, "seq digit_permutation b=%u perm[%u]", base, base / 2);
        put_u(what, perm[base / 2]);
    }
    uint64_t v64[] = {1, 0x0123456789abcdefULL, UINT64_MAX - 17};
    for (size_t a = 0; a < 3; a++) {
        uint32_t v32 = (uint32_t)(v64[a] * 2654435761u);
        snprintf(what, sizeof what, "seq reverse_bits32 v=%" PRIu32, v32);
        put_u(what, smp_reverse_bits32(v32));
        snprintf(what, sizeof what, "seq reverse_bits64 v=%" PRIu64, v64[a]);
        put_u(what, smp_reverse_bits64(v64[a]));
        snprintf(what, sizeof what, "seq owen_scramble32 v=%" PRIu32, v32);
        put_u(what, smp_owen_scramble32(v32, 0x9e3779b9u));
        snprintf(what, sizeof what, "seq owen_scramble64 v=%" PRIu64, v64[a]);
        put_u(what, smp_owen_scramble64(v64[a], 0x9e3779b97f4a7c15ULL));
        snprintf(what, sizeof what, "seq fastowen_scramble32 v=%" PRIu32, v32);
        put_u(what, smp_fastowen_scramble32(v32, 0x9e3779b9u));
        snprintf(what, sizeof what, "seq fastowen_scramble64 v=%" PRIu64, v64[a]);
        put_u(what, smp_fastowen_scramble64(v64[a], 0x9e3779b97f4a7c15ULL));
        snprintf(what, sizeof what, "seq bits_to_unit v=%" PRIu64, v64[a]);
        put(what, smp_bits_to_unit(v64[a]));
    }
    unsigned sdims[] = {0, 1, 2, 17, 1000, SMP_SOBOL_MAX_DIMS - 1};
    for (size_t a = 0; a < sizeof sdims / sizeof sdims[0]; a++) {
        uint64_t col[SMP_SOBOL_COLUMNS];
        int rc = smp_sobol_matrix(sdims[a], col);
        snprintf(what, sizeof what, "seq sobol_matrix dim=%u", sdims[a]);
        put_rc(what, rc);
        if (rc != SMP_OK) continue;
        for (size_t b = 0; b < sizeof is / sizeof is[0]; b++) {
            snprintf(what, sizeof what, "seq sobol_bits dim=%u i=%" PRIu64, sdims[a], is[b]);
            put_u(what, smp_sobol_bits(col, is[b]));
            snprintf(what, sizeof what, "seq sobol_sample dim=%u i=%" PRIu64, sdims[a], is[b]);
            put(what, smp_sobol_sample(col, is[b]));
        }
    }
}

static void stratified_parts(void)
{
    char what[160];
    uint64_t ns[] = {1, 7, 1000, ((uint64_t)1 << 40) + 3};
    for (size_t a = 0; a < sizeof ns / sizeof ns[0]; a++) {
        uint64_t i = ns[a] / 3;
        snprintf(what, sizeof what, "strat permute n=%" PRIu64 " i=%" PRIu64, ns[a], i);
        put_u(what, smp_permute(i, ns[a], 77));
    }
    for (unsigned dim = 0; dim < 4; dim++) {
        snprintf(what, sizeof what, "strat cmj m=7 n=9 i=40 dim=%u", dim);
        put(what, smp_cmj(40, 7, 9, 1234567, dim));
    }
}

/* ---- Discrepancy measures on a small set --------------------------------- */

static double *make_points(const char *name, unsigned d, size_t n, int scramble)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = d;
    p.n = n;
    p.seed = 2024;
    p.scramble = (enum smp_scramble)scramble;
    smp_sampler *s = NULL;
    double *x = malloc(n * d * sizeof *x);
    if (!x || smp_sampler_create(name, &p, &s) != SMP_OK || smp_sampler_fill(s, 0, n, x) != SMP_OK) {
        fprintf(stderr, "matrix: cannot make the %s points\n", name);
        exit(2);
    }
    smp_sampler_free(s);
    return x;
}

static void discrepancy_set(const char *set, const double *x, size_t n, unsigned d)
{
    char what[200];
    for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
        for (int algo = SMP_L2_AUTO; algo <= SMP_L2_SWEEP; algo++) {
            if (algo == SMP_L2_SWEEP && !smp_l2_sweep_applies((enum smp_l2_kind)k, d)) continue;
            double sq = 0;
            unsigned flags = 0;
            int rc = smp_l2_discrepancy((enum smp_l2_kind)k, x, n, d, (enum smp_l2_algorithm)algo,
                                        NULL, &sq, &flags);
            snprintf(what, sizeof what, "discrepancy l2 %s %s algo=%d", set,
                     smp_l2_name((enum smp_l2_kind)k), algo);
            put_rc(what, rc);
            put(what, sq);
            printf("%s flags\t%u\n", what, flags);
        }
    }
    double v = 0, lo = 0, up = 0;
    snprintf(what, sizeof what, "discrepancy star %s", set);
    put_rc(what, smp_star_discrepancy(x, n, d, NULL, &v));
    put(what, v);
    snprintf(what, sizeof what, "discrepancy star_lower %s", set);
    put_rc(what, smp_star_lower(x, n, d, 2000, 99, &lo));
    put(what, lo);
    snprintf(what, sizeof what, "discrepancy star_upper %s", set);
    put_rc(what, smp_star_upper(x, n, d, 0.25, lo, NULL, &up));
    put(what, up);
    snprintf(what, sizeof what, "discrepancy star_bounds %s", set);
    put_rc(what, smp_star_bounds(x, n, d, 0.25, 2000, 99, NULL, &lo, &up));
    printf("%s lower\t%a\n%s upper\t%a\n", what, lo, what, up);
    snprintf(what, sizeof what, "discrepancy extreme %s", set);
    put_rc(what, smp_extreme_discrepancy(x, n, d, &v));
    put(what, v);
    for (int torus = 0; torus < 2; torus++) {
        double mn = 0, mean = 0;
        snprintf(what, sizeof what, "discrepancy min_distance %s torus=%d", set, torus);
        put_rc(what, smp_min_distance(x, n, d, torus, &v));
        put(what, v);
        snprintf(what, sizeof what, "discrepancy mean_nn_distance %s torus=%d", set, torus);
        put_rc(what, smp_mean_nn_distance(x, n, d, torus, &v));
        put(what, v);
        snprintf(what, sizeof what, "discrepancy nn_stats %s torus=%d", set, torus);
        put_rc(what, smp_nn_stats(x, n, d, torus, &mn, &mean));
        printf("%s min\t%a\n%s mean\t%a\n", what, mn, what, mean);
    }
}

static void discrepancies(void)
{
    struct { const char *name; unsigned d; size_t n; int scr; } sets[] = {
        {"halton", 2, 64, SMP_SCRAMBLE_NONE},
        {"sobol", 3, 50, SMP_SCRAMBLE_OWEN},
        {"random", 5, 40, SMP_SCRAMBLE_NONE},
    };
    char set[64];
    for (size_t a = 0; a < sizeof sets / sizeof sets[0]; a++) {
        double *x = make_points(sets[a].name, sets[a].d, sets[a].n, sets[a].scr);
        snprintf(set, sizeof set, "%s/d=%u/n=%zu", sets[a].name, sets[a].d, sets[a].n);
        discrepancy_set(set, x, sets[a].n, sets[a].d);
        free(x);
    }
    for (size_t n = 1; n <= 1000000; n *= 100) {
        char what[64];
        snprintf(what, sizeof what, "discrepancy hex_spacing n=%zu", n);
        put(what, smp_hex_spacing(n));
    }
}

/* ---- Filters: values on a grid of x, responses on a grid of nu ----------- */

/* The 1-D kernel, its response and its table do not depend on the shape:
 * a radial filter prints the 2-D functions only (one1d = 0). */
static void filter_one(const char *label, const struct smp_filter_params *p, int one1d)
{
    char what[200];
    smp_filter *f = NULL;
    int rc = smp_filter_create(p, &f);
    snprintf(what, sizeof what, "filter %s create", label);
    put_rc(what, rc);
    if (rc != SMP_OK) return;
    double r = smp_filter_radius(f);
    /* 49 points across [-1.2 r, 1.2 r]: the support, its edges and beyond;
     * x = 0 and the exact radius among them. */
    for (int k = -24; one1d && k <= 24; k++) {
        double x = r * 1.2 * (double)k / 24.0;
        snprintf(what, sizeof what, "filter %s eval x=%a", label, x);
        put(what, smp_filter_eval(f, x));
    }
    if (one1d) {
        snprintf(what, sizeof what, "filter %s eval x=r", label);
        put(what, smp_filter_eval(f, r));
        snprintf(what, sizeof what, "filter %s eval x=1e-9", label);
        put(what, smp_filter_eval(f, 1e-9));
    }
    for (int k = 0; k < 5; k++) {
        double x = r * (double)k / 5.0, y = r * (double)(4 - k) / 7.0;
        snprintf(what, sizeof what, "filter %s eval2 x=%a y=%a", label, x, y);
        put(what, smp_filter_eval2(f, x, y));
    }
    snprintf(what, sizeof what, "filter %s integral", label);
    put(what, smp_filter_integral(f));
    snprintf(what, sizeof what, "filter %s integral2", label);
    put(what, smp_filter_integral2(f));
    /* nu in cycles per unit: 0 .. 4 in steps of 1/4. */
    for (int k = 0; one1d && k <= 16; k++) {
        double nu = (double)k / 4.0, out[2];
        smp_filter_response(f, nu, out);
        snprintf(what, sizeof what, "filter %s response nu=%a", label, nu);
        printf("%s re\t%a\n%s im\t%a\n", what, out[0], what, out[1]);
    }
    {
        double out[2];
        smp_filter_response2(f, 0.375, -1.25, out);
        snprintf(what, sizeof what, "filter %s response2 u=0.375 v=-1.25", label);
        printf("%s re\t%a\n%s im\t%a\n", what, out[0], what, out[1]);
    }
    smp_filter_sampler *fs = NULL;
    rc = smp_filter_sampler_create(f, 8, &fs);   /* 8 cells: quick to build */
    snprintf(what, sizeof what, "filter %s sampler", label);
    put_rc(what, rc);
    if (rc == SMP_OK) {
        for (int k = 0; k < 4; k++) {
            double u0 = (double)k / 4.0 + 0.1, u1 = 0.9 - (double)k / 5.0, x = 0, y = 0;
            double w = smp_filter_sample(fs, u0, u1, &x, &y);
            snprintf(what, sizeof what, "filter %s sample u=%a,%a", label, u0, u1);
            printf("%s w\t%a\n%s x\t%a\n%s y\t%a\n", what, w, what, x, what, y);
            w = smp_filter_sample1(fs, u0, &x);
            snprintf(what, sizeof what, "filter %s sample1 u=%a", label, u0);
            printf("%s w\t%a\n%s x\t%a\n", what, w, what, x);
        }
        smp_filter_sampler_free(fs);
    }
    smp_filter_table *t = NULL;
    rc = one1d ? smp_filter_table_create(f, 1e-4, &t) : SMP_ENOTSUP;
    snprintf(what, sizeof what, "filter %s table", label);
    put_rc(what, rc);
    if (rc == SMP_OK) {
        const struct smp_filter_table_view *v = smp_filter_table_get_view(t);
        put_u(what, v->n);
        printf("%s max_error\t%a\n", what, v->max_error);
        for (int k = 0; k <= 8; k++) {
            double x = r * (double)k / 8.0 * 0.999;
            snprintf(what, sizeof what, "filter %s table x=%a", label, x);
            put(what, smp_filter_table_eval(v, x));
        }
        smp_filter_table_free(t);
    }
    smp_filter_free(f);
}

static void filters(void)
{
    char label[96];
    for (int k = 0; k < SMP_FILTER_KIND_COUNT; k++) {
        const char *name = smp_filter_name((enum smp_filter_kind)k);
        for (int shape = 0; shape < 2; shape++) {
            struct smp_filter_params p;
            if (smp_filter_params_default(&p, name) != SMP_OK) {
                fprintf(stderr, "matrix: no defaults for filter %s\n", name);
                exit(2);
            }
            p.shape = (enum smp_filter_shape)shape;
            int windowed = p.kind == SMP_FILTER_SINC || p.kind == SMP_FILTER_COSC;
            for (int w = 0; w < (windowed ? SMP_WINDOW_COUNT : 1); w++) {
                if (windowed) p.window = (enum smp_window)w;
                snprintf(label, sizeof label, "%s/%s%s%s", name, shape ? "radial" : "separable",
                         windowed ? "/" : "", windowed ? smp_window_name((enum smp_window)w) : "");
                filter_one(label, &p, shape == SMP_FILTER_SEPARABLE);
            }
        }
    }
    /* Non-default parameters: a wide Gaussian, Mitchell's other (B, C),
     * a 2-lobe Lanczos on radius 3, a strong Kaiser. */
    struct smp_filter_params p;
    smp_filter_params_default(&p, "gaussian");
    p.radius = 2.5, p.sigma = 0.9;
    filter_one("gaussian/r=2.5/sigma=0.9", &p, 1);
    smp_filter_params_default(&p, "mitchell");
    p.b = 0.0, p.c = 0.5;
    filter_one("mitchell/b=0/c=0.5", &p, 1);
    smp_filter_params_default(&p, "lanczos");
    p.radius = 3.0, p.tau = 2.0;
    filter_one("lanczos/r=3/tau=2", &p, 1);
    smp_filter_params_default(&p, "sinc");
    p.window = SMP_WINDOW_KAISER, p.alpha = 9.0, p.radius = 4.0;
    filter_one("sinc/kaiser/alpha=9/r=4", &p, 1);
}

/* ---- Spectra ------------------------------------------------------------- */

static void put_array(const char *what, const double *v, size_t n)
{
    char w[200];
    for (size_t k = 0; k < n; k++) {
        snprintf(w, sizeof w, "%s [%zu]", what, k);
        put(w, v[k]);
    }
}

static void spectra(void)
{
    enum { N = 64, R = 12, R3 = 5 };
    double *x = make_points("sobol", 3, N, SMP_SCRAMBLE_OWEN);
    struct smp_spectrum_window w = {R, 1.0};
    static double p2[R * R], p2n[R * R], p1[R], p3[R3 * R3 * R3];
    int rc = smp_periodogram2(x, N, 3, 0, 1, &w, 0, 1, p2);
    put_rc("spectrum periodogram2", rc);
    put_array("spectrum periodogram2", p2, R * R);
    rc = smp_periodogram2_nufft(x, N, 3, 0, 2, &w, 1e-9, p2n);
    put_rc("spectrum periodogram2_nufft", rc);
    put_array("spectrum periodogram2_nufft", p2n, R * R);
    struct smp_spectrum_window w1 = {R, 0.75};
    rc = smp_periodogram1(x, N, 3, 2, &w1, p1);
    put_rc("spectrum periodogram1", rc);
    put_array("spectrum periodogram1", p1, R);
    const unsigned dims[3] = {0, 1, 2};
    struct smp_spectrum_window w3 = {R3, 1.0};
    rc = smp_periodogram3(x, N, 3, dims, &w3, 0, 1, p3);
    put_rc("spectrum periodogram3", rc);
    put_array("spectrum periodogram3", p3, R3 * R3 * R3);
    double mean[R / 2 + 1], anis[R / 2 + 1];
    size_t cnt[R / 2 + 1];
    rc = smp_spectrum_radial(p2, R, 2, R / 2 + 1, mean, anis, cnt);
    put_rc("spectrum radial", rc);
    put_array("spectrum radial mean", mean, R / 2 + 1);
    put_array("spectrum radial anis_db", anis, R / 2 + 1);
    free(x);

    /* An FFT of a prime length above 31 (Bluestein) and of a mixed one. */
    size_t lens[] = {12, 37};
    for (size_t a = 0; a < 2; a++) {
        smp_fft *plan = NULL;
        rc = smp_fft_create(lens[a], &plan);
        char what[64];
        snprintf(what, sizeof what, "spectrum fft n=%zu", lens[a]);
        put_rc(what, rc);
        if (rc != SMP_OK) continue;
        double data[2 * 37], *work = malloc((smp_fft_work_size(plan) + 1) * sizeof *work);
        if (!work) exit(2);
        for (size_t k = 0; k < 2 * lens[a]; k++) data[k] = (double)((k * 7919) % 101) / 101.0 - 0.5;
        smp_fft_exec(plan, data, -1, work);
        put_array(what, data, 2 * lens[a]);
        free(work);
        smp_fft_free(plan);
    }
    double img[8 * 6], spec[8 * 6];
    for (size_t k = 0; k < 48; k++) img[k] = (double)((k * k * 31) % 17) / 16.0;
    rc = smp_image_spectrum(img, 8, 6, 1, spec);
    put_rc("spectrum image 8x6", rc);
    put_array("spectrum image 8x6", spec, 48);
}

/* ---- A small reconstruction ---------------------------------------------- */

/* An 8 x 8 image of f(x, y) = x^2 (1 - y) + y/4 on [0,1)^2 from 256 Owen
 * scrambled Sobol' points: pixel (i, j) = sum w(s - c) f(s) / sum w(s - c)
 * over the samples s within the radius of the pixel centre c, in sample
 * order; as recon does it, without the recon tool. */
static void reconstruction(void)
{
    enum { N = 256, W = 8 };
    double *s = make_points("sobol", 2, N, SMP_SCRAMBLE_OWEN);
    const char *names[] = {"mitchell", "gaussian", "lanczos", "blackman-harris"};
    for (size_t a = 0; a < sizeof names / sizeof names[0]; a++) {
        for (int shape = 0; shape < 2; shape++) {
            struct smp_filter_params p;
            smp_filter *f = NULL;
            if (smp_filter_params_default(&p, names[a]) != SMP_OK) {
                fprintf(stderr, "matrix: no defaults for filter %s\n", names[a]);
                exit(2);
            }
            p.shape = (enum smp_filter_shape)shape;
            p.radius = 1.5;
            if (smp_filter_create(&p, &f) != SMP_OK) exit(2);
            for (int j = 0; j < W; j++) {
                for (int i = 0; i < W; i++) {
                    double sum = 0, wsum = 0;
                    for (size_t k = 0; k < N; k++) {
                        double x = s[2 * k] * W, y = s[2 * k + 1] * W;
                        double wgt = smp_filter_eval2(f, x - (i + 0.5), y - (j + 0.5));
                        double fx = s[2 * k], fy = s[2 * k + 1];
                        sum += wgt * (fx * fx * (1 - fy) + fy / 4);
                        wsum += wgt;
                    }
                    char what[96];
                    snprintf(what, sizeof what, "recon %s/%s pixel=%d,%d", names[a],
                             shape ? "radial" : "separable", i, j);
                    put(what, wsum != 0 ? sum / wsum : 0.0);
                }
            }
            smp_filter_free(f);
        }
    }
    free(s);
}

int main(int argc, char **argv)
{
    /* A group name as the argument prints that group only (for debugging). */
    const char *only = argc > 1 ? argv[1] : NULL;
    struct { const char *name; void (*run)(void); } groups[] = {
        {"sampler", samplers},         {"seq", sequence_parts},   {"strat", stratified_parts},
        {"discrepancy", discrepancies}, {"filter", filters},       {"spectrum", spectra},
        {"recon", reconstruction},     {"kronecker", kronecker_alpha}, {"warp", warps},
        {"pixel", pixels},
    };
    printf("version\t%s\n", smp_version());
    for (size_t g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        if (only && strcmp(only, groups[g].name) != 0) continue;
        groups[g].run();
    }
    return fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
}
