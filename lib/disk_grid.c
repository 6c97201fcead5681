/* The Poisson-disk background grid and maximal fill (see disk_grid.h). */
#include <math.h>
#include <stdlib.h>

#include "disk_grid.h"
#include "strata.h"

/* The cell offsets (dx, dy) of the cells that can hold a point within
 * `reach2` (squared) of a point of the centre cell, sorted by that lower
 * bound, so a search usually stops in the first few cells. */
static int sorted_offsets(const struct disk_grid *dg, double reach2, int8_t off[128][2])
{
    double lb[128];
    int R = (int)ceil(sqrt(reach2) * dg->g), m = 0;
    for (int dy = -R; dy <= R && R <= 5; dy++)
        for (int dx = -R; dx <= R; dx++) {
            double ax = abs(dx) > 1 ? (abs(dx) - 1) * dg->cell : 0;
            double ay = abs(dy) > 1 ? (abs(dy) - 1) * dg->cell : 0;
            double b = ax * ax + ay * ay + (abs(dx) + abs(dy)) * 1e-9 * dg->cell;
            if (ax * ax + ay * ay >= reach2 || m == 128)
                continue;
            int k = m++;
            for (; k > 0 && lb[k - 1] > b; k--) {
                lb[k] = lb[k - 1];
                off[k][0] = off[k - 1][0];
                off[k][1] = off[k - 1][1];
            }
            lb[k] = b;
            off[k][0] = (int8_t)dx;
            off[k][1] = (int8_t)dy;
        }
    return m;
}

int dg_init(struct disk_grid *dg, double r, int torus)
{
    /* g cells of side 1/g <= sqrt(2) r: at most one point per cell. */
    double gd = ceil(1.0 / (1.4142135623730950488 * r));
    if (!(gd >= 1 && gd <= 46000))
        return -1;
    dg->g = (uint32_t)gd;
    dg->stride = dg->g + 2 * DG_PAD;
    dg->r = r;
    dg->min_d2 = 4 * r * r;
    dg->cell = 1.0 / dg->g;
    dg->reach = (int)ceil(2 * r * dg->g);
    if (dg->reach > DG_PAD)
        return -1;
    dg->noff = sorted_offsets(dg, dg->min_d2, dg->off);
    for (int k = 0; k < dg->noff; k++)
        dg->delta[k] = (int64_t)dg->off[k][1] * dg->stride + dg->off[k][0];
    dg->torus = torus;
    dg->count = 0;
    size_t cells = (size_t)dg->stride * dg->stride;
    dg->pts = malloc((size_t)dg->g * dg->g * 2 * sizeof *dg->pts);
    dg->cellxy = malloc(cells * 2 * sizeof *dg->cellxy);
    if (!dg->pts || !dg->cellxy) {
        dg_free(dg);
        return -1;
    }
    for (size_t k = 0; k < cells; k++)
        dg->cellxy[2 * k] = dg->cellxy[2 * k + 1] = DG_EMPTY;
    return 0;
}

void dg_free(struct disk_grid *dg)
{
    free(dg->pts);
    free(dg->cellxy);
    dg->cellxy = NULL;
    dg->pts = NULL;
}

static uint32_t cell_of(const struct disk_grid *dg, double t)
{
    uint32_t c = (uint32_t)(t * dg->g);
    return c < dg->g ? c : dg->g - 1;
}

/* The padded index of cell (col, row), -DG_PAD <= col, row < g + DG_PAD. */
static inline size_t cell_index(const struct disk_grid *dg, int64_t col, int64_t row)
{
    return (size_t)((row + DG_PAD) * dg->stride + col + DG_PAD);
}

/* The point of cell (col, row) (or of the pad around the grid): the empty
 * cells hold DG_EMPTY, farther than any distance, so no test is needed. */
static inline const double *neighbour(const struct disk_grid *dg, int64_t col, int64_t row)
{
    return dg->cellxy + 2 * cell_index(dg, col, row);
}

/* Branch-light: one index step and one distance per cell that can hold a
 * conflict, nearest cells first. */
int dg_conflict(const struct disk_grid *dg, double x, double y)
{
    const double *base = neighbour(dg, cell_of(dg, x), cell_of(dg, y));
    for (int k = 0; k < dg->noff; k++) {
        const double *c = base + 2 * dg->delta[k];
        double dx = c[0] - x, dy = c[1] - y;
        if (dx * dx + dy * dy < dg->min_d2)
            return 1;
    }
    return 0;
}

void dg_insert(struct disk_grid *dg, double x, double y)
{
    uint64_t k = dg->count++;
    dg->pts[2 * k] = x;
    dg->pts[2 * k + 1] = y;
    int64_t cx = cell_of(dg, x), cy = cell_of(dg, y), g = dg->g;
    double *c = dg->cellxy + 2 * cell_index(dg, cx, cy);
    c[0] = x;
    c[1] = y;
    if (!dg->torus)
        return;
    /* its images in the pad, one period away in each direction (several
     * periods when g is smaller than the pad) */
    int64_t w = (DG_PAD + g - 1) / g;
    for (int64_t wy = -w; wy <= w; wy++)
        for (int64_t wx = -w; wx <= w; wx++) {
            int64_t ix = cx + wx * g, iy = cy + wy * g;
            if ((wx || wy) && ix >= -DG_PAD && ix < g + DG_PAD && iy >= -DG_PAD && iy < g + DG_PAD) {
                double *e = dg->cellxy + 2 * cell_index(dg, ix, iy);
                e[0] = x + (double)wx;
                e[1] = y + (double)wy;
            }
        }
}

