/* spectrum end to end: usage and data errors, no partial output, radial
 * columns of known spectra, the same bytes whatever the thread count. */
#include "check.h"
#include "imageio/imageio.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[400], out[600], err[600], grid[512], white[512], line1[512], cube[512];

/* m x m cell centres, as text. */
static void write_grid(const char *path, unsigned m)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    for (unsigned i = 0; i < m; i++)
        for (unsigned j = 0; j < m; j++)
            fprintf(fp, "%.17g %.17g\n", (i + 0.5) / m, (j + 0.5) / m);
    fclose(fp);
}

/* sets x n points of d coordinates from a fixed LCG, '#' between sets. */
static void write_random(const char *path, unsigned sets, unsigned n, unsigned d)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    unsigned long long s = 12345;
    for (unsigned k = 0; k < sets; k++) {
        for (unsigned i = 0; i < n; i++)
            for (unsigned j = 0; j < d; j++) {
                s = s * 6364136223846793005ull + 1442695040888963407ull;
                fprintf(fp, "%.17g%c", (double)(s >> 11) * 0x1p-53, j + 1 < d ? ' ' : '\n');
            }
        fprintf(fp, "#\n");
    }
    fclose(fp);
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    snprintf(grid, sizeof grid, "%s/grid.txt", dir);
    snprintf(white, sizeof white, "%s/white.txt", dir);
    snprintf(line1, sizeof line1, "%s/line.txt", dir);
    snprintf(cube, sizeof cube, "%s/cube.txt", dir);
    write_grid(grid, 16);
    write_random(white, 3, 300, 2);
    write_random(line1, 2, 100, 1);
    write_random(cube, 1, 64, 3);
    return 0;
}


static void usage_errors_exit_2_with_one_line(void **state)
{
    (void)state;
    const char *bad[] = {
        "-r 1", "-r abc", "-r", "--frobnicate", "-o x.txt", "--dims 1,2,3,4", "--dims a",
        "--dims 1,", "--tol 1", "--fmax -1", "-j 999", "--image a.png GRID", "--dims 0 -o x.exr GRID",
        "--anisotropy -o x.exr GRID", "--filter nosuch", "--filter box GRID", "--filter box --nodc",
        "--filter box:radius=-1", "GRID.unknownext", "--image x.exr -r 64",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        char cmd[1200];
        const char *g = strstr(bad[k], "GRID");
        if (g)
            snprintf(cmd, sizeof cmd, "spectrum %.*s'%s'%s", (int)(g - bad[k]), bad[k], grid, g + 4);
        else
            snprintf(cmd, sizeof cmd, "spectrum %s < '%s'", bad[k], grid);
        int rc = run_tool(out, err, "%s", cmd);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", bad[k], rc);
        assert_one_line_in(err);
    }
}

static void data_errors_exit_1_and_leave_no_file(void **state)
{
    (void)state;
    char ragged[600], empty[600];
    snprintf(ragged, sizeof ragged, "%s/ragged.txt", dir);
    snprintf(empty, sizeof empty, "%s/empty.txt", dir);
    FILE *fp = fopen(ragged, "w");
    fputs("0.1 0.2\n0.3 0.4\n0.5\n", fp);
    fclose(fp);
    fp = fopen(empty, "w");
    fclose(fp);
    assert_int_equal(run_tool(out, err, "spectrum '%s/nosuch.txt'", dir), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "spectrum --radial '%s/r.txt' '%s'", dir, ragged), 1);
    assert_one_line_in(err);
    char *e = slurp(err, NULL);
    assert_non_null(strstr(e, "ragged.txt:3"));
    free(e);
    assert_int_equal(access(ragged, F_OK), 0);
    char rpath[600];
    snprintf(rpath, sizeof rpath, "%s/r.txt", dir);
    assert_int_equal(access(rpath, F_OK), -1);
    assert_int_equal(run_tool(out, err, "spectrum '%s'", empty), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "spectrum --dims 0,5 '%s'", grid), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "spectrum '%s' '%s'", grid, line1), 1);
    assert_one_line_in(err);
}

