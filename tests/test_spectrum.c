/* Spectral analysis against independent truth: direct double sums with
 * sin/cos written here, closed forms (regular grids, white noise, the
 * jittered grid's expected spectrum, Parseval), a naive DFT. */
#include "check.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "spectrum/spectrum_impl.h"   /* the two copies of the panel product */

static const double PI = 3.14159265358979323846;

/* A small generator of our own (SplitMix64), so the tests need no sampler. */
static uint64_t rng_state;
static double urand(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}

static double *random_points(size_t n, unsigned d)
{
    double *x = malloc(n * d * sizeof *x);
    assert_non_null(x);
    for (size_t i = 0; i < n * d; i++)
        x[i] = urand();
    return x;
}

/* The definition, term by term: |sum_k exp(-2 pi i f.x_k)|^2 / n, the phase
 * reduced mod 1 in long double before a double cos/sin. */
static double direct_power(const double *x, size_t n, unsigned d, const unsigned *dims,
                           unsigned nd, const double *f)
{
    long double re = 0, im = 0;
    for (size_t k = 0; k < n; k++) {
        long double ph = 0;
        for (unsigned j = 0; j < nd; j++)
            ph += (long double)f[j] * x[k * d + dims[j]];
        double t = (double)(ph - floorl(ph));
        re += cos(-2 * PI * t);
        im += sin(-2 * PI * t);
    }
    return (double)((re * re + im * im) / n);
}

static double freq(unsigned a, unsigned res, double step)
{
    return ((double)a - (double)(res / 2)) * step;
}

static void check_2d_against_direct(size_t n, unsigned d, unsigned dx, unsigned dy,
                                    unsigned res, double step)
{
    double *x = random_points(n, d);
    double *p = calloc((size_t)res * res, sizeof *p);
    struct smp_spectrum_window w = {res, step};
    assert_int_equal(smp_periodogram2(x, n, d, dx, dy, &w, 0, 1, p), SMP_OK);
    unsigned dims[2] = {dx, dy};
    for (unsigned b = 0; b < res; b++)
        for (unsigned a = 0; a < res; a++) {
            double f[2] = {freq(a, res, step), freq(b, res, step)};
            assert_close(p[b * res + a], direct_power(x, n, d, dims, 2, f), 1e-12 * (double)n);
        }
    free(x);
    free(p);
}

static void periodogram2_matches_direct_sum(void **state)
{
    (void)state;
    rng_state = 1;
    check_2d_against_direct(1, 2, 0, 1, 9, 1.0);
    check_2d_against_direct(100, 2, 0, 1, 33, 1.0);
    check_2d_against_direct(257, 2, 1, 0, 40, 1.0);       /* even: -20 .. 19 */
    check_2d_against_direct(130, 3, 2, 0, 17, 0.37);      /* a projection, real step */
    check_2d_against_direct(300, 2, 0, 1, 2, 1.0);
}

static void periodogram2_bands_give_the_same_bits(void **state)
{
    (void)state;
    rng_state = 2;
    size_t n = 500;
    unsigned res = 91;
    double *x = random_points(n, 2);
    struct smp_spectrum_window w = {res, 1.0};
    double *ref = calloc((size_t)res * res, sizeof *ref), *p = calloc((size_t)res * res, sizeof *p);
    assert_int_equal(smp_periodogram2(x, n, 2, 0, 1, &w, 0, 1, ref), SMP_OK);
    const unsigned counts[] = {2, 3, 7, 16, 40};
    for (size_t c = 0; c < sizeof counts / sizeof *counts; c++) {
        memset(p, 0, (size_t)res * res * sizeof *p);
        for (unsigned b = 0; b < counts[c]; b++)
            assert_int_equal(smp_periodogram2(x, n, 2, 0, 1, &w, b, counts[c], p), SMP_OK);
        assert_memory_equal(p, ref, (size_t)res * res * sizeof *p);
    }
    free(x);
    free(ref);
    free(p);
}

/* m x m cell centres: S(f) = n where m divides both f components (times a
 * phase), zero elsewhere. */
