/* recon: the splatting sum against a brute-force one written here, exact
 * reconstruction of a constant, the edge scene's exact pixel averages, and
 * the tool end to end (errors, exit codes, no partial output, PNG out). */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "film.h"
#include "imageio.h"
#include "sampling.h"
#include "scene.h"

static char dir[400], out[512], err[512];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/stdout", dir);
    snprintf(err, sizeof err, "%s/stderr", dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    cleanup_tmpdir();
    return 0;
}

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static double uniform(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

/* Brute force: every pixel against every sample, the filter at the offset
 * of the pixel centre, no support bookkeeping. */
static void brute_force(const struct smp_filter *f, int w, int h, int n, const double *xy,
                        const double *v, double *img)
{
    for (int py = 0; py < h; py++)
        for (int px = 0; px < w; px++) {
            long double s = 0, ws = 0;
            for (int i = 0; i < n; i++) {
                double dx = px + 0.5 - xy[2 * i] * w, dy = py + 0.5 - xy[2 * i + 1] * h;
                double k = f->shape == SMP_FILTER_RADIAL ? smp_filter_eval(f, hypot(dx, dy))
                                                         : smp_filter_eval(f, dx) * smp_filter_eval(f, dy);
                s += k * v[i];
                ws += k;
            }
            img[py * w + px] = ws != 0 ? (double)(s / ws) : 0.0;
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
            struct smp_filter f;
            smp_filter_init(&f, names[k]);
            f.shape = shape ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE;
            smp_filter_prepare(&f);
            struct film fm;
            struct image im;
            assert_int_equal(film_init(&fm, W, H, 1, &f, NULL), 0);
            for (int i = 0; i < N; i++)
                film_splat(&fm, xy[2 * i] * W, xy[2 * i + 1] * H, &v[i]);
            assert_int_equal(image_alloc(&im, W, H, 1), 0);
            assert_int_equal(film_resolve(&fm, &im), 0);
            brute_force(&f, W, H, N, xy, v, ref);
            for (int p = 0; p < W * H; p++)
                assert_close(im.px[p], ref[p], 1e-6);
            image_free(&im);
            film_free(&fm);
        }
}

/* A constant comes back exactly (to float rounding), negative lobes
 * included, from few and uneven samples. */
static void constant_is_exact(void **state)
{
    (void)state;
    const char *names[] = { "box", "mitchell", "catmull-rom", "lanczos", "sinc", "gaussian" };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        struct smp_filter f;
        smp_filter_init(&f, names[k]);
        struct film fm;
        struct image im;
        assert_int_equal(film_init(&fm, 16, 9, 1, &f, NULL), 0);
        double c = 0.3;
        for (int i = 0; i < 16 * 9 * 30; i++)
            film_splat(&fm, uniform() * 16, uniform() * 9, &c);
        assert_int_equal(image_alloc(&im, 16, 9, 1), 0);
        film_resolve(&fm, &im);
        for (int p = 0; p < 16 * 9; p++)
            assert_close(im.px[p], (float)0.3, 1e-7);
        image_free(&im);
        film_free(&fm);
    }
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

static void write_points(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

static int one_line(void)
{
    size_t len;
    char *e = slurp(err, &len);
    int ok = e && len > 0 && strchr(e, '\n') == e + len - 1;
    free(e);
    return ok;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Bad input: one line, exit 1 (data) or 2 (usage), no output file. */
static void bad_input(void **state)
{
    (void)state;
    char good[600], outside[600], nan[600], three[600], png[600];
    snprintf(good, sizeof good, "%s/good.txt", dir);
    snprintf(outside, sizeof outside, "%s/outside.txt", dir);
    snprintf(nan, sizeof nan, "%s/nan.txt", dir);
    snprintf(three, sizeof three, "%s/two-values.txt", dir);
    snprintf(png, sizeof png, "%s/never.png", dir);
    write_points(good, "0.1 0.2\n0.5 0.5\n");
    write_points(outside, "0.1 0.2\n1.0 0.5\n");
    write_points(nan, "0.1 0.2\nnan 0.5\n");
    write_points(three, "0.1 0.2 0.3 0.4\n");
    struct { int rc; const char *args; const char *file; } cases[] = {
        { 1, "-r 8x8", outside }, { 1, "-r 8x8", nan }, { 1, "-r 8x8 --values", three },
        { 1, "-r 8x8 --scene image:/nonexistent.png", good },
        { 1, "-r 8x8 --scene defocus", good },
        { 2, "-r 8x8 -f nosuch", good }, { 2, "-r 8x8 -f mitchell:q=1", good },
        { 2, "-r 8x8 -f gaussian:sigma=0", good }, { 2, "-r 8x8 -f box:window=hann", good },
        { 2, "-r 8x8 --scene nosuch", good }, { 2, "-r 8x8 --scene zoneplate:f=abc", good },
        { 2, "-r 8x0", good }, { 2, "-r 8x8 --spp 4", good }, { 2, "-r 8x8 --sampler nosuch --spp 4", NULL },
        { 2, "-r 8x8 --sampler vdc --spp 4", NULL }, { 2, "-r 8x8 --frobnicate", good },
        { 1, "-r 8x8 --ref /nonexistent.exr", good }, { 2, "-r 8x8 --fis", good },
        { 2, "-r 8x8 --ref-spp 4 --ref x.png", good },
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        int rc = run_tool(out, err, "recon %s -o '%s' %s", cases[k].args, png,
                          cases[k].file ? cases[k].file : "");
        if (rc != cases[k].rc)
            fail_msg("recon %s %s: exit %d, expected %d", cases[k].args, cases[k].file ? cases[k].file : "", rc, cases[k].rc);
        assert_true(one_line());
        assert_false(exists(png));
    }
    /* Another extension than .exr/.png is a usage error. */
    assert_int_equal(run_tool(out, err, "recon -r 8x8 -o '%s/x.tif' '%s'", dir, good), 2);
}

/* A constant scene through the whole tool against its exact box average:
 * error 0; and --values carrying the scene's values gives the same PNG. */
static void end_to_end(void **state)
{
    (void)state;
    char pts[600], vals[600], a[600], b[600];
    snprintf(pts, sizeof pts, "%s/pts.txt", dir);
    snprintf(vals, sizeof vals, "%s/vals.txt", dir);
    snprintf(a, sizeof a, "%s/a.png", dir);
    snprintf(b, sizeof b, "%s/b.png", dir);
    FILE *fp = fopen(pts, "w"), *fv = fopen(vals, "w");
    for (int i = 0; i < 16 * 16 * 32; i++) {
        double x = uniform(), y = uniform();
        fprintf(fp, "%.17g %.17g\n", x, y);
        fprintf(fv, "%.17g %.17g 0.25\n", x, y);
    }
    fclose(fp);
    fclose(fv);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 -f box --scene constant:v=0.25 --ref-spp 4 '%s'", pts), 0);
    char *o = slurp(out, NULL);
    assert_non_null(strstr(o, "rmse 0\n"));
    free(o);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene constant:v=0.25 -o '%s' '%s'", a, pts), 0);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --values -o '%s' '%s'", b, vals), 0);
    size_t la, lb;
    char *da = slurp(a, &la), *db = slurp(b, &lb);
    assert_int_equal(la, lb);
    assert_memory_equal(da, db, la);
    free(da);
    free(db);
    /* The PNG reads back as 0.25 to 8-bit sRGB precision. */
    struct image im;
    char e[256];
    assert_int_equal(image_read(a, &im, e, sizeof e), 0);
    assert_int_equal(im.w, 16);
    assert_int_equal(im.h, 16);
    for (int p = 0; p < 256; p++)
        assert_close(im.px[p * im.c], 0.25, 0.003);
    image_free(&im);
    /* --ref against that image: the PNG's quantisation only. */
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene constant:v=0.25 --ref '%s' '%s'", a, pts), 0);
    o = slurp(out, NULL);
    double e1 = -1;
    assert_int_equal(sscanf(o, "rmse %lf", &e1), 1);
    assert_true(e1 >= 0 && e1 < 0.003);
    free(o);
}

static double read_number(const char *key)
{
    char *o = slurp(out, NULL), *p = o ? strstr(o, key) : NULL;
    double v = NAN;
    if (p)
        sscanf(p + strlen(key), " %lf", &v);
    free(o);
    return v;
}

/* --sampler: errors fall as spp grows, a constant is exact, the output is
 * deterministic, EXR holds the floats (read back exactly as written by a
 * second run's --ref: error 0). */
static void sampler_runs(void **state)
{
    (void)state;
    if (!smp_sampler_find("sobol"))
        skip();
    char exr[600];
    snprintf(exr, sizeof exr, "%s/z.exr", dir);
    double e[3];
    unsigned spp[3] = { 1, 4, 16 };
    for (int k = 0; k < 3; k++) {
        assert_int_equal(run_tool(out, err, "recon -r 32x32 --scene disk --sampler sobol --spp %u -f box --ref-spp 256", spp[k]), 0);
        e[k] = read_number("rmse");
    }
    assert_true(e[1] < e[0] && e[2] < e[1]);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene constant:v=0.7 --sampler sobol --spp 4 -f lanczos --ref-spp 4"), 0);
    assert_close(read_number("rmse"), 0.0, 1e-7);
    assert_int_equal(run_tool(out, err, "recon -r 24x16 --scene motion --sampler sobol --spp 8 -o '%s'", exr), 0);
    assert_int_equal(run_tool(out, err, "recon -r 24x16 --scene motion --sampler sobol --spp 8 --ref '%s'", exr), 0);
    assert_close(read_number("rmse"), 0.0, 0.0);
    struct image im;
    char msg[256];
    assert_int_equal(image_read(exr, &im, msg, sizeof msg), 0);
    assert_int_equal(im.w, 24);
    assert_int_equal(im.h, 16);
    image_free(&im);
    /* A reference of the wrong size is a data error. */
    assert_int_equal(run_tool(out, err, "recon -r 8x8 --scene motion --sampler sobol --spp 8 --ref '%s'", exr), 1);
    assert_true(one_line());
    /* Filter importance sampling converges to the splatted image. */
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene edge --sampler sobol --spp 1024 --fis -f gaussian --ref-spp 1024"), 0);
    assert_true(read_number("rmse") < 0.02);
}

/* --adaptive spends fewer samples than the uniform maximum and reaches a
 * lower error than a uniform run of the same budget on an edge. */
static void adaptive_beats_uniform_on_an_edge(void **state)
{
    (void)state;
    if (!smp_sampler_find("sobol"))
        skip();
    assert_int_equal(run_tool(out, err, "recon -r 64x64 --scene edge --sampler sobol --spp 64 --adaptive 0.01 -f box --ref-spp 256 --stats"), 0);
    double spent = read_number("samples"), ea = read_number("rmse"), eu = read_number("uniform rmse");
    assert_true(spent < 64.0 * 64 * 64 / 4);
    assert_true(ea < eu);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(splatting_matches_brute_force),
        cmocka_unit_test(constant_is_exact),
        cmocka_unit_test(edge_box_average_is_exact),
        cmocka_unit_test(bad_input),
        cmocka_unit_test(end_to_end),
        cmocka_unit_test(sampler_runs),
        cmocka_unit_test(adaptive_beats_uniform_on_an_edge),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
