/* Internal: the first primes, the bases of Halton and Hammersley. */
#ifndef SMP_PRIME_TABLE_H
#define SMP_PRIME_TABLE_H

#include <stdint.h>

#define SMP_PRIME_TABLE_COUNT 1024
extern const uint16_t smpi_prime_table[SMP_PRIME_TABLE_COUNT];

#endif
