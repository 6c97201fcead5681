/* Radially averaged power spectrum and anisotropy (Ulichney 1987; the
 * definitions of PSA, Heck, Schloemer & Deussen 2013, "Blue noise sampling
 * with controlled aliasing", section 3): rings of unit width in index space,
 * anisotropy = variance over the ring / squared ring mean, in decibels. */
#include <math.h>
#include <stdlib.h>

#include "core/elementary.h"
#include "spectrum/spectrum_impl.h"

/* A Neumaier-compensated running sum: rings of thousands of values of very
 * different magnitudes (the DC neighbourhood of blue noise) lose nothing. */
struct ksum {
    double s, c;
};

static void ksum_add(struct ksum *k, double v)
{
    double t = k->s + v;
    if (fabs(k->s) >= fabs(v))
        k->c += (k->s - t) + v;
    else
        k->c += (v - t) + k->s;
    k->s = t;
}

/* The ring of the value at flat index i of a res^dim array, or -1 when its
 * ring lies beyond nrings. */
static long ring_of(size_t i, unsigned res, unsigned dim, size_t nrings)
{
    long c = (long)(res / 2);
    double d2 = 0;
    for (unsigned j = 0; j < dim; j++) {
        long off = (long)(i % res) - c;
        d2 += (double)(off * off);
        i /= res;
    }
    long r = (long)floor(sqrt(d2) + 0.5);
    return (size_t)r < nrings ? r : -1;
}

/* Sums of power (pass 0) or of squared deviations from mean (pass 1). */
static void ring_pass(const double *power, size_t total, unsigned res, unsigned dim,
                      size_t nrings, const double *mean, struct ksum *acc, size_t *count)
{
    for (size_t i = 0; i < total; i++) {
        long r = ring_of(i, res, dim, nrings);
        if (r < 0)
            continue;
        double v = mean ? (power[i] - mean[r]) * (power[i] - mean[r]) : power[i];
        ksum_add(&acc[r], v);
        if (count)
            count[r]++;
    }
}

int smp_spectrum_radial(const double *power, unsigned res, unsigned dim, size_t nrings,
                        double *mean, double *anis_db, size_t *count)
{
    if (!power || !mean || dim < 1 || dim > 3 || res < 1 || res > SMP_SPECTRUM_MAX_RES ||
        nrings < 1 || nrings > res / 2 + 1)
        return SMP_EINVAL;
    size_t total = 1;
    for (unsigned j = 0; j < dim; j++)
        total *= res;
    struct ksum *acc = calloc(nrings, sizeof *acc);
    size_t *cnt = calloc(nrings, sizeof *cnt);
    if (!acc || !cnt) {
        free(acc);
        free(cnt);
        return SMP_ENOMEM;
    }
    ring_pass(power, total, res, dim, nrings, NULL, acc, cnt);
    for (size_t r = 0; r < nrings; r++)
        mean[r] = cnt[r] ? (acc[r].s + acc[r].c) / (double)cnt[r] : NAN;
    if (anis_db) {
        for (size_t r = 0; r < nrings; r++)
            acc[r] = (struct ksum){0, 0};
        ring_pass(power, total, res, dim, nrings, mean, acc, NULL);
        for (size_t r = 0; r < nrings; r++) {
            double var = cnt[r] > 1 ? (acc[r].s + acc[r].c) / (double)(cnt[r] - 1) : NAN;
            /* 10 log10 q = (10 / ln 10) ln q, with the library's own log:
             * libm's log10 is not promised the same bits on every target */
            anis_db[r] = cnt[r] > 1 && mean[r] != 0
                             ? 4.3429448190325182765 * smpi_log(var / (mean[r] * mean[r]))
                             : NAN;
        }
    }
    if (count)
        for (size_t r = 0; r < nrings; r++)
            count[r] = cnt[r];
    free(acc);
    free(cnt);
    return SMP_OK;
}
