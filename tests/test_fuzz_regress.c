/* What the fuzzers (tests/fuzz/) found, each reduced to its cause and
 * checked against a closed form; the reproducers themselves are kept in
 * tests/fuzz/regress/NAME/ and replayed by make fuzz. */
#define _XOPEN_SOURCE 700   /* M_PI */
#include "check.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/filter_spec.h"
#include "imageio/imageio.h"
#include "pointio/pointio.h"
#include "scene/scene.h"

/* The filter of a spec; freed by the caller. */
static smp_filter *filter(const char *spec)
{
    smp_filter *f = NULL;
    char err[256];
    assert_int_equal(filter_from_spec(spec, &f, err, sizeof err), 0);
    return f;
}

/* gaussian:radius=92 (sigma 0.5) was NaN everywhere inside: exp(-r^2/2s^2)
 * underflowed to 0 and expm1 of the same overflowed.  The truncation term is
 * then far below a double's reach: the value is exp(-x^2/2s^2). */
static void gaussian_wide_radius(void **state)
{
    (void)state;
    smp_filter *f = filter("gaussian:radius=92");
    assert_double_eq(smp_filter_eval(f, 0.0), 1.0);
    assert_rel(smp_filter_eval(f, 1.0), exp(-2.0), 1e-15);
    assert_rel(smp_filter_eval(f, -0.75), exp(-1.125), 1e-15);
    assert_rel(smp_filter_eval2(f, 0.5, 0.25), exp(-0.5) * exp(-0.125), 1e-15);
    assert_double_eq(smp_filter_eval(f, 92.5), 0.0);
    double out[2];
    smp_filter_response(f, 0.5, out);
    /* the Gaussian's transform, s sqrt(2 pi) exp(-2 pi^2 s^2 nu^2) */
    assert_rel(out[0], 0.5 * sqrt(2 * M_PI) * exp(-2 * M_PI * M_PI * 0.25 * 0.25), 1e-6);
    smp_filter_free(f);
}

/* Either side of the switch (r^2/2s^2 = 11000) the two forms agree. */
static void gaussian_switch_is_continuous(void **state)
{
    (void)state;
    char spec[64];
    for (int side = -1; side <= 1; side += 2) {
        snprintf(spec, sizeof spec, "gaussian:radius=%.17g", sqrt(0.5 * (11000 + side)));
        smp_filter *f = filter(spec);
        assert_rel(smp_filter_eval(f, 1.0), exp(-2.0), 1e-15);
        assert_rel(smp_filter_eval(f, 10.0), exp(-200.0), 1e-14);
        smp_filter_free(f);
    }
}

static struct scene scene(const char *spec, int w, int h)
{
    struct scene s;
    char err[256];
    assert_int_equal(scene_create(spec, w, h, &s, err, sizeof err), 0);
    return s;
}

/* zoneplate:f=1e300 overflowed the cast of its phase (NaN, and undefined
 * behaviour); a negative f took the wrong rounding (the spec refuses f <= 0
 * now, so the parameter is set past it: the evaluation stays even).  The
 * value is
 * 1/2 + 1/2 cos(pi f r^2 / R), R = w/2: even in f, and in [0, 1] always
 * (to the scene's documented 2.2e-14). */
static void zoneplate_extreme_frequency(void **state)
{
    (void)state;
    struct scene huge = scene("zoneplate:f=1e300", 64, 64);
    struct scene neg = scene("zoneplate:f=0.37", 64, 64);
    neg.p[0] = -0.37;
    for (int k = 0; k < 64; k++) {
        double u[2] = {(k + 0.5) / 64, (63 - k + 0.25) / 64};
        double v = scene_eval(&huge, u);
        assert_true(v >= -2.2e-14 && v <= 1.0 + 2.2e-14);
        double x = (u[0] - 0.5) * 64, y = (u[1] - 0.5) * 64;
        assert_close(scene_eval(&neg, u), 0.5 + 0.5 * cos(M_PI * 0.37 * (x * x + y * y) / 32), 1e-12);
    }
}

/* checker:size=1e-300 overflowed the casts of its square indices; squares
 * that small have lost their parity to rounding, and the board's average,
 * 1/2, is the value.  Above the horizon the sky is 1/2 as ever. */
static void checker_tiny_squares(void **state)
{
    (void)state;
    struct scene s = scene("checker:size=1e-300", 64, 64);
    for (int k = 0; k < 64; k++) {
        double u[2] = {(k + 0.5) / 64, (k + 0.5) / 64};
        assert_double_eq(scene_eval(&s, u), 0.5);
    }
}

/* A 2 x 2 EXR whose header is then made to claim a 20000 x 20000 data
 * window (1.6 GB of floats) in a file of a few hundred bytes: both readers
 * refuse it from the header, before taking memory (the fuzzer's 329-byte
 * file asked for 17 GB). */
static void patch_data_window(const char *path, int32_t max)
{
    size_t len;
    char *b = slurp(path, &len);
    assert_non_null(b);
    static const char key[] = "dataWindow\0box2i";
    char *at = NULL;
    for (size_t k = 0; k + sizeof key + 20 <= len && !at; k++)
        if (!memcmp(b + k, key, sizeof key))
            at = b + k + sizeof key + 4;    /* past the name, type and size */
    assert_non_null(at);
    int32_t xmax;
    memcpy(&xmax, at + 8, 4);
    assert_int_equal(xmax, 1);              /* the window written: 0..1 */
    memcpy(at + 8, &max, 4);                /* little-endian, as EXR and x86 */
    memcpy(at + 12, &max, 4);
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(b, 1, len, fp), len);
    fclose(fp);
    free(b);
}

static void exr_lying_data_window(void **state)
{
    (void)state;
    char path[512], err[256];
    snprintf(path, sizeof path, "%s/lie.exr", make_tmpdir());
    float px[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    struct image im = {2, 2, 1, px};
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(image_write(fp, path, &im, err, sizeof err), 0);
    fclose(fp);
    patch_data_window(path, 19999);
    struct image back = {0};
    assert_int_equal(image_read(path, &back, err, sizeof err), -1);
    assert_non_null(strstr(err, "more pixels than the file can hold"));
    struct ps_list list = {0};
    struct ps_read_opts ro = {0};
    assert_int_equal(ps_read(path, &ro, &list, err, sizeof err), -1);
    assert_non_null(strstr(err, "more pixels than the file can hold"));
    ps_list_free(&list);
    cleanup_tmpdir();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gaussian_wide_radius),
        cmocka_unit_test(gaussian_switch_is_continuous),
        cmocka_unit_test(zoneplate_extreme_frequency),
        cmocka_unit_test(checker_tiny_squares),
        cmocka_unit_test(exr_lying_data_window),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
