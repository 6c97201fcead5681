/* bench_pixel_error (--ref REF.exr | --exact SCENE -r WxH) [--radial OUT]
 *                   IMG.exr...
 * The error images IMG - REF of renders of one configuration (several seeds),
 * for bench/bench_pixel_error.sh.  Prints one line of 'key value' pairs:
 *   rmse      the root of the mean squared error over all images and pixels;
 *   blurS     the same after a Gaussian blur of standard deviation S pixels
 *             (S = 1, 2, 3, 4) of each error image: the error a viewer sees
 *             from a distance, where error pushed to high frequencies (blue
 *             noise) is averaged away and white noise only falls like 1/S;
 *   low       the fraction of the error power (mean removed) at radial
 *             frequencies below 1/8 cycle per pixel, from the periodograms of
 *             the error images (smp_image_spectrum) summed over the images;
 *   white     that fraction for white noise: the share of the non-DC
 *             frequencies of the w x h DFT grid inside that radius (about
 *             pi/64 = 0.049).
 * --radial OUT writes 'frequency power' per ring (smp_spectrum_radial, square
 * images only) of the summed periodogram divided by its mean over the non-DC
 * frequencies: white noise is flat at 1, blue noise below 1 at low frequency.
 * --exact SCENE: the reference is the scene's exact pixel averages (the box
 * filter; edge and constant have them). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/cli.h"
#include "imageio/imageio.h"
#include "sampling.h"
#include "scene/scene.h"

/* Separable Gaussian blur, truncated at 4 sigma; at the border only the
 * pixels inside the image are weighted and the weights renormalised, so
 * the blur neither loses nor invents error there. */
static void blur(const double *in, double *out, double *tmp, int w, int h, double sigma)
{
    int r = (int)ceil(4.0 * sigma);
    double *k = malloc(sizeof *k * (size_t)(2 * r + 1));
    if (!k)
        cli_data_error("out of memory");
    for (int i = -r; i <= r; i++)
        k[i + r] = exp(-0.5 * (double)i * i / (sigma * sigma));
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double s = 0.0, ws = 0.0;
            for (int i = -r; i <= r; i++)
                if (x + i >= 0 && x + i < w)
                    s += k[i + r] * in[(size_t)y * w + x + i], ws += k[i + r];
            tmp[(size_t)y * w + x] = s / ws;
        }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double s = 0.0, ws = 0.0;
            for (int i = -r; i <= r; i++)
                if (y + i >= 0 && y + i < h)
                    s += k[i + r] * tmp[(size_t)(y + i) * w + x], ws += k[i + r];
            out[(size_t)y * w + x] = s / ws;
        }
    free(k);
}

