/* Lloyd relaxation on the torus (optimize.h): each site moved to the
 * centroid of its Voronoi cell, the cells estimated on a fixed quasi-random
 * probe set (Lloyd 1982, "Least squares quantization in PCM", IEEE Trans.
 * Inf. Theory 28; on a finite probe set this is k-means' alternation).
 *
 * Probes: 64 n points of the Kronecker sequence frac(s + j alpha) with
 * alpha = (1/phi_d, ..., 1/phi_d^d), phi_d the real root of x^(d+1) = x + 1
 * (Roberts 2018, the R_d sequence), s a shift drawn from the seed; fixed over
 * the iterations.  Each probe goes to its nearest site (a grid of the
 * sites, searched ring by ring until the ring is farther than the best
 * found: exact), each site to the mean of its probes' displacements wrapped
 * into [-1/2, 1/2)^d (a site without probes stays).  Neither step raises
 * the probe energy E = sum over probes of the squared toroidal distance to
 * the nearest site: the assignment picks the nearest, and the mean minimises
 * the squared distances to the images used, which bound the toroidal ones.
 * So E never increases from one iteration to the next.  Exact Voronoi
 * centroids (the periodic Delaunay triangulation in 2-D) are not used: a
 * quadrature on 64 probes per site, to about 1/64 of a cell. */
#include <math.h>
#include <stdlib.h>

#include "core/elementary.h"
#include "core/hash.h"
#include "sampling.h"

enum { PROBES_PER_SITE = 64, MAX_G = 1024 };

struct sites {
    unsigned d;
    uint32_t g;
    size_t n, stride[3];
    int64_t *head, *next;
};

static uint32_t cell_of(uint32_t g, double t)
{
    uint32_t c = (uint32_t)(t * g);
    return c < g ? c : g - 1;
}

static void sites_index(struct sites *S, const double *x)
{
    size_t cells = S->stride[S->d - 1] * S->g;
    for (size_t c = 0; c < cells; c++)
        S->head[c] = -1;
    for (size_t i = 0; i < S->n; i++) {
        size_t c = 0;
        for (unsigned k = 0; k < S->d; k++)
            c += cell_of(S->g, x[i * S->d + k]) * S->stride[k];
        S->next[i] = S->head[c];
        S->head[c] = (int64_t)i;
    }
}

static double wrap_diff(double a, double b)
{
    double t = a - b;          /* in (-1, 1) */
    if (t >= 0.5)
        t -= 1;
    else if (t < -0.5)
        t += 1;
    return t;
}

/* The nearest site of p and its squared toroidal distance. */
static size_t nearest_site(const struct sites *S, const double *x, const double *p, double *best2)
{
    unsigned d = S->d;
    int64_t g = S->g, c[3];
    for (unsigned k = 0; k < d; k++)
        c[k] = cell_of(S->g, p[k]);
    double best = 1e300;
    size_t arg = 0;
    for (int64_t R = 0;; R++) {
        int whole = 2 * R + 1 >= g;
        int64_t lo = whole ? 0 : -R, hi = whole ? g - 1 : R;
        int64_t o[3] = { lo, lo, lo };
        for (;;) {
            int64_t ring = 0;
            for (unsigned k = 0; k < d; k++) {
                int64_t a = o[k] < 0 ? -o[k] : o[k];
                ring = a > ring ? a : ring;
            }
            /* whole: every cell once (offsets 0..g-1); else the outer ring */
            if (whole || ring == R) {
                size_t cell = 0;
                for (unsigned k = 0; k < d; k++)
                    cell += (size_t)(((c[k] + o[k]) % g + g) % g) * S->stride[k];
                for (int64_t i = S->head[cell]; i >= 0; i = S->next[i]) {
                    double e = 0;
                    for (unsigned k = 0; k < d; k++) {
                        double t = wrap_diff(p[k], x[(size_t)i * d + k]);
                        e += t * t;
                    }
                    if (e < best || (e == best && (size_t)i < arg)) {
                        best = e;
                        arg = (size_t)i;
                    }
                }
            }
            unsigned k = 0;
            while (k < d && ++o[k] > hi)
                o[k++] = lo;
            if (k == d)
                break;
        }
        /* every site within R cells of p's cell is read: within R / g */
        double reach = (double)R / (double)g;
        if (whole || (best < 1e300 && best <= reach * reach))
            break;
    }
    *best2 = best;
    return arg;
}

int smp_optimize_lloyd(double *x, size_t n, unsigned d, unsigned iterations, uint64_t seed,
                       struct smp_optimize_report *rep)
{
    if (!x || n == 0 || (d != 2 && d != 3) || n > ((size_t)1 << 26))
        return SMP_EINVAL;
    static const double phi[4] = { 0, 0, 1.32471795724474602596, 1.22074408460575947536 };
    double alpha[3], s[3], gd = floor(smpi_rootn((double)n / 2, d));
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, seed, 0x6c6c6f79u);
    for (unsigned k = 0; k < d; k++) {
        alpha[k] = 1 / smpi_pown(phi[d], k + 1);
        s[k] = smpi_pcg32_unit(&rng);
    }
    struct sites S = { d, (uint32_t)(gd < 1 ? 1 : gd > MAX_G ? MAX_G : gd), n, { 1, 1, 1 }, NULL, NULL };
    for (unsigned k = 1; k < d; k++)
        S.stride[k] = S.stride[k - 1] * S.g;
    size_t m = PROBES_PER_SITE * n;
    S.head = malloc(S.stride[d - 1] * S.g * sizeof *S.head);
    S.next = malloc(n * sizeof *S.next);
    double *sum = malloc(n * (d + 1) * sizeof *sum);
    int rc = S.head && S.next && sum ? SMP_OK : SMP_ENOMEM;
    double first = 0, energy = 0;
    for (unsigned it = 0; rc == SMP_OK && it <= iterations; it++) {
        sites_index(&S, x);
        for (size_t i = 0; i < n * (d + 1); i++)
            sum[i] = 0;
        energy = 0;
        for (size_t j = 0; j < m; j++) {
            double p[3], e;
            for (unsigned k = 0; k < d; k++) {
                /* frac(s + j alpha): j alpha's fraction first, exact in
                 * its integer part for j < 2^52 */
                double t = (double)j * alpha[k];
                t = t - floor(t) + s[k];
                p[k] = t >= 1 ? t - 1 : t;
            }
            size_t i = nearest_site(&S, x, p, &e);
            energy += e;
            for (unsigned k = 0; k < d; k++)
                sum[i * (d + 1) + k] += wrap_diff(p[k], x[i * d + k]);
            sum[i * (d + 1) + d] += 1;
        }
        if (it == 0)
            first = energy;
        if (it == iterations)
            break;               /* the last pass only measures */
        for (size_t i = 0; i < n; i++) {
            double c = sum[i * (d + 1) + d];
            for (unsigned k = 0; c > 0 && k < d; k++) {
                double t = x[i * d + k] + sum[i * (d + 1) + k] / c;
                t = t < 0 ? t + 1 : t >= 1 ? t - 1 : t;
                x[i * d + k] = t < 1 ? t : 0;
            }
        }
    }
    free(S.head);
    free(S.next);
    free(sum);
    if (rc == SMP_OK && rep) {
        rep->before = first / (double)m;
        rep->after = energy / (double)m;
        rep->tried = iterations;
        rep->kept = iterations;
    }
    return rc;
}