/* Reads "frequency power [anisotropy]" lines after the header. */
static size_t read_columns(double *f, double *p, double *a, size_t max)
{
    FILE *fp = fopen(out, "r");
    assert_non_null(fp);
    char buf[256];
    size_t k = 0;
    assert_non_null(fgets(buf, sizeof buf, fp));
    assert_int_equal(buf[0], '#');
    while (k < max && fgets(buf, sizeof buf, fp)) {
        char *end;
        f[k] = strtod(buf, &end);
        p[k] = strtod(end, &end);
        if (a)
            a[k] = strtod(end, &end);
        k++;
    }
    fclose(fp);
    return k;
}

/* A 16 x 16 grid: ring 0 holds N, rings 16 and 23 (|(16,16)| = 22.6) the
 * grid's peaks, every other ring nothing. */
static void radial_of_a_grid(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "spectrum -r 50 '%s'", grid), 0);
    double f[64], p[64];
    assert_int_equal(read_columns(f, p, NULL, 64), 26);
    for (int r = 0; r < 26; r++) {
        assert_double_eq(f[r], r);
        if (r == 0)
            assert_close(p[r], 256, 1e-9);
        else if (r == 16 || r == 23)
            assert_true(p[r] > 1);
        else
            assert_close(p[r], 0, 1e-12);
    }
    assert_int_equal(run_tool(out, err, "spectrum -r 50 --nodc --normalize --anisotropy '%s'", grid), 0);
    double a[64];
    assert_int_equal(read_columns(f, p, a, 64), 26);
    assert_double_eq(p[0], 0);
    assert_close(f[16], 1.0, 1e-15);   /* 16 / sqrt(256) */
    /* --fmax alone: integer frequencies -F..F; with -r: step F / (res/2) */
    assert_int_equal(run_tool(out, err, "spectrum --fmax 10 '%s'", grid), 0);
    assert_int_equal(read_columns(f, p, NULL, 64), 11);
    assert_double_eq(f[10], 10);
    assert_int_equal(run_tool(out, err, "spectrum -r 80 --fmax 20 '%s'", grid), 0);
    assert_int_equal(read_columns(f, p, NULL, 64), 41);
    assert_double_eq(f[1], 0.5);
    assert_true(p[32] > 1);   /* f = 16: the grid's ring */
}

static void same_bytes_whatever_the_threads(void **state)
{
    (void)state;
    char o1[600], o3[600];
    snprintf(o1, sizeof o1, "%s/j1.txt", dir);
    snprintf(o3, sizeof o3, "%s/j3.txt", dir);
    assert_int_equal(run_tool(NULL, err, "spectrum -j 1 -r 70 --anisotropy --radial '%s' '%s'", o1, white), 0);
    assert_int_equal(run_tool(NULL, err, "spectrum -j 3 -r 70 --anisotropy --radial '%s' '%s'", o3, white), 0);
    size_t l1, l3;
    char *a = slurp(o1, &l1), *b = slurp(o3, &l3);
    assert_non_null(a);
    assert_non_null(b);
    assert_int_equal(l1, l3);
    assert_memory_equal(a, b, l1);
    free(a);
    free(b);
}

/* White noise, 3 sets averaged: rings near 1; 1-D and 3-D sets give their
 * own radial curves (rings res/2 + 1). */
static void white_noise_and_other_dimensions(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "spectrum -r 80 '%s'", white), 0);
    double f[128], p[128];
    assert_int_equal(read_columns(f, p, NULL, 128), 41);
    double s = 0;
    for (int r = 20; r <= 40; r++)
        s += p[r];
    assert_close(s / 21, 1.0, 0.1);
    assert_int_equal(run_tool(out, err, "spectrum -r 100 '%s'", line1), 0);
    assert_int_equal(read_columns(f, p, NULL, 128), 51);
    assert_close(p[0], 100, 1e-9);
    assert_int_equal(run_tool(out, err, "spectrum -r 12 '%s'", cube), 0);
    assert_int_equal(read_columns(f, p, NULL, 128), 7);
    assert_close(p[0], 64, 1e-9);
    assert_int_equal(run_tool(out, err, "spectrum -r 12 --dims 2,0 '%s'", cube), 0);
    assert_int_equal(read_columns(f, p, NULL, 128), 7);
}

