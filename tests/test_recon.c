/* recon's parts: the splatting sum against a brute-force one written here,
 * exact reconstruction of a constant, the edge scene's exact pixel
 * averages.  The tool end to end is in test_recon_cli.c. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render/film.h"
#include "imageio/imageio.h"
#include "sampling.h"
#include "scene/scene.h"

static char dir[400], out[512], err[512];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/stdout", dir);
    snprintf(err, sizeof err, "%s/stderr", dir);
    return 0;
}

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static double uniform(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

/* Brute force: every pixel against every sample, the filter at the offset
 * of the pixel centre, no support bookkeeping; the documented guard: where
 * sum(w) <= sum(|w|)/10, the |w|-weighted mean. */
static void brute_force(const smp_filter *f, int w, int h, int n, const double *xy,
                        const double *v, double *img)
{
    int radial = smp_filter_get_params(f)->shape == SMP_FILTER_RADIAL;
    for (int py = 0; py < h; py++)
        for (int px = 0; px < w; px++) {
            long double s = 0, ws = 0, as = 0, aws = 0;
            for (int i = 0; i < n; i++) {
                double dx = px + 0.5 - xy[2 * i] * w, dy = py + 0.5 - xy[2 * i + 1] * h;
                double k = radial ? smp_filter_eval(f, hypot(dx, dy))
                                   : smp_filter_eval(f, dx) * smp_filter_eval(f, dy);
                s += k * v[i];
                ws += k;
                as += fabsl(k) * v[i];
                aws += fabsl(k);
            }
            img[py * w + px] = aws > 0 && ws <= aws / 10 ? (double)(as / aws)
                             : ws != 0 ? (double)(s / ws) : 0.0;
        }
}

static void splatting_matches_brute_force(void **state)
{
    (void)state;
    const char *names[] = { "box", "tent", "gaussian", "mitchell", "lanczos", "blackman-harris" };
    enum { W = 7, H = 5, N = 400 };
    double xy[2 * N], v[N], ref[W * H];
    for (int i = 0; i < N; i++) {
        xy[2 * i] = uniform();
        xy[2 * i + 1] = uniform();
        v[i] = uniform();
    }
    for (int shape = 0; shape < 2; shape++)
        for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
            struct smp_filter_params p;
            smp_filter *f;
            assert_int_equal(smp_filter_params_default(&p, names[k]), SMP_OK);
            p.shape = shape ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE;
            assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
            struct film fm;
            struct image im;
            assert_int_equal(film_init(&fm, W, H, 1, f, NULL), 0);
            for (int i = 0; i < N; i++)
                film_splat(&fm, xy[2 * i] * W, xy[2 * i + 1] * H, &v[i]);
            assert_int_equal(image_alloc(&im, W, H, 1), 0);
            assert_true(film_resolve(&fm, &im) <= 2);
            brute_force(f, W, H, N, xy, v, ref);
            for (int q = 0; q < W * H; q++)
                assert_close(im.px[q], ref[q], 1e-6);
            image_free(&im);
            film_free(&fm);
            smp_filter_free(f);
        }
}

/* A constant comes back exactly (to float rounding), negative lobes
 * included, from few and uneven samples. */
static void constant_is_exact(void **state)
{
    (void)state;
    const char *names[] = { "box", "mitchell", "catmull-rom", "lanczos", "sinc", "gaussian" };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        struct smp_filter_params p;
        smp_filter *f;
        assert_int_equal(smp_filter_params_default(&p, names[k]), SMP_OK);
        assert_int_equal(smp_filter_create(&p, &f), SMP_OK);
        struct film fm;
        struct image im;
        assert_int_equal(film_init(&fm, 16, 9, 1, f, NULL), 0);
        double c = 0.3;
        for (int i = 0; i < 16 * 9 * 30; i++)
            film_splat(&fm, uniform() * 16, uniform() * 9, &c);
        assert_int_equal(image_alloc(&im, 16, 9, 1), 0);
        film_resolve(&fm, &im);
        for (int q = 0; q < 16 * 9; q++)
            assert_close(im.px[q], (float)0.3, 1e-7);
        image_free(&im);
        film_free(&fm);
        smp_filter_free(f);
    }
}

