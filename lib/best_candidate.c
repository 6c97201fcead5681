/* bestcandidate: Mitchell's best-candidate sampling (Mitchell 1991,
 * "Spectrally optimal sampling for distribution ray tracing"; PBRT 7.5):
 * for the i-th point draw k*i uniform candidates (k = -k, default 10) and
 * keep the one farthest from the points already accepted.  Distances are
 * toroidal, so the pattern tiles the plane (smp_tile_point, tile.c); --torus
 * is implied.  Every prefix is itself a best-candidate pattern: progressive.
 *
 * Drawing the k*i candidates one by one costs k N^2 / 2 nearest-point
 * queries (10^5 points: 5 10^10).  Instead, the same random experiment is
 * run lazily, exactly: the square is cut into B ~ 4 k N equal cells; the
 * number of the k*i candidates falling in each cell is multinomial, revealed
 * cell by cell as a binomial of the candidates not yet placed; within a cell
 * they are uniform.  Only the winner matters, so cells are visited in
 * decreasing order of an upper bound on their distance to the points
 * (distance of the cell centre + half its diagonal, kept in buckets and
 * lowered as points arrive), and the search stops once the best candidate
 * found beats every bound left: the cells it skips cannot hold the winner.
 * The pattern has Mitchell's distribution; the work is about O(N log N)
 * cell updates plus a few cells per point.  Candidate distances come from a
 * grid of the accepted points (about one per cell, rebuilt at each
 * doubling) with early exit once a nearer point than the best is found. */
#include <math.h>
#include <stdlib.h>

#include "whole_set.h"
#include "hash.h"
#include "strata.h"

struct bc_grid {
    uint32_t g;
    double cell;
    int32_t *head, *next;    /* per-cell lists of point indices */
    const double *xy;
};

/* The cell of a coordinate in [0,1), clamped (t * g may round up to g). */
static uint32_t bc_cell(double t, uint32_t g)
{
    uint32_t c = (uint32_t)(t * g);
    return c < g ? c : g - 1;
}

static int bc_grid_build(struct bc_grid *bg, const double *xy, uint64_t count)
{
    uint32_t g = 1;
    while ((uint64_t)(g + 1) * (g + 1) <= count)
        g++;
    free(bg->head);
    bg->head = malloc((size_t)g * g * sizeof *bg->head);
    if (!bg->head)
        return -1;
    bg->g = g;
    bg->cell = 1.0 / g;
    bg->xy = xy;
    for (size_t c = 0; c < (size_t)g * g; c++)
        bg->head[c] = -1;
    for (uint64_t k = 0; k < count; k++) {
        size_t c = (size_t)bc_cell(xy[2 * k + 1], g) * g + bc_cell(xy[2 * k], g);
        bg->next[k] = bg->head[c];
        bg->head[c] = (int32_t)k;
    }
    return 0;
}

static double torus_d2(const double *p, double x, double y)
{
    double dx = p[0] > x ? p[0] - x : x - p[0], dy = p[1] > y ? p[1] - y : y - p[1];
    dx = dx > 0.5 ? 1 - dx : dx;
    dy = dy > 0.5 ? 1 - dy : dy;
    return dx * dx + dy * dy;
}

/* Squared toroidal distance from (x, y) to the nearest point, searching
 * rings of cells outwards; returns early, with some distance <= beat, as
 * soon as a point at most sqrt(beat) away is found. */
static double bc_nearest(const struct bc_grid *bg, double x, double y, double beat)
{
    int64_t g = bg->g, cx = bc_cell(x, bg->g), cy = bc_cell(y, bg->g);
    double best = 4.0;
    for (int64_t ring = 0; ring <= g; ring++) {
        double lo = ring > 0 ? (double)(ring - 1) * bg->cell : 0;
        if (lo * lo >= best)
            break;
        for (int64_t dy = -ring; dy <= ring; dy++)
            for (int64_t dx = -ring; dx <= ring; dx += (dy == -ring || dy == ring) ? 1 : 2 * ring) {
                int64_t ux = ((cx + dx) % g + g) % g, uy = ((cy + dy) % g + g) % g;
                for (int32_t k = bg->head[uy * g + ux]; k >= 0; k = bg->next[k]) {
                    double d2 = torus_d2(bg->xy + 2 * k, x, y);
                    if (d2 < best && (best = d2) <= beat)
                        return best;
                }
                if (ring == 0)
                    break;
            }
    }
    return best;
}

/* ---- The lazy candidate experiment ------------------------------------ */

enum { BC_BUCKETS = 1 << 20 };   /* bounds quantised in [0,1), 2^-20 wide */

