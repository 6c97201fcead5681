/* Internal: Mitchell's best-candidate points (best_candidate.c), with the
 * settings of its work open to tests: they change the work, never the
 * distribution. */
#ifndef SMP_BEST_CANDIDATE_H
#define SMP_BEST_CANDIDATE_H

#include <stdint.h>

struct smpi_bc_tuning {
    double refresh_to;   /* candidates expected in B(t*) when it is set */
    double refresh_at;   /* ... below which it is set again */
    int bands;           /* bands below t* before the whole torus */
    uint64_t *bands_seen;   /* when not NULL, counts the bands revealed */
};

extern const struct smpi_bc_tuning smpi_bc_default_tuning;

/* n points into xy (2n doubles), the i-th the best of k i candidates
 * (k >= 1), for a seed: SMP_OK or SMP_ENOMEM. */
int smpi_best_candidate(uint64_t n, uint64_t k, uint64_t seed, const struct smpi_bc_tuning *tune,
                       double *xy);

#endif
