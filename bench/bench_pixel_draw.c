/* Draw cost per sample dimension, as a renderer draws: for every pixel of a
 * 16 x 16 tile and every sample index < SPP, dimensions 0 .. DIMS-1, timed
 * through smp_sampler_value (one global sequence, index = pixel * SPP +
 * sample) and, when the library has the pixel module, through
 * smp_pixel_sample for every back-end.  The OpenQMC peer
 * (bench/openqmc_peer) does the same loop in 4-D domains; bench_pixel_draw.sh
 * runs both.  Median of 7 runs and the spread; ns per dimension, as
 * tab-separated lines: name, ns, spread.  Process CPU time (the machine is
 * shared: the wall clock would count the others' time), as the peer.
 *   bench_pixel_draw [SPP DIMS]        (default 16 256) */
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"
#include "timing.h"

#define TILE 16u
#define RUNS 7

static volatile double sink;

static double time_sampler(const smp_sampler *s, unsigned spp, unsigned dims, unsigned max_dims)
{
    double t0 = bench_cpu(), acc = 0.0;
    for (unsigned p = 0; p < TILE * TILE; p++)
        for (unsigned i = 0; i < spp; i++)
            for (unsigned j = 0; j < dims; j++)
                acc += smp_sampler_value(s, (uint64_t)p * spp + i, j % max_dims);
    sink = acc;
    return bench_cpu() - t0;
}

static void row(const char *name, double *t, unsigned spp, unsigned dims)
{
    struct bench_timing b = bench_timing_of(t, RUNS);
    double per = 1e9 / ((double)TILE * TILE * spp * dims);
    char sp[16];
    printf("%s\t%.2f\t%s\n", name, b.median * per, bench_spread_text(b, sp, sizeof sp));
}

static void bench_sequence(const char *label, const char *name, enum smp_scramble sc,
                           unsigned spp, unsigned dims)
{
    struct smp_params p;
    smp_params_default(&p);
    const struct smp_sampler_info *in = smp_sampler_find(name);
    unsigned max_dims = in && in->max_dims < dims ? in->max_dims : dims;
    p.dims = max_dims;
    p.scramble = sc;
    p.seed = 7;
    smp_sampler *s;
    if (smp_sampler_create(name, &p, &s) != SMP_OK) {
        printf("%s\tn/a\t-\n", label);
        return;
    }
    double t[RUNS];
    time_sampler(s, spp, dims, max_dims);   /* warm-up */
    for (int r = 0; r < RUNS; r++)
        t[r] = time_sampler(s, spp, dims, max_dims);
    row(label, t, spp, dims);
    smp_sampler_free(s);
}

#if defined(__has_include)
#if __has_include("sampling/pixel.h")
#define HAVE_PIXEL 1
#endif
#endif

#ifdef HAVE_PIXEL
static double time_pixel(const smp_pixel_sampler *s, unsigned spp, unsigned dims, unsigned max_dims)
{
    double t0 = bench_cpu(), acc = 0.0;
    for (uint32_t y = 0; y < TILE; y++)
        for (uint32_t x = 0; x < TILE; x++)
            for (unsigned i = 0; i < spp; i++)
                for (unsigned j = 0; j < dims; j++)
                    acc += smp_pixel_sample(s, x, y, i, j % max_dims);
    sink = acc;
    return bench_cpu() - t0;
}

/* Every pixel back-end: smp_pixel_sample(s, x, y, i, dim); a back-end that
 * takes fewer dimensions (lattice: 128) is made with 128 and drawn mod 128. */
static void bench_pixel(unsigned spp, unsigned dims)
{
    for (size_t k = 0; k < smp_pixel_list_count(); k++) {
        const struct smp_pixel_info *in = smp_pixel_list_at(k);
        struct smp_pixel_params p;
        smp_pixel_params_default(&p);
        p.width = p.height = TILE;
        p.spp = spp;
        p.dims = dims;
        p.seed = 7;
        char label[64];
        snprintf(label, sizeof label, "pixel %s", in->name);
        smp_pixel_sampler *s;
        if (smp_pixel_sampler_create(in->name, &p, &s) != SMP_OK && dims > 128) {
            p.dims = 128;
            snprintf(label, sizeof label, "pixel %s (128 dims, mod 128)", in->name);
            if (smp_pixel_sampler_create(in->name, &p, &s) != SMP_OK)
                s = NULL;
        }
        if (!s) {
            printf("%s\tn/a\t-\n", label);
            continue;
        }
        double t[RUNS];
        time_pixel(s, spp, dims, p.dims);
        for (int r = 0; r < RUNS; r++)
            t[r] = time_pixel(s, spp, dims, p.dims);
        row(label, t, spp, dims);
        smp_pixel_sampler_free(s);
    }
}
#endif

int main(int argc, char **argv)
{
    unsigned spp = argc > 1 ? (unsigned)atoi(argv[1]) : 16;
    unsigned dims = argc > 2 ? (unsigned)atoi(argv[2]) : 256;
    if (spp == 0 || dims == 0) {
        fprintf(stderr, "usage: bench_pixel_draw [SPP DIMS]\n");
        return 2;
    }
    printf("draw (ours)\tns/dim\tspread\n");
    bench_sequence("value sobol owen", "sobol", SMP_SCRAMBLE_OWEN, spp, dims);
    bench_sequence("value sobol fastowen", "sobol", SMP_SCRAMBLE_FASTOWEN, spp, dims);
    bench_sequence("value pmj02", "pmj02", SMP_SCRAMBLE_NONE, spp, dims);
    bench_sequence("value lattice shift", "lattice", SMP_SCRAMBLE_SHIFT, spp, dims);
#ifdef HAVE_PIXEL
    bench_pixel(spp, dims);
#else
    /* PIXEL DRAWS GO HERE: this library has no pixel module (lib/pixel,
     * smp_pixel_sample) yet; bench_pixel() above compiles in once it has. */
    printf("pixel: no pixel module in this build\t-\t-\n");
#endif
    return 0;
}
