/* The stratified warps of sampling/warp.h.  Sources:
 *  disk: P. Shirley and K. Chiu, "A Low Distortion Map Between Disk and
 *    Square", JGT 2(3), 1997 (PBRT 13.6.2's concentric map), and its inverse
 *    by the same sector split;
 *  triangle: E. Heitz, "A Low-Distortion Map Between Triangle and Square",
 *    2019: piecewise linear, Jacobian 1/2 everywhere;
 *  sphere, hemisphere: Archimedes' hat-box theorem (the zone between two
 *    planes has area 2 pi times its height), i.e. Lambert's cylindrical
 *    equal-area map: z uniform, longitude uniform;
 *  cosine: Malley's method, the concentric disk lifted onto the hemisphere
 *    (PBRT 13.6.3), density cos(theta)/pi.
 * Trigonometry in turns through core/elementary.h's sinpi/cospi; the inverses
 * need an arctangent, here of +, -, *, / and sqrt only (IEEE correctly
 * rounded, the same bits everywhere). */
#include <math.h>
#include <string.h>

#include "sampling.h"
#include "core/elementary.h"

static const char *const warp_names[SMP_WARP_COUNT] = { "disk", "triangle", "sphere",
                                                        "hemisphere", "cosine" };

const char *smp_warp_name(enum smp_warp w)
{
    return (unsigned)w < SMP_WARP_COUNT ? warp_names[w] : NULL;
}

int smp_warp_from_name(const char *name)
{
    for (int k = 0; name && k < SMP_WARP_COUNT; k++)
        if (strcmp(name, warp_names[k]) == 0)
            return k;
    return -1;
}

unsigned smp_warp_dims(enum smp_warp w)
{
    return (unsigned)w >= SMP_WARP_COUNT ? 0 : w <= SMP_WARP_TRIANGLE ? 2 : 3;
}

static double clamp_unit(double t)
{
    return t < 0 ? 0 : t < SMP_ONE_MINUS_EPSILON ? t : SMP_ONE_MINUS_EPSILON;
}

/* atan(t) / (pi/4) for |t| <= 1: two half-angle steps
 * tan(x/2) = tan x / (1 + sqrt(1 + tan^2 x)) bring |t| to tan(pi/16) < 0.2,
 * then the Taylor series of atan to x^31 (the next term < 0.2^33/33 ~ 1e-25
 * of x); atan = 4 atan(reduced).  Odd, exactly 0 at 0 and 1 at 1. */
static double atan_quarters(double t)
{
    if (t == 1.0 || t == -1.0)
        return t;
    double x = t;
    for (int k = 0; k < 2; k++)
        x = x / (1.0 + sqrt(1.0 + x * x));
    double x2 = x * x, s = 0;
    for (int k = 15; k >= 1; k--)          /* sum_k (-1)^k x^2k / (2k+1), Horner */
        s = (k & 1 ? -1.0 : 1.0) / (double)(2 * k + 1) + x2 * s;
    s = s * x2 * x + x;                    /* atan(x), x the reduced argument */
    return s * (16.0 / 3.14159265358979323846);
}

/* atan2(y, x) / (2 pi) in [0, 1) (0 at the origin). */
static double atan2_turns(double y, double x)
{
    double ax = fabs(x), ay = fabs(y), q;
    if (ax == 0 && ay == 0)
        return 0;
    /* the angle in [0, pi/2] of (ax, ay), in quarter turns (units of pi/2) */
    if (ay <= ax)
        q = atan_quarters(ay / ax) * 0.5;
    else
        q = 1.0 - atan_quarters(ax / ay) * 0.5;
    /* the quadrant */
    double turns;
    if (x >= 0 && y >= 0)
        turns = q;
    else if (x < 0 && y >= 0)
        turns = 2.0 - q;
    else if (x < 0)
        turns = 2.0 + q;
    else
        turns = 4.0 - q;
    turns *= 0.25;
    return turns < 1.0 ? turns : 0.0;
}

void smp_warp_disk(const double u[2], double p[2])
{
    double a = 2.0 * u[0] - 1.0, b = 2.0 * u[1] - 1.0, r, t;  /* t: the angle in turns of pi */
    if (a == 0 && b == 0) {
        p[0] = p[1] = 0;
        return;
    }
    if (fabs(a) > fabs(b)) {
        r = a;
        t = 0.25 * (b / a);                 /* theta = (pi/4)(b/a) */
    } else {
        r = b;
        t = 0.5 - 0.25 * (a / b);           /* theta = pi/2 - (pi/4)(a/b) */
    }
    double s, c;
    smpi_sincospi(t, &s, &c);
    p[0] = r * c;
    p[1] = r * s;
}