static void regular_grid_has_peaks_at_multiples_of_sqrt_n(void **state)
{
    (void)state;
    unsigned m = 16, res = 100;
    size_t n = (size_t)m * m;
    double *x = malloc(2 * n * sizeof *x);
    for (unsigned i = 0; i < m; i++)
        for (unsigned j = 0; j < m; j++) {
            x[2 * (i * m + j)] = (i + 0.5) / m;
            x[2 * (i * m + j) + 1] = (j + 0.5) / m;
        }
    struct smp_spectrum_window w = {res, 1.0};
    double *p = calloc((size_t)res * res, sizeof *p);
    assert_int_equal(smp_periodogram2(x, n, 2, 0, 1, &w, 0, 1, p), SMP_OK);
    for (unsigned b = 0; b < res; b++)
        for (unsigned a = 0; a < res; a++) {
            long u = (long)a - 50, v = (long)b - 50;
            int peak = u % (long)m == 0 && v % (long)m == 0;
            assert_close(p[b * res + a], peak ? (double)n : 0.0, 1e-10);
        }
    free(x);
    free(p);
}

/* Mean of the averaged periodogram over the window, DC excluded. */
static double mean_off_dc(const double *p, unsigned res)
{
    double s = 0;
    for (size_t i = 0; i < (size_t)res * res; i++)
        if (i != (size_t)(res / 2) * res + res / 2)
            s += p[i];
    return s / ((double)res * res - 1);
}

/* Uniform random points: E P(f) = 1 for f != 0; 20 sets of 64^2 frequencies
 * average 81920 exponential(1) values: standard error 0.0035. */
static void white_noise_averages_to_one(void **state)
{
    (void)state;
    rng_state = 3;
    unsigned res = 64, sets = 20;
    size_t n = 400;
    struct smp_spectrum_window w = {res, 1.0};
    double *p = calloc((size_t)res * res, sizeof *p);
    for (unsigned s = 0; s < sets; s++) {
        double *x = random_points(n, 2);
        assert_int_equal(smp_periodogram2(x, n, 2, 0, 1, &w, 0, 1, p), SMP_OK);
        free(x);
    }
    for (size_t i = 0; i < (size_t)res * res; i++)
        p[i] /= sets;
    assert_close(p[32 * res + 32], (double)n, 1e-9);
    assert_close(mean_off_dc(p, res), 1.0, 0.02);
    free(p);
}

static double sinc(double t)
{
    return t == 0 ? 1 : sin(PI * t) / (PI * t);
}

/* Jittered grid of m x m strata: E P(u,v) = 1 - sinc^2(u/m) sinc^2(v/m) away
 * from DC and the grid's own peaks -- the dark centre.  Ring means of 60
 * averaged sets against ring means of the closed form. */
static void jittered_grid_has_its_low_frequency_hole(void **state)
{
    (void)state;
    rng_state = 4;
    unsigned m = 16, res = 96, sets = 60, c = res / 2;
    size_t n = (size_t)m * m;
    struct smp_spectrum_window w = {res, 1.0};
    double *p = calloc((size_t)res * res, sizeof *p), *x = malloc(2 * n * sizeof *x);
    for (unsigned s = 0; s < sets; s++) {
        for (size_t k = 0; k < n; k++) {
            x[2 * k] = ((double)(k % m) + urand()) / m;
            x[2 * k + 1] = ((double)(k / m) + urand()) / m;
        }
        assert_int_equal(smp_periodogram2(x, n, 2, 0, 1, &w, 0, 1, p), SMP_OK);
    }
    double got[49] = {0}, want[49] = {0}, cnt[49] = {0};
    for (unsigned b = 0; b < res; b++)
        for (unsigned a = 0; a < res; a++) {
            double u = (double)a - c, v = (double)b - c;
            long r = lround(sqrt(u * u + v * v));
            if (r < 1 || r > (long)c)
                continue;
            double e = 1 - sinc(u / m) * sinc(u / m) * sinc(v / m) * sinc(v / m);
            if ((long)u % (long)m == 0 && (long)v % (long)m == 0)
                e = 0;   /* the strata are a grid: its peaks (u,v) = m (i,j), i or j != 0 */
            got[r] += p[b * res + a] / sets;
            want[r] += e;
            cnt[r]++;
        }
    for (unsigned r = 1; r <= c; r++)
        assert_close(got[r] / cnt[r], want[r] / cnt[r], 0.12 + 0.5 / sqrt(cnt[r] * sets));
    /* the hole itself: E P < 0.12 inside |f| < m/4 (white noise: 1) */
    for (unsigned r = 1; r < m / 4; r++)
        assert_true(got[r] / cnt[r] < 0.15);
    free(p);
    free(x);
}

/* A single point has |S| = 1 at every frequency; two points half a period
 * apart give 2 at even and 0 at odd frequencies: the phasor recurrence must
 * hold its accuracy up to the highest frequency. */
