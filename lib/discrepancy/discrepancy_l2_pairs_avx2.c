/* The pair-sum kernel of the L2 family with AVX2 + FMA, four pairs per
 * instruction: discrepancy_l2_pair_kernel.h over 256-bit lanes.  Chosen at
 * run time when the CPU has both extensions; the same bits as the portable
 * copy in discrepancy_l2_pairs.c (the same operations lane by lane). */
#include "discrepancy/discrepancy_l2_impl.h"

#ifdef SMP_HAVE_AVX2_PAIRS
#include <immintrin.h>
/* clang ignores GCC's target pragma; its own form gives every function
 * below the same extensions (clang's immintrin.h declares all intrinsics). */
#ifdef __clang__
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC target("avx2,fma")
#endif

typedef __m256d V;
typedef __m256d M;
#define PK(name) avx2_##name
#define PK_W 4
#define PK_U 2
#define VI static SMPI_ALWAYS_INLINE
VI V v_set(double a) { return _mm256_set1_pd(a); }
VI V v_ld(const double *p) { return _mm256_loadu_pd(p); }
VI void v_st(double *p, V a) { _mm256_storeu_pd(p, a); }
VI V v_add(V a, V b) { return _mm256_add_pd(a, b); }
VI V v_sub(V a, V b) { return _mm256_sub_pd(a, b); }
VI V v_mul(V a, V b) { return _mm256_mul_pd(a, b); }
VI V v_fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
VI V v_fms(V a, V b, V c) { return _mm256_fmsub_pd(a, b, c); }
/* minpd/maxpd return the second operand unless the first wins strictly:
 * the scalar a < b ? a : b, a > b ? a : b. */
VI V v_min(V a, V b) { return _mm256_min_pd(a, b); }
VI V v_max(V a, V b) { return _mm256_max_pd(a, b); }
VI M v_lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
VI M v_gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
VI V v_sel(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
VI M v_live(size_t count)
{
    return _mm256_cmp_pd(_mm256_set_pd(3, 2, 1, 0), _mm256_set1_pd((double)count), _CMP_LT_OQ);
}
#include "discrepancy/discrepancy_l2_pair_kernel.h"

void smpi_l2_row_block_avx2(const struct pair_data *c, size_t r0, size_t r1, smpi_dd *out,
                           double *sq)
{
    avx2_row_block_any(c, r0, r1, out, sq);
}
#ifdef __clang__
#pragma clang attribute pop
#endif
#else
typedef int smpi_no_avx2_pairs;   /* ISO C wants a declaration in every file */
#endif