/* A live square of the fill: corner (x, y), side dg->cell / 2^level. */
struct square { double x, y; };

/* 1 when one disk of radius 2r holds the whole square (disks are convex:
 * when it holds the corner farthest from its centre).  Such a disk holds
 * the square's centre too, so its point is within 2r of the centre: the
 * conflict offsets of the centre's cell, nearest first.  The farthest
 * corner's squared distance is the sum of the larger squared offsets on
 * each axis, the same roundings as testing the four corners. */
static int square_covered(const struct disk_grid *dg, double x, double y, double side)
{
    const double *base = neighbour(dg, cell_of(dg, x + side / 2), cell_of(dg, y + side / 2));
    double x1 = x + side, y1 = y + side;
    for (int k = 0; k < dg->noff; k++) {
        const double *c = base + 2 * dg->delta[k];
        double ax = fabs(c[0] - x), bx = fabs(c[0] - x1);
        double ay = fabs(c[1] - y), by = fabs(c[1] - y1);
        double fx = ax > bx ? ax : bx, fy = ay > by ? ay : by;
        if (fx * fx + fy * fy <= dg->min_d2)
            return 1;
    }
    return 0;
}

/* Darts into random live squares (dart throwing proper); a square that
 * receives a point is covered (its diagonal is at most 2r) and leaves. */
static void throw_darts(struct disk_grid *dg, struct smp_pcg32 *rng, struct square *sq,
                        size_t *live, double side, uint64_t stop, unsigned attempts)
{
    uint64_t darts = (uint64_t)attempts * *live;
    for (uint64_t t = 0; t < darts && *live && dg->count < stop; t++) {
        size_t k = (size_t)smp_bounded(((uint64_t)smp_pcg32_next(rng) << 32) | smp_pcg32_next(rng), *live);
        double x = sq[k].x + side * smp_pcg32_unit(rng);
        double y = sq[k].y + side * smp_pcg32_unit(rng);
        if (x >= 1 || y >= 1 || dg_conflict(dg, x, y))
            continue;
        dg_insert(dg, x, y);
        sq[k] = sq[--*live];
    }
}

/* The same darts, square after square in grid order, so the grid stays in
 * cache: for closing the small holes Bridson's algorithm leaves, where the
 * order hardly matters (10x faster than random squares on 10^6 points). */
static void sweep_darts(struct disk_grid *dg, struct smp_pcg32 *rng, struct square *sq,
                        size_t *live, double side, uint64_t stop, unsigned attempts)
{
    size_t kept = 0;
    for (size_t k = 0; k < *live; k++) {
        int placed = 0;
        for (unsigned t = 0; t < attempts && !placed && dg->count < stop; t++) {
            double x = sq[k].x + side * smp_pcg32_unit(rng);
            double y = sq[k].y + side * smp_pcg32_unit(rng);
            if (x < 1 && y < 1 && !dg_conflict(dg, x, y)) {
                dg_insert(dg, x, y);
                placed = 1;
            }
        }
        if (!placed)
            sq[kept++] = sq[k];
    }
    *live = kept;
}

/* Splits every live square in four, keeping the quarters not yet covered
 * and inside [0,1)^2.  Returns the new list (or NULL), *live updated. */
static struct square *refine(const struct disk_grid *dg, struct square *sq, size_t *live,
                             double side)
{
    struct square *next = malloc((*live * 4 + 1) * sizeof *next);
    if (!next)
        return NULL;
    size_t m = 0;
    double h = side / 2;
    for (size_t k = 0; k < *live; k++)
        for (int q = 0; q < 4; q++) {
            double x = sq[k].x + (q & 1) * h, y = sq[k].y + (q >> 1) * h;
            if (x < 1 && y < 1 && !square_covered(dg, x, y, h))
                next[m++] = (struct square){ x, y };
        }
    free(sq);
    *live = m;
    return next;
}

int dg_fill_maximal(struct disk_grid *dg, struct smp_pcg32 *rng, uint64_t stop,
                    unsigned attempts, int sweep)
{
    size_t g = dg->g, live = 0;
    struct square *sq = malloc((g * g + 1) * sizeof *sq);
    if (!sq)
        return -1;
    for (size_t row = 0; row < g; row++)
        for (size_t col = 0; col < g; col++) {
            double x = (double)col * dg->cell, y = (double)row * dg->cell;
            if (neighbour(dg, (int64_t)col, (int64_t)row)[0] == DG_EMPTY &&
                !square_covered(dg, x, y, dg->cell))
                sq[live++] = (struct square){ x, y };
        }
    /* 40 levels shrink a square to 2^-40 of a cell: far below any probe. */
    double side = dg->cell;
    for (int level = 0; level < 40 && live && dg->count < stop; level++) {
        /* sweep (the few holes Bridson's growth leaves): no darts in whole
         * cells, which the disks around almost always cover */
        if (!sweep)
            throw_darts(dg, rng, sq, &live, side, stop, attempts);
        else if (level > 0)
            sweep_darts(dg, rng, sq, &live, side, stop, attempts);
        if (!live || dg->count >= stop)
            break;
        sq = refine(dg, sq, &live, side);
        if (!sq)
            return -1;
        side /= 2;
    }
    free(sq);
    return 0;
}