struct bc_cells {
    uint32_t g;                  /* g x g cells */
    uint64_t b;                  /* g * g */
    double w, half;              /* cell side, half its diagonal */
    double *dc;                  /* distance of each centre to the points (upper bound) */
    int32_t *next, *prev, *head; /* bucket lists */
    uint32_t *key, *stamp, top;
    uint32_t *stack;
};

static uint32_t bucket_of(const struct bc_cells *bc, uint32_t c)
{
    double u = (bc->dc[c] + bc->half) * BC_BUCKETS;
    return u < BC_BUCKETS - 1 ? (uint32_t)u : BC_BUCKETS - 1;
}

static void bucket_unlink(struct bc_cells *bc, uint32_t c)
{
    if (bc->prev[c] >= 0)
        bc->next[bc->prev[c]] = bc->next[c];
    else
        bc->head[bc->key[c]] = bc->next[c];
    if (bc->next[c] >= 0)
        bc->prev[bc->next[c]] = bc->prev[c];
}

static void bucket_link(struct bc_cells *bc, uint32_t c)
{
    uint32_t k = bc->key[c] = bucket_of(bc, c);
    bc->prev[c] = -1;
    bc->next[c] = bc->head[k];
    if (bc->head[k] >= 0)
        bc->prev[bc->head[k]] = (int32_t)c;
    bc->head[k] = (int32_t)c;
}

static void bc_cells_free(struct bc_cells *bc)
{
    free(bc->dc); free(bc->next); free(bc->prev); free(bc->head);
    free(bc->key); free(bc->stamp); free(bc->stack);
}

static int bc_cells_init(struct bc_cells *bc, uint64_t n, uint64_t k)
{
    uint64_t g = 1;
    while (g * g < 4 * k * n && g < 2048)
        g++;
    bc->g = (uint32_t)g;
    bc->b = g * g;
    bc->w = 1.0 / (double)g;
    bc->half = bc->w * 0.70710678118654757;
    bc->dc = malloc(bc->b * sizeof *bc->dc);
    bc->next = malloc(bc->b * sizeof *bc->next);
    bc->prev = malloc(bc->b * sizeof *bc->prev);
    bc->key = malloc(bc->b * sizeof *bc->key);
    bc->stamp = calloc(bc->b, sizeof *bc->stamp);
    bc->stack = malloc(bc->b * sizeof *bc->stack);
    bc->head = malloc(BC_BUCKETS * sizeof *bc->head);
    if (!bc->dc || !bc->next || !bc->prev || !bc->key || !bc->stamp || !bc->stack || !bc->head)
        return -1;
    for (uint32_t q = 0; q < BC_BUCKETS; q++)
        bc->head[q] = -1;
    for (uint64_t c = 0; c < bc->b; c++) {
        bc->dc[c] = 2.0;         /* no point yet: above any distance */
        bucket_link(bc, (uint32_t)c);
    }
    bc->top = BC_BUCKETS - 1;
    return 0;
}

/* Point (px, py) arrived: lower the centre distances of the cells nearer to
 * it than to any other point -- a flood fill from its cell, through cells
 * that improve.  (A cell the fill misses keeps a larger distance, which is
 * still an upper bound: only speed depends on the fill's reach.) */
static void bc_cells_add(struct bc_cells *bc, double px, double py, uint32_t stamp)
{
    int64_t g = bc->g;
    uint32_t start = (uint32_t)(bc_cell(py, bc->g) * g + bc_cell(px, bc->g));
    size_t top = 0;
    bc->stack[top++] = start;
    bc->stamp[start] = stamp;
    while (top) {
        uint32_t c = bc->stack[--top];
        double cx = ((double)(c % g) + 0.5) * bc->w, cy = ((double)(c / g) + 0.5) * bc->w;
        double d = sqrt(torus_d2((const double[2]){ px, py }, cx, cy));
        if (d < bc->dc[c]) {
            bucket_unlink(bc, c);
            bc->dc[c] = d;
            bucket_link(bc, c);
        } else if (c != start) {
            continue;
        }
        int64_t x = c % g, y = c / g;
        int64_t nb[4][2] = { { x + 1, y }, { x - 1, y }, { x, y + 1 }, { x, y - 1 } };
        for (int k = 0; k < 4; k++) {
            uint32_t e = (uint32_t)(((nb[k][1] + g) % g) * g + (nb[k][0] + g) % g);
            if (bc->stamp[e] != stamp) {
                bc->stamp[e] = stamp;
                bc->stack[top++] = e;
            }
        }
    }
}

/* q^n by squaring: the same multiplications, so the same bits, everywhere. */
static double int_pow(double q, uint64_t n)
{
    double r = 1;
    for (; n; n >>= 1, q *= q)
        if (n & 1)
            r *= q;
    return r;
}