/* The pixel-tile path of film_splat_pixel (16 samples inside each pixel,
 * the two sums, a fine table) against the brute force with the exact
 * kernel: the difference is the table's error, below 1e-10 per weight.
 * Samples on pixel edges and at half pixels (where a centre lies exactly
 * at distance r) are among them, but for the box, whose table is 0 at
 * |x| = r where the kernel is 1 (a sample there is counted on neither
 * side by the table, on both by the kernel).  W and H are powers of two, so the
 * brute force's positions x / W * W are exact. */
static void pixel_tiles_match_brute_force(void **state)
{
    (void)state;
    const char *names[] = { "box", "tent", "gaussian", "mitchell", "catmull-rom", "lanczos" };
    enum { W = 8, H = 4, K = 16, N = W * H * K };
    static double xy[2 * N], v[N], ref[W * H];
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        struct smp_filter_params fp;
        smp_filter *f;
        smp_filter_table *tab;
        struct film fm;
        struct image im;
        assert_int_equal(smp_filter_params_default(&fp, names[k]), SMP_OK);
        assert_int_equal(smp_filter_create(&fp, &f), SMP_OK);
        assert_int_equal(smp_filter_table_create(f, 1e-10, &tab), SMP_OK);
        assert_int_equal(film_init(&fm, W, H, 1, f, tab), 0);
        fm.robust = 0;
        assert_true(film_tiles(&fm));
        for (int p = 0; p < W * H; p++) {
            double x[K], y[K];
            int edges = smp_filter_eval(f, fp.radius) == 0.0;
            for (int j = 0; j < K; j++) {
                x[j] = p % W + (edges && j == 0 ? 0.0 : edges && j == 1 ? 0.5 : uniform());
                y[j] = p / W + (edges && j == 2 ? 0.0 : edges && j == 3 ? 0.5 : uniform());
                v[p * K + j] = uniform();
                xy[2 * (p * K + j)] = x[j] / W;
                xy[2 * (p * K + j) + 1] = y[j] / H;
            }
            film_splat_pixel(&fm, p % W, p / W, K, x, y, &v[p * K]);
        }
        brute_force(f, W, H, N, xy, v, ref);
        assert_int_equal(image_alloc(&im, W, H, 1), 0);
        film_resolve(&fm, &im);
        for (int p = 0; p < W * H; p++) {
            assert_close(im.px[p], ref[p], 1e-7);
        }
        image_free(&im);
        film_free(&fm);
        smp_filter_table_free(tab);
        smp_filter_free(f);
    }
}

/* The zone plate's polynomial cosine against libm's, the phase reduced
 * here by fmod (exact): within 1e-13 over the image, rings of every
 * phase. */
static void zoneplate_matches_cos(void **state)
{
    (void)state;
    const double pi = 3.14159265358979323846;
    struct scene s;
    char e[256];
    assert_int_equal(scene_create("zoneplate:f=0.7", 1920, 1080, &s, e, sizeof e), 0);
    double worst = 0;
    for (int i = 0; i < 200000; i++) {
        double u[2] = { uniform(), uniform() };
        double x = (u[0] - 0.5) * 1920, y = (u[1] - 0.5) * 1080;
        double t = fmod(0.7 * (x * x + y * y) * (2.0 / 1920), 2.0);
        worst = fmax(worst, fabs(scene_eval(&s, u) - (0.5 + 0.5 * cos(pi * t))));
    }
    assert_true(worst < 1e-13);
    scene_free(&s);
}

/* The edge scene's exact pixel average against 512 x 512 point sampling. */
static void edge_box_average_is_exact(void **state)
{
    (void)state;
    struct scene s;
    char e[256];
    assert_int_equal(scene_create("edge:angle=17", 8, 8, &s, e, sizeof e), 0);
    for (int py = 2; py < 6; py++)
        for (int px = 2; px < 6; px++) {
            double sum = 0, u[2];
            for (int j = 0; j < 512; j++)
                for (int i = 0; i < 512; i++) {
                    u[0] = (px + (i + 0.5) / 512) / 8;
                    u[1] = (py + (j + 0.5) / 512) / 8;
                    sum += scene_eval(&s, u);
                }
            assert_close(s.kind->box(&s, px, py), sum / (512.0 * 512.0), 4e-3);
        }
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(splatting_matches_brute_force),
        cmocka_unit_test(constant_is_exact),
        cmocka_unit_test(pixel_tiles_match_brute_force),
        cmocka_unit_test(zoneplate_matches_cos),
        cmocka_unit_test(edge_box_average_is_exact),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
