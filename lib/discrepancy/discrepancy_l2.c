/* The L2 family of discrepancies: names, the constant and one-point terms,
 * and the choice between the pair sum and the sweep.  Every measure is
 *   D^2 = scale * (c0 - (2/N) sum_i prod_k g1(x_ik) + (1/N^2) sum_ij prod_k k1(x_ik, x_jk))
 * (Warnock 1972 for L2-star; Hickernell 1998 for centred, wrap-around,
 * symmetric and modified; Zhou, Fang and Ning 2013 for mixture; Zinterhof 1976
 * and Hellekalek's normalisation for diaphony).  The terms are O(1) and cancel
 * to D^2, which is tiny for good sets, so every sum here is a double-double. */
#include "discrepancy/discrepancy_l2_impl.h"

#include <math.h>
#include <string.h>

static const char *const l2_names[SMP_L2_KIND_COUNT] = {
    "l2star", "cd", "wd", "md", "sd", "gl2", "ul2", "diaphony",
};

const char *smp_l2_name(enum smp_l2_kind kind)
{
    return (unsigned)kind < SMP_L2_KIND_COUNT ? l2_names[kind] : NULL;
}

int smp_l2_from_name(const char *name)
{
    for (int k = 0; k < SMP_L2_KIND_COUNT; k++)
        if (name && strcmp(name, l2_names[k]) == 0)
            return k;
    return -1;
}

/* alpha(min) beta(max) kernels: discrepancy_l2_sweep.c; the others are
 * polynomials in |a - b|: discrepancy_l2_sweep_poly.c. */
static int minmax_kernel(enum smp_l2_kind kind)
{
    return kind == SMP_L2_STAR || kind == SMP_L2_GENERALIZED || kind == SMP_L2_UNANCHORED;
}

int smp_l2_sweep_applies(enum smp_l2_kind kind, unsigned d)
{
    return (d >= 1 && d <= 2 && (unsigned)kind < SMP_L2_KIND_COUNT) ||
           smpi_l2_heinrich_applies(kind, d);
}

/* One-point factor g1(v) = a0 + a1 v + a2 v^2, v = x or |x - 1/2|. */
struct g1_poly { int centred; double a0p, a0q, a1, a2; };

static const struct g1_poly g1_table[SMP_L2_KIND_COUNT] = {
    [SMP_L2_STAR]        = {0, 1, 2, 0, -0.5},      /* (1 - x^2)/2 */
    [SMP_L2_CENTERED]    = {1, 1, 1, 0.5, -0.5},    /* 1 + u/2 - u^2/2 */
    [SMP_L2_WRAP]        = {0, 4, 3, 0, 0},         /* 4/3 */
    [SMP_L2_MIXTURE]     = {1, 5, 3, -0.25, -0.25}, /* 5/3 - u/4 - u^2/4 */
    [SMP_L2_SYMMETRIC]   = {0, 1, 1, 2, -2},        /* 1 + 2x - 2x^2 */
    [SMP_L2_GENERALIZED] = {0, 3, 2, 0, -0.5},      /* (3 - x^2)/2 */
    [SMP_L2_UNANCHORED]  = {0, 0, 1, 0.5, -0.5},    /* x(1 - x)/2 */
    [SMP_L2_DIAPHONY]    = {0, 1, 1, 0, 0},         /* 1 */
};

/* |x - 1/2| exactly, as a double-double. */
static smpi_dd centred_abs(double x)
{
    smpi_dd u;
    u.hi = smpi_two_sum(x, -0.5, &u.lo);
    return u.hi < 0 ? smpi_dd_neg(u) : u;
}

static smpi_dd g1_value(const struct g1_poly *g, double x)
{
    smpi_dd v = g->centred ? centred_abs(x) : smpi_dd_make(x);
    smpi_dd r = smpi_dd_mul_d(smpi_dd_mul(v, v), g->a2);
    r = smpi_dd_add(r, smpi_dd_mul_d(v, g->a1));
    return smpi_dd_add(r, smpi_dd_ratio(g->a0p, g->a0q));
}

