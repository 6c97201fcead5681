/* Per-operation costs behind recon: a filter weight exact and tabulated,
 * a zone-plate value, a splat; and a calibration loop (a dependent
 * multiply-add chain, ~8 cycles an iteration on an idle x86-64 core) so
 * that figures from a shared machine can be read against its speed at the
 * time.  CPU time per operation: median of 5 runs, and their spread. */
#include <stdio.h>
#include <stdlib.h>

#include "timing.h"

#include "render/film.h"
#include "sampling.h"
#include "scene/scene.h"

#define cpu bench_cpu

#define N 4000000L
static volatile double sink;

static double calibration(void)
{
    double x = 0.0;
    for (long i = 0; i < 10 * N; i++)
        x = x * 0.999999 + 1.0;
    sink = x;
    return 10.0 * N;
}

static const char *const names[] = { "box", "tent", "gaussian", "mitchell", "catmull-rom", "bspline", "lanczos", "sinc",
                                      "blackman-harris", "cosc" };
static smp_filter *cur;
static smp_filter_table *tab;
static const struct smp_filter_table_view *tv;   /* tab's, for the inline look-up */

/* The filter of a family's defaults, into cur (the previous one freed). */
static void use_filter(const char *name)
{
    struct smp_filter_params p;
    smp_filter_free(cur);
    cur = NULL;
    if (smp_filter_params_default(&p, name) != SMP_OK || smp_filter_create(&p, &cur) != SMP_OK)
        abort();
}

static double eval_exact(void)
{
    double s = 0.0, r = smp_filter_radius(cur);
    for (long i = 0; i < N; i++)
        s += smp_filter_eval(cur, r * (double)(i % 1000) / 1000.0);
    sink = s;
    return N;
}

static double eval_table(void)
{
    double s = 0.0, r = smp_filter_radius(cur);
    for (long i = 0; i < N; i++)
        s += smp_filter_table_eval(tv, r * (double)(i % 1000) / 1000.0);
    sink = s;
    return N;
}

static struct scene zp;
static double zoneplate(void)
{
    double s = 0.0, u[2];
    for (long i = 0; i < N; i++) {
        u[0] = ((double)(i % 1920) + 0.37) / 1920.0;
        u[1] = ((double)((i / 1920) % 1080) + 0.61) / 1080.0;
        s += scene_eval(&zp, u);
    }
    sink = s;
    return N;
}

static struct film fm;
static double splat(void)
{
    double v = 0.5;
    for (long i = 0; i < N; i++)
        film_splat(&fm, (double)((i / 16) % 1920) + (double)(i % 16) / 16.0 + 0.03,
                   (double)(((i / 16) / 1920) % 1080) + 0.5, &v);
    return N;
}

/* The per-pixel tile path recon takes: 16 samples of one pixel at a time
 * (a 4 x 4 grid, jittered by a fixed offset), the two sums; per sample. */
static double splat_tile(void)
{
    double x[16], y[16], v[16];
    for (int k = 0; k < 16; k++)
        v[k] = 0.5;
    for (long p = 0; p < N / 16; p++) {
        int px = (int)(p % 1920), py = (int)((p / 1920) % 1080);
        for (int k = 0; k < 16; k++) {
            x[k] = px + (k % 4 + 0.37) / 4.0;
            y[k] = py + (k / 4 + 0.61) / 4.0;
        }
        film_splat_pixel(&fm, px, py, 16, x, y, v);
    }
    return N;
}

/* "median | spread" of 5 runs of f, in ns per operation, into one static
 * buffer (one call per printf). */
static const char *median_ns(double (*f)(void))
{
    static char out[48];
    double t[5];
    char sp[16];
    for (int rep = 0; rep < 5; rep++) {
        double t0 = cpu(), n = f(), t1 = cpu();
        t[rep] = (t1 - t0) / n * 1e9;
    }
    struct bench_timing s = bench_timing_of(t, 5);
    snprintf(out, sizeof out, "%.2f | %s", s.median, bench_spread_text(s, sp, sizeof sp));
    return out;
}

int main(void)
{
    printf("| operation | ns (CPU, median of 5) | spread |\n|---|---|---|\n");
    printf("| calibration: dependent multiply-add | %s |\n", median_ns(calibration));
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        use_filter(names[k]);
        printf("| %s, exact (double) | %s |\n", names[k], median_ns(eval_exact));
        if (smp_filter_table_create(cur, 1e-6, &tab) == SMP_OK) {
            tv = smp_filter_table_get_view(tab);
            printf("| %s, table 1e-6 (%zu cells, error %.2g) | %s |\n", names[k], tv->n, tv->max_error,
                   median_ns(eval_table));
            smp_filter_table_free(tab);
        }
    }
    char err[256];
    scene_create("zoneplate", 1920, 1080, &zp, err, sizeof err);
    printf("| zoneplate value | %s |\n", median_ns(zoneplate));
    use_filter("mitchell");
    if (smp_filter_table_create(cur, 1e-6, &tab) != SMP_OK || film_init(&fm, 1920, 1080, 1, cur, tab))
        abort();
    printf("| splat, mitchell r=2 table (16 pixels) | %s |\n", median_ns(splat));
    fm.robust = 0;
    printf("| splat in a pixel tile, mitchell r=2 table (as recon --sampler) | %s |\n", median_ns(splat_tile));
    film_free(&fm);
    smp_filter_table_free(tab);
    smp_filter_free(cur);
    return 0;
}
