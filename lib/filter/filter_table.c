/* The tabulated fast path: k(|x|) at n + 1 equally spaced points, linearly
 * interpolated.  Linear interpolation errs by at most h^2 max|k''| / 8
 * (the remainder of the interpolating line), so h follows from the error
 * asked for and an estimate of max|k''| by second differences; the error
 * actually reached is then measured on a grid 16 times finer. */
#include "filter/filter_impl.h"

#include <stdlib.h>

static double max_second_derivative(const struct smp_filter *f)
{
    double r = f->radius, h = r / 4096.0, m = 0.0;
    for (int i = 1; i < 4096; i++) {
        double x = i * h;
        double d2 = (smp_filter_eval(f, x - h) - 2.0 * smp_filter_eval(f, x) + smp_filter_eval(f, x + h)) / (h * h);
        m = fmax(m, fabs(d2));
    }
    return m;
}

int smp_filter_table_create(const struct smp_filter *f, double tol, struct smp_filter_table *t)
{
    if (!f || !t || !(tol > 0.0) || f->kind == SMP_FILTER_COSC)
        return f && f->kind == SMP_FILTER_COSC ? SMP_ENOTSUP : SMP_EINVAL;
    double r = f->radius, k2 = max_second_derivative(f);
    double n = k2 > 0.0 ? ceil(r / sqrt(8.0 * tol / k2)) : 1.0;
    if (!(n >= 1.0 && n <= (double)(1u << 24)))
        return SMP_ERANGE;
    t->n = (size_t)n;
    t->radius = r;
    t->scale = t->n / r;
    t->limit = (double)t->n;
    t->v = malloc(sizeof(double) * (t->n + 2));
    if (!t->v)
        return SMP_ENOMEM;
    for (size_t i = 0; i <= t->n; i++)
        t->v[i] = smp_filter_eval(f, i == t->n ? r : i / t->scale);
    t->v[t->n + 1] = 0.0;
    t->max_error = 0.0;
    for (size_t i = 0; i < 16 * t->n; i++) {
        double x = (i + 0.5) / (16.0 * t->scale);
        t->max_error = fmax(t->max_error, fabs(smp_filter_table_eval(t, x) - smp_filter_eval(f, x)));
    }
    return SMP_OK;
}

void smp_filter_table_free(struct smp_filter_table *t)
{
    if (t) {
        free(t->v);
        t->v = NULL;
    }
}
