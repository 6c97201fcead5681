/* recon's samples, made with the library pixel by pixel: the first n points
 * of a registry sampler in the dimensions a scene reads, Cranley-Patterson
 * rotated per pixel and per dimension by a hash of (seed, pixel, dimension)
 * (per-pixel scrambling that keeps each pixel's pattern stratified as the
 * sampler made it, and decorrelates neighbours). */
#ifndef PIXEL_SAMPLER_H
#define PIXEL_SAMPLER_H

#include <stddef.h>
#include <stdint.h>

struct pixel_sampler {
    unsigned dims, n;
    uint64_t seed;
    double *base;     /* n x dims, point-major */
};

/* -1 with one line in err (unknown sampler, too many dimensions, ...);
 * *usage tells whether it is the user's option at fault. */
int pixel_sampler_init(struct pixel_sampler *ps, const char *name, unsigned dims, unsigned n,
                       uint64_t seed, int *usage, char *err, size_t errlen);
void pixel_sampler_free(struct pixel_sampler *ps);
/* The rotation of pixel `pixel`: dims values in [0,1). */
void pixel_sampler_shift(const struct pixel_sampler *ps, uint64_t pixel, double *shift);
/* Sample j (< n) of the pixel whose rotation is shift: dims values in
 * [0,1).  Inline: it is called once per sample. */
static inline void pixel_sampler_get(const struct pixel_sampler *ps, const double *shift,
                                     unsigned j, double *u)
{
    const double *b = ps->base + (size_t)j * ps->dims;
    for (unsigned d = 0; d < ps->dims; d++) {
        /* Rotation mod 1; a sum that rounds up to 1 wraps to 0. */
        double v = b[d] + shift[d];
        v -= (double)(v >= 1.0);   /* branch-free: the wrap is a coin toss */
        u[d] = v < 1.0 ? v : 0.0;
    }
}

/* A hashed uniform in [0,1) of three integers (splitmix64 finaliser). */
double pixel_hash_unit(uint64_t a, uint64_t b, uint64_t c);

#endif
