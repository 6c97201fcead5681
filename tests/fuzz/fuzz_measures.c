/* Fuzzes the measures themselves (tests/test_fuzz_measures.c is the
 * deterministic sweep run by make test): the input is a tiny point set, one
 * byte for n (1..8), one for d (1..64), then a byte per coordinate picking
 * a boundary value (0, 1 - 2^-53, an exact dyadic) or, with the next seven
 * bytes, a double in [0, 1).  Every measure must return in its documented
 * range, the star bounds must bracket the exact value where it finished,
 * and the star searches stop after a few progress reports (no input may
 * take long). */
#include <math.h>

#include <stdint.h>
#include <stdlib.h>

#include "sampling.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int stop_after(void *ctx, double fraction)
{
    unsigned *calls = ctx;
    if (!(fraction >= 0 && fraction <= 1))
        abort();
    return ++*calls >= 4;
}

static void check(int ok)
{
    if (!ok)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const double edge[] = {0.0, 0x1.fffffffffffffp-1, 0.5, 0.25, 0.75, 0x1p-53, 0.375};
    static double x[8 * 64];
    if (size < 2)
        return 0;
    size_t n = 1 + data[0] % 8, pos = 2;
    unsigned d = 1 + data[1] % 64;
    for (size_t i = 0; i < n * d; i++) {
        uint8_t b = pos < size ? data[pos++] : 0;
        if (b < 0xf0) {
            x[i] = edge[b % (sizeof edge / sizeof edge[0])];
            continue;
        }
        uint64_t u = 0;
        for (int k = 0; k < 7; k++)
            u = u << 8 | (pos < size ? data[pos++] : 0);
        x[i] = (double)(u >> 3) * 0x1p-53;
    }
    unsigned calls = 0;
    struct smp_progress pr = {stop_after, &calls};
    double v = -1, lo, up;
    int rc = smp_star_discrepancy(x, n, d, &pr, &v), exact = rc == SMP_OK;
    check((rc == SMP_OK || rc == SMP_ERANGE) && v >= 0 && v <= 1);
    calls = 0;
    rc = smp_star_bounds(x, n, d, 0.25, 30, 1, &pr, &lo, &up);
    check(rc == SMP_OK || rc == SMP_ERANGE);
    check(0 <= lo && lo <= up && up <= 1);
    if (exact)
        check(lo <= v + 1e-15 && v <= up);
    for (int kind = 0; kind < SMP_L2_KIND_COUNT; kind++) {
        double sq;
        unsigned flags;
        check(smp_l2_discrepancy((enum smp_l2_kind)kind, x, n, d, SMP_L2_AUTO, NULL, &sq, &flags) ==
              SMP_OK);
        check(sq >= 0 && isfinite(sq));
    }
    if (d <= 2) {
        check(smp_extreme_discrepancy(x, n, d, &v) == SMP_OK);
        check(v >= 0 && v <= 1);
    }
    if (n >= 2) {
        double mn, mean;
        check(smp_nn_stats(x, n, d, 1, &mn, &mean) == SMP_OK);
        check(mn >= 0 && mn <= mean && mean <= sqrt((double)d));
    }
    return 0;
}
