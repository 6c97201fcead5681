/* A run-time model of the exact star discrepancy (star_cost.c). */
#ifndef STAR_COST_H
#define STAR_COST_H

#include <stddef.h>

/* The predicted seconds smp_star_discrepancy() takes for n points in d
 * dimensions, on one core of the machine the model was fitted on
 * (discrep(1), bench/results/star.md): a model, a rough guide, since the
 * pruning depends on the set and the time on the machine and its load. */
double star_cost_seconds(size_t n, unsigned d);

#endif