/* sum_i prod_k g1(x_ik). */
static smpi_dd one_point_sum(enum smp_l2_kind kind, const double *x, size_t n, unsigned d)
{
    const struct g1_poly *g = &g1_table[kind];
    smpi_dd s = smpi_dd_make(0);
    for (size_t i = 0; i < n; i++) {
        smpi_dd p = g1_value(g, x[i * d]);
        for (unsigned k = 1; k < d; k++)
            p = smpi_dd_mul(p, g1_value(g, x[i * d + k]));
        s = smpi_dd_add(s, p);
    }
    return s;
}

smpi_dd smpi_l2_diag_factor(enum smp_l2_kind kind, double a)
{
    smpi_dd one_minus = {0, 0};
    one_minus.hi = smpi_fast_two_sum(1.0, -a, &one_minus.lo);
    switch (kind) {
    case SMP_L2_STAR: return one_minus;
    case SMP_L2_GENERALIZED: return smpi_dd_add_d(one_minus, 1.0);
    case SMP_L2_UNANCHORED: return smpi_dd_mul_d(one_minus, a);
    case SMP_L2_CENTERED: return smpi_dd_add_d(centred_abs(a), 1.0);
    case SMP_L2_MIXTURE:
        return smpi_dd_add(smpi_dd_ratio(15, 8), smpi_dd_mul_d(centred_abs(a), -0.5));
    case SMP_L2_WRAP: return smpi_dd_make(1.5);
    case SMP_L2_SYMMETRIC: return smpi_dd_make(2.0);
    case SMP_L2_DIAPHONY: /* 1 + 2 pi^2 B2(0) = 1 + pi^2/3 */
        return smpi_dd_add_d(smpi_dd_div(smpi_dd_pi_squared(), smpi_dd_make(3)), 1.0);
    default: return smpi_dd_make(0);
    }
}

static smpi_dd diagonal_sum(enum smp_l2_kind kind, const double *x, size_t n, unsigned d)
{
    smpi_dd s = smpi_dd_make(0);
    for (size_t i = 0; i < n; i++) {
        smpi_dd p = smpi_dd_make(1);
        for (unsigned k = 0; k < d; k++)
            p = smpi_dd_mul(p, smpi_l2_diag_factor(kind, x[i * d + k]));
        s = smpi_dd_add(s, p);
    }
    return s;
}

/* c0 = integral of K over both arguments: the mean of the kernel. */
static smpi_dd constant_term(enum smp_l2_kind kind, unsigned d)
{
    static const double ratio[SMP_L2_KIND_COUNT][2] = {
        [SMP_L2_STAR] = {1, 3}, [SMP_L2_CENTERED] = {13, 12}, [SMP_L2_WRAP] = {4, 3},
        [SMP_L2_MIXTURE] = {19, 12}, [SMP_L2_SYMMETRIC] = {4, 3},
        [SMP_L2_GENERALIZED] = {4, 3}, [SMP_L2_UNANCHORED] = {1, 12}, [SMP_L2_DIAPHONY] = {1, 1},
    };
    return smpi_dd_pow(smpi_dd_ratio(ratio[kind][0], ratio[kind][1]), d);
}

/* Diaphony's normalisation 1 / ((1 + pi^2/3)^d - 1); 1 for the others. */
static smpi_dd scale_factor(enum smp_l2_kind kind, unsigned d)
{
    if (kind != SMP_L2_DIAPHONY)
        return smpi_dd_make(1);
    smpi_dd base = smpi_dd_add_d(smpi_dd_div(smpi_dd_pi_squared(), smpi_dd_make(3)), 1.0);
    return smpi_dd_div(smpi_dd_make(1), smpi_dd_add_d(smpi_dd_pow(base, d), -1.0));
}

/* Heinrich's algorithm against the pair sum, measured on one thread against
 * the plain pass of the pair sum (random sets; for sets of low discrepancy,
 * whose pair sum needs the compensated pass, Heinrich wins earlier): the
 * smallest N where it wins, by d.  d = 3: 0.017 s against 0.018 s at 4000;
 * d = 4: 2.5 s against 5.3 s at 65536, 0.43 against 0.34 at 16384; d = 5:
 * 9.2 s at 65536 against about 6 (N log^4 N against N^2: even near 2^18). */
