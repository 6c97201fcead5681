/* Internal: the Poisson-disk and best-candidate sets in 3 to 8 dimensions
 * (nd_disk.c).  A background grid of cells of side at least the minimum
 * distance, each cell holding a list of its points: a conflict test reads
 * the 3^d cells around a candidate, a nearest-point query grows the box of
 * cells ring by ring.  Plain or toroidal distances. */
#ifndef SMP_ND_DISK_H
#define SMP_ND_DISK_H

#include <stdint.h>

#include "core/hash.h"
#include "core/sampler_impl.h"

enum { SMPI_ND_MIN_DIMS = 3, SMPI_ND_MAX_DIMS = 8 };

struct smpi_ndg {
    unsigned d;
    uint32_t g;            /* cells per side */
    int torus;
    double cell;           /* 1 / g */
    uint64_t ncell, stride[SMPI_ND_MAX_DIMS];
    int64_t *head;         /* per cell its last point, -1 if none */
    int64_t *next;         /* per point the previous point of its cell */
    double *pts;           /* d-tuples */
    uint64_t count, cap;
};

/* A grid of g^d cells: SMP_OK, SMP_ERANGE (g^d beyond the index limit,
 * decided before any allocation) or SMP_ENOMEM. */
int smpi_ndg_init(struct smpi_ndg *G, unsigned d, uint32_t g, int torus);
void smpi_ndg_free(struct smpi_ndg *G);
/* Adds x (d coordinates in [0,1)): SMP_OK or SMP_ENOMEM. */
int smpi_ndg_insert(struct smpi_ndg *G, const double *x);

/* The squared distance from x to its nearest point (toroidal on the torus)
 * when it is at least lo2; a smaller value as soon as a point nearer than
 * sqrt(lo2) is found.  exact = 0: any value >= lo2 once it is known that
 * no point is nearer than sqrt(lo2) (the conflict test).  No point: 1e300. */
double smpi_ndg_nearest2(const struct smpi_ndg *G, const double *x, double lo2, int exact);

/* The N-D init of poisson (bridson = 0) and bridson: parameters checked
 * (3 <= d <= 8, 0 <= radius < 1/2), the d-tuples in s->state. */
int smpi_nd_disk_init(smp_sampler *s, int bridson);
/* The N-D best candidate: n d-tuples into pts, the i-th the best of k i
 * uniform candidates on the torus.  SMP_OK, SMP_ENOMEM. */
int smpi_nd_best_candidate(unsigned d, uint64_t n, uint64_t k, uint64_t seed, double *pts);

#endif
