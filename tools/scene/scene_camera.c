/* Scenes that read more than the image plane: a disk seen through a thin
 * lens (dimensions 2, 3: the lens position) and a disk moving during the
 * shutter (dimension 2: the time), as in PBRT 5.2 and 6.2.  Both blur the
 * disk of scene_disk. */
#include "scene/scene.h"

#include "sampling.h"

/* Shirley-Chiu concentric mapping of the square onto the unit disk
 * (PBRT 13.6.2): the library's smp_warp_disk, whose sine and cosine are its
 * own (libm's differ by an ulp between platforms; the same bits on every
 * target, as the samples themselves). */
static void concentric_disk(double u0, double u1, double *x, double *y)
{
    const double u[2] = {u0, u1};
    double p[2];
    smp_warp_disk(u, p);
    *x = p[0];
    *y = p[1];
}

/* defocus: the disk (radius r of the height) behind a lens whose circle of
 * confusion has radius coc pixels. */
static double defocus_eval(const struct scene *s, const double *u)
{
    double lx, ly;
    concentric_disk(u[2], u[3], &lx, &ly);
    return scene_disk_at(s, u[0] * s->w + s->p[1] * lx, u[1] * s->h + s->p[1] * ly, 0.5 * s->w);
}

const struct scene_kind scene_defocus = {
    "defocus", "the disk out of focus: reads the lens (dimensions 3 and 4)", 4,
    { "r", "coc", NULL }, { 0.35, 8.0 }, defocus_eval, NULL,
};

/* motion: the disk moving `dist` pixels to the right while the shutter is
 * open (time u[2] in [0,1)). */
static double motion_eval(const struct scene *s, const double *u)
{
    double cx = 0.5 * s->w + (u[2] - 0.5) * s->p[1];
    return scene_disk_at(s, u[0] * s->w, u[1] * s->h, cx);
}

const struct scene_kind scene_motion = {
    "motion", "the disk moving during the shutter: reads the time (dimension 3)", 3,
    { "r", "dist", NULL }, { 0.35, 40.0 }, motion_eval, NULL,
};
