/* Internal: the cell decomposition for the exact star discrepancy, d >= 3
 * (discrepancy_star_cells.c), called from discrepancy_star.c. */
#ifndef SMP_STAR_CELLS_H
#define SMP_STAR_CELLS_H

#include <stddef.h>
#include <stdint.h>

#include "sampling.h"

/* The critical corner values: per axis k, count[k] sorted distinct values
 * g[k][0..count[k]) (the points' k-th coordinates and 1), and rank[i*d + k]
 * the index of point i's x_k in g[k]. */
struct smp_star_grid {
    const double *const *g;
    const size_t *count;
    const uint32_t *rank;
};

/* The storage behind a grid (smp_star_grid_build; free with
 * smp_star_grid_free, also after a failed build).  n < 2^32. */
struct smp_star_grid_store {
    double *vals;
    const double **g;
    size_t *count;
    uint32_t *rank;
    struct smp_star_grid grid;
};
int smp_star_grid_build(struct smp_star_grid_store *s, const double *x, size_t n, unsigned d);

/* The critical coordinates of axis k: the k-th coordinates of the n points and
 * 1, sorted, duplicates removed, into v (room for n + 1); returns their count. */
size_t smp_star_axis_coords(const double *x, size_t n, unsigned d, unsigned k, double *v);
void smp_star_grid_free(struct smp_star_grid_store *s);

/* The largest open (open != 0) or closed local discrepancy over critical
 * corners, at least `best` (a value already known to be reached).  *stopped
 * is set when progress asked to stop (then *value is only a lower bound). */
int smp_star_cells(const double *x, size_t n, unsigned d, int open, double best,
                   const struct smp_star_grid *grid, const struct smp_progress *progress,
                   double *value, int *stopped);

/* Bounds by best-first refinement of the cells (Thiemard's adaptive
 * bracketing), at most about `budget` cells counted in O(N d) each:
 * *lower is a corner's local discrepancy, *upper >= D*_N (volumes rounded
 * outwards); equal when the refinement finished. */
int smp_star_refine(size_t n, unsigned d, const struct smp_star_grid *grid, size_t budget,
                    double *lower, double *upper);

#endif
