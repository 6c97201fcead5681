/* Gauss-Legendre quadrature, 16 nodes per panel: exact for polynomials of
 * degree 31, so a smooth kernel on panels a fraction of a lobe wide is
 * integrated to rounding.  Nodes and weights from the roots of P16 (computed
 * to 40 digits with mpmath; Abramowitz & Stegun table 25.4 agrees). */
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

double smpi_quad_gl(double (*g)(const void *ctx, double x), const void *ctx,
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
