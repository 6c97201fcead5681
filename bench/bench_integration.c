/* Integration error against N and against time, for every sampler and
 * randomization of the registry: the convergence benchmark of `make bench`.
 *
 *   bench_integration [--full] [--tsv FILE]
 *
 * For d = 2, 4, 8 and N = 2^2 .. 2^12 (2^20 with --full): R independent
 * randomizations (seeds 1..R; R = 1 for deterministic constructions) of each
 * sampler, each integrand's estimate against its exact integral; RMSE, the
 * median time to make one point set, and the least-squares slope of
 * log RMSE against log N, set beside the theory where the theory is clear.
 * N stops growing for a sampler once one point set takes longer than the
 * set budget, or the R sets and their integrands together take longer than
 * the step budget (--full: 2 s and 4 s, so that the whole sweep takes
 * minutes, not hours: a step doubles with N).
 * Markdown on stdout; every measurement as TSV in FILE for the plots. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench_util.h"
#include "integrands.h"

#define NINT (sizeof integrands / sizeof integrands[0])
#define MAXLOG 20

/* The slope the theory gives for RMSE against N, or NAN where it is not clear.
 * Random and Latin hypercube: N^-1/2.  Jittered: N^-(1/2 + 1/d) for smooth
 * integrands (Mitchell 1996; Owen's stratification results), N^-(1/2 + 1/(2d))
 * for discontinuous ones.  Owen-scrambled (t,s)-sequences: N^-3/2 (up to log
 * factors) for smooth integrands (Owen 1997), N^-(1/2 + 1/(2d)) for indicators
 * of smooth regions (He and Owen 2014 bound, for d = 2 that is 3/4). */
static double theory_slope(const char *name, enum smp_scramble sc, unsigned d, int smooth)
{
    if (!strcmp(name, "random") || !strcmp(name, "nrooks"))
        return -0.5;
    if (!strcmp(name, "jitter"))
        return d == 2 ? (smooth ? -1.0 : -0.75) : NAN;
    /* pmj02 is an Owen-scrambled (0,2)-sequence by construction */
    int owen = sc == SMP_SCRAMBLE_OWEN || sc == SMP_SCRAMBLE_FASTOWEN || !strcmp(name, "pmj02");
    if ((!strcmp(name, "sobol") || !strcmp(name, "zerotwo") || !strcmp(name, "pmj02")) && owen && d == 2)
        return smooth ? -1.5 : -0.75;
    return NAN;
}

