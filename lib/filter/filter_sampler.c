/* Importance sampling of a filter, as pbrt-v4's FilterSampler: a
 * piecewise-constant density over |k| on a grid, a point drawn from it, and
 * the weight k(p)/pdf(p), signed, so that negative lobes are sampled with
 * negative weights and E[w g(p)] = int k g exactly (unbiased), whatever the
 * grid.  Separable filters use one 1-D density per axis (then the weight is
 * the product of the 1-D weights); radial ones a 2-D marginal/conditional
 * pair (PBRT 13.6.7). */
#include "filter/filter_impl.h"

#include <stdlib.h>

struct smp_filter_sampler {
    struct smp_filter f; /* a copy: the caller's filter may be freed first */
    unsigned n;          /* cells per axis over [-r, r] */
    double h;            /* cell width */
    double *cdf1;        /* n + 1: the 1-D density's running sums, cdf1[n] = total */
    double *cdf2;        /* radial: n rows of n + 1, each row's running sums */
    double *marg;        /* radial: n + 1, running sums of the row totals */
};

/* The density's value on a cell: the largest |k| of five points, so that a
 * cell where k is anywhere non-zero gets a non-zero density. */
static double cell_value(const smp_filter *f, double lo, double h, double y, int radial)
{
    double m = 0.0;
    for (int k = 0; k <= 4; k++) {
        double x = lo + 0.25 * k * h;
        double v = radial ? smp_filter_eval2(f, x, y) : smp_filter_eval(f, x);
        m = fmax(m, fabs(v));
    }
    return m;
}

static void running_sums(double *cdf, const double *v, unsigned n)
{
    cdf[0] = 0.0;
    for (unsigned i = 0; i < n; i++)
        cdf[i + 1] = cdf[i] + v[i];
}

static int build_radial(smp_filter_sampler *s, double *tmp)
{
    unsigned n = s->n;
    s->cdf2 = malloc(sizeof(double) * n * (n + 1));
    s->marg = malloc(sizeof(double) * (n + 1));
    if (!s->cdf2 || !s->marg)
        return SMP_ENOMEM;
    double *rows = tmp + n;
    for (unsigned j = 0; j < n; j++) {
        /* Row j: the maximum over five lines of the cell, like columns. */
        for (unsigned i = 0; i < n; i++) {
            double m = 0.0, xlo = -s->f.p.radius + i * s->h;
            for (int k = 0; k <= 4; k++)
                m = fmax(m, cell_value(&s->f, xlo, s->h, -s->f.p.radius + (j + 0.25 * k) * s->h, 1));
            tmp[i] = m;
        }
        running_sums(s->cdf2 + (size_t)j * (n + 1), tmp, n);
        rows[j] = s->cdf2[(size_t)j * (n + 1) + n];
    }
    running_sums(s->marg, rows, n);
    return SMP_OK;
}

int smp_filter_sampler_create(const smp_filter *f, unsigned cells, smp_filter_sampler **out)
{
    if (!f || !out || cells > 4096)
        return SMP_EINVAL;
    double nn = ceil(2.0 * f->p.radius * (cells ? cells : 32));
    if (!(nn >= 1.0 && nn <= 8192.0))
        return SMP_ERANGE;
    smp_filter_sampler *s = calloc(1, sizeof *s);
    double *tmp = malloc(sizeof(double) * 2 * (size_t)nn);
    int rc = s && tmp ? SMP_OK : SMP_ENOMEM;
    if (rc == SMP_OK) {
        s->f = *f;
        s->n = (unsigned)nn;
        s->h = 2.0 * f->p.radius / s->n;
        s->cdf1 = malloc(sizeof(double) * (s->n + 1));
        rc = s->cdf1 ? SMP_OK : SMP_ENOMEM;
    }
    if (rc == SMP_OK) {
        for (unsigned i = 0; i < s->n; i++)
            tmp[i] = cell_value(f, -f->p.radius + i * s->h, s->h, 0.0, 0);
        running_sums(s->cdf1, tmp, s->n);
        if (f->p.shape == SMP_FILTER_RADIAL)
            rc = build_radial(s, tmp);
    }
    free(tmp);
    if (rc != SMP_OK) {
        smp_filter_sampler_free(s);
        return rc;
    }
    *out = s;
    return SMP_OK;
}

void smp_filter_sampler_free(smp_filter_sampler *s)
{
    if (!s)
        return;
    free(s->cdf1);
    free(s->cdf2);
    free(s->marg);
    free(s);
}

/* Inverts a running sum: the cell i with cdf[i] <= u T < cdf[i+1] (binary
 * search, empty cells skipped), the position in it, and the cell's density
 * (its value over T). */
static double invert(const double *cdf, unsigned n, double u, double *frac)
{
    double target = u * cdf[n];
    unsigned lo = 0, hi = n;   /* invariant: cdf[lo] <= target < cdf[hi] */
    while (hi - lo > 1) {
        unsigned mid = lo + (hi - lo) / 2;
        if (cdf[mid] <= target)
            lo = mid;
        else
            hi = mid;
    }
    double w = cdf[lo + 1] - cdf[lo];
    double t = w > 0.0 ? (target - cdf[lo]) / w : 0.5;
    *frac = lo + fmin(t, SMP_ONE_MINUS_EPSILON);
    return w / cdf[n];
}

double smp_filter_sample1(const smp_filter_sampler *s, double u, double *x)
{
    double fr, p = invert(s->cdf1, s->n, u, &fr);
    *x = -s->f.p.radius + fr * s->h;
    double pdf = p / s->h;
    return pdf > 0.0 ? smp_filter_eval(&s->f, *x) / pdf : 0.0;
}

double smp_filter_sample(const smp_filter_sampler *s, double u0, double u1, double *x, double *y)
{
    if (s->f.p.shape == SMP_FILTER_SEPARABLE)
        return smp_filter_sample1(s, u0, x) * smp_filter_sample1(s, u1, y);
    double fy, fx;
    double py = invert(s->marg, s->n, u1, &fy);
    unsigned row = (unsigned)fy;
    double px = invert(s->cdf2 + (size_t)row * (s->n + 1), s->n, u0, &fx);
    *x = -s->f.p.radius + fx * s->h;
    *y = -s->f.p.radius + fy * s->h;
    double pdf = py * px / (s->h * s->h);
    return pdf > 0.0 ? smp_filter_eval2(&s->f, *x, *y) / pdf : 0.0;
}
