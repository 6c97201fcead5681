/* Spectral analysis: power spectra (periodograms) of point sets and images,
 * their radial average and anisotropy, and the FFT and NUFFT behind them.
 * Included by <sampling.h>.  See smp_spectrum(3). */
#ifndef SAMPLING_SPECTRUM_H
#define SAMPLING_SPECTRUM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

/* The frequency window: res frequencies along each axis, frequency
 * f(a) = (a - res/2) * step for a = 0 .. res-1, so DC sits at index res/2
 * (integer division).  step = 1 gives the integer frequencies of the unit
 * torus, the only ones at which the periodogram of a periodic set is defined. */
struct smp_spectrum_window {
    unsigned res;   /* 1 .. SMP_SPECTRUM_MAX_RES */
    double step;    /* cycles per unit between neighbours, > 0 and finite */
};
#define SMP_SPECTRUM_MAX_RES 65536u

/* The periodogram of the projection (dx, dy) of one set of n points of d
 * coordinates (point-major, pts[k*d + j]), added into power[res*res]:
 *     power[b*res + a] += |sum_k exp(-2 pi i (f(a) x_k + f(b) y_k))|^2 / n.
 * Positions are used as they are (never snapped to a grid).  Computed exactly
 * (double precision, error below 1e-12 * n in the sum) as a matrix product of
 * per-point cos/sin tables, cost n * res^2 real multiply-adds.
 * Only band `band` of `nbands` (a fixed partition of the columns by |f(a)|) is
 * computed; the bands are disjoint and together cover the window, and every
 * value is bit-identical whatever nbands is: run bands on threads.
 * Returns SMP_OK, SMP_EINVAL, SMP_ENOMEM. */
int smp_periodogram2(const double *pts, size_t n, unsigned d, unsigned dx, unsigned dy,
                     const struct smp_spectrum_window *w, unsigned band, unsigned nbands,
                     double *power);

/* The same window by a type-1 non-uniform FFT (Gaussian gridding on a
 * twice-oversampled grid, Greengard & Lee 2004): relative l2 error of the
 * Fourier sums at most tol (1e-13 <= tol <= 1e-2).  Cost about
 * n * (2 m)^2 + (2 res)^2 log(2 res) with m = spreading half-width; memory
 * about 16 res^2 bytes.  Single-threaded. */
int smp_periodogram2_nufft(const double *pts, size_t n, unsigned d, unsigned dx, unsigned dy,
                           const struct smp_spectrum_window *w, double tol, double *power);

/* 1-D periodogram of coordinate dim, added into power[res]; cost n * res. */
int smp_periodogram1(const double *pts, size_t n, unsigned d, unsigned dim,
                     const struct smp_spectrum_window *w, double *power);

/* 3-D periodogram of coordinates dims[0..2], added into power[res^3]
 * (index (c*res + b)*res + a); exact, cost n * res^3 real multiply-adds.
 * Bands as for smp_periodogram2 (partition of the third axis). */
int smp_periodogram3(const double *pts, size_t n, unsigned d, const unsigned dims[3],
                     const struct smp_spectrum_window *w, unsigned band, unsigned nbands,
                     double *power);

/* Radial average and anisotropy of a res^dim power array (dim = 1, 2 or 3)
 * laid out as above: ring r holds the frequencies whose index distance to DC,
 * rounded to the nearest integer, is r, for r = 0 .. nrings-1 with
 * nrings = res/2 + 1 (the rings that fit inside the window); its frequency is
 * r * step.  mean[r] is the ring's mean power; anis_db[r] (may be NULL) is
 * 10 log10(s^2 / mean^2) with s^2 the unbiased variance of the ring (Heck,
 * Schloemer & Deussen 2013), NaN when the ring has fewer than two values or
 * zero mean; count[r] (may be NULL) the values in the ring.
 * Returns SMP_OK or SMP_EINVAL (nrings too small, dim out of range). */
int smp_spectrum_radial(const double *power, unsigned res, unsigned dim, size_t nrings,
                        double *mean, double *anis_db, size_t *count);

/* ---- The FFT: any length, mixed radix, Bluestein for large prime factors -- */
typedef struct smp_fft smp_fft;

/* Plans a length-n complex DFT (1 <= n <= 2^28): twiddles and, when n has a
 * prime factor above 31, a Bluestein convolution.  SMP_OK, EINVAL, ENOMEM. */
int smp_fft_create(size_t n, smp_fft **out);
void smp_fft_free(smp_fft *p);
/* Doubles of scratch smp_fft_exec needs. */
size_t smp_fft_work_size(const smp_fft *p);
/* In place on n complex values interleaved (re, im):
 *     X[k] = sum_j x[j] exp(sign 2 pi i j k / n),  sign = -1 (forward) or +1,
 * unnormalised.  work holds smp_fft_work_size() doubles.  A const plan may be
 * used by many threads at once, each with its own work. */
void smp_fft_exec(const smp_fft *p, double *data, int sign, double *work);

/* The power spectrum of a w x h image (row-major, one value a pixel):
 * out[b*w + a] = |DFT(b - h/2, a - w/2)|^2 / (w h), DC at (h/2, w/2); the
 * image mean is subtracted first when nodc is set.  SMP_OK, EINVAL, ENOMEM. */
int smp_image_spectrum(const double *img, size_t w, size_t h, int nodc, double *out);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
