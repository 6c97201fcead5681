/* Radical inverses and the van der Corput sequence (PBRT 7.4.1).
 * Placeholder: the sequences issue replaces this file. */
#include "sampler_impl.h"

double smp_radical_inverse(unsigned base, uint64_t i)
{
    double inv = 1.0 / base, scale = inv, r = 0.0;
    while (i) {
        r += (double)(i % base) * scale;
        i /= base;
        scale *= inv;
    }
    return r < SMP_ONE_MINUS_EPSILON ? r : SMP_ONE_MINUS_EPSILON;
}

static double vdc_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    (void)s; (void)dim;
    return smp_radical_inverse(2, i);
}

const struct smp_family smp_family_vdc = {
    .info = { "vdc", NULL, "van der Corput sequence, radical inverse in base 2",
              SMP_KIND_SEQUENCE, 1, 0, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE), UINT64_MAX },
    .value = vdc_value,
};
