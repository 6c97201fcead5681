/* 3-D: the jittered BCC lattice beside jitter, random, kronecker (shifted R_3)
 * and Owen-scrambled Sobol': integration RMSE of the integrands of
 * integrands.h and the L2 discrepancies (Warnock's L2-star and the
 * wrap-around one, the torus's), at N = 2 m^3 (where bcc is the exact
 * lattice) and at N = 10^k (bcc's stretched boxes).
 *
 *   bench_bcc [--full] [--tsv FILE]
 *
 * R = 32 seeds a point (128 with --full); the discrepancies are the root
 * mean square over the seeds.  Markdown on stdout. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench_util.h"
#include "integrands.h"

#define NINT (sizeof integrands / sizeof integrands[0])

int main(int argc, char **argv)
{
    int full;
    FILE *tsv;
    int status = bench_args(argc, argv, &full, &tsv);
    if (status)
        return status;
    const int R = full ? 128 : 32;
    static const uint64_t ns[] = { 16, 54, 128, 250, 432, 1000, 1024, 2000, 3456, 10000 };
    static const struct { const char *name; enum smp_scramble sc; } samp[] = {
        { "bcc", SMP_SCRAMBLE_NONE },      { "jitter", SMP_SCRAMBLE_NONE },
        { "random", SMP_SCRAMBLE_NONE },   { "kronecker", SMP_SCRAMBLE_SHIFT },
        { "sobol", SMP_SCRAMBLE_OWEN },
    };
    const unsigned d = 3;
    double *pts = malloc(10000 * 3 * sizeof *pts);
    if (!pts)
        return 1;
    if (tsv) fprintf(tsv, "sampler\tN\tmeasure\tvalue\n");
    printf("d = 3, R = %d seeds per entry; RMSE of each integrand's estimate, and the root mean\n"
           "square over the seeds of the L2-star (l2star) and wrap-around (wd) discrepancies.\n"
           "N = 2 m^3 (16, 54, 128, 250, 432, 1024, 3456) is bcc's exact lattice of period 1/m;\n"
           "the others are boxes a x b x L/2 stretched onto the cube.\n\n", R);
    printf("| N | sampler | l2star | wd |");
    for (size_t f = 0; f < NINT; f++) printf(" %s |", integrands[f].name);
    printf("\n|---|---|---|---|");
    for (size_t f = 0; f < NINT; f++) printf("---|");
    printf("\n");
    for (size_t k = 0; k < sizeof ns / sizeof *ns; k++) {
        uint64_t n = ns[k];
        if (!full && n > 3456)
            continue;
        for (size_t s = 0; s < sizeof samp / sizeof *samp; s++) {
            double err2[NINT] = { 0 }, l2 = 0, wd = 0;
            for (int r = 0; r < R; r++) {
                if (bench_make_set(samp[s].name, d, n, samp[s].sc, (uint64_t)r + 1, pts) < 0)
                    return 1;
                for (size_t f = 0; f < NINT; f++) {
                    double sum = 0;
                    for (uint64_t i = 0; i < n; i++)
                        sum += integrands[f].f(pts + i * d, d);
                    double e = sum / (double)n - integrands[f].exact(d);
                    err2[f] += e * e;
                }
                double sq;
                if (smp_l2_discrepancy(SMP_L2_STAR, pts, n, d, SMP_L2_AUTO, NULL, &sq, NULL) == SMP_OK)
                    l2 += sq;
                if (smp_l2_discrepancy(SMP_L2_WRAP, pts, n, d, SMP_L2_AUTO, NULL, &sq, NULL) == SMP_OK)
                    wd += sq;
            }
            printf("| %llu | %s%s | %.3g | %.3g |", (unsigned long long)n, samp[s].name,
                   samp[s].sc == SMP_SCRAMBLE_NONE ? "" : samp[s].sc == SMP_SCRAMBLE_OWEN ? " owen" : " shift",
                   sqrt(l2 / R), sqrt(wd / R));
            if (tsv) {
                fprintf(tsv, "%s\t%llu\tl2star\t%.6g\n", samp[s].name, (unsigned long long)n, sqrt(l2 / R));
                fprintf(tsv, "%s\t%llu\twd\t%.6g\n", samp[s].name, (unsigned long long)n, sqrt(wd / R));
            }
            for (size_t f = 0; f < NINT; f++) {
                printf(" %.3g |", sqrt(err2[f] / R));
                if (tsv)
                    fprintf(tsv, "%s\t%llu\t%s\t%.6g\n", samp[s].name, (unsigned long long)n,
                            integrands[f].name, sqrt(err2[f] / R));
            }
            printf("\n");
            fflush(stdout);
        }
    }
    free(pts);
    if (tsv) fclose(tsv);
    return 0;
}
