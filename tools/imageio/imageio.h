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

/* Sizes refused by image_alloc (and so by image_read): a side longer than
 * IMAGE_MAX_SIDE pixels or more than IMAGE_MAX_VALUES floats (4 GiB) in all. */
#define IMAGE_MAX_SIDE (1 << 20)
#define IMAGE_MAX_VALUES ((unsigned long long)1 << 30)

/* Reads an .exr (scanline, any compression; tiled files refused with a clear
 * message) or a .png (decoded from sRGB to linear).  Channels: Y, or R G B
 * [A].  Returns 0, or -1 with one line in err naming the file.
 * Details: an EXR's R G B [A] channels are taken when present, else Y;
 * Y with A becomes RGBA (c = 4, Y replicated); half, float and uint channels
 * are all converted to float; multi-part, tiled, deep and subsampled files
 * are refused.  A PNG of any type is expanded: palette to RGB, gray with
 * alpha (or tRNS) to RGBA; 8- and 16-bit colour samples are decoded with the
 * IEC 61966-2-1 sRGB curve whatever gAMA says, alpha is linear (v / max).
 * A PNG header claiming more pixels than its file could hold is refused
 * before anything is allocated. */
int image_read(const char *path, struct image *im, char *err, size_t errlen);

/* Writes im to fp in the format named by path's extension: .exr as 32-bit
 * float channels, .png as 8-bit sRGB (values clamped to [0,1], then encoded).
 * fp comes from cli_output_open(path); the caller commits it.
 * EXR: ZIP-compressed scanlines, channels Y (c = 1), R G B (3), R G B A (4);
 * written in place to a regular file, through memory to a pipe.  PNG: alpha
 * is clamped but not sRGB-encoded; an sRGB chunk is written.  c = 2 is
 * refused. */
int image_write(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen);

/* Allocates im->px for w x h x c floats, zeroed; -1 when too large or no memory. */
int image_alloc(struct image *im, int w, int h, int c);
void image_free(struct image *im);

#endif
