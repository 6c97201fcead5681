/* A filter from "NAME[:k=v,...]" (recon -f): keys radius, sigma, b, c, tau,
 * window, alpha, shape (separable or radial). */
#ifndef FILTER_SPEC_H
#define FILTER_SPEC_H

#include <stddef.h>

#include "sampling.h"

/* Makes *f (the caller frees it with smp_filter_free()); -1 with one line in
 * err for an unknown name, key or value, *f then untouched. */
int filter_from_spec(const char *spec, smp_filter **f, char *err, size_t errlen);

#endif
