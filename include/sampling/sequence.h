/* Low-discrepancy sequences as pure functions: radical inverses, Halton,
 * Hammersley, Zaremba folding, Sobol'.  Included by <sampling.h>. */
#ifndef SAMPLING_SEQUENCE_H
#define SAMPLING_SEQUENCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The radical inverse Phi_b(i) of i in base b >= 2: the digits of i mirrored
 * about the radix point (PBRT 7.4.1).  In [0,1), never 1.0. */
double smp_radical_inverse(unsigned base, uint64_t i);

#ifdef __cplusplus
}
#endif

#endif
