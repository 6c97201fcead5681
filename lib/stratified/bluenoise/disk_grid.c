/* The Poisson-disk background grid and maximal fill (see disk_grid.h). */
#include <math.h>
#include <stdlib.h>

#include "stratified/bluenoise/disk_grid.h"
#include "stratified/strata.h"
#include "stratified/bluenoise/whole_set.h"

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

int smpi_dg_init(struct disk_grid *dg, double r, int torus)
{
    /* g cells of side 1/g <= sqrt(2) r: at most one point per cell. */
    double gd = ceil(1.0 / (1.4142135623730950488 * r));
    dg->pts = NULL;
    dg->cellxy = NULL;
    if (!(gd >= 1 && gd <= 46000))
        return -2;
    dg->g = (uint32_t)gd;
    dg->stride = dg->g + 2 * DG_PAD;
    dg->r = r;
    dg->min_d2 = 4 * r * r;
    dg->cell = 1.0 / dg->g;
    dg->reach = (int)ceil(2 * r * dg->g);
    if (dg->reach > DG_PAD)
        return -2;
    dg->noff = sorted_offsets(dg, dg->min_d2, dg->off);
    for (int k = 0; k < dg->noff; k++)
        dg->delta[k] = (int64_t)dg->off[k][1] * dg->stride + dg->off[k][0];
    dg->torus = torus;
    dg->count = 0;
    size_t cells = (size_t)dg->stride * dg->stride;
    dg->pts = malloc((size_t)dg->g * dg->g * 2 * sizeof *dg->pts);
    dg->cellxy = malloc(cells * 2 * sizeof *dg->cellxy);
    if (!dg->pts || !dg->cellxy) {
        smpi_dg_free(dg);
        return -1;
    }
    for (size_t k = 0; k < cells; k++)
        dg->cellxy[2 * k] = dg->cellxy[2 * k + 1] = DG_EMPTY;
    return 0;
}

void smpi_dg_free(struct disk_grid *dg)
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
int smpi_dg_conflict(const struct disk_grid *dg, double x, double y)
{
    const double *base = neighbour(dg, cell_of(dg, x), cell_of(dg, y));
    /* in groups of four, one branch per group: the compares of a group
     * are independent, so their loads overlap */
    int k = 0, n = dg->noff;
    for (; k + 4 <= n; k += 4) {
        const double *c0 = base + 2 * dg->delta[k], *c1 = base + 2 * dg->delta[k + 1];
        const double *c2 = base + 2 * dg->delta[k + 2], *c3 = base + 2 * dg->delta[k + 3];
        double a0 = (c0[0] - x) * (c0[0] - x) + (c0[1] - y) * (c0[1] - y);
        double a1 = (c1[0] - x) * (c1[0] - x) + (c1[1] - y) * (c1[1] - y);
        double a2 = (c2[0] - x) * (c2[0] - x) + (c2[1] - y) * (c2[1] - y);
        double a3 = (c3[0] - x) * (c3[0] - x) + (c3[1] - y) * (c3[1] - y);
        if ((a0 < dg->min_d2) | (a1 < dg->min_d2) | (a2 < dg->min_d2) | (a3 < dg->min_d2))
            return 1;
    }
    for (; k < n; k++) {
        const double *c = base + 2 * dg->delta[k];
        double dx = c[0] - x, dy = c[1] - y;
        if (dx * dx + dy * dy < dg->min_d2)
            return 1;
    }
    return 0;
}

void smpi_dg_insert(struct disk_grid *dg, double x, double y)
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
 * corner of a square of centre c and half side e is |p - c| + e away on
 * each axis: two absolute values instead of four and two maxima. */
static inline double far_corner_d2(const double *p, double cx, double cy, double e)
{
    double fx = fabs(p[0] - cx) + e, fy = fabs(p[1] - cy) + e;
    return fx * fx + fy * fy;
}

static int square_covered(const struct disk_grid *dg, double x, double y, double side)
{
    double e = side / 2, cx = x + e, cy = y + e, m2 = dg->min_d2;
    const double *base = neighbour(dg, cell_of(dg, cx), cell_of(dg, cy));
    for (int k = 0; k < dg->noff; k++)
        if (far_corner_d2(base + 2 * dg->delta[k], cx, cy, e) <= m2)
            return 1;
    return 0;
}

/* Darts into random live squares (dart throwing proper); a square that
 * receives a point is covered (its diagonal is at most 2r) and leaves. */