static size_t heinrich_from(unsigned d)
{
    static const size_t from[] = {0, 0, 0, 3000, 20000, 250000};
    return d < sizeof from / sizeof from[0] ? from[d] : (size_t)-1;
}

static int use_sweep(enum smp_l2_kind kind, size_t n, unsigned d, enum smp_l2_algorithm algo)
{
    if (algo == SMP_L2_PAIRS || !smp_l2_sweep_applies(kind, d))
        return 0;
    if (algo == SMP_L2_SWEEP)
        return 1;
    /* Measured: the min/max sweep wins from a few dozen points on, the
     * polynomial one (nine moments per tree node) from a few hundred. */
    if (d <= 2)
        return n >= (minmax_kernel(kind) ? 32u : 256u);
    return n >= heinrich_from(d);
}

/* D^2 from the three parts, in double-double. */
static smpi_dd assemble(enum smp_l2_kind kind, const double *x, size_t n, unsigned d, smpi_dd off)
{
    smpi_dd nn = smpi_dd_make((double)n);
    smpi_dd pair = smpi_dd_add(diagonal_sum(kind, x, n, d), smpi_dd_mul_d(off, 2.0));
    smpi_dd pair_mean = smpi_dd_div(smpi_dd_div(pair, nn), nn);
    smpi_dd one_mean = smpi_dd_mul_d(smpi_dd_div(one_point_sum(kind, x, n, d), nn), 2.0);
    smpi_dd r = smpi_dd_add(smpi_dd_add(constant_term(kind, d), smpi_dd_neg(one_mean)), pair_mean);
    return smpi_dd_mul(r, scale_factor(kind, d));
}

/* Roundings in the plain factor of each kernel (factor_plain in
 * discrepancy_l2_pair_kernel.h), bounded generously: a relative error of at
 * most r u per factor, u = 2^-53; 0: no plain pass (diaphony's factor
 * changes sign, so no relative bound holds).  wd: t = max - min, w = t - 1/2
 * and the FMA 5/4 + w^2 round once each, and an error e t in t moves the
 * factor by 2 |w| e t <= e, against a factor >= 5/4. */
static const unsigned plain_roundings[SMP_L2_KIND_COUNT] = {
    [SMP_L2_STAR] = 1, [SMP_L2_CENTERED] = 2, [SMP_L2_WRAP] = 3, [SMP_L2_MIXTURE] = 6,
    [SMP_L2_SYMMETRIC] = 2, [SMP_L2_GENERALIZED] = 1, [SMP_L2_UNANCHORED] = 2,
    [SMP_L2_DIAPHONY] = 0,
};

/* The plain pass on the first m points, and in *ratio its error bound
 * over 2e-12 of the D^2 it gives (1e-12 of D): the pass is good when the
 * ratio is at most 1.  Every factor is off by
 * at most r u of itself (u = 2^-53), every product step by u, so a term by
 * at most m u, m = d (r + 1); the accumulation and everything else are
 * compensated.  Two bounds on the error of the pair sum S:
 *  - worst case: gamma_m S (positive terms; Higham 2002, "Accuracy and
 *    Stability of Numerical Algorithms", Lemma 3.1), valid for any data;
 *  - when every per-point value is exact in double, each rounding depends on
 *    a pair, and modelled as independent and of mean zero (Higham and Mary
 *    2019, "A new approach to probabilistic rounding error analysis") the
 *    errors, weighted by the terms, form a martingale: by Azuma-Hoeffding
 *    their sum exceeds 10 u sqrt(m sum of squared terms) with probability
 *    below 2 exp(-50) = 4e-22.
 * The smaller bound, doubled for the two halves of the pair mean and
 * divided by N^2, is set against D^2. */