/* Binomial(n, p) by inversion of the uniform u (pmf recurrence from 0). */
static uint64_t binomial(uint64_t n, double p, double u)
{
    if (p >= 1)
        return n;
    double q = 1 - p, pk = int_pow(q, n), f = pk, ratio = p / q;
    uint64_t k = 0;
    while (u >= f && k < n && pk > 0) {
        pk *= ratio * (double)(int64_t)(n - k) / (double)(int64_t)(k + 1);
        k++;
        f += pk;
    }
    return k;
}

struct bc_best { double x, y, d2, d; };

/* The candidates of cell c, counted from the rem not yet placed among the
 * `left` cells not yet revealed. */
static void bc_cell_candidates(const struct bc_cells *bc, const struct bc_grid *bg, uint32_t c,
                               uint64_t cnt, struct smp_pcg32 *rng, struct bc_best *best)
{
    double x0 = (double)(c % bc->g) * bc->w, y0 = (double)(c / bc->g) * bc->w;
    for (uint64_t t = 0; t < cnt; t++) {
        double x = x0 + bc->w * smp_pcg32_unit(rng), y = y0 + bc->w * smp_pcg32_unit(rng);
        x = x < SMP_ONE_MINUS_EPSILON ? x : SMP_ONE_MINUS_EPSILON;
        y = y < SMP_ONE_MINUS_EPSILON ? y : SMP_ONE_MINUS_EPSILON;
        double d2 = bc_nearest(bg, x, y, best->d2);
        if (d2 > best->d2) {
            *best = (struct bc_best){ x, y, d2, sqrt(d2) };
        }
    }
}

/* The best of m candidates: cells in decreasing bound order, stopping when
 * the best found beats every bound left or no candidate is left. */
static struct bc_best bc_select(struct bc_cells *bc, const struct bc_grid *bg, uint64_t m,
                                struct smp_pcg32 *rng)
{
    struct bc_best best = { 0, 0, -1, -1 };
    uint64_t rem = m, revealed = 0;
    while (bc->top > 0 && bc->head[bc->top] < 0)
        bc->top--;
    for (int64_t q = bc->top; q >= 0 && rem; q--) {
        if (best.d >= (double)(q + 1) / BC_BUCKETS)
            break;
        for (int32_t c = bc->head[q]; c >= 0 && rem; c = bc->next[c]) {
            if (bc->dc[c] + bc->half <= best.d)
                continue;
            double p = 1.0 / (double)(int64_t)(bc->b - revealed++);
            uint64_t cnt = binomial(rem, p, smp_pcg32_unit(rng));
            rem -= cnt;
            bc_cell_candidates(bc, bg, (uint32_t)c, cnt, rng, &best);
        }
    }
    return best;
}

static int bc_init(smp_sampler *s)
{
    uint64_t n = s->params.n, k = s->params.candidates ? s->params.candidates : 10;
    if (s->params.dims != 2)
        return SMP_EINVAL;
    double *xy = malloc(2 * n * sizeof *xy);
    struct bc_grid bg = { 0, 0, NULL, malloc(n * sizeof(int32_t)), xy };
    struct bc_cells bc = { 0 };
    struct smp_pcg32 rng;
    smp_pcg32_seed(&rng, s->params.seed, 0x62657374u);
    int rc = xy && bg.next && bc_grid_build(&bg, NULL, 0) == 0 && bc_cells_init(&bc, n, k) == 0
                 ? SMP_OK : SMP_ENOMEM;
    bg.xy = xy;
    for (uint64_t i = 0, rebuilt = 1; i < n && rc == SMP_OK; i++) {
        struct bc_best b = { 0, 0, 0, 0 };
        if (i == 0) {
            b.x = smp_pcg32_unit(&rng);
            b.y = smp_pcg32_unit(&rng);
        } else {
            b = bc_select(&bc, &bg, k * i, &rng);
        }
        xy[2 * i] = b.x;
        xy[2 * i + 1] = b.y;
        size_t cell = (size_t)bc_cell(b.y, bg.g) * bg.g + bc_cell(b.x, bg.g);
        bg.next[i] = bg.head[cell];
        bg.head[cell] = (int32_t)i;
        bc_cells_add(&bc, b.x, b.y, (uint32_t)i + 1);
        if (i + 1 >= 2 * rebuilt) {
            rebuilt = i + 1;
            if (bc_grid_build(&bg, xy, i + 1))
                rc = SMP_ENOMEM;
        }
    }
    free(bg.head);
    free(bg.next);
    bc_cells_free(&bc);
    if (rc != SMP_OK) {
        free(xy);
        return rc;
    }
    s->state = xy;
    return SMP_OK;
}

const struct smp_family smp_family_bestcandidate = {
    .info = { "bestcandidate", NULL, "Mitchell's best candidate, k*i candidates, toroidal (tiles)",
              SMP_KIND_WHOLE_SET, 2, 1, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 24 },
    .init = bc_init,
    .value = whole_set_value,
};
