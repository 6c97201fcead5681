/* The plane scenes: constant, zone plate, slanted edge, disk, and the
 * perspective checkerboard of the lecture notes.  Coordinates in pixels:
 * X = u0 w across, Y = u1 h down. */
#include "scene.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

/* ---- constant: v everywhere, its box average exact. */
static double constant_eval(const struct scene *s, const double *u)
{
    (void)u;
    return s->p[0];
}

static double constant_box(const struct scene *s, int px, int py)
{
    (void)px; (void)py;
    return s->p[0];
}

const struct scene_kind scene_constant = {
    "constant", "the value v everywhere (reconstruction must be exact)", 2,
    { "v", NULL }, { 0.5 }, constant_eval, constant_box,
};

/* ---- zoneplate: 1/2 + 1/2 cos(pi f r^2 / R), r from the centre, R = w/2:
 * the local frequency f r / R cycles per pixel rises linearly from the
 * centre and is f (default: Nyquist) at the left and right edges.
 * It is evaluated tens of millions of times, so its cosine is the Taylor
 * polynomial of cos z on the reduced argument z in [0, pi/2], 11 terms in
 * z^2 (truncation below 2e-17), branch-free: absolute error ~1e-16, which is
 * what a value in [0,1] needs. */
static double cos_quarter(double z)
{
    /* a_k = (-1)^k / (2k)!, k = 0 .. 10, in w = z^2, by Estrin's scheme
     * (pairs, then pairs of pairs): a short dependency chain. */
    static const double a[11] = {
        1.0, -1.0 / 2.0, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0, -1.0 / 3628800.0,
        1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0,
        -1.0 / 6402373705728000.0, 1.0 / 2432902008176640000.0,
    };
    double w = z * z, w2 = w * w, w4 = w2 * w2, w8 = w4 * w4;
    double p01 = a[0] + a[1] * w, p23 = a[2] + a[3] * w, p45 = a[4] + a[5] * w;
    double p67 = a[6] + a[7] * w, p89 = a[8] + a[9] * w;
    double q0 = p01 + p23 * w2, q1 = p45 + p67 * w2, q2 = p89 + a[10] * w2;
    return (q0 + q1 * w4) + q2 * w8;
}

static double zoneplate_eval(const struct scene *s, const double *u)
{
    double x = (u[0] - 0.5) * s->w, y = (u[1] - 0.5) * s->h;
    /* The phase in half-turns, t = f r^2 / R >= 0, reduced exactly to
     * [-1, 1] (t - 2 round(t/2)), folded to a quarter turn. */
    double t = s->p[0] * (x * x + y * y) * s->inv_half_w;
    long long n = (long long)(0.5 * t + 0.5);
    double a = fabs(t - 2.0 * (double)n);
    /* Branch-free (the rings make the fold unpredictable): m = 1 folds
     * a to 1 - a and flips the sign. */
    double m = (double)(a > 0.5);
    double c = cos_quarter(PI * (a + m * (1.0 - 2.0 * a)));
    return 0.5 + 0.5 * (1.0 - 2.0 * m) * c;
}

const struct scene_kind scene_zoneplate = {
    "zoneplate", "concentric rings whose frequency reaches f cycles/pixel at the edges", 2,
    { "f", NULL }, { 0.5 }, zoneplate_eval, NULL,
};

/* ---- edge: hi on one side of a line through the centre at `angle`
 * degrees from the vertical, lo on the other (ISO 12233's slanted edge). */
static double edge_side(const struct scene *s, double x, double y)
{
    double a = s->p[0] * PI / 180.0;
    return (x - 0.5 * s->w) * cos(a) - (y - 0.5 * s->h) * sin(a);
}

static double edge_eval(const struct scene *s, const double *u)
{
    return edge_side(s, u[0] * s->w, u[1] * s->h) >= 0.0 ? s->p[2] : s->p[1];
}

/* The area of the unit pixel on the hi side: the half-plane clips the
 * square to a convex polygon (Sutherland-Hodgman), shoelace area. */
static double edge_box(const struct scene *s, int px, int py)
{
    double vx[4] = { px, px + 1.0, px + 1.0, px }, vy[4] = { py, py, py + 1.0, py + 1.0 };
    double ox[8], oy[8];
    int n = 0;
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) % 4;
        double di = edge_side(s, vx[i], vy[i]), dj = edge_side(s, vx[j], vy[j]);
        if (di >= 0) { ox[n] = vx[i]; oy[n++] = vy[i]; }
        if ((di >= 0) != (dj >= 0)) {
            double t = di / (di - dj);
            ox[n] = vx[i] + t * (vx[j] - vx[i]);
            oy[n++] = vy[i] + t * (vy[j] - vy[i]);
        }
    }
    double area = 0;
    for (int i = 0; i < n; i++)
        area += ox[i] * oy[(i + 1) % n] - ox[(i + 1) % n] * oy[i];
    area = fabs(area) * 0.5;
    return s->p[1] + (s->p[2] - s->p[1]) * area;
}

const struct scene_kind scene_edge = {
    "edge", "a slanted edge through the centre, angle in degrees from vertical", 2,
    { "angle", "lo", "hi", NULL }, { 5.0, 0.0, 1.0 }, edge_eval, edge_box,
};

/* ---- disk: 1 inside a disk of radius r (a fraction of the height) at the
 * centre, 0 outside. */
double scene_disk_at(const struct scene *s, double x, double y, double cx)
{
    double dx = x - cx, dy = y - 0.5 * s->h, rr = s->p[0] * s->h;
    return dx * dx + dy * dy <= rr * rr ? 1.0 : 0.0;
}

static double disk_eval(const struct scene *s, const double *u)
{
    return scene_disk_at(s, u[0] * s->w, u[1] * s->h, 0.5 * s->w);
}

const struct scene_kind scene_disk = {
    "disk", "a disk of radius r (fraction of the height) at the centre", 2,
    { "r", NULL }, { 0.35 }, disk_eval, NULL,
};

/* ---- checker: the infinite checkerboard of the lecture notes, a ground
 * plane `height` below a pinhole camera looking at the horizon, vertical
 * field of view `fov` degrees, horizon `horizon` of the way down; squares of
 * side `size`; the sky is 1/2. */
static double checker_eval(const struct scene *s, const double *u)
{
    double t = tan(0.5 * s->p[1] * PI / 180.0) / (0.5 * s->h);
    double sx = (u[0] * s->w - 0.5 * s->w) * t, sy = (u[1] * s->h - s->p[2] * s->h) * t;
    if (!(sy > 0.0))
        return 0.5;
    double z = s->p[0] / sy, x = sx * z;
    long long i = (long long)floor(x / s->p[3]), j = (long long)floor(z / s->p[3]);
    return ((i + j) & 1) ? 1.0 : 0.0;
}

const struct scene_kind scene_checker = {
    "checker", "an infinite checkerboard in perspective, to the horizon", 2,
    { "height", "fov", "horizon", "size", NULL }, { 1.0, 60.0, 0.3, 1.0 }, checker_eval, NULL,
};
