/* Internal: the interface every sampler family implements, and the registry. */
#ifndef SAMPLER_IMPL_H
#define SAMPLER_IMPL_H

#include "sampling.h"

struct smpi_family {
    struct smp_sampler_info info;
    /* Validates p (already checked against info.max_dims, needs_n and scrambles)
     * and builds s->state.  Whole-set families generate their points here and
     * set s->count. */
    int (*init)(smp_sampler *s);
    /* Coordinate dim of point i. */
    double (*value)(const smp_sampler *s, uint64_t i, unsigned dim);
    /* Optional fast path for consecutive points (NULL: value() per coordinate). */
    void (*fill)(const smp_sampler *s, uint64_t start, uint64_t count, double *out);
    /* Frees s->state (NULL: free(s->state)). */
    void (*fini)(smp_sampler *s);
};

struct smp_sampler {
    const struct smpi_family *family;
    struct smp_params params;
    uint64_t count;       /* points available */
    void *state;          /* the family's own */
};

/* The registry, in lib/core/registry.c. */
extern const struct smpi_family *const smpi_families[];
extern const size_t smpi_family_count;

#endif