static double *luminance(const struct image *im)
{
    double *v = malloc(sizeof *v * (size_t)im->w * im->h);
    if (!v)
        cli_data_error("out of memory");
    for (size_t i = 0; i < (size_t)im->w * im->h; i++)
        v[i] = im->px[i * im->c];   /* recon writes Y, one channel */
    return v;
}

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    const char *refpath = NULL, *exact = NULL, *radial = NULL;
    int w = 0, h = 0, a = 1;
    char err[256];
    for (; a < argc && argv[a][0] == '-' && argv[a][1]; a++) {
        if (a + 1 >= argc)
            cli_usage_error("%s needs a value", argv[a]);
        if (!strcmp(argv[a], "--ref"))
            refpath = argv[++a];
        else if (!strcmp(argv[a], "--exact"))
            exact = argv[++a];
        else if (!strcmp(argv[a], "--radial"))
            radial = argv[++a];
        else if (!strcmp(argv[a], "-r")) {
            if (sscanf(argv[++a], "%dx%d", &w, &h) != 2 || w < 1 || h < 1)
                cli_usage_error("-r %s: expected WxH", argv[a]);
        } else
            cli_usage_error("unknown option %s", argv[a]);
    }
    if (a >= argc || !refpath == !exact)
        cli_usage_error("usage: bench_pixel_error (--ref REF.exr | --exact SCENE -r WxH) [--radial OUT] IMG.exr...");
    double *ref;
    if (refpath) {
        struct image im;
        if (image_read(refpath, &im, err, sizeof err))
            cli_data_error("%s", err);
        w = im.w, h = im.h;
        ref = luminance(&im);
        image_free(&im);
    } else {
        struct scene sc;
        if (!w)
            cli_usage_error("--exact needs -r WxH");
        if (scene_create(exact, w, h, &sc, err, sizeof err))
            cli_usage_error("%s", err);
        if (!sc.kind->box)
            cli_usage_error("--exact %s: the scene has no exact pixel averages", exact);
        ref = malloc(sizeof *ref * (size_t)w * h);
        if (!ref)
            cli_data_error("out of memory");
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                ref[(size_t)y * w + x] = sc.kind->box(&sc, x, y);
        scene_free(&sc);
    }
    size_t n = (size_t)w * h;
    double *e = malloc(sizeof *e * n), *b = malloc(sizeof *b * n), *t = malloc(sizeof *t * n),
           *p = malloc(sizeof *p * n), *psum = calloc(n, sizeof *psum);
    if (!e || !b || !t || !p || !psum)
        cli_data_error("out of memory");
    static const double sigmas[4] = { 1, 2, 3, 4 };
    double se = 0.0, sb[4] = { 0 };
    int nimg = argc - a;
    for (; a < argc; a++) {
        struct image im;
        if (image_read(argv[a], &im, err, sizeof err))
            cli_data_error("%s", err);
        if (im.w != w || im.h != h)
            cli_data_error("%s: %dx%d, the reference is %dx%d", argv[a], im.w, im.h, w, h);
        for (size_t i = 0; i < n; i++) {
            e[i] = im.px[i * im.c] - ref[i];
            se += e[i] * e[i];
        }
        image_free(&im);
        for (int k = 0; k < 4; k++) {
            blur(e, b, t, w, h, sigmas[k]);
            for (size_t i = 0; i < n; i++)
                sb[k] += b[i] * b[i];
        }
        if (smp_image_spectrum(e, (size_t)w, (size_t)h, 1, p) != SMP_OK)
            cli_data_error("smp_image_spectrum failed");
        for (size_t i = 0; i < n; i++)
            psum[i] += p[i];
    }
    /* Frequencies in cycles per pixel: column a is (a - w/2) / w, row b is
     * (b - h/2) / h (smp_image_spectrum's layout). */
    double low = 0.0, all = 0.0;
    size_t nlow = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double fx = (double)(x - w / 2) / w, fy = (double)(y - h / 2) / h;
            int dc = x == w / 2 && y == h / 2;
            all += psum[(size_t)y * w + x];
            if (!dc && fx * fx + fy * fy < 1.0 / 64.0)
                low += psum[(size_t)y * w + x], nlow++;
        }
    printf("rmse %.6g", sqrt(se / ((double)n * nimg)));
    for (int k = 0; k < 4; k++)
        printf(" blur%g %.6g", sigmas[k], sqrt(sb[k] / ((double)n * nimg)));
    printf(" low %.4f white %.4f\n", all > 0 ? low / all : 0.0, (double)nlow / (double)(n - 1));
    if (radial) {
        if (w != h)
            cli_usage_error("--radial needs a square image");
        size_t nr = (size_t)w / 2 + 1;
        double *mean = malloc(sizeof *mean * nr);
        if (!mean || smp_spectrum_radial(psum, (unsigned)w, 2, nr, mean, NULL, NULL) != SMP_OK)
            cli_data_error("smp_spectrum_radial failed");
        double avg = all / (double)(n - 1);   /* DC is 0: the mean was removed */
        FILE *fp = cli_output_open(radial);
        for (size_t r = 1; r < nr; r++)
            fprintf(fp, "%.6g %.6g\n", (double)r / w, avg > 0 ? mean[r] / avg : 0.0);
        cli_output_commit(fp);
        free(mean);
    }
    free(e), free(b), free(t), free(p), free(psum), free(ref);
    return 0;
}
