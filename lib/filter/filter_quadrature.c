/* Gauss-Legendre quadrature, 16 nodes per panel: exact for polynomials of
 * degree 31, so a smooth kernel on panels a fraction of a lobe wide is
 * integrated to rounding.  Nodes and weights from the roots of P16 (computed
 * to 40 digits with mpmath; Abramowitz & Stegun table 25.4 agrees).  Over a
 * filter's support the panels end at the kernel's breakpoints and are at most
 * a quarter of a unit (a quarter lobe of sinc) wide.  The kernel is reached
 * through the filter's own family pointer: this file depends on no other of
 * the filter's. */
#include "filter/filter_impl.h"

static const double gl16[8][2] = {
    { 0.989400934991649932596, 0.0271524594117540948518 },
    { 0.944575023073232576078, 0.0622535239386478928628 },
    { 0.86563120238783174388, 0.0951585116824927848099 },
    { 0.755404408355003033895, 0.124628971255533872052 },
    { 0.617876244402643748447, 0.149595988816576732082 },
    { 0.458016777657227386342, 0.169156519395002538189 },
    { 0.28160355077925891323, 0.182603415044923588867 },
    { 0.0950125098376374401853, 0.189450610455068496285 },
};

/* Gauss-Legendre quadrature of g over [a, b] in `panels` equal panels. */
static double quad_gl(double (*g)(const void *ctx, double x), const void *ctx,
                      double a, double b, unsigned panels)
{
    double h = (b - a) / panels, sum = 0.0, comp = 0.0;
    for (unsigned p = 0; p < panels; p++) {
        /* One panel, symmetric node pairs about its midpoint. */
        double mid = a + (p + 0.5) * h, half = 0.5 * h, s = 0.0;
        for (int k = 0; k < 8; k++)
            s += gl16[k][1] * (g(ctx, mid - half * gl16[k][0]) + g(ctx, mid + half * gl16[k][0]));
        /* Kahan summation over the panels. */
        double y = s * half - comp, t = sum + y;
        comp = (t - sum) - y;
        sum = t;
    }
    return sum;
}

struct quad_ctx {
    const struct smp_filter *f;
    double nu;
    enum smpi_filter_integrand what;
};

static double quad_integrand(const void *ctx, double a)
{
    const struct quad_ctx *q = ctx;
    double k = q->f->fam->eval(q->f, a);
    switch (q->what) {
    /* cos(2 pi nu a) as cospi(2 nu a): the same bits everywhere (and J0
     * the library's own, lib/core/elementary.c). */
    case SMPI_QUAD_COS: return k * smpi_cospi(2.0 * q->nu * a);
    case SMPI_QUAD_SIN: return k * smpi_sinpi(2.0 * q->nu * a);
    case SMPI_QUAD_HANKEL: return 2.0 * SMP_PI * a * k * smpi_j0(2.0 * SMP_PI * q->nu * a);
    default: return k;
    }
}

double smpi_filter_quad_half(const struct smp_filter *f, double nu, enum smpi_filter_integrand what)
{
    const struct quad_ctx q = { f, nu, what };
    double r = f->p.radius, lo = 0.0, sum = 0.0;
    double step = 0.25 / (1.0 + 2.0 * fabs(nu));
    double ends[3] = { 0, 0, r };
    for (int k = 0; k < 2; k++)
        ends[k] = f->fam->breaks[k] > 0.0 ? f->fam->breaks[k] * r : 0.0;
    for (int k = 0; k < 3; k++) {
        if (!(ends[k] > lo))
            continue;
        double panels = ceil((ends[k] - lo) / step);
        sum += quad_gl(quad_integrand, &q, lo, ends[k], panels < 1e6 ? (unsigned)panels : 1000000u);
        lo = ends[k];
    }
    return sum;
}

double smpi_filter_response_quadrature(const struct smp_filter *f, double nu)
{
    return 2.0 * smpi_filter_quad_half(f, fabs(nu), SMPI_QUAD_COS);
}
