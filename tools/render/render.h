/* recon's rendering loops: samples made pixel by pixel, uniform or
 * adaptive, splatted or importance-sampled through the filter, and the
 * supersampled or exact reference. */
#ifndef RENDER_H
#define RENDER_H

#include <stdint.h>

#include "render/film.h"
#include "render/pixel_sampler.h"
#include "scene/scene.h"

struct render {
    const struct scene *scene;
    const struct pixel_sampler *ps;
    const smp_filter_sampler *fis;   /* filter importance sampling, or NULL */
    unsigned spp;                    /* per pixel (the most, when adaptive) */
    double tol;                      /* adaptive: stop when the error estimate is below */
    uint64_t samples;                /* spent, counted by the loops */
    double inv_w, inv_h;             /* set by the loops */
};

/* spp samples in every pixel. */
void render_uniform(struct render *r, struct film *fm);
/* From min(4, spp) samples per pixel, doubling while the standard error of
 * the pixel's mean (with a floor from the range of its values, as pbrt-v2's
 * contrast test) exceeds tol, up to spp. */
void render_adaptive(struct render *r, struct film *fm);
/* The reference: the exact pixel average where the filter is the unit box
 * and the scene has one; otherwise k samples per pixel on a jittered
 * sqrt(k) x sqrt(k) grid (further dimensions hashed), reconstructed with
 * the same filter. */
void render_reference(const struct scene *s, unsigned k, uint64_t seed, struct film *fm);

#endif
