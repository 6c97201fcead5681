/* recon end to end: errors, exit codes, no partial output, PNG and EXR out,
 * --values, --sampler, --adaptive, --fis, --ref and --ref-spp, --exact
 * against the default table. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "imageio/imageio.h"
#include "sampling.h"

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
        { 2, "-r 8x8 --exact --table 1e-6", good }, { 2, "-r 8x8 --table 1e-6 --exact", good },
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
    /* The same from a pipe (a renderer's samples on standard input). */
    assert_int_equal(run_tool(out, err, "cat '%s' | recon -r 16x16 --values -o '%s.pipe.png'", vals, b), 0);
    char piped[700];
    snprintf(piped, sizeof piped, "%s.pipe.png", b);
    db = slurp(piped, &lb);
    da = slurp(a, &la);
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
    /* Lanczos from one sample per pixel: the guard against sums of
     * weights near zero keeps every pixel bounded (without it, RMSE > 1). */
    assert_int_equal(run_tool(out, err, "recon -r 48x27 --sampler sobol --spp 1 -f lanczos --ref-spp 16"), 0);
    assert_true(read_number("rmse") < 0.5);
    /* Filter importance sampling converges to the splatted image. */
    assert_int_equal(run_tool(out, err, "recon -r 8x8 --scene edge --sampler sobol --spp 1024 --fis -f gaussian --ref-spp 1024"), 0);
    assert_true(read_number("rmse") < 0.02);
}

/* The largest difference between the EXR images of recon with `a` and
 * with `b` (the same run otherwise). */
static double exr_difference(const char *run, const char *a, const char *b)
{
    char pa[600], pb[600], msg[256];
    snprintf(pa, sizeof pa, "%s/a.exr", dir);
    snprintf(pb, sizeof pb, "%s/b.exr", dir);
    assert_int_equal(run_tool(out, err, "recon %s %s -o '%s'", run, a, pa), 0);
    assert_int_equal(run_tool(out, err, "recon %s %s -o '%s'", run, b, pb), 0);
    struct image ia, ib;
    assert_int_equal(image_read(pa, &ia, msg, sizeof msg), 0);
    assert_int_equal(image_read(pb, &ib, msg, sizeof msg), 0);
    assert_int_equal(ia.w * ia.h * ia.c, ib.w * ib.h * ib.c);
    double d = 0.0;
    for (int p = 0; p < ia.w * ia.h * ia.c; p++)
        d = fmax(d, fabs((double)ia.px[p] - ib.px[p]));
    image_free(&ia);
    image_free(&ib);
    return d;
}

/* --exact evaluates the kernels; the default table is within 1e-6 of them
 * per weight (smp_filter(3)), so the two images agree to about that much of
 * the pixel values (the zone plate's in [0, 1]): 1e-5 asked, for an even
 * filter on both the tile path (--sampler) and the sample-by-sample one
 * (a points file).  A coarse table is not that close: the comparison can
 * tell.  (Not cosc: odd, its weights sum to about 0 around a pixel, and
 * sum(w f) / sum(w) magnifies any change of a weight without bound, the
 * |w| fallback flipping at some pixels; its odd table is checked against
 * the kernel in test_filter.c.) */
static void exact_against_the_default_table(void **state)
{
    (void)state;
    if (!smp_sampler_find("sobol"))
        skip();
    static const char *const filters[] = { "mitchell", "lanczos" };
    char run[800];
    for (size_t k = 0; k < 2; k++) {
        snprintf(run, sizeof run, "-r 48x32 --scene zoneplate --sampler sobol --spp 16 -f %s -q", filters[k]);
        double d = exr_difference(run, "", "--exact");
        if (!(d <= 1e-5))   /* measured: mitchell 4.8e-7, lanczos 8.9e-7 */
            fail_msg("%s: default and --exact differ by %g", filters[k], d);
    }
    char pts[600];
    snprintf(pts, sizeof pts, "%s/zp.txt", dir);
    FILE *fp = fopen(pts, "w");
    assert_non_null(fp);
    for (int i = 0; i < 32 * 24 * 16; i++)
        fprintf(fp, "%.17g %.17g\n", uniform(), uniform());
    fclose(fp);
    snprintf(run, sizeof run, "-r 32x24 --scene zoneplate -f lanczos -q '%s'", pts);
    assert_true(exr_difference(run, "", "--exact") <= 1e-5);
    snprintf(run, sizeof run, "-r 48x32 --scene zoneplate --sampler sobol --spp 16 -f lanczos -q");
    assert_true(exr_difference(run, "--table 1e-2", "--exact") > 1e-5);   /* measured: 7.6e-3 */
}

