/* The image sampling interface (PBRT 7.2): the samples a renderer asks for
 * pixel by pixel.  A pixel sampler answers (pixel, sample index, dimension)
 * with a value in [0,1), a pure function of a const object: thread-safe, no
 * allocation per sample, tables built once by smp_pixel_sampler_create().
 * A domain tree (as OpenQMC's) hands out independent groups of up to four
 * dimensions by key, and smp_pixel_camera_sample() gives pbrt's
 * CameraSample in one call.  Included by <sampling.h>; see smp_pixel(3). */
#ifndef SAMPLING_PIXEL_H
#define SAMPLING_PIXEL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

/* The image and the budget.  width, height >= 1 (< 2^16 for sobol, zsobol:
 * one sequence over the image), spp >= 1 the samples per pixel the pattern
 * is built for, dims >= 1 the dimensions a sample has (a dimension at or
 * beyond dims is answered by independent hashed values), seed the
 * randomization.  smp_pixel_params_default: 1 x 1, 16 spp, 8 dims, seed 0. */
struct smp_pixel_params {
    uint32_t width, height, spp;
    unsigned dims;
    uint64_t seed;
};
void smp_pixel_params_default(struct smp_pixel_params *p);

/* What a back-end is.  progressive: every index is a new sample, and each
 * pixel's first 2^k form a well stratified prefix; otherwise the pattern
 * has spp samples and index is taken mod spp (zsobol: mod spp rounded up to
 * a power of two).  blue_noise: neighbouring pixels' errors are negatively
 * correlated (blue noise in screen space). */
struct smp_pixel_info {
    const char *name;
    const char *summary;
    int progressive;
    int blue_noise;
};
/* Every back-end in a fixed order: how many, entry k (NULL past the end),
 * the entry for a name (NULL when unknown). */
size_t smp_pixel_list_count(void);
const struct smp_pixel_info *smp_pixel_list_at(size_t k);
const struct smp_pixel_info *smp_pixel_find(const char *name);

typedef struct smp_pixel_sampler smp_pixel_sampler;

/* Creates back-end `name` for p.  SMP_EINVAL: unknown name or a parameter
 * out of range; SMP_ERANGE: an image too large for the back-end; SMP_ENOMEM.
 * On error *out is NULL. */
int smp_pixel_sampler_create(const char *name, const struct smp_pixel_params *p,
                             smp_pixel_sampler **out);
void smp_pixel_sampler_free(smp_pixel_sampler *s);
const struct smp_pixel_info *smp_pixel_sampler_get_info(const smp_pixel_sampler *s);
/* The number of distinct indices a pixel has: spp (or its power of two) for
 * the non-progressive back-ends, the largest index + 1 otherwise. */
uint64_t smp_pixel_sampler_max_index(const smp_pixel_sampler *s);

/* Dimension dim of sample `index` of pixel (px, py) (px < width, py < height;
 * others are taken mod the image size): in [0,1).  The float variant is the
 * value's top 24 bits, in [0,1) as a float (never 1.0f). */
double smp_pixel_sample(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                        unsigned dim);
float smp_pixel_sample_float(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                             uint64_t index, unsigned dim);

/* ---- The domain tree ----------------------------------------------------
 * A domain is a small value: a pixel's sample and a key.  The root domain
 * draws dimensions 0..3 of smp_pixel_sample (the same values); a domain made
 * by smp_pixel_domain_new(d, key) draws the back-end's first four dimensions
 * again under a randomization keyed by (d's key, key), independent of its
 * parent's and of its siblings' with other keys, and with the same
 * stratification.  No allocation, no table: make as many as you like. */
struct smp_pixel_domain {
    const smp_pixel_sampler *sampler;
    uint64_t index, key;
    uint32_t px, py;
};
struct smp_pixel_domain smp_pixel_domain_root(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                              uint64_t index);
struct smp_pixel_domain smp_pixel_domain_new(const struct smp_pixel_domain *d, uint64_t key);
/* Up to four values (n = 1..4; n > 4 is taken as 4) into out. */
void smp_pixel_draw(const struct smp_pixel_domain *d, unsigned n, double *out);
void smp_pixel_draw_float(const struct smp_pixel_domain *d, unsigned n, float *out);

/* ---- The camera sample (pbrt-v4's CameraSample) -------------------------
 * film: the position on the film, pixel (px, py) covering [px, px+1) x
 * [py, py+1); the offset from the pixel centre drawn through the filter's
 * importance sampling from dimensions 0 and 1 (filter NULL: a box of one
 * pixel, film = (px + u0, py + u1)), weight the filter's weight (1 with
 * NULL; its sign carries negative lobes).  lens: dimensions 2 and 3 mapped to
 * the unit disk by Shirley and Chiu's concentric map.  time: dimension 4. */
struct smp_filter_sampler;
struct smp_camera_sample {
    double film[2], lens[2], time, weight;
};
void smp_pixel_camera_sample(const smp_pixel_sampler *s, const struct smp_filter_sampler *filter,
                             uint32_t px, uint32_t py, uint64_t index,
                             struct smp_camera_sample *cs);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
