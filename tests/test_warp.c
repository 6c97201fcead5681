/* The warps against independent truth: area preservation by counting the
 * images of a fine midpoint grid and of jittered sets in regions whose area
 * is known in closed form (disk segments, triangle corners, spherical caps
 * about tilted axes, the cosine law P(z > t) = 1 - t^2), points on their
 * target, the inverses round-tripping (to the documented tolerance), and
 * sampgen --warp, good and bad. */
#include "check.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"

#define K 512    /* the midpoint grid: K^2 points, fraction errors O(1/K) */

typedef int (*region_fn)(const double *p, const double *arg);

/* The fraction of the K x K midpoint grid's images in a region. */
static double grid_fraction(enum smp_warp w, region_fn in, const double *arg)
{
    double p[3];
    long hit = 0;
    for (int a = 0; a < K; a++)
        for (int b = 0; b < K; b++) {
            double u[2] = { (a + 0.5) / K, (b + 0.5) / K };
            smp_warp(w, u, p);
            hit += in(p, arg);
        }
    return (double)hit / ((double)K * K);
}

/* disk: the half-plane x cos t + y sin t > c; segment area acos c - c sqrt(1-c^2) */
static int disk_seg(const double *p, const double *a) { return p[0] * cos(a[0]) + p[1] * sin(a[0]) > a[1]; }
/* triangle: x > c (area (1-c)^2 / 2), y > c, x + y < c (c^2 / 2) */
static int tri_x(const double *p, const double *a) { return p[0] > a[0]; }
static int tri_y(const double *p, const double *a) { return p[1] > a[0]; }
static int tri_s(const double *p, const double *a) { return p[0] + p[1] < a[0]; }
/* sphere: the cap p . axis > t (fraction (1 - t) / 2, Archimedes) */
static int cap(const double *p, const double *a) { return p[0] * a[0] + p[1] * a[1] + p[2] * a[2] > a[3]; }
static int zabove(const double *p, const double *a) { return p[2] > a[0]; }

static void axis(double theta, double phi, double t, double a[4])
{
    a[0] = sin(theta) * cos(phi);
    a[1] = sin(theta) * sin(phi);
    a[2] = cos(theta);
    a[3] = t;
}

static void check_frac(double got, double want, const char *what, double x)
{
    if (fabs(got - want) > 4.0 / K)
        fail_msg("%s (%g): fraction %.6f, expected %.6f", what, x, got, want);
}

static void area_preserved(void **state)
{
    (void)state;
    for (double t = 0.1; t < 6.3; t += 0.7)
        for (double c = -0.8; c < 0.9; c += 0.4) {
            double a[2] = { t, c };
            check_frac(grid_fraction(SMP_WARP_DISK, disk_seg, a), (acos(c) - c * sqrt(1 - c * c)) / M_PI,
                       "disk segment", c);
        }
    for (double c = 0.05; c < 1; c += 0.15) {
        double a[1] = { c };
        check_frac(grid_fraction(SMP_WARP_TRIANGLE, tri_x, a), (1 - c) * (1 - c), "triangle x>c", c);
        check_frac(grid_fraction(SMP_WARP_TRIANGLE, tri_y, a), (1 - c) * (1 - c), "triangle y>c", c);
        check_frac(grid_fraction(SMP_WARP_TRIANGLE, tri_s, a), c * c, "triangle x+y<c", c);
        check_frac(grid_fraction(SMP_WARP_COSINE, zabove, a), 1 - c * c, "cosine z>c", c);
    }
    double a[4];
    for (double th = 0.3; th < 3.1; th += 0.9)
        for (double t = -0.9; t < 1; t += 0.45) {
            axis(th, 1.0 + th, t, a);
            check_frac(grid_fraction(SMP_WARP_SPHERE, cap, a), (1 - t) / 2, "sphere cap", t);
        }
    /* hemisphere: caps of angular radius rho about an axis tilted by beta,
     * inside the hemisphere (beta + rho <= pi/2): fraction 1 - cos rho */
    for (double beta = 0; beta < 1.0; beta += 0.3)
        for (double rho = 0.2; beta + rho <= M_PI / 2; rho += 0.3) {
            axis(beta, 2.0, cos(rho), a);
            check_frac(grid_fraction(SMP_WARP_HEMISPHERE, cap, a), 1 - cos(rho), "hemisphere cap", rho);
        }
}

/* A jittered set of 64^2 (the library's jitter sampler) in 16 equal-area
 * regions of the disk, annular sectors r^2 in [k/4, (k+1)/4) x quadrants
 * turned by 0.3: 256 each, the deviation of stratified points (well below
 * the +-16 standard deviation of independent ones). */
