/* Library batch generation speed of the sequences, in ns per coordinate:
 * smp_sampler_fill over consecutive indices (the fast path) and
 * smp_sampler_value (random access).  The median of 7 runs and their spread
 * (bench/timing.h), and the least CPU time of the 7 (the process's, not the
 * wall clock: on a shared machine, the fairest figure for a comparison);
 * not a test.
 *
 *   bench_sequences [sampler scramble dims n [value]] ...
 * With no arguments it runs the standard table printed by bench_sequences.sh,
 * then the pure smp_radical_inverse beside a pbrt-style digit loop.
 *   bench_sequences radical      that second table alone */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "timing.h"

#define RUNS 7

static volatile double sink;

/* ns per coordinate over RUNS passes over n points: median and spread of
 * the wall clock, *cpu_min the least CPU time; runs = 0 if the sampler
 * refused. */
static struct bench_timing time_one(const char *name, const char *scramble, unsigned dims, uint64_t n,
                       int random_access, double *cpu_min)
{
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.n = n;
    p.seed = 12345;
    p.scramble = (enum smp_scramble)smp_scramble_from_name(scramble);
    smp_sampler *s;
    struct bench_timing none = { 0, 0, 0, 0 };
    if (smp_sampler_create(name, &p, &s) != SMP_OK)
        return none;
    double *buf = malloc((size_t)n * dims * sizeof *buf), t[RUNS], c[RUNS];
    /* Run -1 warms up (first touch of buf, caches) and is not counted. */
    for (int run = -1; run < RUNS; run++) {
        double t0 = bench_wall(), c0 = bench_cpu();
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
        if (run >= 0) {
            t[run] = (bench_wall() - t0) * 1e9 / ((double)n * dims);
            c[run] = (bench_cpu() - c0) * 1e9 / ((double)n * dims);
        }
    }
    free(buf);
    smp_sampler_free(s);
    *cpu_min = bench_timing_of(c, RUNS).min;
    return bench_timing_of(t, RUNS);
}

static void row(const char *name, const char *scramble, unsigned dims, uint64_t n, int ra)
{
    double cpu_min = -1.0;
    struct bench_timing ns = time_one(name, scramble, dims, n, ra, &cpu_min);
    char sp[16];
    printf("%-12s %-9s %5u %9llu %-6s %9.2f %7s %8.2f\n", name, scramble, dims, (unsigned long long)n,
           ra ? "value" : "fill", ns.runs ? ns.median : -1.0, bench_spread_text(ns, sp, sizeof sp),
           ns.runs ? cpu_min : -1.0);
}

/* The peer: pbrt-v4's RadicalInverse (sampling/lowdiscrepancy.h) in
 * double, written out here: one 64-bit division a digit, the reversed digits
 * in a uint64 times the product of the 1/b (which rounds once a digit, and
 * whose uint64 overflows past b^D > 2^64: the peer is timed, not trusted). */
__attribute__((noinline)) static double pbrt_radical_inverse(unsigned base, uint64_t a)
{
    double inv_base = 1.0 / base, inv_base_m = 1;
    uint64_t reversed = 0;
    while (a) {
        uint64_t next = a / base;
        uint64_t digit = a - next * base;
        reversed = reversed * base + digit;
        inv_base_m *= inv_base;
        a = next;
    }
    double v = (double)reversed * inv_base_m;
    return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
}

enum { RI_CALLS = 1 << 20 };

/* ns per call over RI_CALLS indices: consecutive from 0 (small) or a
 * 64-bit LCG's words (large, almost all beyond b^J: the tail path). */
static struct bench_timing time_ri(double (*f)(unsigned, uint64_t), unsigned base, int large)
{
    double t[RUNS];
    /* read through a volatile: no call is specialised for a constant base */
    volatile unsigned vbase = base;
    for (int run = -1; run < RUNS; run++) {
        uint64_t x = 0x853c49e6748fea9bu;
        double acc = 0, t0 = bench_wall();
        for (uint64_t k = 0; k < RI_CALLS; k++) {
            uint64_t i = k;
            if (large)
                i = x = x * 6364136223846793005u + 1442695040888963407u;
            acc += f(vbase, i);
        }
        sink = acc;
        if (run >= 0)
            t[run] = (bench_wall() - t0) * 1e9 / RI_CALLS;
    }
    return bench_timing_of(t, RUNS);
}

static void radical_table(void)
{
    printf("\n## smp_radical_inverse (pure call) against a pbrt-style loop, ns per call, median of %d\n",
           RUNS);
    printf("%-5s %-22s %9s %7s %9s %7s %7s\n", "base", "indices", "lib ns", "spread", "pbrt ns",
           "spread", "ratio");
    static const unsigned bases[] = { 2, 3, 1021 };
    for (int large = 0; large < 2; large++)
        for (int k = 0; k < 3; k++) {
            struct bench_timing a = time_ri(smp_radical_inverse, bases[k], large);
            struct bench_timing b = time_ri(pbrt_radical_inverse, bases[k], large);
            char sa[16], sb[16];
            printf("%-5u %-22s %9.2f %7s %9.2f %7s %6.1fx\n", bases[k],
                   large ? "64-bit LCG words" : "0 .. 2^20-1", a.median,
                   bench_spread_text(a, sa, sizeof sa), b.median, bench_spread_text(b, sb, sizeof sb),
                   b.median / a.median);
        }
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "radical") == 0) {
        radical_table();
        return 0;
    }
    printf("%-12s %-9s %5s %9s %-6s %9s %7s %8s\n", "sampler", "scramble", "dims", "n", "path", "ns/coord",
           "spread", "cpu min");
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
    radical_table();
    return 0;
}