static void phasors_stay_accurate_at_high_frequency(void **state)
{
    (void)state;
    unsigned res = 60001;
    struct smp_spectrum_window w = {res, 1.0};
    double *p = calloc(res, sizeof *p);
    double one[1] = {0.123456789012345};
    assert_int_equal(smp_periodogram1(one, 1, 1, 0, &w, p), SMP_OK);
    for (unsigned a = 0; a < res; a++)
        assert_close(p[a], 1.0, 1e-12);
    memset(p, 0, res * sizeof *p);
    double two[2] = {0.3125, 0.8125};   /* exactly half apart */
    assert_int_equal(smp_periodogram1(two, 2, 1, 0, &w, p), SMP_OK);
    for (unsigned a = 0; a < res; a++) {
        long u = (long)a - (long)(res / 2);
        assert_close(p[a], u % 2 == 0 ? 2.0 : 0.0, 1e-11);
    }
    free(p);
    /* 2-D, a large window: one point has P = 1 everywhere, two points half
     * a period apart in x and y give 2 where u + v is even, else 0 */
    res = 1601;
    w = (struct smp_spectrum_window){res, 1.0};
    p = calloc((size_t)res * res, sizeof *p);
    double pt[4] = {0.7071067811865476, 0.1234567890123457, 0.2071067811865476, 0.6234567890123457};
    assert_int_equal(smp_periodogram2(pt, 1, 2, 0, 1, &w, 0, 1, p), SMP_OK);
    for (size_t i = 0; i < (size_t)res * res; i++)
        assert_close(p[i], 1.0, 1e-12);
    memset(p, 0, (size_t)res * res * sizeof *p);
    assert_int_equal(smp_periodogram2(pt, 2, 2, 0, 1, &w, 0, 1, p), SMP_OK);
    for (unsigned b = 0; b < res; b++)
        for (unsigned a = 0; a < res; a++)
            assert_close(p[(size_t)b * res + a], (a + b) % 2 == 0 ? 2.0 : 0.0, 1e-11);
    free(p);
}

static void periodogram1_and_3_match_direct_sum(void **state)
{
    (void)state;
    rng_state = 5;
    size_t n = 70;
    double *x = random_points(n, 4);
    unsigned res = 41, dim = 3;
    struct smp_spectrum_window w = {res, 0.8};
    double *p = calloc(res, sizeof *p);
    assert_int_equal(smp_periodogram1(x, n, 4, dim, &w, p), SMP_OK);
    for (unsigned a = 0; a < res; a++) {
        double f = freq(a, res, 0.8);
        assert_close(p[a], direct_power(x, n, 4, &dim, 1, &f), 1e-12 * (double)n);
    }
    free(p);
    const unsigned dims[3] = {2, 0, 3};
    const unsigned sizes[2] = {9, 12};
    for (int s = 0; s < 2; s++) {
        res = sizes[s];
        w = (struct smp_spectrum_window){res, 1.0};
        p = calloc((size_t)res * res * res, sizeof *p);
        assert_int_equal(smp_periodogram3(x, n, 4, dims, &w, 0, 2, p), SMP_OK);
        assert_int_equal(smp_periodogram3(x, n, 4, dims, &w, 1, 2, p), SMP_OK);
        for (unsigned e = 0; e < res; e++)
            for (unsigned b = 0; b < res; b++)
                for (unsigned a = 0; a < res; a++) {
                    double f[3] = {freq(a, res, 1), freq(b, res, 1), freq(e, res, 1)};
                    assert_close(p[((size_t)e * res + b) * res + a],
                                 direct_power(x, n, 4, dims, 3, f), 1e-12 * (double)n);
                }
        /* and the same bits whatever the number of bands */
        double *q = calloc((size_t)res * res * res, sizeof *q);
        for (unsigned b = 0; b < 3; b++)
            assert_int_equal(smp_periodogram3(x, n, 4, dims, &w, b, 3, q), SMP_OK);
        assert_memory_equal(p, q, (size_t)res * res * res * sizeof *q);
        free(q);
        free(p);
    }
    free(x);
}