/* --tol: the NUFFT, against the exact sum through the same tool. */
static void nufft_option_agrees_with_exact(void **state)
{
    (void)state;
    char ex[600];
    snprintf(ex, sizeof ex, "%s/exact.txt", dir);
    assert_int_equal(run_tool(NULL, err, "spectrum -r 60 --radial '%s' '%s'", ex, white), 0);
    assert_int_equal(run_tool(out, err, "spectrum -r 60 --tol 1e-10 '%s'", white), 0);
    double f[64], p[64], q[64];
    size_t k = read_columns(f, p, NULL, 64);
    assert_int_equal(k, 31);
    char keep[600];
    snprintf(keep, sizeof keep, "%s", out);
    snprintf(out, sizeof out, "%s", ex);
    assert_int_equal(read_columns(f, q, NULL, 64), 31);
    snprintf(out, sizeof out, "%s", keep);
    for (size_t r = 0; r < k; r++)
        assert_close(p[r], q[r], 1e-8 * (1 + q[r]));
}

/* -o: EXR holds the raw power, DC in the centre, y frequency up. */
static void picture_outputs(void **state)
{
    (void)state;
    char exr[600], png[600];
    snprintf(exr, sizeof exr, "%s/grid.exr", dir);
    snprintf(png, sizeof png, "%s/grid.png", dir);
    assert_int_equal(run_tool(out, err, "spectrum -r 40 -o '%s' '%s'", exr, grid), 0);
    struct image im;
    char msg[512];
    assert_int_equal(image_read(exr, &im, msg, sizeof msg), 0);
    assert_int_equal(im.w, 40);
    assert_int_equal(im.h, 40);
    for (int row = 0; row < 40; row++)
        for (int a = 0; a < 40; a++) {
            long u = a - 20, v = 39 - row - 20;
            int peak = u % 16 == 0 && v % 16 == 0;
            assert_close(im.px[(size_t)row * 40 + a], peak ? 256.0 : 0.0, 1e-4);
        }
    image_free(&im);
    assert_int_equal(run_tool(out, err, "spectrum -r 40 --nodc -o '%s' --radial - '%s'", png, grid), 0);
    assert_int_equal(image_read(png, &im, msg, sizeof msg), 0);
    assert_int_equal(im.w, 40);
    assert_close(im.px[(size_t)19 * 40 * im.c + 20 * im.c], 0.0, 1e-6);   /* DC removed: black */
    image_free(&im);
    /* a failing run leaves neither output */
    char ex2[600], rad2[600];
    snprintf(ex2, sizeof ex2, "%s/never.exr", dir);
    snprintf(rad2, sizeof rad2, "%s/never.txt", dir);
    assert_int_equal(run_tool(out, err, "spectrum -o '%s' --radial '%s' --dims 0,7 '%s'", ex2, rad2, grid), 1);
    assert_int_equal(access(ex2, F_OK), -1);
    assert_int_equal(access(rad2, F_OK), -1);
}

/* --image: a cosine of (5, 3) cycles has exactly two peaks of w h / 4. */
static void image_spectrum_of_a_cosine(void **state)
{
    (void)state;
    char img[600], spec[600], msg[512];
    snprintf(img, sizeof img, "%s/cos.exr", dir);
    snprintf(spec, sizeof spec, "%s/cos-spec.exr", dir);
    struct image im;
    int w = 48, h = 30;
    assert_int_equal(image_alloc(&im, w, h, 1), 0);
    for (int b = 0; b < h; b++)
        for (int a = 0; a < w; a++)
            im.px[b * w + a] = (float)cos(2 * 3.14159265358979323846 * (5.0 * a / w + 3.0 * b / h));
    FILE *fp = fopen(img, "wb");
    assert_int_equal(image_write(fp, img, &im, msg, sizeof msg), 0);
    fclose(fp);
    image_free(&im);
    assert_int_equal(run_tool(out, err, "spectrum --image '%s' -o '%s'", img, spec), 0);
    assert_int_equal(image_read(spec, &im, msg, sizeof msg), 0);
    assert_int_equal(im.w, w);
    assert_int_equal(im.h, h);
    for (int row = 0; row < h; row++)
        for (int a = 0; a < w; a++) {
            long u = a - w / 2, v = (h - 1 - row) - h / 2;
            int peak = (u == 5 && v == 3) || (u == -5 && v == -3);
            assert_close(im.px[row * w + a], peak ? w * h / 4.0 : 0.0, 1e-3);
        }
    image_free(&im);
    assert_int_equal(run_tool(out, err, "spectrum --image '%s' --radial -", img), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "spectrum --image '%s/nosuch.exr'", dir), 1);
    assert_one_line_in(err);
}

