/* smp_permute: the public face of the hashed permutation in strata.h. */
#include "stratified/strata.h"

uint64_t smp_permute(uint64_t i, uint64_t n, uint64_t seed)
{
    struct smp_perm p;
    smp_perm_init(&p, n, seed);
    return smp_perm_apply(&p, i);
}