/* Ring r = round(|offset|): means and unbiased variances computed here. */
static void radial_average_and_anisotropy(void **state)
{
    (void)state;
    rng_state = 6;
    unsigned res = 30, c = 15;
    double *p = malloc((size_t)res * res * sizeof *p);
    for (size_t i = 0; i < (size_t)res * res; i++)
        p[i] = 0.5 + urand();
    size_t nr = c + 1;
    double mean[16], anis[16];
    size_t count[16];
    assert_int_equal(smp_spectrum_radial(p, res, 2, nr, mean, anis, count), SMP_OK);
    for (unsigned r = 0; r < nr; r++) {
        double s = 0, s2 = 0;
        size_t k = 0;
        for (unsigned b = 0; b < res; b++)
            for (unsigned a = 0; a < res; a++) {
                double du = (double)a - c, dv = (double)b - c, dist = sqrt(du * du + dv * dv);
                if (fabs(dist - r) < 0.5) {
                    s += p[b * res + a];
                    k++;
                }
            }
        double m = s / (double)k;
        for (unsigned b = 0; b < res; b++)
            for (unsigned a = 0; a < res; a++) {
                double du = (double)a - c, dv = (double)b - c, dist = sqrt(du * du + dv * dv);
                if (fabs(dist - r) < 0.5)
                    s2 += (p[b * res + a] - m) * (p[b * res + a] - m);
            }
        assert_int_equal(count[r], k);
        assert_rel(mean[r], m, 1e-14);
        if (k > 1)
            assert_close(anis[r], 10 * log10(s2 / (double)(k - 1) / (m * m)), 1e-12);
        else
            assert_true(isnan(anis[r]));
    }
    /* 1-D: ring r is {c - r, c + r} */
    double line[7] = {1, 2, 3, 4, 5, 6, 7};
    assert_int_equal(smp_spectrum_radial(line, 7, 1, 4, mean, anis, count), SMP_OK);
    assert_double_eq(mean[0], 4);
    assert_double_eq(mean[3], 4);
    assert_close(anis[1], 10 * log10(2.0 / 16.0), 1e-13);   /* {3, 5}: s^2 = 2 */
    assert_int_equal(smp_spectrum_radial(line, 7, 1, 5, mean, NULL, NULL), SMP_EINVAL);
    assert_int_equal(smp_spectrum_radial(line, 7, 4, 2, mean, NULL, NULL), SMP_EINVAL);
    free(p);
}

/* ---- FFT ------------------------------------------------------------------ */

static void check_fft_size(size_t n)
{
    double *x = malloc(2 * n * sizeof *x), *y = malloc(2 * n * sizeof *y);
    for (size_t i = 0; i < 2 * n; i++)
        x[i] = y[i] = urand() - 0.5;
    smp_fft *p;
    assert_int_equal(smp_fft_create(n, &p), SMP_OK);
    double *work = malloc(smp_fft_work_size(p) * sizeof *work);
    for (int sign = -1; sign <= 1; sign += 2) {
        memcpy(y, x, 2 * n * sizeof *y);
        smp_fft_exec(p, y, sign, work);
        double err = 0, big = 0;
        for (size_t k = 0; k < n; k++) {
            long double re = 0, im = 0;
            for (size_t j = 0; j < n; j++) {
                double a = sign * 2 * PI * (double)((j * k) % n) / (double)n;
                double ca = cos(a), sa = sin(a);
                re += x[2 * j] * ca - x[2 * j + 1] * sa;
                im += x[2 * j] * sa + x[2 * j + 1] * ca;
            }
            err = fmax(err, hypot(y[2 * k] - (double)re, y[2 * k + 1] - (double)im));
            big = fmax(big, hypot((double)re, (double)im));
        }
        if (err > 1e-14 * big * (2 + log2((double)n)))
            fail_msg("fft n=%zu sign=%d: error %g of %g", n, sign, err, big);
    }
    free(work);
    smp_fft_free(p);
    free(x);
    free(y);
}

static void fft_matches_naive_dft(void **state)
{
    (void)state;
    rng_state = 7;
    for (size_t n = 1; n <= 70; n++)
        check_fft_size(n);
    const size_t more[] = {97, 101, 127, 128, 243, 256, 257, 625, 1000, 1009, 1024, 2310};
    for (size_t k = 0; k < sizeof more / sizeof *more; k++)
        check_fft_size(more[k]);
    smp_fft *p;
    assert_int_equal(smp_fft_create(0, &p), SMP_EINVAL);
}

/* Forward then inverse is n times the identity, for a large smooth size and
 * a large prime (Bluestein). */