int main(int argc, char **argv)
{
    int full;
    FILE *tsv;
    int status = bench_args(argc, argv, &full, &tsv);
    if (status)
        return status;
    const int maxlog = full ? MAXLOG : 12, reps = full ? 32 : 16;
    const double set_budget = full ? 2.0 : 0.05;  /* seconds per set before stopping N */
    const double step_budget = full ? 4.0 : 1.0;  /* seconds per N (R sets, every integrand) */
    static const unsigned dims[] = {2, 4, 8};
    if (tsv) fprintf(tsv, "d\tsampler\tscramble\tintegrand\tN\tR\tseconds\trmse\n");
    double *pts = malloc(((size_t)1 << maxlog) * 8 * sizeof *pts);
    if (!pts) return 1;

    printf("RMSE slope against N (N = 16 .. 2^%d, or less where a step outgrows its budget: the\n"
           "largest N column; R = %d randomizations; theory in brackets, 'ok' within 0.25)\n\n",
           maxlog, reps);
    printf("| d | sampler | scramble | largest N | s/set at largest N (median of max(R, 3) runs) | spread |");
    for (size_t f = 0; f < NINT; f++) printf(" %s |", integrands[f].name);
    printf("\n|---|---|---|---|---|---|");
    for (size_t f = 0; f < NINT; f++) printf("---|");
    printf("\n");
    for (size_t di = 0; di < sizeof dims / sizeof *dims; di++) {
        unsigned d = dims[di];
        for (size_t k = 0; k < smp_sampler_list_count(); k++) {
            const struct smp_sampler_info *in = smp_sampler_list_at(k);
            if (in->max_dims < d) continue;
            for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
                if (!(in->scrambles & SMP_SCRAMBLE_BIT(sc))) continue;
                if (bench_make_set(in->name, d, 4, (enum smp_scramble)sc, 1, pts) < 0) continue;
                int R = bench_is_randomized(in->name, d, (enum smp_scramble)sc) ? reps : 1;
                double logn[MAXLOG + 1], rmse[NINT][MAXLOG + 1], last_t = 0;
                struct bench_timing last = { 0, 0, 0, 0 };
                int kmax = 0;
                for (int lg = 2; lg <= maxlog; lg++) {
                    uint64_t n = (uint64_t)1 << lg;
                    double err2[NINT] = {0}, times[64], step = bench_wall();
                    int ok = 1;
                    for (int r = 0; r < R && ok; r++) {
                        times[r] = bench_make_set(in->name, d, n, (enum smp_scramble)sc, (uint64_t)r + 1, pts);
                        if (times[r] < 0) { ok = 0; break; }
                        for (size_t f = 0; f < NINT; f++) {
                            double s = 0, c = 0;  /* Kahan-Babuska sum of f */
                            for (uint64_t i = 0; i < n; i++) {
                                double v = integrands[f].f(pts + i * d, d), t = s + v;
                                c += fabs(s) >= fabs(v) ? (s - t) + v : (v - t) + s;
                                s = t;
                            }
                            double e = (s + c) / (double)n - integrands[f].exact(d);
                            err2[f] += e * e;
                        }
                    }
                    if (!ok) break;
                    /* A deterministic set is timed twice more: every time is a median. */
                    int runs = R;
                    for (; runs < 3; runs++)
                        times[runs] = bench_make_set(in->name, d, n, (enum smp_scramble)sc, 1, pts);
                    last = bench_timing_of(times, runs);
                    last_t = last.median;
                    logn[kmax] = log((double)n);
                    for (size_t f = 0; f < NINT; f++) {
                        rmse[f][kmax] = sqrt(err2[f] / R);
                        if (tsv)
                            fprintf(tsv, "%u\t%s\t%s\t%s\t%llu\t%d\t%.6g\t%.6g\n", d, in->name,
                                    smp_scramble_name((enum smp_scramble)sc), integrands[f].name,
                                    (unsigned long long)n, R, last_t, rmse[f][kmax]);
                    }
                    kmax++;
                    if (last_t > set_budget || bench_wall() - step > step_budget) break;
                }
                char spread[16];
                printf("| %u | %s | %s | 2^%d | %.3g | %s |", d, in->name,
                       smp_scramble_name((enum smp_scramble)sc), kmax + 1, last_t,
                       bench_spread_text(last, spread, sizeof spread));
                for (size_t f = 0; f < NINT; f++) {
                    double sl = bench_slope(logn, rmse[f], kmax, 16);
                    double th = theory_slope(in->name, (enum smp_scramble)sc, d, integrands[f].smooth);
                    if (isnan(th)) printf(" %.2f |", sl);
                    else printf(" %.2f [%.2f %s] |", sl, th, fabs(sl - th) <= 0.25 ? "ok" : "differs");
                }
                printf("\n");
                fflush(stdout);
            }
        }
    }
    printf("\nHow to read it: the slope is fitted over N >= 16; the theory is the asymptotic rate\n"
           "of the RMSE, given where it is clear (random and Latin hypercube N^-1/2; jittered\n"
           "N^-1 smooth and N^-3/4 discontinuous in 2-D; Owen-scrambled (0,2)-sequences N^-3/2\n"
           "smooth and at most N^-3/4 for indicators in 2-D).  A 'differs' has one of three\n"
           "causes: log factors that keep scrambled nets short of N^-3/2 at small N (the slope\n"
           "steepens with FULL=1); a discontinuous integrand whose boundary happens to align\n"
           "with the strata (the N^-3/4 is a bound, faster is possible); or a deterministic\n"
           "construction (R = 1), whose error is not an RMSE and oscillates with N.\n");
    free(pts);
    if (tsv) fclose(tsv);
    return 0;
}
