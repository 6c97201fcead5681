/* The plane scenes: constant, zone plate, slanted edge, disk, and the
 * perspective checkerboard of the lecture notes.  Coordinates in pixels:
 * X = u0 w across, Y = u1 h down. */
#include "scene/scene.h"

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
 * It is evaluated tens of millions of times, so its cosine is a short
 * polynomial on the reduced phase a in [0, 1] half-turns, without a fold:
 * cos(pi a) = sin(pi b), b = 1/2 - a in [-1/2, 1/2], and sin(pi b) is
 * b P(b^2), P of degree 6, near-minimax in the absolute error (Lawson's
 * iteration on Chebyshev nodes).  Its error, measured on 400001 points with
 * the rounding of this evaluation, is below 4.4e-14, so the scene value
 * errs by less than 2.2e-14: six orders below a float's spacing at 1/2
 * (3e-8), far below an 8-bit output step.  (tests/test_recon.c checks the
 * scene against libm's cos to 1e-13.) */
static double sin_halfturn(double b)
{
    /* By Estrin's scheme (pairs, then pairs of pairs): a short chain. */
    static const double c[7] = {
        3.1415926535886221, -5.1677127798741278, 2.5501640322671029, -0.59926438405161175,
        0.0821444622879553, -0.0073629423482855349, 0.00044618417528057138,
    };
    double s = b * b, s2 = s * s, s4 = s2 * s2;
    return b * ((c[0] + c[1] * s) + (c[2] + c[3] * s) * s2 + ((c[4] + c[5] * s) + c[6] * s2) * s4);
}

static double zoneplate_eval(const struct scene *s, const double *u)
{
    double x = (u[0] - 0.5) * s->w, y = (u[1] - 0.5) * s->h;
    /* The phase in half-turns, t = f r^2 / R >= 0, reduced exactly to
     * [-1, 1] (t - 2 round(t/2)); cos is even. */
    double t = fabs(s->p[0] * (x * x + y * y) * s->inv_half_w);
    /* Past 2^53 half-turns (a huge f) the phase has no fraction left, and
     * the cast below would overflow: it is taken as 0. */
    if (!(t < 0x1p53))
        t = 0.0;
    long long n = (long long)(0.5 * t + 0.5);
    double a = fabs(t - 2.0 * (double)n);
    return 0.5 + 0.5 * sin_halfturn(0.5 - a);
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
    double fi = floor(x / s->p[3]), fj = floor(z / s->p[3]);
    /* Squares 2^60 away (or a zero size): the parity is lost to rounding,
     * and the casts would overflow; the board's average is the value. */
    if (!(fabs(fi) < 0x1p60 && fabs(fj) < 0x1p60))
        return 0.5;
    return (((long long)fi + (long long)fj) & 1) ? 1.0 : 0.0;
}

const struct scene_kind scene_checker = {
    "checker", "an infinite checkerboard in perspective, to the horizon", 2,
    { "height", "fov", "horizon", "size", NULL }, { 1.0, 60.0, 0.3, 1.0 }, checker_eval, NULL,
};
