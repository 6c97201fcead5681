/* smp_permute: the public face of the hashed permutation in strata.h. */
#include "stratified/strata.h"

uint64_t smp_permute(uint64_t i, uint64_t n, uint64_t seed)
{
    struct smpi_perm p;
    smpi_perm_init(&p, n, seed);
    return smpi_perm_apply(&p, i);
}