void smp_warp_disk_inverse(const double p[2], double u[2])
{
    double x = p[0], y = p[1], rad = smpi_hypot(x, y), a, b;
    if (rad == 0) {
        u[0] = u[1] = 0.5;
        return;
    }
    if (fabs(x) >= fabs(y)) {               /* |theta| <= pi/4 about the x axis: r = a */
        a = x < 0 ? -rad : rad;
        b = a * atan_quarters(y / x);
    } else {                                /* about the y axis: r = b */
        b = y < 0 ? -rad : rad;
        a = b * atan_quarters(x / y);
    }
    u[0] = clamp_unit(0.5 * (a + 1.0));
    u[1] = clamp_unit(0.5 * (b + 1.0));
}

void smp_warp_triangle(const double u[2], double p[2])
{
    if (u[1] > u[0]) {
        p[0] = 0.5 * u[0];
        p[1] = u[1] - p[0];
    } else {
        p[1] = 0.5 * u[1];
        p[0] = u[0] - p[1];
    }
}

void smp_warp_triangle_inverse(const double p[2], double u[2])
{
    if (p[1] > p[0]) {
        u[0] = 2.0 * p[0];
        u[1] = p[1] + p[0];
    } else {
        u[1] = 2.0 * p[1];
        u[0] = p[0] + p[1];
    }
    u[0] = clamp_unit(u[0]);
    u[1] = clamp_unit(u[1]);
}

/* z and the longitude 2 pi u1; r = sqrt(1 - z^2) given by the caller in a
 * form without cancellation near the poles. */
static void lift(double z, double r, double u1, double p[3])
{
    double s, c;
    smpi_sincospi(2.0 * u1, &s, &c);
    p[0] = r * c;
    p[1] = r * s;
    p[2] = z;
}

void smp_warp_sphere(const double u[2], double p[3])
{
    /* z = 1 - 2 u0; 1 - z^2 = 4 u0 (1 - u0) */
    double v = u[0] * (1.0 - u[0]);
    lift(1.0 - 2.0 * u[0], 2.0 * sqrt(v > 0 ? v : 0), u[1], p);
}

void smp_warp_sphere_inverse(const double p[3], double u[2])
{
    u[0] = clamp_unit(0.5 * (1.0 - p[2]));
    u[1] = clamp_unit(atan2_turns(p[1], p[0]));
}

void smp_warp_hemisphere(const double u[2], double p[3])
{
    /* z = 1 - u0; 1 - z^2 = u0 (2 - u0) */
    double v = u[0] * (2.0 - u[0]);
    lift(1.0 - u[0], sqrt(v > 0 ? v : 0), u[1], p);
}

void smp_warp_hemisphere_inverse(const double p[3], double u[2])
{
    u[0] = clamp_unit(1.0 - p[2]);
    u[1] = clamp_unit(atan2_turns(p[1], p[0]));
}

void smp_warp_cosine(const double u[2], double p[3])
{
    smp_warp_disk(u, p);
    double v = 1.0 - p[0] * p[0] - p[1] * p[1];
    p[2] = sqrt(v > 0 ? v : 0);
}

void smp_warp_cosine_inverse(const double p[3], double u[2])
{
    smp_warp_disk_inverse(p, u);            /* the projection onto the disk */
}

void smp_warp(enum smp_warp w, const double u[2], double *p)
{
    switch (w) {
    case SMP_WARP_DISK: smp_warp_disk(u, p); break;
    case SMP_WARP_TRIANGLE: smp_warp_triangle(u, p); break;
    case SMP_WARP_SPHERE: smp_warp_sphere(u, p); break;
    case SMP_WARP_HEMISPHERE: smp_warp_hemisphere(u, p); break;
    case SMP_WARP_COSINE: smp_warp_cosine(u, p); break;
    default: p[0] = p[1] = 0; break;
    }
}

void smp_warp_inverse(enum smp_warp w, const double *p, double u[2])
{
    switch (w) {
    case SMP_WARP_DISK: smp_warp_disk_inverse(p, u); break;
    case SMP_WARP_TRIANGLE: smp_warp_triangle_inverse(p, u); break;
    case SMP_WARP_SPHERE: smp_warp_sphere_inverse(p, u); break;
    case SMP_WARP_HEMISPHERE: smp_warp_hemisphere_inverse(p, u); break;
    case SMP_WARP_COSINE: smp_warp_cosine_inverse(p, u); break;
    default: u[0] = u[1] = 0; break;
    }
}
