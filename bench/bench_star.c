/* The exact star discrepancy's run time against N and d, and the bounds.
 * Usage: bench_star LIMIT D N...   One markdown row per (set, N):
 * scrambled Sobol' (Owen, seed 7) and random points (seed 7), the exact
 * value or "stopped" at LIMIT seconds, the time (the median of 3 runs where
 * three fit in LIMIT, with their spread), and star_cost_seconds()'s prediction
 * (discrep's model, tools/common/star_cost.c). */
#include "bench_util.h"
#include "common/star_cost.h"

struct limit { double start, seconds; };

static int past_limit(void *ctx, double fraction)
{
    (void)fraction;
    const struct limit *l = ctx;
    return bench_wall() - l->start > l->seconds;
}

static void row(const char *name, enum smp_scramble sc, unsigned d, size_t n, double seconds)
{
    double *x = malloc(n * d * sizeof *x), v = 0;
    if (!x || bench_make_set(name, d, n, sc, 7, x) < 0) {
        printf("| %u | %s | %zu | -- | sampler refused |\n", d, name, n);
        free(x);
        return;
    }
    struct limit l = {bench_wall(), seconds};
    struct smp_progress p = {past_limit, &l};
    int rc = smp_star_discrepancy(x, n, d, &p, &v);
    double t[3] = {bench_wall() - l.start};
    /* Two more runs, and the median, where three fit in the limit. */
    int runs = 1;
    for (; rc == SMP_OK && runs < 3 && 3 * t[0] < seconds; runs++) {
        double t0 = bench_wall();
        smp_star_discrepancy(x, n, d, NULL, &v);
        t[runs] = bench_wall() - t0;
    }
    struct bench_timing tm = bench_timing_of(t, runs);
    char sp[16];
    if (rc == SMP_OK)
        printf("| %u | %s | %zu | %.6g | %.3f | %s | %.3g |\n", d, name, n, v, tm.median,
               runs > 1 ? bench_spread_text(tm, sp, sizeof sp) : "(1 run)", star_cost_seconds(n, d));
    else
        printf("| %u | %s | %zu | stopped (>= %.6g) | > %.0f | | %.3g |\n", d, name, n, v, seconds,
               star_cost_seconds(n, d));
    fflush(stdout);
    free(x);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: bench_star LIMIT D N...\n");
        return 2;
    }
    double limit = atof(argv[1]);
    unsigned d = (unsigned)atoi(argv[2]);
    for (int a = 3; a < argc; a++)
        row("sobol", SMP_SCRAMBLE_OWEN, d, (size_t)atol(argv[a]), limit);
    for (int a = 3; a < argc; a++)
        row("random", SMP_SCRAMBLE_NONE, d, (size_t)atol(argv[a]), limit);
    return 0;
}
