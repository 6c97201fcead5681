/* Internal: sorting (key, index) records by key, for the sweeps of the
 * discrepancy code (lib/core/key_sort.c). */
#ifndef SMP_KEY_SORT_H
#define SMP_KEY_SORT_H

#include <stddef.h>

struct smpi_keyed { double key; size_t index; };

/* Sorts s[0..n) by key, stably (records with equal keys keep their order,
 * so records made in index order come out with ties by index).  Keys are
 * coordinates: >= 0 or -0 (taken as 0), never NaN.  0, or -1 when out of
 * memory (s unchanged). */
int smpi_sort_keyed(struct smpi_keyed *s, size_t n);

#endif
