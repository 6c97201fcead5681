/* The spherical cap discrepancy of points on the unit sphere S^2,
 *   D = sup over caps C of | #(points in C) / n - area(C) / (4 pi) |,
 * caps C(c, h) = { x : x . c >= h } (closed) and > h (open), area fraction
 * (1 - h) / 2 (Archimedes).  A documented approximation with a bound:
 *
 * For one centre c the sup over every height is exact: with the dots t_i =
 * c . p_i sorted, the count is a step function of h and the area linear, so
 * the extremes are at the distinct levels v of the dots, the closed cap at v
 * (count #{t >= v}, area (1 - v)/2: count - area largest) and the open one
 * (count #{t > v}: area - count largest), and the whole/empty caps.  The
 * centres are the n points themselves and the centres of a K x K grid on each
 * face of the cube, radially projected.
 *
 * The bound: every direction lies within delta of a grid centre, and a cap
 * C(c, rho) of angular radius rho lies between C(c', rho - delta) and
 * C(c', rho + delta) for the centre c' within delta of c, whose area
 * fractions (1 - cos)/2 differ from C's by at most delta/2 (the derivative
 * sin(rho)/2 <= 1/2).  So lower <= D <= lower + delta/2 = upper, lower
 * attained by a cap.  delta: a face cell of side 2/K has half-diagonal
 * sqrt(2)/K, the radial projection x -> x/|x| is 1-Lipschitz for |x| >= 1
 * (it is the nearest-point projection onto the unit ball), so the chord is
 * at most sqrt(2)/K and the angle 2 asin(chord/2) <= (pi/3) chord for chords
 * <= 1 (asin(y)/y increases, pi/3 at y = 1/2): delta <= (pi/3) sqrt(2)/K.
 * Cost 6 K^2 sorts of n dots: O(K^2 n log n). */
#include <math.h>
#include <stdlib.h>

#include "sampling.h"

static int cmp_desc(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x < y) - (x > y);
}

/* The exact sup over heights for centre c (unit), dots into t. */
static double centre_sup(const double *p, size_t n, const double c[3], double *t)
{
    for (size_t i = 0; i < n; i++)
        t[i] = p[3 * i] * c[0] + p[3 * i + 1] * c[1] + p[3 * i + 2] * c[2];
    qsort(t, n, sizeof *t, cmp_desc);
    double best = 0, inv = 1.0 / (double)n;
    for (size_t k = 0; k < n;) {
        double v = t[k];
        size_t above = k;                 /* #{t > v} */
        while (k < n && t[k] == v)
            k++;
        double area = 0.5 * (1.0 - (v > 1 ? 1 : v < -1 ? -1 : v));
        double closed = (double)k * inv - area, open = area - (double)above * inv;
        best = closed > best ? closed : best;
        best = open > best ? open : best;
    }
    return best;
}

int smp_cap_discrepancy(const double *x, size_t n, unsigned k, double *lower, double *upper)
{
    if (!x || n == 0 || !lower || !upper || k > 4096)
        return SMP_EINVAL;
    if (k == 0)
        k = 48;
    double *p = malloc(3 * n * sizeof *p), *t = malloc(n * sizeof *t);
    if (!p || !t) {
        free(p);
        free(t);
        return SMP_ENOMEM;
    }
    int rc = SMP_OK;
    for (size_t i = 0; i < n && rc == SMP_OK; i++) {
        double r = sqrt(x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1] + x[3 * i + 2] * x[3 * i + 2]);
        /* on the sphere to within a part in 10^6 (text files round); normalised */
        if (!(fabs(r - 1) <= 1e-6))
            rc = SMP_EINVAL;
        for (int j = 0; j < 3; j++)
            p[3 * i + j] = x[3 * i + j] / r;
    }
    double best = 0;
    for (size_t i = 0; i < n && rc == SMP_OK; i++) {   /* the points as centres */
        double s = centre_sup(p, n, p + 3 * i, t);
        best = s > best ? s : best;
    }
    for (unsigned f = 0; f < 6 && rc == SMP_OK; f++)
        for (unsigned a = 0; a < k; a++)
            for (unsigned b = 0; b < k; b++) {
                double q[3], u = (2.0 * a + 1.0) / k - 1.0, v = (2.0 * b + 1.0) / k - 1.0;
                unsigned ax = f / 2;
                q[ax] = f & 1 ? -1.0 : 1.0;
                q[(ax + 1) % 3] = u;
                q[(ax + 2) % 3] = v;
                double r = sqrt(1.0 + u * u + v * v);
                for (int j = 0; j < 3; j++)
                    q[j] /= r;
                double s = centre_sup(p, n, q, t);
                best = s > best ? s : best;
            }
    free(p);
    free(t);
    if (rc != SMP_OK)
        return rc;
    *lower = best;
    *upper = best + 0.5 * (3.14159265358979323846 / 3) * 1.4142135623730951 / k * (1 + 1e-15);
    if (*upper > 1)
        *upper = 1;
    return SMP_OK;
}
