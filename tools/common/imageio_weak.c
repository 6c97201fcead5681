/* Temporary weak stand-ins for imageio.h, so that recon links and runs
 * before the image I/O module (imageio.c) is merged: its definitions, being
 * strong, replace these at link time.  PNG only, through libpng's
 * simplified API; .exr reports that it is not built yet.  To be deleted
 * when imageio.c is on main. */
#include "imageio.h"

#include <png.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#define WEAK __attribute__((weak))

static int is_png(const char *path)
{
    size_t n = strlen(path);
    return n >= 4 && !strcmp(path + n - 4, ".png");
}

WEAK int image_alloc(struct image *im, int w, int h, int c)
{
    im->w = w;
    im->h = h;
    im->c = c;
    im->px = (w > 0 && h > 0 && c > 0) ? calloc((size_t)w * h * c, sizeof(float)) : NULL;
    return im->px ? 0 : -1;
}

WEAK void image_free(struct image *im)
{
    free(im->px);
    im->px = NULL;
}

static float srgb_to_linear(unsigned v)
{
    double s = v / 255.0;
    return (float)(s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4));
}

WEAK int image_read(const char *path, struct image *im, char *err, size_t errlen)
{
    if (!is_png(path)) {
        snprintf(err, errlen, "%s: EXR input needs the image I/O module (not merged yet)", path);
        return -1;
    }
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        snprintf(err, errlen, "%s: %s", path, pi.message);
        return -1;
    }
    pi.format = PNG_FORMAT_GRAY;
    unsigned char *buf = malloc(PNG_IMAGE_SIZE(pi));
    if (!buf || !png_image_finish_read(&pi, NULL, buf, 0, NULL) ||
        image_alloc(im, (int)pi.width, (int)pi.height, 1)) {
        snprintf(err, errlen, "%s: cannot decode", path);
        free(buf);
        png_image_free(&pi);
        return -1;
    }
    for (size_t i = 0; i < (size_t)pi.width * pi.height; i++)
        im->px[i] = srgb_to_linear(buf[i]);
    free(buf);
    return 0;
}

static unsigned linear_to_srgb(float v)
{
    double x = v < 0 ? 0 : v > 1 ? 1 : v;
    double s = x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
    return (unsigned)lrint(s * 255.0);
}

WEAK int image_write(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen)
{
    if (!is_png(path)) {
        snprintf(err, errlen, "%s: EXR output needs the image I/O module (not merged yet)", path);
        return -1;
    }
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = (png_uint_32)im->w;
    pi.height = (png_uint_32)im->h;
    pi.format = im->c == 1 ? PNG_FORMAT_GRAY : im->c == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA;
    size_t n = (size_t)im->w * im->h * im->c;
    unsigned char *buf = malloc(n);
    if (!buf) {
        snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        buf[i] = (unsigned char)linear_to_srgb(im->px[i]);
    int ok = png_image_write_to_stdio(&pi, fp, 0, buf, 0, NULL);
    free(buf);
    if (!ok) {
        snprintf(err, errlen, "%s: %s", path, pi.message);
        return -1;
    }
    return 0;
}
