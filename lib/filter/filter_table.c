/* The tabulated fast path: k(|x|) at n + 1 equally spaced points, linearly
 * interpolated.  Linear interpolation errs by at most h^2 max|k''| / 8
 * (the remainder of the interpolating line), so h follows from the error
 * asked for and an estimate of max|k''| by second differences; the error
 * actually reached is then measured on a grid 16 times finer (on x > 0:
 * an even or odd kernel's error is the same at -x). */
#include "filter/filter_impl.h"

#include <stdlib.h>

/* The view and, after it, the n + 2 values, in one allocation. */
struct smp_filter_table {
    struct smp_filter_table_view view;
    double v[];
};

static double max_second_derivative(const smp_filter *f)
{
    double r = f->p.radius, h = r / 4096.0, m = 0.0;
    for (int i = 1; i < 4096; i++) {
        double x = i * h;
        double d2 = (smp_filter_eval(f, x - h) - 2.0 * smp_filter_eval(f, x) + smp_filter_eval(f, x + h)) / (h * h);
        m = fmax(m, fabs(d2));
    }
    return m;
}

int smp_filter_table_create(const smp_filter *f, double tol, smp_filter_table **out)
{
    if (!f || !out || !(tol > 0.0))
        return SMP_EINVAL;
    double r = f->p.radius, k2 = max_second_derivative(f);
    double n = k2 > 0.0 ? ceil(r / sqrt(8.0 * tol / k2)) : 1.0;
    if (!(n >= 1.0 && n <= (double)(1u << 24)))
        return SMP_ERANGE;
    smp_filter_table *t = malloc(sizeof *t + sizeof(double) * ((size_t)n + 2));
    if (!t)
        return SMP_ENOMEM;
    struct smp_filter_table_view *tv = &t->view;
    tv->n = (size_t)n;
    tv->radius = r;
    tv->scale = tv->n / r;
    tv->limit = (double)tv->n;
    tv->v = t->v;
    /* An odd kernel: the values on |x| (smp_filter_eval() at x >= 0 is the
     * family's own), the eval negating them at x < 0. */
    tv->odd = f->fam->odd;
    for (size_t i = 0; i <= tv->n; i++)
        t->v[i] = smp_filter_eval(f, i == tv->n ? r : i / tv->scale);
    t->v[tv->n + 1] = 0.0;
    tv->max_error = 0.0;
    for (size_t i = 0; i < 16 * tv->n; i++) {
        double x = (i + 0.5) / (16.0 * tv->scale);
        tv->max_error = fmax(tv->max_error, fabs(smp_filter_table_eval(tv, x) - smp_filter_eval(f, x)));
    }
    *out = t;
    return SMP_OK;
}

void smp_filter_table_free(smp_filter_table *t)
{
    free(t);
}

const struct smp_filter_table_view *smp_filter_table_get_view(const smp_filter_table *t)
{
    return &t->view;
}