static void fft_round_trip(void **state)
{
    (void)state;
    const size_t sizes[] = {6400, 65537};
    for (int s = 0; s < 2; s++) {
        size_t n = sizes[s];
        double *x = malloc(2 * n * sizeof *x), *y = malloc(2 * n * sizeof *y);
        for (size_t i = 0; i < 2 * n; i++)
            x[i] = y[i] = urand() - 0.5;
        smp_fft *p;
        assert_int_equal(smp_fft_create(n, &p), SMP_OK);
        double *work = malloc(smp_fft_work_size(p) * sizeof *work);
        smp_fft_exec(p, y, -1, work);
        smp_fft_exec(p, y, +1, work);
        for (size_t i = 0; i < 2 * n; i++)
            assert_close(y[i] / (double)n, x[i], 1e-13);
        free(work);
        smp_fft_free(p);
        free(x);
        free(y);
    }
}

/* Parseval: sum of |DFT|^2 / (w h) = sum of squares; and a cosine image has
 * exactly its two peaks. */
static void image_spectrum_parseval_and_cosine(void **state)
{
    (void)state;
    const size_t dims[][2] = {{37, 24}, {64, 64}, {101, 3}};
    for (int t = 0; t < 3; t++) {
        size_t w = dims[t][0], h = dims[t][1];
        double *img = malloc(w * h * sizeof *img), *out = malloc(w * h * sizeof *out);
        double energy = 0, sum = 0;
        for (size_t i = 0; i < w * h; i++) {
            img[i] = urand();
            energy += img[i] * img[i];
            sum += img[i];
        }
        assert_int_equal(smp_image_spectrum(img, w, h, 0, out), SMP_OK);
        double tot = 0;
        for (size_t i = 0; i < w * h; i++)
            tot += out[i];
        assert_rel(tot, energy, 1e-12);
        assert_rel(out[(h / 2) * w + w / 2], sum * sum / (double)(w * h), 1e-12);
        assert_int_equal(smp_image_spectrum(img, w, h, 1, out), SMP_OK);
        assert_close(out[(h / 2) * w + w / 2], 0, 1e-20 * energy);
        free(img);
        free(out);
    }
    size_t w = 48, h = 30;
    double *img = malloc(w * h * sizeof *img), *out = malloc(w * h * sizeof *out);
    for (size_t b = 0; b < h; b++)
        for (size_t a = 0; a < w; a++)
            img[b * w + a] = cos(2 * PI * (5.0 * a / w + 3.0 * b / h));
    assert_int_equal(smp_image_spectrum(img, w, h, 0, out), SMP_OK);
    for (size_t b = 0; b < h; b++)
        for (size_t a = 0; a < w; a++) {
            long u = (long)a - 24, v = (long)b - 15;
            int peak = (u == 5 && v == 3) || (u == -5 && v == -3);
            assert_close(out[b * w + a], peak ? (double)(w * h) / 4 : 0.0, 1e-9);
        }
    free(img);
    free(out);
}

/* ---- NUFFT ---------------------------------------------------------------- */

static void nufft_within_tolerance(void **state)
{
    (void)state;
    rng_state = 8;
    const double tols[] = {1e-2, 1e-4, 1e-6, 1e-9, 1e-12};
    const unsigned sizes[] = {64, 81, 5};
    for (int s = 0; s < 3; s++) {
        unsigned res = sizes[s];
        size_t n = 900;
        double *x = random_points(n, 3);
        struct smp_spectrum_window w = {res, s == 1 ? 0.75 : 1.0};
        double *ref = calloc((size_t)res * res, sizeof *ref), *p = malloc((size_t)res * res * sizeof *p);
        unsigned dims[2] = {2, 1};
        for (unsigned b = 0; b < res; b++)
            for (unsigned a = 0; a < res; a++) {
                double f[2] = {freq(a, res, w.step), freq(b, res, w.step)};
                ref[b * res + a] = direct_power(x, n, 3, dims, 2, f);
            }
        for (size_t t = 0; t < sizeof tols / sizeof *tols; t++) {
            memset(p, 0, (size_t)res * res * sizeof *p);
            assert_int_equal(smp_periodogram2_nufft(x, n, 3, 2, 1, &w, tols[t], p), SMP_OK);
            double e = 0, s2 = 0;
            for (size_t i = 0; i < (size_t)res * res; i++) {
                e += (p[i] - ref[i]) * (p[i] - ref[i]);
                s2 += ref[i] * ref[i];
            }
            if (!(sqrt(e / s2) <= tols[t]))
                fail_msg("nufft res %u tol %g: relative l2 error %g", res, tols[t], sqrt(e / s2));
        }
        assert_int_equal(smp_periodogram2_nufft(x, n, 3, 2, 1, &w, 0.5, p), SMP_EINVAL);
        free(x);
        free(ref);
        free(p);
    }
}

