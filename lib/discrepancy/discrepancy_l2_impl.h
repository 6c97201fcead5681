/* Internal interface between the L2-discrepancy files: every measure of the
 * family is D^2 = scale * (c0 - (2/N) sum_i g(x_i) + (1/N^2) sum_ij K(x_i, x_j))
 * with product forms g = prod_k g1(x_k) and K = prod_k k1(x_k, y_k)
 * (Hickernell 1998, "A generalized discrepancy and quadrature error bound";
 * Fang, Li and Sudjianto 2006, ch. 3; Zhou, Fang and Ning 2013). */
#ifndef SMP_DISCREPANCY_L2_IMPL_H
#define SMP_DISCREPANCY_L2_IMPL_H

#include <stddef.h>

#include "core/compiler.h"
#include "core/dd.h"
#include "sampling.h"

/* What the plain pass reports for its error bound: the sum of squared terms,
 * and whether every per-point value the factors use is exact in double (then
 * each rounding depends on the pair, none on one point alone). */
struct smpi_l2_plain_info { double sumsq; int exact_points; };

/* The pair sum over i < j (each unordered pair once) as a double-double, by
 * the blocked O(N^2 d) loop, its blocks spread over par.  isa: 0 the best the
 * CPU has, 1 the portable path (the same bits, for the tests).  plain: the
 * uncompensated pass (not for diaphony), its error bounded in discrepancy_l2.c. */
int smpi_l2_pairs_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         const struct smp_parallel *par, int isa, int plain, smpi_dd *sum,
                         struct smpi_l2_plain_info *info);

/* The one-coordinate factor of l2star, gl2 and ul2 is alpha(min) beta(max):
 * alpha = 1 (t for ul2), beta = 1 - t (2 - t for gl2), beta as an exact
 * double-double.  Shared by the sweep and Heinrich's algorithm. */
static inline smpi_dd smpi_l2_alpha(enum smp_l2_kind kind, double t)
{
    return smpi_dd_make(kind == SMP_L2_UNANCHORED ? t : 1.0);
}

static inline smpi_dd smpi_l2_beta(enum smp_l2_kind kind, double t)
{
    smpi_dd r;
    r.hi = smpi_fast_two_sum(kind == SMP_L2_GENERALIZED ? 2.0 : 1.0, -t, &r.lo);
    return r;
}

/* The same sum by the sort-and-Fenwick sweep (d <= 2, kernels of the form
 * alpha(min) * beta(max) in each coordinate). */
int smpi_l2_sweep_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         smpi_dd *sum);

/* The same sum by Heinrich's divide and conquer, O(N log^(d-1) N), for the
 * alpha(min) beta(max) kernels in d >= 3 (discrepancy_l2_heinrich.c). */
int smpi_l2_heinrich_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                            smpi_dd *sum);
int smpi_l2_heinrich_applies(enum smp_l2_kind kind, unsigned d);

/* The pair-sum loop's data: up to five per-point arrays, coordinate-major
 * (k * stride + i, padded with SMP_PAIR_PAD zeros per coordinate), chosen per
 * kernel (discrepancy_l2_pairs.c, make_pair_data). */
enum { TILE = 256, ROWS = 64, SMP_PAIR_PAD = 12 };
struct pair_data {
    enum smp_l2_kind kind;
    size_t n, stride;
    unsigned d;
    int plain;            /* the first pass: plain double factors and products */
    double *a[5];
    smpi_dd *block_sum;
    double *block_sq;
    int exact_points;
    int lows;             /* some relative low of a per-point value is not 0 */
    smpi_dd diaph_c;       /* 1/(2 pi^2) - 1/12, for diaphony */
};

#ifdef SMPI_X86_DISPATCH   /* core/compiler.h: x86-64, GCC or clang, no -DSMP_NO_AVX2 */
#define SMP_HAVE_AVX2_PAIRS 1
/* Rows [r0, r1) of the pair sum with AVX2 + FMA (the CPU must have both). */
void smpi_l2_row_block_avx2(const struct pair_data *c, size_t r0, size_t r1, smpi_dd *out,
                           double *sq);
#endif

/* The same for the kernels polynomial in |a - b| and |b - 1/2| (centred,
 * wrap-around, mixture, symmetric, diaphony), d <= 2. */
int smpi_l2_poly_sweep_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                              smpi_dd *sum);

/* The double nearest r, or 0 with SMP_L2_CLAMPED added to *flags when r < 0. */
double smpi_l2_clamp(smpi_dd r, unsigned *flags);

/* The factor k1(a, b) of the diagonal term K(x, x), exact to double-double. */
smpi_dd smpi_l2_diag_factor(enum smp_l2_kind kind, double a);

#endif
