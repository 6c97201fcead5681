/* The first primes, bases of the Halton and Hammersley constructions. */
#include "sequence/prime_table.h"
#include "sampling.h"

unsigned smp_prime_count(void)
{
    return SMP_PRIME_TABLE_COUNT;
}

unsigned smp_prime(unsigned k)
{
    return k < SMP_PRIME_TABLE_COUNT ? smpi_prime_table[k] : 0;
}
