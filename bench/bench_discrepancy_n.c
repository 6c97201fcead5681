/* Discrepancy against N for every sampler of the registry, in 2-D: the
 * L2-star discrepancy (RMS over R randomizations) and the exact star
 * discrepancy (mean over R), N = 2^4 .. 2^14 (2^18 with --full), with the
 * fitted slopes.  Theory: random sets have E[D^2] = O(1/N) (slope -1/2);
 * low-discrepancy constructions O(log N / N) in 2-D (slope near -1, the log
 * factor pulling it up at small N); jittered sampling's L2-star is
 * O(N^-3/4) in 2-D (its RMS error for indicators of boxes).
 *
 *   bench_discrepancy_n [--full] [--tsv FILE]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_util.h"

#define MAXLOG 18

static double theory_slope(const char *name, enum smp_scramble sc)
{
    if (!strcmp(name, "random") || !strcmp(name, "nrooks"))
        return -0.5;
    if (!strcmp(name, "jitter"))
        return -0.75;
    if (!strcmp(name, "sobol") || !strcmp(name, "halton") || !strcmp(name, "hammersley") ||
        !strcmp(name, "pmj02") || !strcmp(name, "zerotwo"))
        return sc == SMP_SCRAMBLE_SHIFT ? NAN : -1.0;
    return NAN;
}

int main(int argc, char **argv)
{
    int full;
    FILE *tsv;
    int status = bench_args(argc, argv, &full, &tsv);
    if (status)
        return status;
    const int maxlog = full ? MAXLOG : 14, reps = full ? 32 : 8;
    const double budget = full ? 2.0 : 0.1;  /* seconds per set before stopping N */
    if (tsv) fprintf(tsv, "sampler\tscramble\tN\tR\tl2star\tstar\tseconds\n");
    double *pts = malloc(((size_t)1 << maxlog) * 2 * sizeof *pts);
    if (!pts) return 1;
    printf("2-D, N = 2^4 .. 2^%d, R = %d randomizations (1 for deterministic sets); slope of\n"
           "log D against log N over N >= 64, theory in brackets ('ok' within 0.2).\n\n", maxlog, reps);
    printf("| sampler | scramble | l2star at N = 2^%d | slope | star at N = 2^%d | slope |\n"
           "|---|---|---|---|---|---|\n", 10, 10);
    for (size_t k = 0; k < smp_sampler_list_count(); k++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(k);
        if (in->max_dims < 2) continue;
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(sc))) continue;
            int R = bench_is_randomized(in->name, 2, (enum smp_scramble)sc) ? reps : 1;
            double logn[MAXLOG + 1], l2[MAXLOG + 1], star[MAXLOG + 1], l2_10 = NAN, star_10 = NAN;
            int kmax = 0;
            for (int lg = 4; lg <= maxlog; lg++) {
                uint64_t n = (uint64_t)1 << lg;
                double s2 = 0, ss = 0, t = 0;
                int ok = 1;
                for (int r = 0; r < R && ok; r++) {
                    double dt = bench_make_set(in->name, 2, n, (enum smp_scramble)sc, (uint64_t)r + 1, pts);
                    double sq, st;
                    unsigned flags;
                    ok = dt >= 0 &&
                         smp_l2_discrepancy(SMP_L2_STAR, pts, n, 2, SMP_L2_AUTO, NULL, &sq, &flags) == SMP_OK &&
                         smp_star_discrepancy(pts, n, 2, NULL, &st) == SMP_OK;
                    s2 += sq;
                    ss += st;
                    t += dt;
                }
                if (!ok) break;
                logn[kmax] = log((double)n);
                l2[kmax] = sqrt(s2 / R);
                star[kmax] = ss / R;
                if (lg == 10) { l2_10 = l2[kmax]; star_10 = star[kmax]; }
                if (tsv)
                    fprintf(tsv, "%s\t%s\t%llu\t%d\t%.6g\t%.6g\t%.6g\n", in->name,
                            smp_scramble_name((enum smp_scramble)sc), (unsigned long long)n, R,
                            l2[kmax], star[kmax], t / R);
                kmax++;
                if (t / R > budget) break;
            }
            double th = theory_slope(in->name, (enum smp_scramble)sc);
            double s1 = bench_slope(logn, l2, kmax, 64), s2 = bench_slope(logn, star, kmax, 64);
            printf("| %s | %s | %.3g | %.2f", in->name, smp_scramble_name((enum smp_scramble)sc), l2_10, s1);
            if (!isnan(th)) printf(" [%.2f %s]", th, fabs(s1 - th) <= 0.2 ? "ok" : "differs");
            printf(" | %.3g | %.2f |\n", star_10, s2);
            fflush(stdout);
        }
    }
    free(pts);
    if (tsv) fclose(tsv);
    return 0;
}
