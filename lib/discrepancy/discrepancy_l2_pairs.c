/* The O(N^2 d) pair sum sum_{i<j} prod_k k1(x_ik, x_jk) of the L2 family.
 * Each unordered pair is visited once (the i-j symmetry), the j loop runs
 * over cache-sized tiles of coordinate-major data, four pairs at a time with
 * AVX2 where the CPU has it (discrepancy_l2_pairs_avx2.c), and the row blocks
 * are independent tasks reduced in a fixed order.  The kernel text is one
 * (discrepancy_l2_pair_kernel.h), so the result has the same bits for any
 * number of threads and either instruction set.
 *
 * The terms are O(1) while their mean minus the other terms is D^2, which can
 * be 1e-13 and smaller: plain double terms would leave a relative error near
 * eps / (N D^2), so every factor, product and sum here keeps its rounding
 * error (see the kernel header). */
#include "discrepancy/discrepancy_l2_impl.h"

#include <stdlib.h>

/* One lane of plain C: the portable copy of the kernel. */
typedef double V;
typedef int M;
#define PK(name) scalar_##name
#define PK_W 1
#define PK_U 1
static inline V v_set(double a) { return a; }
static inline V v_ld(const double *p) { return *p; }
static inline void v_st(double *p, V a) { *p = a; }
static inline V v_add(V a, V b) { return a + b; }
static inline V v_sub(V a, V b) { return a - b; }
static inline V v_mul(V a, V b) { return a * b; }
static inline V v_fma(V a, V b, V c) { return fma(a, b, c); }
static inline V v_fms(V a, V b, V c) { return fma(a, b, -c); }
static inline V v_min(V a, V b) { return a < b ? a : b; }
static inline V v_max(V a, V b) { return a > b ? a : b; }
static inline M v_lt(V a, V b) { return a < b; }
static inline M v_gt(V a, V b) { return a > b; }
static inline V v_sel(M m, V a, V b) { return m ? a : b; }
static inline M v_live(size_t count) { return count > 0; }
#include "discrepancy/discrepancy_l2_pair_kernel.h"

struct pair_job { struct pair_data *c; int avx2; };

static void pair_task(void *arg, size_t k)
{
    const struct pair_job *job = arg;
    const struct pair_data *c = job->c;
    size_t r0 = k * ROWS, r1 = r0 + ROWS < c->n ? r0 + ROWS : c->n;
#ifdef SMP_HAVE_AVX2_PAIRS
    if (job->avx2) {
        smpi_l2_row_block_avx2(c, r0, r1, &c->block_sum[k], &c->block_sq[k]);
        return;
    }
#endif
    scalar_row_block_any(c, r0, r1, &c->block_sum[k], &c->block_sq[k]);
}

/* |x - 1/2| as a double-double (TwoSum: x - 1/2 is inexact below 1/4). */
static smpi_dd centred_abs(double x)
{
    smpi_dd u;
    u.hi = smpi_two_sum(x, -0.5, &u.lo);
    return u.hi < 0 ? smpi_dd_neg(u) : u;
}

/* The per-point values of each kernel's factor (see the kernel header):
 * min/max kernels x and c - x; centred x - 1/2 (its side), a key that orders
 * points of one side by nearness to 1/2, and 1 + |x - 1/2|; mixture x,
 * A = 51/32 - |x - 1/2|/2 and |x - 1/2|; sd x and 1 - x; the others x
 * alone; for the plain pass the relative low part l/h of c - x and of
 * 1 + |x - 1/2|.  exact_points records whether the per-point values the plain
 * factors use without such a correction (sd's 1 - x, md's |x - 1/2|) are
 * exact. */
static void point_values(struct pair_data *c, size_t m, double x)
{
    smpi_dd v = smpi_dd_make(0), u = centred_abs(x);
    double key = 0;
    switch (c->kind) {
    case SMP_L2_STAR: case SMP_L2_UNANCHORED: v.hi = smpi_fast_two_sum(1.0, -x, &v.lo); break;
    case SMP_L2_GENERALIZED: v.hi = smpi_fast_two_sum(2.0, -x, &v.lo); break;
    case SMP_L2_CENTERED:
        key = x >= 0.5 ? x : -x;
        v = smpi_dd_add_d(u, 1.0);
        c->a[0][m] = x - 0.5;   /* only its sign is used */
        c->a[1][m] = key;
        c->a[2][m] = v.hi;
        c->a[3][m] = v.lo;
        c->a[4][m] = v.lo / v.hi;   /* the plain pass's relative low */
        c->lows |= v.lo != 0;
        return;
    case SMP_L2_MIXTURE:
        v = smpi_dd_add(smpi_dd_ratio(51, 32), smpi_dd_mul_d(u, -0.5));
        c->a[3][m] = u.hi;   /* for the plain pass: exact when u.lo is 0 */
        c->exact_points &= u.lo == 0;
        c->a[0][m] = x;
        c->a[1][m] = v.hi;
        c->a[2][m] = v.lo;
        return;
    default: break;
    }
    if (c->kind == SMP_L2_SYMMETRIC)
        v.hi = smpi_fast_two_sum(1.0, -x, &v.lo);
    c->a[0][m] = x;
    if (c->a[1]) {
        c->a[1][m] = v.hi;
        c->a[2][m] = v.lo;
    }
    if (c->a[3])   /* the relative low (c - x is 0 only at x = c = 1: exact) */
        c->a[3][m] = v.hi != 0 ? v.lo / v.hi : 0;
    if (c->a[3])
        c->lows |= v.lo != 0;
    else   /* sd: the plain 1 - max must be exact */
        c->exact_points &= v.lo == 0;
}

