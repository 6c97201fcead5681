/* Sobol' generator matrices from the Joe-Kuo direction numbers (Joe and Kuo
 * 2008; Bratley and Fox 1988, algorithm 659) and sampling from them. */
#include "core/bits.h"
#include "sampling.h"
#include "sequence/sobol_table.h"

int smp_sobol_matrix(unsigned dim, uint64_t col[SMP_SOBOL_COLUMNS])
{
    if (dim >= SMP_SOBOL_DIMS)         /* the build's table (sobol_table.h) */
        return SMP_EINVAL;
    if (dim == 0) {
        /* the van der Corput sequence: the identity matrix */
        for (unsigned k = 0; k < SMP_SOBOL_COLUMNS; k++)
            col[k] = UINT64_C(1) << (63 - k);
        return SMP_OK;
    }
    uint32_t poly = smpi_sobol_jk_poly[dim - 1];
    unsigned s = poly & 31u, a = poly >> 5;
    const uint32_t *m = smpi_sobol_jk_m + smpi_sobol_jk_offset[dim - 1];
    /* v_k = m_k / 2^k as a 64-bit fraction, k = 1 .. s */
    for (unsigned k = 0; k < s; k++)
        col[k] = (uint64_t)m[k] << (63 - k);
    /* v_k = a_1 v_{k-1} ^ ... ^ a_{s-1} v_{k-s+1} ^ v_{k-s} ^ (v_{k-s} >> s) */
    for (unsigned k = s; k < SMP_SOBOL_COLUMNS; k++) {
        uint64_t v = col[k - s] ^ (col[k - s] >> s);
        for (unsigned j = 1; j < s; j++)
            if ((a >> (s - 1 - j)) & 1u)
                v ^= col[k - j];
        col[k] = v;
    }
    return SMP_OK;
}

uint64_t smp_sobol_bits(const uint64_t col[SMP_SOBOL_COLUMNS], uint64_t i)
{
    uint64_t x = 0;
    for (; i; i &= i - 1)
        x ^= col[smpi_low_bit64(i)];
    return x;
}

double smp_bits_to_unit(uint64_t bits)
{
    return smpi_unit_from_bits(bits);
}

double smp_sobol_sample(const uint64_t col[SMP_SOBOL_COLUMNS], uint64_t i)
{
    return smp_bits_to_unit(smp_sobol_bits(col, i));
}
