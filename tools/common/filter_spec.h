/* A filter from "NAME[:k=v,...]" (recon -f, spectrum --filter): keys
 * radius and shape (separable or radial) for every family, sigma for
 * gaussian, b and c for mitchell (and catmull-rom, bspline), tau for
 * lanczos, window and alpha (with window=kaiser) for sinc and cosc. */
#ifndef FILTER_SPEC_H
#define FILTER_SPEC_H

#include <stddef.h>

#include "sampling.h"

/* Makes *f (the caller frees it with smp_filter_free()); -1 with one line in
 * err for an unknown name, a key the family does not read (the message
 * lists those it does), a value that is not a number or out of the range
 * of struct smp_filter_params, *f then untouched. */
int filter_from_spec(const char *spec, smp_filter **f, char *err, size_t errlen);

#endif