static int plain_pass(enum smp_l2_kind kind, const double *x, size_t m, unsigned d,
                      const struct smp_parallel *par, smpi_dd *off, double *ratio)
{
    struct smpi_l2_plain_info info;
    int rc = smpi_l2_pairs_offdiag(kind, x, m, d, par, 0, 1, off, &info);
    if (rc != SMP_OK)
        return rc;
    smpi_dd r = assemble(kind, x, m, d, *off);
    double rounds = (plain_roundings[kind] + 1.0) * d, u = 0x1p-53;
    double worst = rounds * u / (1 - rounds * u) * (off->hi + off->lo);
    double likely = info.exact_points ? 10 * u * sqrt(rounds * info.sumsq) : worst;
    double bound = (worst < likely ? worst : likely) * 2 / (double)m / (double)m;
    double need = 2e-12 * (r.hi + r.lo);
    *ratio = need > 0 ? bound / need : HUGE_VAL;
    return SMP_OK;
}

/* The pair sum: plain first where that may pass its bound, else (or when it
 * fails) compensated.  Whether the plain pass may pass at N is foreseen
 * from two probes, on the first N/16 and N/8 points (3/256 of the work):
 * the ratio of the bound to D^2 grows with the points, like N for sets of
 * low discrepancy in few dimensions (D^2 near N^-2 up to logarithms), more
 * slowly in many dimensions (at d = 8 about N^0.6 up to N = 2^14), and not
 * at all for random sets (D^2 near 1/N); the growth of the last doubling,
 * at least 1, is carried over the three doublings to N.  A failed plain
 * pass costs less than half the compensated one, so it is tried unless it
 * is foreseen to fail by a factor of 2.  The probes change only the time:
 * the result either passed the bound at N or is the compensated one. */
#define PLAIN_PROBE_MIN 256

static int pair_sum(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                    const struct smp_parallel *par, smpi_dd *off)
{
    if (plain_roundings[kind] > 0) {
        int rc = SMP_OK;
        double r16 = 0, r8 = 0, r = HUGE_VAL, foreseen = 0;
        if (n / 16 >= PLAIN_PROBE_MIN) {
            rc = plain_pass(kind, x, n / 16, d, par, off, &r16);
            if (rc == SMP_OK)
                rc = plain_pass(kind, x, n / 8, d, par, off, &r8);
            double g = r16 > 0 && r8 > r16 ? r8 / r16 : 1;
            foreseen = r8 * g * g * g;
        }
        if (rc == SMP_OK && foreseen <= 2)
            rc = plain_pass(kind, x, n, d, par, off, &r);
        if (rc != SMP_OK || r <= 1)
            return rc;
    }
    return smpi_l2_pairs_offdiag(kind, x, n, d, par, 0, 0, off, NULL);
}

/* D^2 is a sum of squares, so a value below zero is a rounding of a D^2
 * near zero: 0, flagged. */
double smpi_l2_clamp(smpi_dd r, unsigned *flags)
{
    double v = r.hi + r.lo;
    if (v >= 0)
        return v;
    *flags |= SMP_L2_CLAMPED;
    return 0;
}

int smp_l2_discrepancy(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                       enum smp_l2_algorithm algo, const struct smp_parallel *par,
                       double *squared, unsigned *flags)
{
    if ((unsigned)kind >= SMP_L2_KIND_COUNT || !x || n == 0 || d == 0 || !squared ||
        (algo == SMP_L2_SWEEP && !smp_l2_sweep_applies(kind, d)))
        return SMP_EINVAL;
    unsigned fl = 0;
    smpi_dd off;
    int sweep = use_sweep(kind, n, d, algo);
    int rc = !sweep ? pair_sum(kind, x, n, d, par, &off)
             : d >= 3 ? smpi_l2_heinrich_offdiag(kind, x, n, d, &off)
             : minmax_kernel(kind) ? smpi_l2_sweep_offdiag(kind, x, n, d, &off)
             : smpi_l2_poly_sweep_offdiag(kind, x, n, d, &off);
    if (rc != SMP_OK)
        return rc;
    if (sweep)
        fl |= SMP_L2_USED_SWEEP;
    *squared = smpi_l2_clamp(assemble(kind, x, n, d, off), &fl);
    if (flags)
        *flags = fl;
    return SMP_OK;
}