/* --adaptive spends fewer samples than the uniform maximum and reaches a
 * lower error than a uniform run of the same budget, on every scene with
 * an edge and for every kind of filter (#15: with mitchell the stop test
 * saw a pixel's own samples while the filter mixed in the neighbours'
 * many more: 0.0103 against 0.0053 on the edge).  The reference is an
 * independent jittered 256 spp render. */
static void adaptive_beats_uniform(void **state)
{
    (void)state;
    static const char *scenes[] = { "edge", "checker", "disk" };
    static const char *filters[] = { "box", "mitchell", "lanczos", "gaussian" };
    static const char *samplers[] = { "sobol", "pmj02" };
    for (int k = 0; k < 3; k++)
        for (int f = 0; f < 4; f++)
            for (int q = 0; q < 2; q++) {
                assert_int_equal(run_tool(out, err, "recon -r 32x32 --scene %s --sampler %s --spp 64 --adaptive 0.01 -f %s --ref-spp 256 --stats",
                                          scenes[k], samplers[q], filters[f]), 0);
                double spent = read_number("samples"), ea = read_number("rmse"), eu = read_number("uniform rmse");
                assert_true(spent < 32.0 * 32 * 64 / 2);
                if (!(ea < eu))
                    fail_msg("%s %s %s: adaptive %g, uniform %g", scenes[k], samplers[q], filters[f], ea, eu);
            }
    /* adaptive needs a progressive pixel sampler */
    assert_int_equal(run_tool(out, err, "recon -r 8x8 --sampler cmj --spp 16 --adaptive 0.01 --stats"), 2);
    assert_true(one_line());
}

/* #15: the grid is deterministic, the pixel centres at 1 spp: the image is
 * that of the points of a 16 x 16 grid given as input (the real moire),
 * whatever the seed; every other pixel back-end is accepted. */
static void grid_is_pixel_centres(void **state)
{
    (void)state;
    char a[600], b[600], c[600];
    snprintf(a, sizeof a, "%s/ga.exr", dir);
    snprintf(b, sizeof b, "%s/gb.exr", dir);
    snprintf(c, sizeof c, "%s/gc.exr", dir);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene zoneplate -f box --sampler grid --spp 1 -o '%s'", a), 0);
    assert_int_equal(run_tool(out, err, "recon -r 16x16 --scene zoneplate -f box --sampler grid --spp 1 --seed 99 -o '%s'", b), 0);
    assert_int_equal(run_tool(out, err, "sampgen -s grid -n 256 | recon -r 16x16 --scene zoneplate -f box -o '%s'", c), 0);
    size_t la, lb, lc;
    char *da = slurp(a, &la), *db = slurp(b, &lb), *dc = slurp(c, &lc);
    assert_int_equal(la, lb);
    assert_memory_equal(da, db, la);
    assert_int_equal(la, lc);
    assert_memory_equal(da, dc, la);
    free(da), free(db), free(dc);
    for (size_t k = 0; k < smp_pixel_list_count(); k++)
        assert_int_equal(run_tool(out, err, "recon -r 8x8 --scene disk --sampler %s --spp 4 --stats -q",
                                  smp_pixel_list_at(k)->name), 0);
    assert_int_equal(run_tool(out, err, "recon -r 8x8 --sampler pmj --spp 4 --stats"), 2);
    assert_true(one_line());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bad_input),
        cmocka_unit_test(end_to_end),
        cmocka_unit_test(sampler_runs),
        cmocka_unit_test(adaptive_beats_uniform),
        cmocka_unit_test(grid_is_pixel_centres),
        cmocka_unit_test(exact_against_the_default_table),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