/* Every format sampgen writes gives the same spectrum, byte for byte. */
static void every_point_format_reads_alike(void **state)
{
    (void)state;
    const char *ext[] = {"txt", "f64", "bin", "exr"};
    char *first = NULL;
    size_t flen = 0;
    for (int k = 0; k < 4; k++) {
        assert_int_equal(run_tool(NULL, err, "sampgen -s sobol -n 300 -m 2 -o '%s/p.%s'", dir, ext[k]), 0);
        assert_int_equal(run_tool(out, err, "spectrum -r 30 --anisotropy '%s/p.%s'", dir, ext[k]), 0);
        size_t len;
        char *o = slurp(out, &len);
        assert_non_null(o);
        if (!first) {
            first = o;
            flen = len;
            continue;
        }
        assert_int_equal(len, flen);
        assert_memory_equal(o, first, len);
        free(o);
    }
    free(first);
}

static double sinc(double x)
{
    return x == 0 ? 1 : sin(3.14159265358979323846 * x) / (3.14159265358979323846 * x);
}

/* --filter: the unit box's response is sinc(f), the tent's of radius 1
 * sinc(f)^2 (closed forms); the picture holds H(u) H(v). */
static void filter_responses(void **state)
{
    (void)state;
    double f[256], p[256], a[256];
    assert_int_equal(run_tool(out, err, "spectrum --filter box --fmax 3 -r 121 --anisotropy"), 0);
    assert_int_equal(read_columns(f, p, a, 256), 61);
    for (int r = 0; r <= 60; r++) {
        assert_close(f[r], r * 0.05, 1e-15);
        assert_close(p[r], sinc(f[r]), 1e-12);
    }
    assert_int_equal(run_tool(out, err, "spectrum --filter tent:radius=1 --fmax 2 -r 81"), 0);
    assert_int_equal(read_columns(f, p, NULL, 256), 41);
    for (int r = 0; r <= 40; r++)
        assert_close(p[r], sinc(f[r]) * sinc(f[r]), 1e-12);
    char exr[600], msg[512];
    snprintf(exr, sizeof exr, "%s/box.exr", dir);
    assert_int_equal(run_tool(out, err, "spectrum --filter box --fmax 2 -r 41 -o '%s'", exr), 0);
    struct image im;
    assert_int_equal(image_read(exr, &im, msg, sizeof msg), 0);
    assert_int_equal(im.w, 41);
    for (int row = 0; row < 41; row++)
        for (int col = 0; col < 41; col++) {
            double u = (col - 20) * 0.1, v = (40 - row - 20) * 0.1;
            assert_close(im.px[row * 41 + col], sinc(u) * sinc(v), 1e-6);
        }
    image_free(&im);
}

static void help_and_version(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "spectrum --help"), 0);
    char *o = slurp(out, NULL);
    assert_non_null(strstr(o, "usage: spectrum"));
    free(o);
    assert_int_equal(run_tool(out, err, "spectrum --version"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(usage_errors_exit_2_with_one_line),
        cmocka_unit_test(data_errors_exit_1_and_leave_no_file),
        cmocka_unit_test(radial_of_a_grid),
        cmocka_unit_test(same_bytes_whatever_the_threads),
        cmocka_unit_test(white_noise_and_other_dimensions),
        cmocka_unit_test(nufft_option_agrees_with_exact),
        cmocka_unit_test(picture_outputs),
        cmocka_unit_test(image_spectrum_of_a_cosine),
        cmocka_unit_test(every_point_format_reads_alike),
        cmocka_unit_test(filter_responses),
        cmocka_unit_test(help_and_version),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
