/* Reconstruction filters: making one (validation and the derived
 * constants), evaluation of the 1-D and 2-D forms, integrals and frequency
 * responses (PBRT 7.8; pbrt-v4 filters.h).  The family table is in
 * filter_family.c, the quadrature in filter_quadrature.c. */
#include "filter/filter_impl.h"

#include <stdlib.h>

int smp_filter_create(const struct smp_filter_params *p, smp_filter **out)
{
    const struct smpi_filter_family *fam = p ? smpi_filter_family_of(p->kind) : NULL;
    if (!fam || !out || !smpi_filter_scale_ok(p->radius) ||
        (p->shape != SMP_FILTER_SEPARABLE && p->shape != SMP_FILTER_RADIAL) ||
        (unsigned)p->window >= SMP_WINDOW_COUNT)
        return SMP_EINVAL;
    if (p->window == SMP_WINDOW_KAISER && !(p->alpha >= 0.0 && p->alpha <= 100.0))
        return SMP_EINVAL;
    struct smp_filter f = { .p = *p, .fam = fam };
    int rc = fam->prepare ? fam->prepare(&f) : SMP_OK;
    if (rc != SMP_OK)
        return rc;
    smp_filter *m = malloc(sizeof *m);
    if (!m)
        return SMP_ENOMEM;
    *m = f;
    *out = m;
    return SMP_OK;
}

void smp_filter_free(smp_filter *f)
{
    free(f);
}

const struct smp_filter_params *smp_filter_get_params(const smp_filter *f)
{
    return &f->p;
}

int smp_filter_has_negative_lobes(const smp_filter *f)
{
    if (f->p.kind == SMP_FILTER_MITCHELL)   /* negative lobes iff C > 0 or B < 0 */
        return f->p.c > 0.0 || f->p.b < 0.0;
    return f->fam->negative_lobes;
}

double smp_filter_radius(const smp_filter *f)
{
    return f->p.radius;
}

double smp_filter_eval(const smp_filter *f, double x)
{
    double a = fabs(x);
    /* NaN fails the comparison too: outside the support is zero. */
    if (!(a <= f->p.radius))
        return 0.0;
    double v = f->fam->eval(f, a);
    return f->fam->odd && x < 0.0 ? -v : v;
}

double smp_filter_eval2(const smp_filter *f, double x, double y)
{
    if (f->p.shape == SMP_FILTER_RADIAL) {
        double r = smpi_hypot(x, y);
        return r <= f->p.radius ? f->fam->eval(f, r) : 0.0;
    }
    return smp_filter_eval(f, x) * smp_filter_eval(f, y);
}

double smp_filter_integral(const smp_filter *f)
{
    if (f->fam->odd)
        return 0.0;
    if (f->fam->integral)
        return f->fam->integral(f);
    return 2.0 * smpi_filter_quad_half(f, 0.0, SMPI_QUAD_K);
}

double smp_filter_integral2(const smp_filter *f)
{
    if (f->p.shape == SMP_FILTER_SEPARABLE) {
        double i = smp_filter_integral(f);
        return i * i;
    }
    double out[2];
    smp_filter_response2(f, 0.0, 0.0, out);
    return out[0];
}

void smp_filter_response(const smp_filter *f, double nu, double out[2])
{
    out[0] = out[1] = 0.0;
    if (!isfinite(nu))
        return;
    if (f->fam->odd)   /* k odd: F = -2i int_0^r k(x) sin(2 pi nu x) dx. */
        out[1] = -2.0 * smpi_filter_quad_half(f, nu, SMPI_QUAD_SIN);
    else if (f->fam->response)
        out[0] = f->fam->response(f, fabs(nu));
    else
        out[0] = smpi_filter_response_quadrature(f, nu);
}

void smp_filter_response2(const smp_filter *f, double u, double v, double out[2])
{
    if (f->p.shape == SMP_FILTER_SEPARABLE) {
        double a[2], b[2];
        smp_filter_response(f, u, a);
        smp_filter_response(f, v, b);
        out[0] = a[0] * b[0] - a[1] * b[1];
        out[1] = a[0] * b[1] + a[1] * b[0];
        return;
    }
    out[0] = out[1] = 0.0;
    if (!isfinite(u) || !isfinite(v))
        return;
    /* Radial: the Hankel transform of order 0 (Bracewell, ch. 12). */
    out[0] = smpi_filter_quad_half(f, smpi_hypot(u, v), SMPI_QUAD_HANKEL);
}
