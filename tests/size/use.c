/* The programs tests/size-check.sh measures (libsampling(3), SIZE): one
 * source, the family chosen by -D.  -DSIZE_BASELINE: the same program with
 * no library call, whose size is subtracted; -DSIZE_FAMILY=halton (or sobol):
 * a sampler from its family handle, Owen-scrambled, read point by point;
 * -DSIZE_BY_NAME: the same through the registry, smp_sampler_create("halton");
 * -DSIZE_LIST: the registry's names, one a line. */
#include <stdio.h>
#include <stdlib.h>

#include "sampling.h"

#ifndef SIZE_DIMS
#define SIZE_DIMS 3
#endif
#define STR_(x) #x
#define STR(x) STR_(x)
#define HANDLE_(f) smp_family_##f
#define HANDLE(f) HANDLE_(f)

int main(int argc, char **argv)
{
    unsigned dims = argc > 1 ? (unsigned)strtoul(argv[1], NULL, 10) : SIZE_DIMS;
    uint64_t n = argc > 2 ? strtoull(argv[2], NULL, 10) : 4;
    double sum = 0;
#if defined SIZE_LIST
    (void)sum;
    (void)dims;
    (void)n;
    for (size_t k = 0; k < smp_sampler_list_count(); k++)
        puts(smp_sampler_list_at(k)->name);
    return 0;
#elif defined SIZE_BASELINE
    for (uint64_t i = 0; i < n; i++)
        for (unsigned d = 0; d < dims; d++)
            sum += (double)(i * dims + d) / (double)(n * dims);
#else
    struct smp_params p;
    smp_params_default(&p);
    p.dims = dims;
    p.scramble = SMP_SCRAMBLE_OWEN;
    p.seed = 7;
    smp_sampler *s;
#ifdef SIZE_BY_NAME
    int rc = smp_sampler_create(STR(SIZE_FAMILY), &p, &s);
#else
    int rc = smp_sampler_create_family(&HANDLE(SIZE_FAMILY), &p, &s);
#endif
    if (rc != SMP_OK) {
        fprintf(stderr, "%s: %s\n", STR(SIZE_FAMILY), smp_strerror(rc));
        return rc == SMP_ERANGE ? 3 : 1;
    }
    for (uint64_t i = 0; i < n; i++)
        for (unsigned d = 0; d < dims; d++)
            sum += smp_sampler_value(s, i, d);
    smp_sampler_free(s);
#endif
    printf("%.17g\n", sum);
    return 0;
}
