/* recon's image accumulator: weighted splatting (PBRT 7.8, pbrt-v4
 * RGBFilm::AddSample): each sample adds w f and w to every pixel whose
 * centre lies within the filter's support, w the filter at the offset;
 * a pixel is sum(w f) / sum(w). */
#ifndef FILM_H
#define FILM_H

#include "imageio/imageio.h"
#include "sampling.h"

struct film {
    int w, h, c;
    const smp_filter *f;                  /* borrowed: outlives the film */
    const struct smp_filter_table_view *tab;   /* the fast path, or NULL */
    int radial;                           /* the filter's shape is radial */
    double r;
    int neg;                              /* negative lobes */
    int robust;                           /* splats keep the |w| sums (default) */
    double *acc;                          /* c = 1: w f, w, |w| f, |w| per pixel */
    double *sum, *wsum;                   /* c > 1: c per pixel, 1 per pixel */
    double *asum, *awsum;                 /* sum |w| f, sum |w| (neg only) */
    double *wx, *wy;                      /* per-sample weights, one row each */
    int nmax;
    int tw, tlo;                          /* pixel tiles: ceil(2r), ceil(-r - 1/2) */
    double *tvd;                          /* tiles: the table as (v[i], v[i+1] - v[i]) */
    int ylo, yhi;                         /* the rows this film adds to: [ylo, yhi) */
    int band;                             /* a band of another film: owns wx, wy only */
    double wscale;                        /* film_splat's weights times this (1 by
                                           * default; adaptive sampling's 1/n) */
};

/* f and tab (NULL: none) must outlive the film. */
int film_init(struct film *fm, int w, int h, int c, const smp_filter *f,
              const smp_filter_table *tab);
void film_free(struct film *fm);
/* A band of fm for one thread: the same sums and pixel coordinates, but
 * every addition outside rows [ylo, yhi) dropped, and its own scratch.
 * Bands with disjoint rows can take samples side by side; each pixel of a
 * band gets what the whole film would, in the order the band is given
 * the samples.  film_free() releases a band's scratch only. */
int film_band(const struct film *fm, int ylo, int yhi, struct film *band);
/* Does a sample at row position y (pixels) reach a row of fm's band? */
int film_reaches(const struct film *fm, double y);
/* A sample at (x, y) in pixels (0..w, 0..h) with c values.  With
 * fm->robust cleared (c = 1 only), splats keep no |w| sums and the
 * fallback below never applies: for callers whose every pixel receives its
 * own stratified samples, where sum(w) stays near the filter's integral. */
void film_splat(struct film *fm, double x, double y, const double *v);
/* The samples of one pixel (px, py): n positions with px <= x <= px + 1,
 * py <= y <= py + 1, and their values.  The same image as film_splat()
 * sample by sample (the same pixels, the same weights; only the order of
 * the additions differs); with c = 1, a tabulated separable filter and
 * fm->robust cleared, the sums gather in a small tile around the pixel,
 * added to the film once (film_tiles()).  Otherwise film_splat() each. */
void film_splat_pixel(struct film *fm, int px, int py, int n, const double *x,
                      const double *y, const double *v);
/* Does film_splat_pixel() take the tile path? */
int film_tiles(const struct film *fm);
/* A sample credited to one pixel only, with weight w (filter importance
 * sampling: the filter is already in the sample's density and weight). */
void film_add(struct film *fm, int px, int py, double w, const double *v);
/* The image: sum(w f)/sum(w); where sum(w) is not above 1/10 of sum(|w|)
 * (negative lobes with too few samples), sum(|w| f)/sum(|w|);
 * 0 where no sample reached.  Returns how many pixels took the fallback. */
long film_resolve(const struct film *fm, struct image *out);

#endif
