/* recon's rendering loops: samples made pixel by pixel, uniform or
 * adaptive, splatted or importance-sampled through the filter, and the
 * supersampled or exact reference; on threads, with the same image for
 * every thread count. */
#ifndef RENDER_H
#define RENDER_H

#include <stdint.h>

#include "render/film.h"
#include "scene/scene.h"

struct render {
    const struct scene *scene;
    const smp_pixel_sampler *ps;     /* the pixel samples (smp_pixel(3)) */
    unsigned dims;                   /* the scene's */
    const smp_filter_sampler *fis;   /* filter importance sampling, or NULL */
    unsigned spp;                    /* per pixel (the most, when adaptive; the reference's k) */
    double tol;                      /* adaptive: stop when the error estimate is below */
    uint64_t seed;                   /* the reference's jitter */
    unsigned jobs;                   /* threads, 1 or more */
    /* Called, from any thread, as rows of the image are finished (the
     * fraction done), or NULL. */
    void (*progress)(void *ctx, double fraction);
    void *progress_ctx;
    uint64_t samples;                /* spent, counted by the loops */
    double inv_w, inv_h;             /* set by the loops */
};

/* spp samples in every pixel. */
void render_uniform(struct render *r, struct film *fm);
/* From min(4, spp) samples per pixel, doubling while the standard error of
 * the pixel's mean (with a floor from the range of its values, as pbrt-v2's
 * contrast test) exceeds tol, up to spp; a progressive pixel sampler's
 * prefixes.  Each pixel's samples are splatted with weights divided by
 * their number, so that every pixel brings its mean with the same weight
 * to the reconstruction: a filter wider than a pixel then mixes the
 * neighbours' means, not their sample densities (with plain splatting a
 * pixel of 4 samples beside one of 64 takes its value mostly from the 64,
 * which is why adaptive sampling lost to uniform with mitchell). */
void render_adaptive(struct render *r, struct film *fm);
/* The reference: the exact pixel average where the filter is the unit box
 * and the scene has one; otherwise k = r->spp samples per pixel on a
 * jittered sqrt(k) x sqrt(k) grid (further dimensions hashed by r->seed),
 * reconstructed with the same filter. */
void render_reference(struct render *r, struct film *fm);

/* The threads: fm cut into bands of rows, fn(ctx, band, s0, s1) called
 * once per band, on jobs threads, with a film_band() of fm and the rows of
 * pixels [s0, s1) whose samples can reach it (the band's rows and halo
 * more on each side).  fn gives the band every sample that reaches it in
 * the order one pass over the whole image would, so each pixel sums the
 * same terms in the same order whatever the thread count: the same bytes.
 * With one job, one band: the whole film.  fn returns the samples it
 * spent on the band's own rows, and calls render_row_done(rows) as it
 * finishes each of them (for the progress line); the total is returned,
 * UINT64_MAX when memory for a band's scratch ran out. */
struct render_rows;
typedef uint64_t render_band_fn(void *ctx, struct film *band, int s0, int s1,
                                struct render_rows *rows);
uint64_t render_bands(struct film *fm, unsigned jobs, int halo, render_band_fn *fn, void *ctx,
                      void (*progress)(void *, double), void *progress_ctx);
void render_row_done(struct render_rows *rows);
/* The rows beyond a band whose pixels' own samples (positions within the
 * pixel) can reach it. */
int render_halo(const struct film *fm);

#endif
