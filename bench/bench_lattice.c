/* Quality of the library's embedded lattice vector (lib/sequence/lattice.h,
 * our fast CBC) against a published one, Kuo's lattice-33002-1024-1048576
 * (bench/data, from qmcpy): the weighted P_2 (smp_lattice_p2, direct sum)
 * at n = 2^m for two weight sequences, and the RMS integration error over
 * 16 random shifts (and shift + baker's transform) on bench/integrands.h.
 * Both are lattices in n = 2^m points: the order does not enter.
 *   bench_lattice KUO_VECTOR_FILE [--full]     (markdown on stdout) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"
#include "sequence/lattice.h"
#include "integrands.h"

#define DMAX SMPI_LATTICE_MAX_DIMS
#define SHIFTS 16

static int read_vector(const char *path, uint32_t *z)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[256];
    unsigned k = 0;
    while (k < DMAX && fgets(line, sizeof line, f))
        if (line[0] != '#')
            z[k++] = (uint32_t)strtoul(line, NULL, 10);
    fclose(f);
    return k == DMAX;
}

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* RMS relative error of the rule {k z / n + u} (baker: then the tent) over SHIFTS
 * shifts u, for integrand f in d dimensions. */
static double rms_error(const struct integrand *f, unsigned d, unsigned m, const uint32_t *z, int baker)
{
    uint64_t n = UINT64_C(1) << m, seed = 12345;
    double x[DMAX], exact = f->exact(d), se = 0.0;
    for (int r = 0; r < SHIFTS; r++) {
        double u[DMAX];
        for (unsigned j = 0; j < d; j++)
            u[j] = (double)(splitmix(&seed) >> 11) * 0x1p-53;
        double sum = 0.0;
        for (uint64_t k = 0; k < n; k++) {
            for (unsigned j = 0; j < d; j++) {
                double v = (double)((k * z[j]) & (n - 1)) / (double)n + u[j];
                v -= v >= 1.0 ? 1.0 : 0.0;
                x[j] = baker ? 1.0 - fabs(2.0 * v - 1.0) : v;
            }
            sum += f->f(x, d);
        }
        double e = (sum / (double)n - exact) / fabs(exact);
        se += e * e;
    }
    return sqrt(se / SHIFTS);
}

int main(int argc, char **argv)
{
    uint32_t kuo[DMAX], ours[DMAX];
    if (argc < 2 || !read_vector(argv[1], kuo)) {
        fprintf(stderr, "bench_lattice: cannot read %d components from %s\n", DMAX,
                argc > 1 ? argv[1] : "(no file)");
        return 1;
    }
    int full = argc > 2;
    for (unsigned j = 0; j < DMAX; j++)
        ours[j] = smpi_lattice_z[j];

    printf("Weighted P_2 (squared worst-case error, Korobov space alpha = 2), direct sum;\n"
           "ratio = Kuo / ours (above 1: ours is better).\n\n");
    printf("| weights | d | n | ours | Kuo 33002 | Kuo/ours |\n|---|---|---|---|---|---|\n");
    static const unsigned ds[] = { 2, 4, 16, 64 };
    double lsum = 0.0;
    int rows = 0;
    for (int w = 0; w < 2; w++)
        for (unsigned a = 0; a < sizeof ds / sizeof ds[0]; a++)
            for (unsigned m = 4; m <= 20; m += (full ? 2 : 4)) {
                unsigned d = ds[a];
                double g[DMAX], eo, ek;
                for (unsigned j = 0; j < d; j++)
                    g[j] = w == 0 ? 1.0 / ((j + 1.0) * (j + 1.0)) : pow(0.5, j + 1.0);
                if (d == 64 && m > 16 && !full)
                    continue;
                smp_lattice_p2(UINT64_C(1) << m, d, ours, g, &eo);
                smp_lattice_p2(UINT64_C(1) << m, d, kuo, g, &ek);
                printf("| %s | %u | 2^%u | %.3e | %.3e | %.2f |\n", w == 0 ? "1/j^2" : "0.5^j", d, m,
                       eo, ek, ek / eo);
                lsum += log(ek / eo);
                rows++;
            }

    printf("\nGeometric mean of Kuo/ours over these rows: %.2f\n", exp(lsum / rows));
    lsum = 0.0;
    rows = 0;
    printf("\nRMS relative integration error over %d random shifts (bench/integrands.h), plain shift\n"
           "and shift + baker's transform; ratio = Kuo / ours.\n\n", SHIFTS);
    printf("| integrand | d | n | rand. | ours | Kuo 33002 | Kuo/ours |\n|---|---|---|---|---|---|---|\n");
    static const unsigned ids[] = { 4, 8 };
    for (size_t i = 0; i < sizeof integrands / sizeof integrands[0]; i++)
        for (unsigned a = 0; a < 2; a++)
            for (unsigned m = 10; m <= (full ? 18u : 14u); m += 4)
                for (int baker = 0; baker < 2; baker++) {
                    unsigned d = ids[a];
                    double eo = rms_error(&integrands[i], d, m, ours, baker);
                    double ek = rms_error(&integrands[i], d, m, kuo, baker);
                    printf("| %s | %u | 2^%u | %s | %.2e | %.2e | %.2f |\n", integrands[i].name, d, m,
                           baker ? "baker" : "shift", eo, ek, ek / eo);
                    if (eo > 1e-12 || ek > 1e-12) {   /* not rounding noise (cosprod is exact) */
                        lsum += log(ek / eo);
                        rows++;
                    }
                }
    printf("\nGeometric mean of Kuo/ours over these rows (errors below 1e-12, rounding, left out): %.2f\n",
           exp(lsum / rows));
    return 0;
}
