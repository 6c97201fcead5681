/* Images in files, shared by recon and spectrum: OpenEXR (float, through
 * OpenEXRCore) and PNG (8-bit, through libpng).  Format by extension. */
#ifndef IMAGEIO_H
#define IMAGEIO_H

#include <stddef.h>
#include <stdio.h>

/* w x h pixels of c channels (1 = Y, 3 = RGB, 4 = RGBA), row-major from the
 * top-left, interleaved, linear (not sRGB-encoded) values. */
struct image {
    int w, h, c;
    float *px;
};

/* Reads an .exr (scanline, any compression; tiled files refused with a clear
 * message) or a .png (decoded from sRGB to linear).  Channels: Y, or R G B
 * [A].  Returns 0, or -1 with one line in err naming the file. */
int image_read(const char *path, struct image *im, char *err, size_t errlen);

/* Writes im to fp in the format named by path's extension: .exr as 32-bit
 * float channels, .png as 8-bit sRGB (values clamped to [0,1], then encoded).
 * fp comes from cli_output_open(path); the caller commits it. */
int image_write(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen);

/* Allocates im->px for w x h x c floats, zeroed; -1 when too large or no memory. */
int image_alloc(struct image *im, int w, int h, int c);
void image_free(struct image *im);

#endif