static void bad_arguments_are_refused(void **state)
{
    (void)state;
    double x[4] = {0.1, 0.2, 0.3, 0.4}, p[16];
    struct smp_spectrum_window w = {4, 1.0}, bad = {0, 1.0}, nanstep = {4, NAN};
    assert_int_equal(smp_periodogram2(x, 2, 2, 0, 2, &w, 0, 1, p), SMP_EINVAL);
    assert_int_equal(smp_periodogram2(x, 0, 2, 0, 1, &w, 0, 1, p), SMP_EINVAL);
    assert_int_equal(smp_periodogram2(x, 2, 2, 0, 1, &bad, 0, 1, p), SMP_EINVAL);
    assert_int_equal(smp_periodogram2(x, 2, 2, 0, 1, &nanstep, 0, 1, p), SMP_EINVAL);
    assert_int_equal(smp_periodogram2(x, 2, 2, 0, 1, &w, 1, 1, p), SMP_EINVAL);
    assert_int_equal(smp_periodogram1(x, 2, 2, 5, &w, p), SMP_EINVAL);
    assert_int_equal(smp_image_spectrum(x, 0, 2, 0, p), SMP_EINVAL);
}

/* Both copies of the periodograms' panel product (the portable one and,
 * where the CPU has AVX2, the AVX2 one) give the bits of the plain loop:
 * per element the sum over k in order from zero, then added to g.  The
 * periodograms are sums of these products, so they have the same bits
 * whichever copy runs. */
static void panel_product_copies_give_the_plain_sums(void **state)
{
    (void)state;
    enum { KC = 200 };
    static double xp[KC * SPX_MR], yp[KC * SPX_NR];
    double g0[SPX_MR * 10], want[SPX_MR * 10], got[SPX_MR * 10];
    size_t ld = 10;
    for (int trial = 0; trial < 20; trial++) {
        size_t kc = trial == 0 ? 1 : (size_t)(urand() * KC) + 1;
        for (size_t i = 0; i < kc * SPX_MR; i++)
            xp[i] = 2 * urand() - 1;
        for (size_t i = 0; i < kc * SPX_NR; i++)
            yp[i] = 2 * urand() - 1;
        for (size_t i = 0; i < SPX_MR * ld; i++)
            g0[i] = want[i] = 100 * (urand() - 0.5);
        for (int r = 0; r < SPX_MR; r++)
            for (int j = 0; j < SPX_NR; j++) {
                double acc = 0;
                for (size_t k = 0; k < kc; k++)
                    acc += xp[k * SPX_MR + r] * yp[k * SPX_NR + j];
                want[r * ld + j] += acc;
            }
        void (*copy[3])(size_t, const double *, const double *, double *, size_t) = {
            smpi_panel_product, smpi_panel_product_portable, NULL};
#ifdef SMPI_X86_DISPATCH
        if (__builtin_cpu_supports("avx2"))
            copy[2] = smpi_panel_product_avx2;
        else if (trial == 0)
            print_message("no AVX2 on this CPU: its copy is not run\n");
#endif
        for (int c = 0; c < 3 && copy[c]; c++) {
            memcpy(got, g0, sizeof got);
            copy[c](kc, xp, yp, got, ld);
            for (size_t i = 0; i < SPX_MR * ld; i++)
                assert_double_eq(got[i], want[i]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(periodogram2_matches_direct_sum),
        cmocka_unit_test(periodogram2_bands_give_the_same_bits),
        cmocka_unit_test(regular_grid_has_peaks_at_multiples_of_sqrt_n),
        cmocka_unit_test(white_noise_averages_to_one),
        cmocka_unit_test(jittered_grid_has_its_low_frequency_hole),
        cmocka_unit_test(phasors_stay_accurate_at_high_frequency),
        cmocka_unit_test(periodogram1_and_3_match_direct_sum),
        cmocka_unit_test(radial_average_and_anisotropy),
        cmocka_unit_test(fft_matches_naive_dft),
        cmocka_unit_test(fft_round_trip),
        cmocka_unit_test(image_spectrum_parseval_and_cosine),
        cmocka_unit_test(nufft_within_tolerance),
        cmocka_unit_test(bad_arguments_are_refused),
        cmocka_unit_test(panel_product_copies_give_the_plain_sums),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
