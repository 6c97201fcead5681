/* Rendering loops of recon. */
#include "render/render.h"

#include <math.h>
#include <stdlib.h>

/* A hashed uniform in [0,1) of three integers (SplitMix64's finaliser), for
 * the reference's jitter. */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double hash_unit(uint64_t a, uint64_t b, uint64_t c)
{
    uint64_t h = mix64(a + 0x9e3779b97f4a7c15ULL);
    h = mix64(h ^ (b + 0x9e3779b97f4a7c15ULL));
    h = mix64(h ^ (c + 0x9e3779b97f4a7c15ULL));
    return (double)(h >> 11) * 0x1p-53;
}

/* Sample j of pixel (px, py): the scene's dimensions from the pixel sampler. */
static inline void get_sample(const struct render *r, int px, int py, uint64_t j, double *u)
{
    for (unsigned d = 0; d < r->dims; d++)
        u[d] = smp_pixel_sample(r->ps, (uint32_t)px, (uint32_t)py, j, d);
}

/* One sample of pixel (px, py) from u: splatted at its position, or, with
 * filter importance sampling, u[0], u[1] drawn through the filter and the
 * sample credited to this pixel only with the filter's weight. */
static double take_sample(struct render *r, struct film *fm, int px, int py, double *u)
{
    double v, w;
    if (r->fis) {
        double dx, dy;
        w = smp_filter_sample(r->fis, u[0], u[1], &dx, &dy);
        double x = px + 0.5 + dx, y = py + 0.5 + dy;
        /* Outside the image plane: clamp to the border (the scene is
         * defined on [0,1) only). */
        u[0] = fmin(fmax(x / fm->w, 0.0), SMP_ONE_MINUS_EPSILON);
        u[1] = fmin(fmax(y / fm->h, 0.0), SMP_ONE_MINUS_EPSILON);
        v = scene_eval(r->scene, u);
        film_add(fm, px, py, w, &v);
    } else {
        /* The position in pixels is splatted as is; the scene gets it in
         * [0,1) (a product, clamped below 1, instead of a division). */
        double x = px + u[0], y = py + u[1];
        u[0] = x * r->inv_w;
        u[1] = y * r->inv_h;
        u[0] = u[0] < 1.0 ? u[0] : SMP_ONE_MINUS_EPSILON;
        u[1] = u[1] < 1.0 ? u[1] : SMP_ONE_MINUS_EPSILON;
        v = scene_eval(r->scene, u);
        film_splat(fm, x, y, &v);
    }
    r->samples++;
    return v;
}

/* Samples of one pixel in batches: all positions, then all scene values,
 * then all splats.  Each stage's iterations are independent, so the
 * processor overlaps them (one sample at a time, the long dependency chain
 * of a scene value would stall the splat behind it). */
enum { BATCH = 32, MAXD = 16 };

static void uniform_pixel(struct render *r, struct film *fm, int px, int py)
{
    double u[BATCH][MAXD], xs[BATCH], ys[BATCH], vs[BATCH];
    for (unsigned j0 = 0; j0 < r->spp; j0 += BATCH) {
        unsigned n = r->spp - j0 < BATCH ? r->spp - j0 : BATCH;
        for (unsigned k = 0; k < n; k++) {
            get_sample(r, px, py, j0 + k, u[k]);
            xs[k] = px + u[k][0];
            ys[k] = py + u[k][1];
            u[k][0] = xs[k] * r->inv_w < 1.0 ? xs[k] * r->inv_w : SMP_ONE_MINUS_EPSILON;
            u[k][1] = ys[k] * r->inv_h < 1.0 ? ys[k] * r->inv_h : SMP_ONE_MINUS_EPSILON;
        }
        for (unsigned k = 0; k < n; k++)
            vs[k] = scene_eval(r->scene, u[k]);
        film_splat_pixel(fm, px, py, (int)n, xs, ys, vs);
        r->samples += n;
    }
}

/* Rows [s0, s1) of pixels, their samples into the band fm; only those of
 * the band's own rows counted and reported. */
static uint64_t uniform_band(void *ctx, struct film *fm, int s0, int s1, struct render_rows *rows)
{
    struct render r = *(const struct render *)ctx;
    double u[16];
    r.samples = 0;
    for (int py = s0; py < s1; py++) {
        uint64_t had = r.samples;
        for (int px = 0; px < fm->w; px++) {
            if (!r.fis) {
                uniform_pixel(&r, fm, px, py);
                continue;
            }
            for (unsigned j = 0; j < r.spp; j++) {
                get_sample(&r, px, py, j, u);
                take_sample(&r, fm, px, py, u);
            }
        }
        if (py < fm->ylo || py >= fm->yhi)
            r.samples = had;   /* a halo row: another band's to count */
        else
            render_row_done(rows);
    }
    return r.samples;
}

/* Filter importance sampling credits each sample to its own pixel: no halo. */
static int sample_halo(const struct render *r, const struct film *fm)
{
    return r->fis ? 0 : render_halo(fm);
}

void render_uniform(struct render *r, struct film *fm)
{
    r->inv_w = 1.0 / fm->w;
    r->inv_h = 1.0 / fm->h;
    r->samples = render_bands(fm, r->jobs, sample_halo(r, fm), uniform_band, r, r->progress,
                              r->progress_ctx);
}

