/* The blue-noise rank tile of the bn back-ends: Ulichney's void-and-cluster
 * (1993, "The void-and-cluster method for dither array generation") on a
 * 64 x 64 torus, made by the library's own code at creation (no data): a
 * Gaussian energy (sigma 1.5, cut to the 13 x 13 neighbourhood, 4 sigma)
 * of the pixels set; an initial pattern of 10% of the pixels
 * relaxed by moving the tightest cluster to the largest void until stable;
 * its pixels ranked by removing tightest clusters, the rest by filling
 * largest voids.  Every threshold of the ranks is then a blue-noise pattern.
 * Ties go to the lowest pixel number, the energies are sums in a fixed
 * order: the same ranks on every platform. */
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
#include "pixel/pixel_impl.h"

enum { N = SMPI_BN_SIDE, NN = N * N, R = 6 };

struct vc {
    double kern[2 * R + 1][2 * R + 1];
    double *energy;
    uint8_t *on;
};

static void splat(struct vc *v, unsigned p, double sign)
{
    int x = (int)(p % N), y = (int)(p / N);
    for (int dy = -R; dy <= R; dy++)
        for (int dx = -R; dx <= R; dx++) {
            unsigned q = (unsigned)(((y + dy) & (N - 1)) * N + ((x + dx) & (N - 1)));
            v->energy[q] += sign * v->kern[dy + R][dx + R];
        }
}

/* The set pixel of largest energy (tightest cluster) or the unset one of
 * least (largest void). */
static unsigned extreme(const struct vc *v, int want_on)
{
    unsigned best = NN;
    for (unsigned p = 0; p < NN; p++) {
        if (v->on[p] != want_on)
            continue;
        if (best == NN || (want_on ? v->energy[p] > v->energy[best] : v->energy[p] < v->energy[best]))
            best = p;
    }
    return best;
}

int smpi_bn_rank_tile(uint16_t *rank)
{
    struct vc v;
    v.energy = calloc(NN, sizeof *v.energy);
    v.on = calloc(NN, 1);
    uint8_t *init = malloc(NN);
    if (!v.energy || !v.on || !init) {
        free(v.energy), free(v.on), free(init);
        return SMP_ENOMEM;
    }
    for (int dy = -R; dy <= R; dy++)
        for (int dx = -R; dx <= R; dx++)
            v.kern[dy + R][dx + R] = smpi_exp(-(double)(dx * dx + dy * dy) / (2.0 * 1.5 * 1.5));
    /* the initial pattern: NN / 10 pixels from a fixed counter hash */
    unsigned ones = NN / 10, set = 0;
    for (uint64_t c = 0; set < ones; c++) {
        unsigned p = (unsigned)smpi_bounded(smpi_hash3(0x766f6964u, c, 0), NN);
        if (!v.on[p]) {
            v.on[p] = 1, set++;
            splat(&v, p, 1.0);
        }
    }
    /* relax: the tightest cluster to the largest void, until it would return */
    for (unsigned it = 0; it < NN; it++) {
        unsigned c = extreme(&v, 1);
        v.on[c] = 0, splat(&v, c, -1.0);
        unsigned h = extreme(&v, 0);
        v.on[h] = 1, splat(&v, h, 1.0);
        if (h == c)
            break;
    }
    memcpy(init, v.on, NN);
    double *e0 = malloc(NN * sizeof *e0);
    if (!e0) {
        free(v.energy), free(v.on), free(init);
        return SMP_ENOMEM;
    }
    memcpy(e0, v.energy, NN * sizeof *e0);
    /* phase 1: rank the initial pixels, the tightest cluster last */
    for (unsigned r = ones; r-- > 0;) {
        unsigned c = extreme(&v, 1);
        v.on[c] = 0, splat(&v, c, -1.0);
        rank[c] = (uint16_t)r;
    }
    /* phase 2: from the initial pattern, fill the largest void, rank by rank */
    memcpy(v.on, init, NN);
    memcpy(v.energy, e0, NN * sizeof *e0);
    for (unsigned r = ones; r < NN; r++) {
        unsigned h = extreme(&v, 0);
        v.on[h] = 1, splat(&v, h, 1.0);
        rank[h] = (uint16_t)r;
    }
    free(e0), free(v.energy), free(v.on), free(init);
    return SMP_OK;
}