static void throw_darts(struct disk_grid *dg, struct smpi_pcg32 *rng, struct square *sq,
                        size_t *live, double side, uint64_t stop, unsigned attempts)
{
    uint64_t darts = (uint64_t)attempts * *live;
    for (uint64_t t = 0; t < darts && *live && dg->count < stop; t++) {
        size_t k = (size_t)smpi_bounded(smpi_pcg32_next64(rng), *live);
        double x = sq[k].x + side * smpi_pcg32_unit(rng);
        double y = sq[k].y + side * smpi_pcg32_unit(rng);
        if (x >= 1 || y >= 1 || smpi_dg_conflict(dg, x, y))
            continue;
        smpi_dg_insert(dg, x, y);
        sq[k] = sq[--*live];
    }
}

/* The same darts, square after square in grid order, so the grid stays in
 * cache: for closing the small holes Bridson's algorithm leaves, where the
 * order hardly matters (10x faster than random squares on 10^6 points). */
static void sweep_darts(struct disk_grid *dg, struct smpi_pcg32 *rng, struct square *sq,
                        size_t *live, double side, uint64_t stop, unsigned attempts)
{
    size_t kept = 0;
    for (size_t k = 0; k < *live; k++) {
        int placed = 0;
        for (unsigned t = 0; t < attempts && !placed && dg->count < stop; t++) {
            double x = sq[k].x + side * smpi_pcg32_unit(rng);
            double y = sq[k].y + side * smpi_pcg32_unit(rng);
            if (x < 1 && y < 1 && !smpi_dg_conflict(dg, x, y)) {
                smpi_dg_insert(dg, x, y);
                placed = 1;
            }
        }
        if (!placed)
            sq[kept++] = sq[k];
    }
    *live = kept;
}

/* The points that can cover a quarter of the square (x, y, 2h): each
 * quarter has the square's centre as a corner, so a disk holding a quarter
 * holds the centre, and its point is among the conflict offsets of the
 * centre's cell, within 2r of the centre.  Read once for the four. */
static int quarter_coverers(const struct disk_grid *dg, double x, double y, double h,
                            double (*out)[2])
{
    double cx = x + h, cy = y + h;
    const double *base = neighbour(dg, cell_of(dg, cx), cell_of(dg, cy));
    int m = 0;
    for (int k = 0; k < dg->noff; k++) {
        const double *c = base + 2 * dg->delta[k];
        double dx = c[0] - cx, dy = c[1] - cy;
        out[m][0] = c[0];
        out[m][1] = c[1];
        m += dx * dx + dy * dy <= dg->min_d2;
    }
    return m;
}

/* Two lists of squares, the live one and the next level's, swapped at
 * each level: allocated once, not at every level (a fresh list of millions
 * of squares costs more in page faults than the refinement itself). */
struct square_lists { struct square *sq, *next; size_t cap_sq, cap_next; };

/* Splits every live square in four, keeping the quarters not yet covered
 * and inside [0,1)^2 in l->next, then swaps the lists.  0, or -1 on
 * allocation failure; *live updated. */
static int refine(const struct disk_grid *dg, struct square_lists *l, size_t *live, double side)
{
    if (*live * 4 + 1 > l->cap_next) {
        struct square *grown = realloc(l->next, (*live * 4 + 1) * sizeof *grown);
        if (!grown)
            return -1;
        l->next = grown;
        l->cap_next = *live * 4 + 1;
    }
    struct square *sq = l->sq, *next = l->next;
    size_t m = 0;
    double h = side / 2, pt[128][2];
    for (size_t k = 0; k < *live; k++) {
        int np = quarter_coverers(dg, sq[k].x, sq[k].y, h, pt);
        for (int q = 0; q < 4; q++) {
            double x = sq[k].x + (q & 1) * h, y = sq[k].y + (q >> 1) * h;
            double e = h / 2, cx = x + e, cy = y + e;
            int covered = 0;
            for (int j = 0; j < np && !covered; j++)
                covered = far_corner_d2(pt[j], cx, cy, e) <= dg->min_d2;
            if (x < 1 && y < 1 && !covered)
                next[m++] = (struct square){ x, y };
        }
    }
    l->next = sq;
    l->sq = next;
    size_t cap = l->cap_sq;
    l->cap_sq = l->cap_next;
    l->cap_next = cap;
    *live = m;
    return 0;
}

/* The quarters of the empty cell at (x, y) that no disk covers, into out
 * (none when one disk covers the cell): one pass over the neighbours finds
 * both a disk covering the cell (it holds the centre) and the points that
 * can cover a quarter (see quarter_coverers). */
