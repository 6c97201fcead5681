/* Reconstruction filters (PBRT 7.8): 1-D kernels, their 2-D separable and
 * radial forms, integrals, frequency responses, importance sampling and a
 * tabulated fast path.  Included by <sampling.h>.
 *
 * A filter is described by a plain struct smp_filter_params (the caller's:
 * smp_filter_params_default() sets a family's defaults by name, the caller
 * may change any field) and made, validated and with its derived constants
 * computed, by smp_filter_create() into an opaque smp_filter: no filter
 * exists in an unprepared state.
 *
 * Ownership, one rule for the three objects (smp_filter, smp_filter_sampler,
 * smp_filter_table): each is allocated by its _create() and released by its
 * _free(), which takes NULL.  A sampler or a table keeps what it needs of the
 * filter, so the filter may be freed first.  The pointers the getters return
 * (smp_filter_get_params(), smp_filter_table_get_view()) are borrowed: read
 * only, valid until the object is freed.
 *
 * Every evaluation is a pure function of a filter; only the support |x| <=
 * radius is evaluated (zero outside), no NaN for any finite argument, 0 for
 * infinities. */
#ifndef SAMPLING_FILTER_H
#define SAMPLING_FILTER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

enum smp_filter_kind {
    SMP_FILTER_BOX = 0,
    SMP_FILTER_TENT,             /* triangle: 1 - |x|/r */
    SMP_FILTER_GAUSSIAN,         /* exp(-x^2/2s^2) - exp(-r^2/2s^2) (pbrt) */
    SMP_FILTER_MITCHELL,         /* Mitchell-Netravali (B, C), on t = 2|x|/r */
    SMP_FILTER_LANCZOS,          /* sinc(x) sinc(x/tau) */
    SMP_FILTER_SINC,             /* sinc(x), truncated or windowed */
    SMP_FILTER_BLACKMAN_HARRIS,  /* the 4-term window as a kernel */
    SMP_FILTER_COSC,             /* sinc'(x) = cos(pi x)/x - sin(pi x)/(pi x^2) */
    SMP_FILTER_KIND_COUNT
};

/* Windows for sinc and cosc, on x/r in [-1, 1]. */
enum smp_window {
    SMP_WINDOW_NONE = 0,         /* plain truncation at the radius */
    SMP_WINDOW_HANN,
    SMP_WINDOW_BLACKMAN,         /* 0.42 + 0.5 cos + 0.08 cos 2 */
    SMP_WINDOW_KAISER,           /* I0(alpha sqrt(1 - (x/r)^2)) / I0(alpha) */
    SMP_WINDOW_BLACKMAN_HARRIS,
    SMP_WINDOW_COUNT
};

enum smp_filter_shape {
    SMP_FILTER_SEPARABLE = 0,    /* k(x) k(y) */
    SMP_FILTER_RADIAL            /* k(sqrt(x^2 + y^2)) */
};

/* What a filter is made from; each family reads only its own fields. */
struct smp_filter_params {
    enum smp_filter_kind kind;
    enum smp_filter_shape shape;
    double radius;               /* support [-radius, radius], in (0, 1e6) */
    double sigma;                /* gaussian: standard deviation, in (0, 1e6) */
    double b, c;                 /* mitchell: B and C, finite, |B|, |C| <= 1000 */
    double tau;                  /* lanczos: lobes of the window sinc, in (0, 1e6) */
    enum smp_window window;      /* sinc, cosc */
    double alpha;                /* kaiser window: shape, in [0, 100] */
};

typedef struct smp_filter smp_filter;

/* Sets *p to the defaults of a family by name (box, tent or triangle,
 * gaussian, mitchell, catmull-rom, bspline, lanczos, sinc, blackman-harris,
 * cosc).  SMP_EINVAL for an unknown name (*p is then zeroed). */
int smp_filter_params_default(struct smp_filter_params *p, const char *name);
/* Validates *p and makes the filter, its derived constants computed.
 * SMP_EINVAL for a parameter out of range, SMP_ENOMEM; *out untouched on
 * failure. */
