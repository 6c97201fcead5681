/* The Poisson-disk background grid and maximal fill (see disk_grid.h). */
#include <math.h>
#include <stdlib.h>

#include "disk_grid.h"

int dg_init(struct disk_grid *dg, double r, int torus)
{
    /* g cells of side 1/g <= sqrt(2) r: at most one point per cell. */
    double gd = ceil(1.0 / (1.4142135623730950488 * r));
    if (!(gd >= 1 && gd <= 46000))
        return -1;
    dg->g = (uint32_t)gd;
    dg->r = r;
    dg->min_d2 = 4 * r * r;
    dg->cell = 1.0 / dg->g;
    dg->reach = (int)ceil(2 * r * dg->g);
    dg->torus = torus;
    dg->count = 0;
    size_t cells = (size_t)dg->g * dg->g;
    dg->cells = malloc(cells * sizeof *dg->cells);
    dg->pts = malloc(cells * 2 * sizeof *dg->pts);
    if (!dg->cells || !dg->pts) {
        dg_free(dg);
        return -1;
    }
    for (size_t k = 0; k < cells; k++)
        dg->cells[k] = -1;
    return 0;
}

void dg_free(struct disk_grid *dg)
{
    free(dg->cells);
    free(dg->pts);
    dg->cells = NULL;
    dg->pts = NULL;
}

static uint32_t cell_of(const struct disk_grid *dg, double t)
{
    uint32_t c = (uint32_t)(t * dg->g);
    return c < dg->g ? c : dg->g - 1;
}

/* The shorter way round the unit torus, or the plain difference. */
static double axis_delta(const struct disk_grid *dg, double a, double b)
{
    double d = fabs(a - b);
    return dg->torus && d > 0.5 ? 1 - d : d;
}

static double dist2(const struct disk_grid *dg, const double *p, double x, double y)
{
    double dx = axis_delta(dg, p[0], x), dy = axis_delta(dg, p[1], y);
    return dx * dx + dy * dy;
}

/* The point in cell (cx, cy), wrapped on the torus; -1 outside or empty. */
static int32_t point_at(const struct disk_grid *dg, int64_t cx, int64_t cy)
{
    int64_t g = dg->g;
    if (dg->torus) {
        cx = (cx % g + g) % g;
        cy = (cy % g + g) % g;
    } else if (cx < 0 || cy < 0 || cx >= g || cy >= g) {
        return -1;
    }
    return dg->cells[cy * g + cx];
}

int dg_conflict(const struct disk_grid *dg, double x, double y)
{
    int64_t cx = cell_of(dg, x), cy = cell_of(dg, y);
    /* with a small g on a torus, cells repeat, which is harmless */
    for (int64_t dy = -dg->reach; dy <= dg->reach; dy++)
        for (int64_t dx = -dg->reach; dx <= dg->reach; dx++) {
            int32_t k = point_at(dg, cx + dx, cy + dy);
            if (k >= 0 && dist2(dg, dg->pts + 2 * k, x, y) < dg->min_d2)
                return 1;
        }
    return 0;
}

void dg_insert(struct disk_grid *dg, double x, double y)
{
    uint64_t k = dg->count++;
    dg->pts[2 * k] = x;
    dg->pts[2 * k + 1] = y;
    dg->cells[(size_t)cell_of(dg, y) * dg->g + cell_of(dg, x)] = (int32_t)k;
}

/* A live square of the fill: corner (x, y), side dg->cell / 2^level. */
struct square { double x, y; };

/* 1 when one disk of radius 2r holds all four corners (disks are convex). */
static int square_covered(const struct disk_grid *dg, double x, double y, double side)
{
    double cxm = x + side / 2, cym = y + side / 2;
    int64_t cx = cell_of(dg, cxm < 1 ? cxm : cxm - 1), cy = cell_of(dg, cym < 1 ? cym : cym - 1);
    for (int64_t dy = -dg->reach - 1; dy <= dg->reach + 1; dy++)
        for (int64_t dx = -dg->reach - 1; dx <= dg->reach + 1; dx++) {
            int32_t k = point_at(dg, cx + dx, cy + dy);
            if (k < 0)
                continue;
            const double *p = dg->pts + 2 * k;
            if (dist2(dg, p, x, y) <= dg->min_d2 && dist2(dg, p, x + side, y) <= dg->min_d2 &&
                dist2(dg, p, x, y + side) <= dg->min_d2 &&
                dist2(dg, p, x + side, y + side) <= dg->min_d2)
                return 1;
        }
    return 0;
}

/* Darts into random live squares; a square that receives a point is covered
 * (its diagonal is at most 2r) and leaves the list. */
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
                    unsigned attempts)
{
    size_t g = dg->g, live = 0;
    struct square *sq = malloc((g * g + 1) * sizeof *sq);
    if (!sq)
        return -1;
    for (size_t k = 0; k < g * g; k++) {
        double x = (double)(k % g) * dg->cell, y = (double)(k / g) * dg->cell;
        if (dg->cells[k] < 0 && !square_covered(dg, x, y, dg->cell))
            sq[live++] = (struct square){ x, y };
    }
    /* 40 levels shrink a square to 2^-40 of a cell: far below any probe. */
    double side = dg->cell;
    for (int level = 0; level < 40 && live && dg->count < stop; level++) {
        throw_darts(dg, rng, sq, &live, side, stop, attempts);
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
