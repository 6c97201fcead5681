/* bench_strat: time one sampler of smp_stratified(3) on one core.
 * usage: bench_strat SAMPLER N [RADIUS [TORUS]]
 * Creates the sampler (whole sets generate here) and fills every point
 * once; prints "SAMPLER N placed wall-seconds cpu-seconds points/s(cpu)".  With RADIUS, N is only
 * an upper bound: a whole set stops when the square is full (SMP_EFULL is
 * then expected and reported as the number placed). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sampling.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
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
    if (rc != SMP_OK && rc != SMP_EFULL) {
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
