/* recon's threads: the image cut into bands of rows, each band given every
 * sample that reaches it, in the order of one pass over the image. */
#include "render/render.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

struct render_rows {
    atomic_long done;
    long total;
    void (*progress)(void *, double);
    void *ctx;
};

void render_row_done(struct render_rows *rows)
{
    long d = atomic_fetch_add(&rows->done, 1) + 1;
    if (rows->progress)
        rows->progress(rows->ctx, (double)d / (double)rows->total);
}

int render_halo(const struct film *fm)
{
    /* A sample at y in [py, py + 1] reaches the rows from ceil(y - r - 1/2)
     * to floor(y + r - 1/2): within ceil(r + 1/2) of its own; one more for
     * positions rounded onto the pixel's far edge. */
    return (int)ceil(fm->r + 0.5) + 1;
}

struct bands {
    struct film *fm;
    int nb, halo;
    render_band_fn *fn;
    void *ctx;
    struct render_rows rows;
    atomic_int next, failed;
    uint64_t *samples;   /* per band: summed in band order at the end */
};

static void *band_worker(void *arg)
{
    struct bands *b = arg;
    const int h = b->fm->h;
    for (;;) {
        int k = atomic_fetch_add(&b->next, 1);
        if (k >= b->nb)
            return NULL;
        int y0 = (int)((long)h * k / b->nb), y1 = (int)((long)h * (k + 1) / b->nb);
        struct film band;
        if (film_band(b->fm, y0, y1, &band)) {
            atomic_store(&b->failed, 1);
            continue;
        }
        int s0 = y0 - b->halo < 0 ? 0 : y0 - b->halo;
        int s1 = y1 + b->halo > h ? h : y1 + b->halo;
        b->samples[k] = b->fn(b->ctx, &band, s0, s1, &b->rows);
        film_free(&band);
    }
}

/* Bands: two a thread, for balance when rows cost unequal amounts, but
 * each at least 16 rows and four halos tall, so that the halo rows every
 * band renders again stay a few percent of the work. */
static int band_count(int h, unsigned jobs, int halo)
{
    int tall = 4 * halo > 16 ? 4 * halo : 16;
    long nb = 2L * jobs, most = h / tall;
    nb = nb < most ? nb : most;
    return nb < 1 ? 1 : (int)nb;
}

uint64_t render_bands(struct film *fm, unsigned jobs, int halo, render_band_fn *fn, void *ctx,
                      void (*progress)(void *, double), void *progress_ctx)
{
    struct bands b = { .fm = fm, .halo = halo, .fn = fn, .ctx = ctx };
    b.rows.total = fm->h;
    b.rows.progress = progress;
    b.rows.ctx = progress_ctx;
    atomic_init(&b.rows.done, 0);
    atomic_init(&b.next, 0);
    atomic_init(&b.failed, 0);
    b.nb = jobs > 1 ? band_count(fm->h, jobs, halo) : 1;
    /* One band: the whole film, as one pass without threads. */
    if (b.nb == 1)
        return fn(ctx, fm, 0, fm->h, &b.rows);
    b.samples = calloc((size_t)b.nb, sizeof *b.samples);
    pthread_t *th = calloc(jobs - 1, sizeof *th);
    if (!b.samples || !th) {
        free(b.samples);
        free(th);
        return fn(ctx, fm, 0, fm->h, &b.rows);   /* the same image, on this thread */
    }
    unsigned started = 0;
    while (started + 1 < jobs && (int)started + 1 < b.nb &&
           pthread_create(&th[started], NULL, band_worker, &b) == 0)
        started++;
    band_worker(&b);
    for (unsigned t = 0; t < started; t++)
        pthread_join(th[t], NULL);
    free(th);
    uint64_t n = 0;
    for (int k = 0; k < b.nb; k++)
        n += b.samples[k];
    free(b.samples);
    /* A band's scratch could not be had: its rows are missing, which the
     * caller reports as out of memory. */
    return atomic_load(&b.failed) ? UINT64_MAX : n;
}