int smp_filter_create(const struct smp_filter_params *p, smp_filter **out);
void smp_filter_free(smp_filter *f);
/* The parameters the filter was made from (borrowed). */
const struct smp_filter_params *smp_filter_get_params(const smp_filter *f);
/* The canonical family name, and window names <-> values (NULL / -1). */
const char *smp_filter_name(enum smp_filter_kind k);
const char *smp_window_name(enum smp_window w);
int smp_window_from_name(const char *name);
/* Does the kernel take negative values anywhere? */
int smp_filter_has_negative_lobes(const smp_filter *f);

/* Evaluation: the 1-D kernel, and the 2-D form of the filter's shape. */
double smp_filter_eval(const smp_filter *f, double x);
double smp_filter_eval2(const smp_filter *f, double x, double y);
double smp_filter_radius(const smp_filter *f);

/* Integrals over the support, closed form where one exists (box, tent,
 * gaussian, mitchell, cosc), Gauss-Legendre to ~1e-14 otherwise. */
double smp_filter_integral(const smp_filter *f);
double smp_filter_integral2(const smp_filter *f);

/* Frequency response F(nu) = integral k(x) exp(-2 pi i nu x) dx, as
 * out[0] + i out[1] (cycles per unit of x).  Closed forms for box, tent,
 * blackman-harris and mitchell (above pi nu r = 1), quadrature otherwise.  The 2-D form at (u, v): the product for separable
 * filters, the Hankel transform 2 pi int k(r) J0(2 pi q r) r dr for radial. */
void smp_filter_response(const smp_filter *f, double nu, double out[2]);
void smp_filter_response2(const smp_filter *f, double u, double v, double out[2]);

/* Importance sampling (as pbrt-v4's FilterSampler): a piecewise-constant
 * distribution over |k| on a grid of `cells` per unit of radius per axis
 * (0: 32), an offset p with density pdf(p) and weight k(p) / pdf(p), whose
 * sign carries the negative lobes: E[w g(p)] = integral k g. */
typedef struct smp_filter_sampler smp_filter_sampler;
int smp_filter_sampler_create(const smp_filter *f, unsigned cells,
                              smp_filter_sampler **out);
void smp_filter_sampler_free(smp_filter_sampler *s);
/* u0, u1 in [0,1); writes the offset (x, y) and returns the weight. */
double smp_filter_sample(const smp_filter_sampler *s, double u0, double u1,
                         double *x, double *y);
/* The 1-D sampler of the same kind, on the kernel itself (u in [0,1)). */
double smp_filter_sample1(const smp_filter_sampler *s, double u, double *x);

/* The tabulated fast path: k(|x|) linearly interpolated from a table whose
 * size follows the absolute error asked for (tol > 0); the error reached,
 * measured on a grid 16 times finer than the table, is in max_error.  An
 * odd kernel (cosc) is tabulated on |x| too and its sign applied: odd = 1
 * in the view, the value at x < 0 the negated one at |x| (0 at 0, as
 * k(0) = 0).  SMP_ERANGE past 2^24 cells.  The view is the
 * table's contents, read only, for an inline evaluation (recon's inner
 * loop) or a caller's own layout of the values. */
typedef struct smp_filter_table smp_filter_table;
struct smp_filter_table_view {
    double radius, scale;        /* scale = cells per unit of |x| */
    double limit;                /* n, as a double */
    size_t n;                    /* cells; n + 2 values, v[n + 1] = 0 */
    double max_error;
    const double *v;
    int odd;                     /* k(-x) = -k(x): the sign of x applied */
};
int smp_filter_table_create(const smp_filter *f, double tol, smp_filter_table **out);
void smp_filter_table_free(smp_filter_table *t);
const struct smp_filter_table_view *smp_filter_table_get_view(const smp_filter_table *t);
static inline double smp_filter_table_eval(const struct smp_filter_table_view *t, double x)
{
    double a = (x < 0 ? -x : x) * t->scale;
    if (!(a < t->limit))
        return 0.0;
    long i = (long)a;   /* signed: a cheap conversion; a < n <= 2^24 */
    double fr = a - (double)i;
    double k = t->v[i] + fr * (t->v[i + 1] - t->v[i]);
    return t->odd && x < 0 ? -k : k;
}

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
