/* The version of the library linked, for a program to compare with the
 * SMP_VERSION of the headers it was compiled with. */
#include "sampling.h"

const char *smp_version(void)
{
    return SMP_VERSION;
}
