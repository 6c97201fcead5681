/* The power spectrum of an image: |2-D DFT|^2 / (w h), rows then columns
 * with the library's FFT, shifted so DC sits at (h/2, w/2) like the point-set
 * windows.  For recon's output: aliasing shows as energy folded back into
 * the window (seed, "Aliasing"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spectrum/spectrum_impl.h"

/* The image mean by a compensated (Kahan-Babuska) sum. */
static double image_mean(const double *img, size_t total)
{
    double s = 0, c = 0;
    for (size_t i = 0; i < total; i++) {
        double t = s + img[i];
        c += fabs(s) >= fabs(img[i]) ? (s - t) + img[i] : (img[i] - t) + s;
        s = t;
    }
    return (s + c) / (double)total;
}

/* FFTs of `count` lines of length len, line j starting at data + 2*j*jump,
 * element stride 2*stride doubles, through the contiguous buffer line. */
static void fft_lines(const smp_fft *p, double *data, size_t len, size_t count, size_t jump,
                      size_t stride, double *line, double *work)
{
    for (size_t j = 0; j < count; j++) {
        double *base = data + 2 * j * jump;
        for (size_t i = 0; i < len; i++) {
            line[2 * i] = base[2 * i * stride];
            line[2 * i + 1] = base[2 * i * stride + 1];
        }
        smp_fft_exec(p, line, -1, work);
        for (size_t i = 0; i < len; i++) {
            base[2 * i * stride] = line[2 * i];
            base[2 * i * stride + 1] = line[2 * i + 1];
        }
    }
}

static int transform(double *z, size_t w, size_t h)
{
    smp_fft *pw = NULL, *ph = NULL;
    int rc = smp_fft_create(w, &pw);
    if (rc == SMP_OK)
        rc = smp_fft_create(h, &ph);
    double *line = NULL, *work = NULL;
    if (rc == SMP_OK) {
        size_t ws = smp_fft_work_size(pw) > smp_fft_work_size(ph) ? smp_fft_work_size(pw)
                                                                   : smp_fft_work_size(ph);
        line = malloc(2 * (w > h ? w : h) * sizeof *line);
        work = malloc(ws * sizeof *work);
        if (!line || !work)
            rc = SMP_ENOMEM;
    }
    if (rc == SMP_OK) {
        fft_lines(pw, z, w, h, w, 1, line, work);   /* rows */
        fft_lines(ph, z, h, w, 1, w, line, work);   /* columns */
    }
    free(line);
    free(work);
    smp_fft_free(pw);
    smp_fft_free(ph);
    return rc;
}

int smp_image_spectrum(const double *img, size_t w, size_t h, int nodc, double *out)
{
    if (!img || !out || w < 1 || h < 1 || w > ((size_t)1 << 28) / h)
        return SMP_EINVAL;
    size_t total = w * h;
    double *z = malloc(2 * total * sizeof *z);
    if (!z)
        return SMP_ENOMEM;
    double mean = nodc ? image_mean(img, total) : 0;
    for (size_t i = 0; i < total; i++) {
        z[2 * i] = img[i] - mean;
        z[2 * i + 1] = 0;
    }
    int rc = transform(z, w, h);
    for (size_t b = 0; rc == SMP_OK && b < h; b++)
        for (size_t a = 0; a < w; a++) {
            /* output (b, a) is frequency (b - h/2, a - w/2), taken mod (h, w) */
            size_t fb = (b + h - h / 2) % h, fa = (a + w - w / 2) % w;
            const double *v = z + 2 * (fb * w + fa);
            out[b * w + a] = (v[0] * v[0] + v[1] * v[1]) / (double)total;
        }
    free(z);
    return rc;
}
