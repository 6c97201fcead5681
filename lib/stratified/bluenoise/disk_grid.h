/* Internal: the background grid of the Poisson-disk samplers (poisson,
 * bridson).  Cells of side at most 2r / sqrt(2), so a cell holds at most one
 * point and a conflict test looks at the 5 x 5 cells around a candidate:
 * O(1).  Distances are plain or toroidal.  Also the maximal fill (Ebeida et
 * al. 2011) that throws darts only where a point can still go. */
#ifndef SMP_DISK_GRID_H
#define SMP_DISK_GRID_H

#include <stdint.h>

#include "core/hash.h"
#include "core/sampler_impl.h"

/* A border of DG_PAD cells (>= any reach, r < 1/2) around the grid, so a
 * test needs no bounds checks and no wrapping. */
enum { DG_PAD = 3 };
#define DG_EMPTY 1e30

struct disk_grid {
    double r, min_d2;      /* the seed's r: points at least 2r apart; (2r)^2 */
    double cell;           /* cell side, 1 / g */
    uint32_t g;            /* cells per side */
    uint32_t stride;       /* g + 2 * DG_PAD: cells per padded row */
    int reach;             /* cells within 2r of a cell: ceil(2r g) */
    int noff;              /* neighbour offsets that can hold a conflict, */
    int8_t off[128][2];    /* nearest first (reach <= 3 since r < 1/2) */
    int torus;
    double *cellxy;        /* per padded cell its point (x, y), DG_EMPTY if
                            * none; on the torus the pad holds the images */
    int64_t delta[128];    /* off[] as index steps in the padded grid */
    double *pts;           /* xy pairs, capacity g * g points */
    uint64_t count;
};

/* 0, -1 on allocation failure (nothing left allocated), or -2 for a grid
 * too large (more than 46000 cells a side, or a reach beyond the pad),
 * decided before any allocation. */
int smpi_dg_init(struct disk_grid *dg, double r, int torus);
void smpi_dg_free(struct disk_grid *dg);

/* 1 when a point lies closer than 2r to (x, y). */
int smpi_dg_conflict(const struct disk_grid *dg, double x, double y);
/* Adds (x, y); the caller has checked smpi_dg_conflict. */
void smpi_dg_insert(struct disk_grid *dg, double x, double y);

/* Dart throwing restricted to the squares not yet covered by a disk of
 * radius 2r: `attempts` darts per live square and level, then each square is
 * split in four and the covered quarters dropped, until no square is left
 * (the set is maximal) or `stop` points are placed.  `sweep`: squares in
 * grid order instead of at random (see throw_darts), and no darts in whole
 * cells (for the few holes left by bridson's growth).  0, or -1 on
 * allocation failure. */
int smpi_dg_fill_maximal(struct disk_grid *dg, struct smpi_pcg32 *rng, uint64_t stop,
                    unsigned attempts, int sweep);

/* A Poisson-disk sampler's set-up: how it places points on a grid of
 * radius r (0, or -1 on allocation failure; it may place more than p->n,
 * of which the first p->n are kept), its generator's stream, the density
 * phi of the radius derived from N (N pi r^2 = phi) and the factor that
 * shrinks a derived radius when a set comes out short. */
struct smpi_disk_set {
    int (*place)(struct disk_grid *dg, struct smpi_pcg32 *rng, const struct smp_params *p);
    uint64_t stream;
    double phi, shrink;
};

/* The init of such a sampler: parameters checked (2-D, 0 <= radius < 1/2),
 * the points placed as xy pairs in s->state, s->count of them; with radius
 * 0 the radius is derived from N and shrunk and the set placed again (up to
 * 40 times) while fewer than N fit; N = 0 with a radius places as many as
 * fit.  SMP_OK, or SMP_EFULL when short. */
int smpi_disk_set_init(smp_sampler *s, const struct smpi_disk_set *kind);

#endif