static void jittered_strata_on_disk(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    p.n = 4096;
    smp_sampler *s = NULL;
    assert_int_equal(smp_sampler_create("jitter", &p, &s), SMP_OK);
    int cnt[16] = { 0 };
    for (uint64_t i = 0; i < p.n; i++) {
        double u[2] = { smp_sampler_value(s, i, 0), smp_sampler_value(s, i, 1) }, q[2];
        smp_warp_disk(u, q);
        double r2 = q[0] * q[0] + q[1] * q[1], ang = atan2(q[1], q[0]) - 0.3;
        ang -= 2 * M_PI * floor(ang / (2 * M_PI));
        int ring = (int)(r2 * 4), sec = (int)(ang / (M_PI / 2));
        assert_true(ring >= 0 && ring < 4 && sec >= 0 && sec < 4);
        cnt[ring * 4 + sec]++;
    }
    for (int k = 0; k < 16; k++)
        if (abs(cnt[k] - 256) > 12)
            fail_msg("region %d: %d points, expected 256", k, cnt[k]);
    smp_sampler_free(s);
}

/* On the target, and back to u: |u' - u| within 8 ulp of 1 (2^-50) but for
 * u where the map is singular (the disk's centre, the sphere's poles)
 * which the grid below avoids by a margin of 2^-20. */
static void targets_and_round_trip(void **state)
{
    (void)state;
    double worst[SMP_WARP_COUNT] = { 0 };
    uint64_t h = 12345;
    for (int k = 0; k < 200000; k++) {
        double u[2];
        for (int j = 0; j < 2; j++) {
            h = h * 6364136223846793005u + 1442695040888963407u;
            u[j] = (double)(h >> 11) * 0x1p-53;
        }
        if (k < 4)                       /* the corners */
            u[0] = k & 1 ? SMP_ONE_MINUS_EPSILON : 0, u[1] = k & 2 ? SMP_ONE_MINUS_EPSILON : 0;
        for (int w = 0; w < SMP_WARP_COUNT; w++) {
            double p[3], v[2];
            smp_warp((enum smp_warp)w, u, p);
            unsigned d = smp_warp_dims((enum smp_warp)w);
            double r2 = p[0] * p[0] + p[1] * p[1] + (d == 3 ? p[2] * p[2] : 0);
            if (w == SMP_WARP_DISK)
                assert_true(r2 <= 1 + 0x1p-50);
            else if (w == SMP_WARP_TRIANGLE)
                assert_true(p[0] >= 0 && p[1] >= 0 && p[0] + p[1] <= 1);
            else
                assert_true(fabs(r2 - 1) <= 0x1p-50);
            if (w >= SMP_WARP_HEMISPHERE)
                assert_true(p[2] >= 0);
            smp_warp_inverse((enum smp_warp)w, p, v);
            assert_unit(v[0]);
            assert_unit(v[1]);
            int singular = (w == SMP_WARP_DISK || w == SMP_WARP_COSINE)
                               ? fabs(u[0] - 0.5) < 0x1p-20 && fabs(u[1] - 0.5) < 0x1p-20
                               : w != SMP_WARP_TRIANGLE && (u[0] < 0x1p-20 || 1 - u[0] < 0x1p-20);
            if (k < 4 || singular)
                continue;
            double e = fmax(fabs(v[0] - u[0]), fabs(v[1] - u[1]));
            if (w >= SMP_WARP_SPHERE) /* longitude: 0 and 1 are the same meridian */
                e = fmax(fabs(v[0] - u[0]), fmin(fabs(v[1] - u[1]), 1 - fabs(v[1] - u[1])));
            worst[w] = fmax(worst[w], e);
        }
    }
    for (int w = 0; w < SMP_WARP_COUNT; w++)
        if (worst[w] > 0x1p-50)
            fail_msg("%s: round trip off by %g", smp_warp_name((enum smp_warp)w), worst[w]);
    /* names */
    for (int w = 0; w < SMP_WARP_COUNT; w++)
        assert_int_equal(smp_warp_from_name(smp_warp_name((enum smp_warp)w)), w);
    assert_int_equal(smp_warp_from_name("torus"), -1);
    assert_null(smp_warp_name(SMP_WARP_COUNT));
    assert_int_equal(smp_warp_dims(SMP_WARP_COUNT), 0);
}

static void sampgen_warp(void **state)
{
    (void)state;
    char out[512], err[512];
    snprintf(out, sizeof out, "%s/out", make_tmpdir());
    snprintf(err, sizeof err, "%s/err", make_tmpdir());
    const char *cli[] = { "sampgen -s sobol -d 3 --warp disk", "sampgen -s vdc -d 1 --warp sphere",
                          "sampgen --warp torus", "sampgen --warp", "sampgen -s bcc -d 3 --warp cosine" };
    for (size_t k = 0; k < sizeof cli / sizeof *cli; k++) {
        int rc = run_tool(out, err, "%s", cli[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", cli[k], rc);
        assert_one_line_in(err);
    }
    /* three coordinates on the unit sphere, the tool's as the library's */
    assert_int_equal(run_tool(out, err, "sampgen -s sobol -n 16 --warp sphere"), 0);
    FILE *f = fopen(out, "r");
    assert_non_null(f);
    double x, y, z;
    int n = 0;
    while (fscanf(f, "%lf %lf %lf", &x, &y, &z) == 3) {
        assert_close(x * x + y * y + z * z, 1.0, 1e-14);
        n++;
    }
    fclose(f);
    assert_int_equal(n, 16);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(area_preserved),
        cmocka_unit_test(jittered_strata_on_disk),
        cmocka_unit_test(targets_and_round_trip),
        cmocka_unit_test(sampgen_warp),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
