/* Single-part scanline OpenEXR files through OpenEXRCore's C API: the part
 * that image I/O (imageio.c) and point-set I/O (pointio.c) share.  Pixels are
 * 32-bit floats, interleaved, row-major from the top row of the data window. */
#ifndef EXRIO_H
#define EXRIO_H

#include <stddef.h>
#include <stdio.h>

/* Writes w x h pixels of nch FLOAT channels named names[] (px interleaved in
 * that order) to fp: directly when fp is a regular file, otherwise (a pipe)
 * assembled in memory and written at the end.  zip: ZIP compression, else
 * none.  0, or -1 with one line in err naming path. */
int exrio_write(FILE *fp, const char *path, int w, int h, int nch,
                const char *const names[], const float *px, int zip,
                char *err, size_t errlen);

/* An EXR file opened for reading: held in memory, header parsed and checked
 * (one part, scanline, no subsampled channels, a sane data window). */
struct exrio_file {
    void *ctx;         /* exr_context_t */
    void *stream;      /* the file's bytes and the last library message */
    const char *name;  /* for messages */
    int w, h;
};

/* Opens path ("-": standard input).  0, or -1 with one line in err. */
int exrio_open(struct exrio_file *f, const char *path, char *err, size_t errlen);
/* 1 when the file has a channel of that name. */
int exrio_has(const struct exrio_file *f, const char *name);
/* Decodes channels names[0..nch-1] (each must exist; half, float or uint)
 * into px, w * h * nch floats, interleaved.  0, or -1 with err. */
int exrio_read(struct exrio_file *f, int nch, const char *const names[], float *px,
               char *err, size_t errlen);
void exrio_close(struct exrio_file *f);

#endif
