/* Library batch generation speed of the sequences, in ns per coordinate:
 * smp_sampler_fill over consecutive indices (the fast path) and
 * smp_sampler_value (random access).  Best of several runs; not a test.
 *
 *   bench_sequences [sampler scramble dims n [value]] ...
 * With no arguments it runs the standard table printed by bench_sequences.sh. */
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

static volatile double sink;

/* ns per coordinate, best of `runs` passes over n points. */
static double time_one(const char *name, const char *scramble, unsigned dims, uint64_t n,
                       int random_access)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.n = n;
    p.seed = 12345;
    p.scramble = (enum smp_scramble)smp_scramble_from_name(scramble);
    smp_sampler *s;
    if (smp_sampler_create(name, &p, &s) != SMP_OK)
        return -1.0;
    double *buf = malloc((size_t)n * dims * sizeof *buf), best = 1e30;
    for (int run = 0; run < 5; run++) {
        double t0 = now();
        if (random_access) {
            double acc = 0;
            for (uint64_t i = 0; i < n; i++)
                for (unsigned j = 0; j < dims; j++)
                    acc += smp_sampler_value(s, i, j);
            sink = acc;
        } else {
            smp_sampler_fill(s, 0, n, buf);
            sink = buf[n * dims - 1];
        }
        double t = now() - t0;
        best = t < best ? t : best;
    }
    free(buf);
    smp_sampler_free(s);
    return best * 1e9 / ((double)n * dims);
}

static void row(const char *name, const char *scramble, unsigned dims, uint64_t n, int ra)
{
    double ns = time_one(name, scramble, dims, n, ra);
    printf("%-12s %-9s %5u %9llu %-6s %9.2f\n", name, scramble, dims, (unsigned long long)n,
           ra ? "value" : "fill", ns);
}

int main(int argc, char **argv)
{
    printf("%-12s %-9s %5s %9s %-6s %9s\n", "sampler", "scramble", "dims", "n", "path", "ns/coord");
    if (argc > 1) {
        for (int a = 1; a + 3 < argc; a += 4) {
            int ra = a + 4 < argc && strcmp(argv[a + 4], "value") == 0;
            row(argv[a], argv[a + 1], (unsigned)atoi(argv[a + 2]), strtoull(argv[a + 3], NULL, 10), ra);
            a += ra;
        }
        return 0;
    }
    static const char *const sobol_scr[] = { "none", "xor", "shift", "owen", "fastowen" };
    for (int k = 0; k < 5; k++)
        row("sobol", sobol_scr[k], 2, 1 << 16, 0);
    row("sobol", "owen", 2, 1 << 12, 0);
    row("sobol", "owen", 2, 1 << 17, 0);
    row("sobol", "owen", 2, 1 << 20, 0);
    row("sobol", "fastowen", 2, 1 << 20, 0);
    row("sobol", "owen", 2, 1 << 24, 0);
    row("sobol", "fastowen", 2, 1 << 24, 0);
    row("sobol", "owen", 16, 1 << 16, 0);
    row("sobol", "fastowen", 16, 1 << 16, 0);
    row("sobol", "owen", 2, 1 << 16, 1);
    row("zerotwo", "fastowen", 4, 1 << 16, 0);
    static const char *const halton_scr[] = { "none", "xor", "shift" };
    for (int k = 0; k < 3; k++)
        row("halton", halton_scr[k], 2, 1 << 16, 0);
    row("halton", "xor", 2, 1 << 20, 0);
    row("halton", "xor", 10, 1 << 16, 0);
    row("halton", "xor", 100, 1 << 14, 0);
    row("halton", "xor", 1000, 1 << 10, 0);
    row("halton", "xor", 2, 1 << 16, 1);
    row("halton", "owen", 2, 1 << 12, 0);
    row("halton-zaremba", "none", 2, 1 << 16, 0);
    row("hammersley", "xor", 2, 1 << 16, 0);
    return 0;
}
