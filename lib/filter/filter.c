/* Reconstruction filters: the family table, evaluation of the 1-D and 2-D
 * forms, integrals and frequency responses (PBRT 7.8; pbrt-v4 filters.h). */
#define _XOPEN_SOURCE 700   /* j0(), the Bessel function, is XSI */
#include "filter/filter_impl.h"

#include <string.h>

static const struct smpi_filter_family *const families[SMP_FILTER_KIND_COUNT] = {
    [SMP_FILTER_BOX] = &smpi_filter_box,
    [SMP_FILTER_TENT] = &smpi_filter_tent,
    [SMP_FILTER_GAUSSIAN] = &smpi_filter_gaussian,
    [SMP_FILTER_MITCHELL] = &smpi_filter_mitchell,
    [SMP_FILTER_LANCZOS] = &smpi_filter_lanczos,
    [SMP_FILTER_SINC] = &smpi_filter_sinc,
    [SMP_FILTER_BLACKMAN_HARRIS] = &smpi_filter_blackman_harris,
    [SMP_FILTER_COSC] = &smpi_filter_cosc,
};

static const struct smpi_filter_family *family_of(const struct smp_filter *f)
{
    return (unsigned)f->kind < SMP_FILTER_KIND_COUNT ? families[f->kind] : NULL;
}

const char *smp_filter_name(enum smp_filter_kind k)
{
    return (unsigned)k < SMP_FILTER_KIND_COUNT ? families[k]->name : NULL;
}

int smp_filter_init(struct smp_filter *f, const char *name)
{
    /* Presets of Mitchell-Netravali (1988), section 6. */
    static const struct { const char *name; double b, c; } presets[] = {
        { "catmull-rom", 0.0, 0.5 }, { "bspline", 1.0, 0.0 },
    };
    if (!f || !name)
        return SMP_EINVAL;
    memset(f, 0, sizeof *f);
    for (size_t k = 0; k < sizeof presets / sizeof *presets; k++)
        if (!strcmp(name, presets[k].name)) {
            smp_filter_init(f, "mitchell");
            f->b = presets[k].b;
            f->c = presets[k].c;
            return smp_filter_prepare(f);
        }
    if (!strcmp(name, "triangle"))
        name = "tent";
    for (int k = 0; k < SMP_FILTER_KIND_COUNT; k++)
        if (!strcmp(name, families[k]->name)) {
            f->kind = (enum smp_filter_kind)k;
            families[k]->defaults(f);
            return smp_filter_prepare(f);
        }
    return SMP_EINVAL;
}

int smp_filter_prepare(struct smp_filter *f)
{
    const struct smpi_filter_family *fam = f ? family_of(f) : NULL;
    if (!fam || !(f->radius > 0.0 && f->radius < 1e6) ||
        (f->shape != SMP_FILTER_SEPARABLE && f->shape != SMP_FILTER_RADIAL) ||
        (unsigned)f->window >= SMP_WINDOW_COUNT)
        return SMP_EINVAL;
    if (f->window == SMP_WINDOW_KAISER && !(f->alpha >= 0.0 && f->alpha <= 100.0))
        return SMP_EINVAL;
    return fam->prepare ? fam->prepare(f) : SMP_OK;
}

int smp_filter_has_negative_lobes(const struct smp_filter *f)
{
    const struct smpi_filter_family *fam = family_of(f);
    if (!fam)
        return 0;
    if (f->kind == SMP_FILTER_MITCHELL)   /* negative lobes iff C > 0 or B < 0 */
        return f->c > 0.0 || f->b < 0.0;
    return fam->negative_lobes;
}

double smp_filter_radius(const struct smp_filter *f)
{
    return f->radius;
}

double smp_filter_eval(const struct smp_filter *f, double x)
{
    const struct smpi_filter_family *fam = family_of(f);
    double a = fabs(x);
    /* NaN fails the comparison too: outside the support is zero. */
    if (!fam || !(a <= f->radius))
        return 0.0;
    double v = fam->eval(f, a);
    return fam->odd && x < 0.0 ? -v : v;
}

