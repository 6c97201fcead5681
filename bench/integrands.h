/* Test integrands on [0,1)^d with their exact integrals, for the convergence
 * benchmark.  Genz (1984) "Testing multidimensional integration routines"
 * families with fixed parameters, plus a disk indicator (UTK's integration
 * tests use the same kinds: smooth Gaussians and discontinuous shapes). */
#ifndef BENCH_INTEGRANDS_H
#define BENCH_INTEGRANDS_H

#include <math.h>

#define PI 3.14159265358979323846

struct integrand {
    const char *name;
    int smooth;
    double (*f)(const double *x, unsigned d);
    double (*exact)(unsigned d);
};

/* Gaussian: prod exp(-a^2 (x_j - 1/2)^2), a = 2;  int = prod sqrt(pi)/a erf(a/2). */
static double gauss_f(const double *x, unsigned d)
{
    double s = 0;
    for (unsigned j = 0; j < d; j++)
        s += (x[j] - 0.5) * (x[j] - 0.5);
    return exp(-4.0 * s);
}
static double gauss_exact(unsigned d)
{
    return pow(sqrt(PI) / 2.0 * erf(1.0), d);
}

/* Product of cosines: prod (1 + cos(2 pi x_j + j)) / 1, int = 1 (each factor
 * integrates to 1 over a whole period). */
static double cosprod_f(const double *x, unsigned d)
{
    double p = 1;
    for (unsigned j = 0; j < d; j++)
        p *= 1.0 + 0.5 * cos(2 * PI * x[j] + j);
    return p;
}
static double cosprod_exact(unsigned d) { (void)d; return 1.0; }

/* Genz oscillatory: cos(2 pi u + sum a_j x_j), u = 0.3, a_j = 4.5 / d^(1/2)... kept
 * simple: a_j = 1.  int = Re[e^{i 2 pi u} prod (e^{i a} - 1)/(i a)] with a = 1. */
static double osc_f(const double *x, unsigned d)
{
    double s = 2 * PI * 0.3;
    for (unsigned j = 0; j < d; j++)
        s += x[j];
    return cos(s);
}
static double osc_exact(unsigned d)
{
    /* (e^{i} - 1)/i = sin 1 + i (1 - cos 1) = r e^{i phi} */
    double re = sin(1.0), im = 1.0 - cos(1.0);
    double r = hypot(re, im), phi = atan2(im, re);
    return pow(r, d) * cos(2 * PI * 0.3 + d * phi);
}

/* Genz product peak: prod 1 / (a^-2 + (x_j - u)^2), a = 5, u = 0.4;
 * int = prod a (atan(a (1 - u)) + atan(a u)). */
static double peak_f(const double *x, unsigned d)
{
    double p = 1;
    for (unsigned j = 0; j < d; j++)
        p *= 1.0 / (1.0 / 25.0 + (x[j] - 0.4) * (x[j] - 0.4));
    return p;
}
static double peak_exact(unsigned d)
{
    return pow(5.0 * (atan(5.0 * 0.6) + atan(5.0 * 0.4)), d);
}

/* Genz discontinuous: exp(sum x_j) where x_1 < 0.6 and x_2 < 0.5, else 0;
 * int = (e^0.6 - 1)(e^0.5 - 1)(e - 1)^(d-2). */
static double disc_f(const double *x, unsigned d)
{
    if (x[0] >= 0.6 || (d > 1 && x[1] >= 0.5))
        return 0.0;
    double s = 0;
    for (unsigned j = 0; j < d; j++)
        s += x[j];
    return exp(s);
}
static double disc_exact(unsigned d)
{
    if (d == 1)
        return expm1(0.6);
    return expm1(0.6) * expm1(0.5) * pow(expm1(1.0), d - 2);
}

/* Disk indicator in the first two coordinates: centre (0.5, 0.5), r = 0.4;
 * int = pi r^2 (the disk lies inside the square). */
static double disk_f(const double *x, unsigned d)
{
    (void)d;
    double dx = x[0] - 0.5, dy = x[1] - 0.5;
    return dx * dx + dy * dy < 0.16 ? 1.0 : 0.0;
}
static double disk_exact(unsigned d) { (void)d; return PI * 0.16; }

static const struct integrand integrands[] = {
    {"gaussian", 1, gauss_f, gauss_exact},
    {"cosprod", 1, cosprod_f, cosprod_exact},
    {"oscillatory", 1, osc_f, osc_exact},
    {"productpeak", 1, peak_f, peak_exact},
    {"discontinuous", 0, disc_f, disc_exact},
    {"disk", 0, disk_f, disk_exact},
};

#endif
