/* Internal: the interface every sampler family implements. */
#ifndef SAMPLER_IMPL_H
#define SAMPLER_IMPL_H

#include "sampling.h"

/* The family handle of sampling.h (smp_family_halton, ...), complete here. */
struct smp_family {
    struct smp_sampler_info info;
    /* Validates p (already checked against info.max_dims, needs_n and scrambles)
     * and builds s->state (NULL on entry; on failure it may hold what was
     * built, fini frees it).  A failed allocation is SMP_ENOMEM, never
     * SMP_ERANGE (sampling.h; tests/test_alloc_fail.c fails each in turn).  Whole-set families generate their points here and
     * set s->count; SMP_EFULL (fewer than N placed) is an error like any other:
     * smp_sampler_create_family frees s. */
    int (*init)(smp_sampler *s);
    /* Coordinate dim of point i, dim < params.dims only (smp_sampler_value
     * pads the dimensions past them itself); any i, the value in [0,1). */
    double (*value)(const smp_sampler *s, uint64_t i, unsigned dim);
    /* Optional fast path for consecutive points (NULL: value() per coordinate). */
    void (*fill)(const smp_sampler *s, uint64_t start, uint64_t count, double *out);
    /* Frees s->state (NULL: free(s->state)). */
    void (*fini)(smp_sampler *s);
    /* Non-zero: n = 0 with a radius > 0 asks for as many points as fit
     * (a maximal disk set; s->count set by init). */
    int fill_to_radius;
};

struct smp_sampler {
    const struct smp_family *family;
    struct smp_params params;
    uint64_t count;       /* points available */
    void *state;          /* the family's own */
};

#endif
