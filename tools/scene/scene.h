/* The scenes recon renders: functions of the image plane (and, for some,
 * of the lens or the shutter time), each declaring the sample dimensions it
 * reads.  Pure maths but for image:FILE, which reads a texture, so they live
 * with the tools rather than in the library. */
#ifndef SCENE_H
#define SCENE_H

#include <stddef.h>

#include "imageio/imageio.h"

struct scene;

struct scene_kind {
    const char *name;
    const char *summary;
    unsigned dims;                 /* sample dimensions read: 2 = image plane only */
    const char *keys[6];           /* parameters, NULL-terminated ... */
    double defaults[6];            /* ... and their defaults */
    /* The value at u (u[0], u[1] in [0,1) across and down the image; u[2..]
     * the further dimensions). */
    double (*eval)(const struct scene *s, const double *u);
    /* The exact average over pixel (px, py), or NULL when there is none. */
    double (*box)(const struct scene *s, int px, int py);
};

struct scene {
    const struct scene_kind *kind;
    int w, h;                      /* the image, for scenes sized in pixels */
    double inv_half_w;             /* 2 / w */
    double p[6];                   /* parameters, in the order of kind->keys */
    struct image tex;              /* image:FILE */
};

/* Creates a scene from "NAME[:k=v,...]" or "image:FILE" for a w x h image;
 * -1 with one line in err for an unknown name or parameter, a bad value or
 * an unreadable texture. */
int scene_create(const char *spec, int w, int h, struct scene *out, char *err, size_t errlen);
void scene_free(struct scene *s);
static inline double scene_eval(const struct scene *s, const double *u)
{
    return s->kind->eval(s, u);
}

/* Every kind, for --help and the man page: how many and entry k. */
size_t scene_kind_count(void);
const struct scene_kind *scene_kind_at(size_t k);

/* 1 inside the disk of scene parameter p[0] (radius, fraction of the
 * height) centred at (cx, h/2), 0 outside: shared by disk, defocus, motion. */
double scene_disk_at(const struct scene *s, double x, double y, double cx);

/* The families. */
extern const struct scene_kind scene_constant, scene_zoneplate, scene_checker,
    scene_edge, scene_disk, scene_image, scene_defocus, scene_motion;

#endif