static unsigned arrays_of(enum smp_l2_kind kind)
{
    switch (kind) {
    case SMP_L2_CENTERED: return 5;
    case SMP_L2_STAR: case SMP_L2_GENERALIZED: case SMP_L2_UNANCHORED: case SMP_L2_MIXTURE:
        return 4;
    case SMP_L2_SYMMETRIC: return 3;
    default: return 1;
    }
}

static int make_pair_data(struct pair_data *c, enum smp_l2_kind kind, const double *x,
                          size_t n, unsigned d)
{
    size_t stride = n + SMP_PAIR_PAD, nd = stride * d, blocks = (n + ROWS - 1) / ROWS;
    unsigned na = arrays_of(kind);
    *c = (struct pair_data){.kind = kind, .n = n, .stride = stride, .d = d, .exact_points = 1};
    c->a[0] = calloc(nd * na, sizeof *c->a[0]);
    c->block_sum = malloc(blocks * sizeof *c->block_sum);
    c->block_sq = malloc(blocks * sizeof *c->block_sq);
    if (!c->a[0] || !c->block_sum || !c->block_sq)
        return SMP_ENOMEM;
    for (unsigned q = 1; q < na; q++)
        c->a[q] = c->a[0] + q * nd;
    smpi_dd pi2 = smpi_dd_mul_d(smpi_dd_pi_squared(), 2.0);
    c->diaph_c = smpi_dd_add(smpi_dd_div(smpi_dd_make(1), pi2), smpi_dd_neg(smpi_dd_ratio(1, 12)));
    for (size_t i = 0; i < n; i++)
        for (unsigned k = 0; k < d; k++)
            point_values(c, (size_t)k * stride + i, x[i * d + k]);
    return SMP_OK;
}

static int cpu_has_avx2(void)
{
#ifdef SMP_HAVE_AVX2_PAIRS
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}

/* The factor the kernels leave out: sd's 2, mixture's 1/2 and diaphony's
 * 2 pi^2 per coordinate. */
static smpi_dd left_out_scale(enum smp_l2_kind kind, unsigned d)
{
    switch (kind) {
    case SMP_L2_SYMMETRIC: return smpi_dd_pow(smpi_dd_make(2.0), d);
    case SMP_L2_MIXTURE: return smpi_dd_pow(smpi_dd_make(0.5), d);
    case SMP_L2_DIAPHONY: return smpi_dd_pow(smpi_dd_mul_d(smpi_dd_pi_squared(), 2.0), d);
    default: return smpi_dd_make(1.0);
    }
}

int smpi_l2_pairs_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                         const struct smp_parallel *par, int isa, int plain, smpi_dd *sum,
                         struct smpi_l2_plain_info *info)
{
    struct pair_data c;
    int rc = make_pair_data(&c, kind, x, n, d);
    c.plain = plain && kind != SMP_L2_DIAPHONY;
    struct pair_job job = {&c, isa == 0 && cpu_has_avx2()};
    if (rc == SMP_OK) {
        size_t blocks = (n + ROWS - 1) / ROWS;
        if (par && par->run)
            par->run(par->ctx, blocks, pair_task, &job);
        else
            for (size_t k = 0; k < blocks; k++)
                pair_task(&job, k);
        smpi_dd s = smpi_dd_make(0);
        double q = 0;
        for (size_t k = 0; k < blocks; k++) {
            s = smpi_dd_add(s, c.block_sum[k]);
            q += c.block_sq[k];
        }
        smpi_dd scale = left_out_scale(kind, d);
        *sum = smpi_dd_mul(s, scale);
        if (info)
            *info = (struct smpi_l2_plain_info){q * scale.hi * scale.hi, c.exact_points};
    }
    free(c.a[0]);
    free(c.block_sum);
    free(c.block_sq);
    return rc;
}