/* Pixel (px, py) adaptively: its values and positions kept in xyv (3 spp
 * doubles) until the count is decided, then splatted with weight 1/n (or,
 * with --fis, credited to the pixel with the filter's weight, a ratio
 * estimate of its own already). */
static void adaptive_pixel(struct render *r, struct film *fm, int px, int py, double *xyv)
{
    double u[16], mean = 0, m2 = 0, lo = INFINITY, hi = -INFINITY;
    unsigned n = 0, target = r->spp < 8 ? r->spp : 8;
    for (;;) {
        for (; n < target; n++) {
            get_sample(r, px, py, n, u);
            double v;
            if (r->fis) {
                v = take_sample(r, fm, px, py, u);
            } else {
                double x = px + u[0], y = py + u[1];
                u[0] = x * r->inv_w < 1.0 ? x * r->inv_w : SMP_ONE_MINUS_EPSILON;
                u[1] = y * r->inv_h < 1.0 ? y * r->inv_h : SMP_ONE_MINUS_EPSILON;
                v = scene_eval(r->scene, u);
                xyv[3 * n] = x, xyv[3 * n + 1] = y, xyv[3 * n + 2] = v;
                r->samples++;
            }
            /* Welford's running mean and variance. */
            double d = v - mean;
            mean += d / (n + 1);
            m2 += d * (v - mean);
            lo = fmin(lo, v);
            hi = fmax(hi, v);
        }
        /* The standard error, but never below the range seen over n (a
         * pixel whose few samples disagree is refined even when the
         * variance estimate is small). */
        double se = sqrt(m2 / (n > 1 ? n - 1 : 1) / n);
        double est = fmax(se, (hi - lo) / n);
        if (est <= r->tol || n >= r->spp)
            break;
        target = 2 * n < r->spp ? 2 * n : r->spp;
    }
    if (r->fis)
        return;
    fm->wscale = 1.0 / n;
    for (unsigned k = 0; k < n; k++)
        film_splat(fm, xyv[3 * k], xyv[3 * k + 1], &xyv[3 * k + 2]);
    fm->wscale = 1.0;
}

static uint64_t adaptive_band(void *ctx, struct film *fm, int s0, int s1, struct render_rows *rows)
{
    struct render rr = *(const struct render *)ctx, *r = &rr;
    double *xyv = malloc(3 * sizeof *xyv * r->spp);
    if (!xyv)
        return UINT64_MAX;
    r->samples = 0;
    for (int py = s0; py < s1; py++) {
        uint64_t had = r->samples;
        for (int px = 0; px < fm->w; px++)
            adaptive_pixel(r, fm, px, py, xyv);
        if (py < fm->ylo || py >= fm->yhi)
            r->samples = had;
        else
            render_row_done(rows);
    }
    free(xyv);
    return r->samples;
}

void render_adaptive(struct render *r, struct film *fm)
{
    r->inv_w = 1.0 / fm->w;
    r->inv_h = 1.0 / fm->h;
    r->samples = render_bands(fm, r->jobs, sample_halo(r, fm), adaptive_band, r, r->progress,
                              r->progress_ctx);
}

static int unit_box(const struct film *fm)
{
    const struct smp_filter_params *fp = smp_filter_get_params(fm->f);
    return fp->kind == SMP_FILTER_BOX && fp->radius == 0.5 && fp->shape == SMP_FILTER_SEPARABLE;
}

static uint64_t reference_band(void *ctx, struct film *fm, int s0, int s1, struct render_rows *rows)
{
    const struct render *r = ctx;
    const struct scene *s = r->scene;
    unsigned k = r->spp, m = (unsigned)ceil(sqrt((double)k)), dims = s->kind->dims;
    uint64_t seed = r->seed;
    double u[16];
    int exact = s->kind->box && unit_box(fm);
    for (int py = s0; py < s1; py++) {
        for (int px = 0; px < fm->w; px++) {
            uint64_t pix = (uint64_t)py * fm->w + px;
            if (exact) {
                double v = s->kind->box(s, px, py);
                film_add(fm, px, py, 1.0, &v);
                continue;
            }
            for (unsigned j = 0; j < m * m; j++) {
                /* Jittered grid in the pixel; hashed further dimensions. */
                u[0] = (px + (j % m + hash_unit(seed, pix, 2 * j)) / m) / fm->w;
                u[1] = (py + (j / m + hash_unit(seed, pix, 2 * j + 1)) / m) / fm->h;
                for (unsigned d = 2; d < dims; d++)
                    u[d] = hash_unit(seed ^ 0x5bd1e995u, pix * 64 + d, j);
                u[0] = fmin(u[0], SMP_ONE_MINUS_EPSILON);
                u[1] = fmin(u[1], SMP_ONE_MINUS_EPSILON);
                double v = scene_eval(s, u);
                film_splat(fm, u[0] * fm->w, u[1] * fm->h, &v);
            }
        }
        if (py >= fm->ylo && py < fm->yhi)
            render_row_done(rows);
    }
    return 0;
}

void render_reference(struct render *r, struct film *fm)
{
    int halo = r->scene->kind->box && unit_box(fm) ? 0 : render_halo(fm);
    r->samples = render_bands(fm, r->jobs, halo, reference_band, r, r->progress, r->progress_ctx);
}
