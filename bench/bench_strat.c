/* bench_strat: time one sampler of smp_stratified(3) on one core.
 * usage: bench_strat SAMPLER N [RADIUS [TORUS]]
 *        bench_strat mitchell-literal N   (the baseline below, k = 10)
 * Creates the sampler (whole sets generate here) and fills every point
 * once; prints "SAMPLER N placed wall-seconds cpu-seconds points/s(cpu)".  With RADIUS, N is only
 * an upper bound: a whole set stops when the square is full (SMP_EFULL,
 * no set: then timed again with n = 0, as many as fit -- the same points --
 * and reported as the number placed). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sampling.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The baseline: Mitchell's algorithm as usually written (PBRT 7.5 and
 * its references): k i candidates for point i, each one's nearest point
 * searched in a uniform grid of about one point per cell, rings outwards. */
struct grid {
    int64_t g;
    int32_t *head, *next;
    double *xy;
};

static double wrap(double d)
{
    d = d < 0 ? -d : d;
    return d > 0.5 ? 1 - d : d;
}

/* Squared toroidal distance from (x, y) to the nearest point placed. */
static double grid_nearest(const struct grid *gr, double x, double y)
{
    int64_t g = gr->g, cx = (int64_t)(x * g), cy = (int64_t)(y * g);
    double d2 = 4;
    for (int64_t ring = 0; ring <= g; ring++) {
        double lo = (double)(ring - 1) / (double)g;
        if (ring > 1 && lo * lo >= d2)
            break;
        for (int64_t dy = -ring; dy <= ring; dy++)
            for (int64_t dx = -ring; dx <= ring; dx += (dy == -ring || dy == ring || !ring) ? 1 : 2 * ring) {
                int64_t ux = ((cx + dx) % g + g) % g, uy = ((cy + dy) % g + g) % g;
                for (int32_t j = gr->head[uy * g + ux]; j >= 0; j = gr->next[j]) {
                    double ex = wrap(gr->xy[2 * j] - x), ey = wrap(gr->xy[2 * j + 1] - y);
                    d2 = ex * ex + ey * ey < d2 ? ex * ex + ey * ey : d2;
                }
            }
    }
    return d2;
}

/* N points, k i candidates for the i-th; returns the last point's x, to
 * keep the work observable. */
static double literal_mitchell(uint64_t n, uint64_t k)
{
    uint64_t state = 1;
    struct grid gr = { 1, NULL, malloc(n * sizeof(int32_t)), malloc(2 * n * sizeof(double)) };
    while ((gr.g + 1) * (gr.g + 1) <= (int64_t)n)
        gr.g++;
    gr.head = malloc((size_t)(gr.g * gr.g) * sizeof *gr.head);
    for (int64_t c = 0; c < gr.g * gr.g; c++)
        gr.head[c] = -1;
    for (uint64_t i = 0; i < n; i++) {
        double best = -1, bx = 0, by = 0;
        for (uint64_t c = 0; c < (i ? k * i : 1); c++) {
            state = state * 6364136223846793005u + 1442695040888963407u;
            double x = (double)(state >> 40) * 0x1p-24;
            state = state * 6364136223846793005u + 1442695040888963407u;
            double y = (double)(state >> 40) * 0x1p-24, d2 = i ? grid_nearest(&gr, x, y) : 4;
            if (d2 > best) {
                best = d2;
                bx = x;
                by = y;
            }
        }
        gr.xy[2 * i] = bx;
        gr.xy[2 * i + 1] = by;
        int64_t c = (int64_t)(by * gr.g) * gr.g + (int64_t)(bx * gr.g);
        gr.next[i] = gr.head[c];
        gr.head[c] = (int32_t)i;
    }
    double last = gr.xy[2 * n - 2];
    free(gr.head);
    free(gr.next);
    free(gr.xy);
    return last;
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "mitchell-literal") == 0) {
        uint64_t n = strtoull(argv[2], NULL, 10);
        double t0 = now();
        clock_t c0 = clock();
        double last = literal_mitchell(n, 10);
        double t = now() - t0, cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
        printf("%s %llu %llu %.4f %.4f %.4g%s\n", argv[1], (unsigned long long)n,
               (unsigned long long)n, t, cpu, (double)n / cpu, last < 0 ? "!" : "");
        return 0;
    }
    if (argc < 3) {
        fputs("usage: bench_strat SAMPLER N [RADIUS [TORUS]]\n", stderr);
        return 2;
    }
    struct smp_params p;
    smp_params_default(&p);
    p.n = strtoull(argv[2], NULL, 10);
    p.radius = argc > 3 ? strtod(argv[3], NULL) : 0;
    p.torus = argc > 4 ? atoi(argv[4]) : 0;
    enum { CHUNK = 1 << 16 };
    double *buf = malloc(CHUNK * 2 * sizeof *buf), sum = 0, t0 = now();
    clock_t c0 = clock();
    smp_sampler *s;
    int rc = smp_sampler_create(argv[1], &p, &s);
    if (rc == SMP_EFULL && p.radius > 0) {
        struct smp_params all = p;
        all.n = 0;
        t0 = now();
        c0 = clock();
        rc = smp_sampler_create(argv[1], &all, &s);
    }
    if (rc != SMP_OK) {
        fprintf(stderr, "bench_strat: %s: %s\n", argv[1], smp_strerror(rc));
        return 1;
    }
    uint64_t count = smp_sampler_count(s);
    if (count > p.n)
        count = p.n;
    for (uint64_t i = 0; i < count; i += CHUNK) {
        uint64_t c = count - i < CHUNK ? count - i : CHUNK;
        smp_sampler_fill(s, i, c, buf);
        sum += buf[0];                      /* keep the work observable */
    }
    double t = now() - t0, cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    printf("%s %llu %llu %.4f %.4f %.4g%s\n", argv[1], (unsigned long long)p.n,
           (unsigned long long)count, t, cpu, (double)count / cpu, sum < 0 ? "!" : "");
    smp_sampler_free(s);
    free(buf);
    return 0;
}