double smp_filter_eval2(const struct smp_filter *f, double x, double y)
{
    if (f->shape == SMP_FILTER_RADIAL) {
        double r = hypot(x, y);
        const struct smpi_filter_family *fam = family_of(f);
        return fam && r <= f->radius ? fam->eval(f, r) : 0.0;
    }
    return smp_filter_eval(f, x) * smp_filter_eval(f, y);
}

/* ---- Quadrature over the support: panels end at the kernel's breakpoints
 * and are at most a quarter of a unit (a quarter lobe of sinc) wide. */
struct quad_ctx {
    const struct smp_filter *f;
    const struct smpi_filter_family *fam;
    double nu;
    int what;   /* 0: k, 1: k cos, 2: k sin, 3: 2 pi r k J0 */
};

static double quad_integrand(const void *ctx, double a)
{
    const struct quad_ctx *q = ctx;
    double k = q->fam->eval(q->f, a);
    switch (q->what) {
    case 1: return k * cos(2.0 * SMP_PI * q->nu * a);
    case 2: return k * sin(2.0 * SMP_PI * q->nu * a);
    case 3: return 2.0 * SMP_PI * a * k * j0(2.0 * SMP_PI * q->nu * a);
    default: return k;
    }
}

/* Integral over [0, radius] of the chosen integrand. */
static double quad_half(const struct quad_ctx *q)
{
    double r = q->f->radius, lo = 0.0, sum = 0.0;
    double step = 0.25 / (1.0 + 2.0 * fabs(q->nu));
    double ends[3] = { 0, 0, r };
    for (int k = 0; k < 2; k++)
        ends[k] = q->fam->breaks[k] > 0.0 ? q->fam->breaks[k] * r : 0.0;
    for (int k = 0; k < 3; k++) {
        if (!(ends[k] > lo))
            continue;
        double panels = ceil((ends[k] - lo) / step);
        sum += smpi_quad_gl(quad_integrand, q, lo, ends[k], panels < 1e6 ? (unsigned)panels : 1000000u);
        lo = ends[k];
    }
    return sum;
}

double smp_filter_integral(const struct smp_filter *f)
{
    const struct smpi_filter_family *fam = family_of(f);
    if (!fam)
        return NAN;
    if (fam->odd)
        return 0.0;
    if (fam->integral)
        return fam->integral(f);
    struct quad_ctx q = { f, fam, 0.0, 0 };
    return 2.0 * quad_half(&q);
}

double smp_filter_integral2(const struct smp_filter *f)
{
    if (f->shape == SMP_FILTER_SEPARABLE) {
        double i = smp_filter_integral(f);
        return i * i;
    }
    double out[2];
    smp_filter_response2(f, 0.0, 0.0, out);
    return out[0];
}

double smpi_filter_response_quadrature(const struct smp_filter *f, double nu)
{
    struct quad_ctx q = { f, family_of(f), fabs(nu), 1 };
    return 2.0 * quad_half(&q);
}

void smp_filter_response(const struct smp_filter *f, double nu, double out[2])
{
    const struct smpi_filter_family *fam = family_of(f);
    out[0] = out[1] = 0.0;
    if (!fam || !isfinite(nu))
        return;
    if (fam->odd) {
        /* k odd: F = -2i int_0^r k(x) sin(2 pi nu x) dx. */
        struct quad_ctx q = { f, fam, nu, 2 };
        out[1] = -2.0 * quad_half(&q);
    } else if (fam->response) {
        out[0] = fam->response(f, fabs(nu));
    } else {
        struct quad_ctx q = { f, fam, fabs(nu), 1 };
        out[0] = 2.0 * quad_half(&q);
    }
}

void smp_filter_response2(const struct smp_filter *f, double u, double v, double out[2])
{
    if (f->shape == SMP_FILTER_SEPARABLE) {
        double a[2], b[2];
        smp_filter_response(f, u, a);
        smp_filter_response(f, v, b);
        out[0] = a[0] * b[0] - a[1] * b[1];
        out[1] = a[0] * b[1] + a[1] * b[0];
        return;
    }
    const struct smpi_filter_family *fam = family_of(f);
    out[0] = out[1] = 0.0;
    if (!fam || !isfinite(u) || !isfinite(v))
        return;
    /* Radial: the Hankel transform of order 0 (Bracewell, ch. 12). */
    struct quad_ctx q = { f, fam, hypot(u, v), 3 };
    out[0] = quad_half(&q);
}
