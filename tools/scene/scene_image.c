/* image:FILE: a texture stretched over the image plane, bilinear between
 * texel centres, clamped at the borders; RGB textures by luminance
 * (Rec. 709 weights). */
#include "scene/scene.h"

#include <math.h>

static double texel(const struct image *t, int x, int y)
{
    x = x < 0 ? 0 : x >= t->w ? t->w - 1 : x;
    y = y < 0 ? 0 : y >= t->h ? t->h - 1 : y;
    const float *p = t->px + ((size_t)y * t->w + x) * t->c;
    return t->c >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
}

static double image_eval(const struct scene *s, const double *u)
{
    const struct image *t = &s->tex;
    double x = u[0] * t->w - 0.5, y = u[1] * t->h - 0.5;
    double fx = floor(x), fy = floor(y), ax = x - fx, ay = y - fy;
    int ix = (int)fx, iy = (int)fy;
    double top = texel(t, ix, iy) + ax * (texel(t, ix + 1, iy) - texel(t, ix, iy));
    double bot = texel(t, ix, iy + 1) + ax * (texel(t, ix + 1, iy + 1) - texel(t, ix, iy + 1));
    return top + ay * (bot - top);
}

const struct scene_kind scene_image = {
    "image", "image:FILE, a PNG or EXR texture over the image plane, bilinear", 2,
    { NULL }, { 0 }, image_eval, NULL,
};
