/* Internal: the grid of critical values (discrepancy_star_grid.c) and the
 * exact search for d >= 3 (discrepancy_star_dem.c), for discrepancy_star.c
 * and the bounds. */
#ifndef SMP_STAR_GRID_H
#define SMP_STAR_GRID_H

#include <stddef.h>
#include <stdint.h>

#include "sampling.h"

/* The critical corner values: per axis k, count[k] sorted distinct values
 * g[k][0..count[k]) (the points' k-th coordinates and 1), and rank[i*d + k]
 * the index of point i's x_k in g[k]. */
struct smpi_star_grid {
    const double *const *g;
    const size_t *count;
    const uint32_t *rank;
};

/* The storage behind a grid (smpi_star_grid_build; free with
 * smpi_star_grid_free, also after a failed build).  n < 2^32. */
struct smpi_star_grid_store {
    double *vals;
    const double **g;
    size_t *count;
    uint32_t *rank;
    struct smpi_star_grid grid;
};
int smpi_star_grid_build(struct smpi_star_grid_store *s, const double *x, size_t n, unsigned d);

/* The critical coordinates of axis k: the k-th coordinates of the n points and
 * 1, sorted, duplicates removed, into v (room for n + 1); returns their count. */
size_t smpi_star_axis_coords(const double *x, size_t n, unsigned d, unsigned k, double *v);
void smpi_star_grid_free(struct smpi_star_grid_store *s);

/* The largest open (open != 0) or closed local discrepancy over critical
 * corners, at least `best` (a value already known to be reached), by
 * Dobkin, Eppstein and Mitchell's cells over the first d - 1 axes and a
 * sweep of the last; 2 <= d <= 65.  *stopped is set when progress asked to stop
 * (then *value is only a lower bound). */
int smpi_star_dem(size_t n, unsigned d, int open, double best, const struct smpi_star_grid *grid,
                 const struct smp_progress *progress, double *value, int *stopped);

/* smp_star_lower() answering progress (NULL: never stopped): every 2^18
 * coordinates visited; stopped, *stopped is set and *lower is the best box
 * seen (still a lower bound). */
int smpi_star_lower_progress(const double *x, size_t n, unsigned d, uint64_t iterations,
                             uint64_t seed, const struct smp_progress *progress, double *lower,
                             int *stopped);

/* The k-th smallest of v[0..m), reordering v (quickselect). */
uint32_t smpi_star_select(uint32_t *v, size_t m, size_t k);

#endif