static int cell_quarters(const struct disk_grid *dg, double x, double y, struct square *out)
{
    double e = dg->cell / 2, cx = x + e, cy = y + e, m2 = dg->min_d2, pt[128][2];
    const double *base = neighbour(dg, cell_of(dg, cx), cell_of(dg, cy));
    int np = 0, m = 0;
    for (int k = 0; k < dg->noff; k++) {
        const double *c = base + 2 * dg->delta[k];
        double dx = c[0] - cx, dy = c[1] - cy;
        if (dx * dx + dy * dy > m2)
            continue;
        if (far_corner_d2(c, cx, cy, e) <= m2)
            return 0;
        pt[np][0] = c[0];
        pt[np++][1] = c[1];
    }
    for (int q = 0; q < 4; q++) {
        double qx = x + (q & 1) * e, qy = y + (q >> 1) * e, h = e / 2;
        int covered = 0;
        for (int j = 0; j < np && !covered; j++)
            covered = far_corner_d2(pt[j], qx + h, qy + h, h) <= m2;
        if (qx < 1 && qy < 1 && !covered)
            out[m++] = (struct square){ qx, qy };
    }
    return m;
}

/* The live squares of the first level: the empty cells no disk covers
 * (sweep: their live quarters, the first refinement done in the same pass
 * over the neighbours).  0, or -1 on allocation failure. */
static int first_squares(const struct disk_grid *dg, struct square_lists *l, size_t *live, int sweep)
{
    size_t g = dg->g;
    for (size_t row = 0; row < g; row++)
        for (size_t col = 0; col < g; col++) {
            if (*live + 4 > l->cap_sq) {
                struct square *grown = realloc(l->sq, 2 * l->cap_sq * sizeof *grown);
                if (!grown)
                    return -1;
                l->sq = grown;
                l->cap_sq *= 2;
            }
            double x = (double)col * dg->cell, y = (double)row * dg->cell;
            if (neighbour(dg, (int64_t)col, (int64_t)row)[0] != DG_EMPTY)
                continue;
            if (sweep)
                *live += (size_t)cell_quarters(dg, x, y, l->sq + *live);
            else if (!square_covered(dg, x, y, dg->cell))
                l->sq[(*live)++] = (struct square){ x, y };
        }
    return 0;
}

int smpi_dg_fill_maximal(struct disk_grid *dg, struct smpi_pcg32 *rng, uint64_t stop,
                    unsigned attempts, int sweep)
{
    size_t g = dg->g, live = 0;
    struct square_lists l = { malloc((g * g + 4) * sizeof *l.sq), NULL, g * g + 4, 0 };
    if (!l.sq || first_squares(dg, &l, &live, sweep)) {
        free(l.sq);
        return -1;
    }
    /* 40 levels shrink a square to 2^-40 of a cell: far below any probe.
     * sweep starts at level 1 (its first squares are quarters). */
    double side = sweep ? dg->cell / 2 : dg->cell;
    int rc = 0;
    for (int level = sweep; level < 40 && live && dg->count < stop; level++) {
        /* sweep (the few holes Bridson's growth leaves): no darts in whole
         * cells, which the disks around almost always cover */
        if (!sweep)
            throw_darts(dg, rng, l.sq, &live, side, stop, attempts);
        else if (level > 0)
            sweep_darts(dg, rng, l.sq, &live, side, stop, attempts);
        if (!live || dg->count >= stop)
            break;
        if ((rc = refine(dg, &l, &live, side)) != 0)
            break;
        side /= 2;
    }
    free(l.sq);
    free(l.next);
    return rc;
}

/* One placement at radius r; its xy pairs in *pts. */
static int disk_set_run(smp_sampler *s, const struct smpi_disk_set *kind, double r, double **pts)
{
    const struct smp_params *p = &s->params;
    struct disk_grid dg;
    /* a grid past its index limit is the limit error, decided before any
     * allocation; an allocation that fails is SMP_ENOMEM (issue #15) */
    int init = smpi_dg_init(&dg, r, p->torus);
    if (init)
        return init == -2 ? SMP_ERANGE : SMP_ENOMEM;
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, p->seed, kind->stream);
    if (kind->place(&dg, &rng, p)) {
        smpi_dg_free(&dg);
        return SMP_ENOMEM;
    }
    /* n = 0 (with a radius): as many as fit */
    uint64_t n = p->n ? p->n : UINT64_MAX;
    s->count = dg.count < n ? dg.count : n;
    *pts = dg.pts;
    dg.pts = NULL;
    smpi_dg_free(&dg);
    return p->n == 0 || s->count == p->n ? SMP_OK : SMP_EFULL;
}

int smpi_disk_set_init(smp_sampler *s, const struct smpi_disk_set *kind)
{
    if (s->params.dims != 2 || !(s->params.radius >= 0 && s->params.radius < 0.5))
        return SMP_EINVAL;
    int derived = s->params.radius == 0;
    double r = derived ? radius_for_density(s->params.n, kind->phi) : s->params.radius;
    for (int tries = 0;; tries++) {
        double *pts = NULL;
        int rc = disk_set_run(s, kind, r, &pts);
        free(s->state);
        s->state = pts;
        if (rc != SMP_EFULL || !derived || tries == 40)
            return rc;
        r *= kind->shrink;
    }
}
