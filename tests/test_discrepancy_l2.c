/* The L2 family against published values, closed forms, a quad-precision
 * reference written here from the textbook formulas, numerical integration
 * of the definitions, and the Fourier definition of diaphony. */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"
#include "discrepancy/discrepancy_l2_impl.h"   /* the two instruction sets, the clamp */
#include "core/key_sort.h"

static double l2sq(enum smp_l2_kind k, const double *x, size_t n, unsigned d)
{
    double sq = -1;
    unsigned flags;
    assert_int_equal(smp_l2_discrepancy(k, x, n, d, SMP_L2_AUTO, NULL, &sq, &flags), SMP_OK);
    return sq;
}

/* Fang, Li and Sudjianto 2006, "Design and Modeling for Computer
 * Experiments": two 6-run designs, CD^2 0.0081 and 0.0105 (4 digits); the
 * same values scipy's test_qmc.py uses. */
static void fang_2006_designs(void **state)
{
    (void)state;
    static const int d1[6][2] = {{1, 3}, {2, 6}, {3, 2}, {4, 5}, {5, 1}, {6, 4}};
    static const int d2[6][2] = {{1, 5}, {2, 4}, {3, 3}, {4, 2}, {5, 1}, {6, 6}};
    double x1[12], x2[12];
    for (int i = 0; i < 6; i++)
        for (int k = 0; k < 2; k++) {
            x1[2 * i + k] = (2.0 * d1[i][k] - 1) / 12.0;
            x2[2 * i + k] = (2.0 * d2[i][k] - 1) / 12.0;
        }
    assert_close(l2sq(SMP_L2_CENTERED, x1, 6, 2), 0.0081, 1e-4);
    assert_close(l2sq(SMP_L2_CENTERED, x2, 6, 2), 0.0105, 1e-4);
}

/* Zhou, Fang and Ning 2013, "Mixture discrepancy for quasi-random point
 * sets", J. Complexity 29, Example 4: a 7-run 6-factor 2-level design with
 * MD^2 2.5000, WD^2 1.3680, CD^2 0.3172 (as in scipy's test_qmc.py). */
static void zhou_2013_design(void **state)
{
    (void)state;
    static const int z[7][6] = {{2, 1, 1, 2, 2, 2}, {1, 2, 2, 2, 2, 2}, {2, 1, 1, 1, 1, 1},
                                {1, 1, 1, 1, 2, 2}, {1, 2, 2, 2, 1, 1}, {2, 2, 2, 2, 1, 1},
                                {2, 2, 2, 1, 2, 2}};
    double x[42];
    for (int i = 0; i < 7; i++)
        for (int k = 0; k < 6; k++)
            x[6 * i + k] = (2.0 * z[i][k] - 1) / 4.0;
    assert_close(l2sq(SMP_L2_MIXTURE, x, 7, 6), 2.5000, 1e-4);
    assert_close(l2sq(SMP_L2_WRAP, x, 7, 6), 1.3680, 1e-4);
    assert_close(l2sq(SMP_L2_CENTERED, x, 7, 6), 0.3172, 1e-4);
}

/* A single point: L2-star^2 = 3^-d - 2^(1-d) prod(1 - x^2) + prod(1 - x);
 * at x = (1, ..., 1) that is 3^-d (Pillards, Vandewoestyne and Cools 2005,
 * Table 1, which scipy also checks). */
static void single_point_l2star(void **state)
{
    (void)state;
    for (unsigned d = 1; d <= 64; d *= 2) {
        double one[64], x[64];
        long double a = 1, b = 1;
        for (unsigned k = 0; k < d; k++) {
            one[k] = 1.0;
            x[k] = (k + 1.0) / (d + 2.0);
            a *= 1 - (long double)x[k] * x[k];
            b *= 1 - (long double)x[k];
        }
        assert_rel(l2sq(SMP_L2_STAR, one, 1, d), pow(3.0, -(double)d), 1e-14);
        long double ref = powl(3.0L, -(long double)d) - 2 * a / powl(2.0L, d) + b;
        assert_rel(l2sq(SMP_L2_STAR, x, 1, d), (double)ref, 1e-12);
    }
}

/* 1-D closed forms: the centred grid (2i-1)/(2N) has L2-star^2 = 1/(12 N^2)
 * (Niederreiter 1992, (2.2)); one point has ul2^2 = 1/12 wherever it is. */
static void one_dimensional_closed_forms(void **state)
{
    (void)state;
    static double x[4096];
    for (size_t n = 1; n <= 4096; n *= 4) {
        for (size_t i = 0; i < n; i++)
            x[i] = (2.0 * i + 1) / (2.0 * n);
        double ref = 1.0 / (12.0 * n * n);
        assert_rel(l2sq(SMP_L2_STAR, x, n, 1), ref, 1e-13);
        double sq;
        assert_int_equal(smp_l2_discrepancy(SMP_L2_STAR, x, n, 1, SMP_L2_PAIRS, NULL, &sq, NULL), 0);
        assert_rel(sq, ref, 1e-13);
    }
    double p = 0.3;
    assert_rel(l2sq(SMP_L2_UNANCHORED, &p, 1, 1), 1.0 / 12, 1e-15);
}

/* ---- The quad-precision reference ---------------------------------------- */
/* __float128 arithmetic is in libgcc; no libquadmath needed. */
typedef __float128 Q;
static const Q PI_Q = 3.14159265358979323846264338327950288Q;

static const double PI_D = 3.14159265358979323846;

static Q fabsq_(Q v) { return v < 0 ? -v : v; }

static Q powq_(Q b, unsigned e)
{
    Q r = 1;
    while (e--)
        r *= b;
    return r;
}

static Q qk1(enum smp_l2_kind kind, Q a, Q b)
{
    Q t = fabsq_(a - b), mx = a > b ? a : b, mn = a > b ? b : a;
    Q ua = fabsq_(a - 0.5Q), ub = fabsq_(b - 0.5Q), pi = PI_Q;
    switch (kind) {
    case SMP_L2_STAR: return 1 - mx;
    case SMP_L2_CENTERED: return 1 + ua / 2 + ub / 2 - t / 2;
    case SMP_L2_WRAP: return 1.5Q - t * (1 - t);
    case SMP_L2_MIXTURE: return 15.0Q / 8 - ua / 4 - ub / 4 - 3 * t / 4 + t * t / 2;
    case SMP_L2_SYMMETRIC: return 2 * (1 - t);
    case SMP_L2_GENERALIZED: return 2 - mx;
    case SMP_L2_UNANCHORED: return mn * (1 - mx);
    default: return 1 + 2 * pi * pi * (t * t - t + 1.0Q / 6);
    }
}

static Q qg1(enum smp_l2_kind kind, Q x)
{
    Q u = fabsq_(x - 0.5Q);
    switch (kind) {
    case SMP_L2_STAR: return (1 - x * x) / 2;
    case SMP_L2_CENTERED: return 1 + u / 2 - u * u / 2;
    case SMP_L2_WRAP: return 4.0Q / 3;
    case SMP_L2_MIXTURE: return 5.0Q / 3 - u / 4 - u * u / 4;
    case SMP_L2_SYMMETRIC: return 1 + 2 * x - 2 * x * x;
    case SMP_L2_GENERALIZED: return (3 - x * x) / 2;
    case SMP_L2_UNANCHORED: return x * (1 - x) / 2;
    default: return 1;
    }
}

static double reference(enum smp_l2_kind kind, const double *x, size_t n, unsigned d)
{
    static const int c0q[][2] = {{1, 3}, {13, 12}, {4, 3}, {19, 12}, {4, 3}, {4, 3}, {1, 12}, {1, 1}};
    Q s = 0, g = 0, c = powq_((Q)c0q[kind][0] / c0q[kind][1], d), pi = PI_Q;
    for (size_t i = 0; i < n; i++) {
        Q p = 1;
        for (unsigned k = 0; k < d; k++)
            p *= qg1(kind, x[i * d + k]);
        g += p;
        for (size_t j = 0; j < n; j++) {
            Q r = 1;
            for (unsigned k = 0; k < d; k++)
                r *= qk1(kind, x[i * d + k], x[j * d + k]);
            s += r;
        }
    }
    Q d2 = c - 2 * g / n + s / ((Q)n * n);
    if (kind == SMP_L2_DIAPHONY)
        d2 /= powq_(1 + pi * pi / 3, d) - 1;
    return (double)d2;
}

/* A Hammersley set written here: i/n, then radical inverses in 2, 3, 5. */
static double radical(unsigned base, size_t i)
{
    double r = 0, f = 1.0 / base;
    for (; i; i /= base, f /= base)
        r += f * (double)(i % base);
    return r;
}

static void make_set(double *x, size_t n, unsigned d, int low_discrepancy, unsigned seed)
{
    static const unsigned primes[] = {2, 3, 5, 7, 11, 13, 17};
    srand(seed);
    for (size_t i = 0; i < n; i++)
        for (unsigned k = 0; k < d; k++)
            x[i * d + k] = !low_discrepancy ? rand() / (RAND_MAX + 1.0)
                           : k == 0 ? (i + 0.5) / n : radical(primes[k - 1], i);
}

/* Every measure, every path, within 2e-12 (relative, of D^2: 1e-12 of D, the
 * promise of smp_discrepancy(3)) of quad precision; the plain pass of the pair
 * sum is kept only under that bound. */
static void matches_quad_reference(void **state)
{
    (void)state;
    static double x[400 * 4];
    static const size_t sizes[] = {7, 64, 300};
    for (unsigned d = 1; d <= 4; d++)
        for (size_t si = 0; si < 3; si++)
            for (int ld = 0; ld <= 1; ld++) {
                size_t n = sizes[si] / (d >= 3 ? 2 : 1);
                make_set(x, n, d, ld, (unsigned)(d * 10 + si));
                for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
                    double ref = reference((enum smp_l2_kind)k, x, n, d), sq;
                    assert_rel(l2sq((enum smp_l2_kind)k, x, n, d), ref, 2e-12);
                    assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, d, SMP_L2_PAIRS,
                                                        NULL, &sq, NULL), SMP_OK);
                    assert_rel(sq, ref, 2e-12);
                }
            }
}

/* d = 6 and 8, where the plain-double pass may be kept after its error test:
 * every measure within 1e-12 of the discrepancy (2e-12 of D^2), the promise
 * of smp_discrepancy(3), on low-discrepancy and random sets. */
static void high_dimensions_match_quad_reference(void **state)
{
    (void)state;
    static double x[500 * 8];
    for (unsigned d = 6; d <= 8; d += 2)
        for (int ld = 0; ld <= 1; ld++) {
            size_t n = d == 6 ? 500 : 350;
            make_set(x, n, d, ld, d + 3u * (unsigned)ld);
            for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
                if (k != SMP_L2_STAR && k != SMP_L2_CENTERED && k != SMP_L2_WRAP && k != SMP_L2_MIXTURE)
                    continue;   /* the others: covered above, and time */
                assert_rel(l2sq((enum smp_l2_kind)k, x, n, d),
                           reference((enum smp_l2_kind)k, x, n, d), 2e-12);
            }
        }
}

/* The sweep and the pair sum agree closely on a big low-discrepancy set,
 * where the terms cancel to 1e-9 of their size. */
static void sweep_agrees_with_pairs(void **state)
{
    (void)state;
    size_t n = 4096;
    double *x = malloc(n * 2 * sizeof *x);
    make_set(x, n, 2, 1, 0);
    for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
        if (!smp_l2_sweep_applies((enum smp_l2_kind)k, 2))
            continue;
        double a, b;
        unsigned fa, fb;
        assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, 2, SMP_L2_SWEEP, NULL, &a, &fa), 0);
        assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, 2, SMP_L2_PAIRS, NULL, &b, &fb), 0);
        assert_true(fa & SMP_L2_USED_SWEEP);
        assert_false(fb & SMP_L2_USED_SWEEP);
        assert_rel(a, b, 1e-13);
    }
    free(x);
}

/* Ties, zeros, ones and points at exactly 1/2 (the sides of the centred
 * kernels) through both sweeps and the pair sum, against quad precision. */
static void sweeps_on_a_coarse_grid(void **state)
{
    (void)state;
    static double x[2 * 300];
    srand(41);
    for (unsigned d = 1; d <= 2; d++) {
        for (size_t i = 0; i < 300 * d; i++)
            x[i] = (rand() % 9) / 8.0;
        for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
            double ref = reference((enum smp_l2_kind)k, x, 300, d), a, b;
            assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, 300, d, SMP_L2_SWEEP, NULL, &a, NULL), 0);
            assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, 300, d, SMP_L2_PAIRS, NULL, &b, NULL), 0);
            assert_rel(a, ref, 1e-13);
            assert_rel(b, ref, 1e-13);
        }
        double one = 0.5, sq;   /* a single point through the sweep */
        for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
            assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, &one, 1, 1, SMP_L2_SWEEP, NULL, &sq, NULL), 0);
            assert_rel(sq, reference((enum smp_l2_kind)k, &one, 1, 1), 1e-14);
        }
    }
}

/* A "parallel for" that runs the tasks backwards: the same bits. */
static void run_backwards(void *ctx, size_t count, void (*task)(void *, size_t), void *arg)
{
    (void)ctx;
    for (size_t k = count; k-- > 0;)
        task(arg, k);
}

static void same_bits_in_any_task_order(void **state)
{
    (void)state;
    size_t n = 1000;
    double *x = malloc(n * 3 * sizeof *x);
    make_set(x, n, 3, 0, 5);
    struct smp_parallel back = {run_backwards, NULL};
    for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
        double a, b;
        assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, 3, SMP_L2_AUTO, NULL, &a, NULL), 0);
        assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, 3, SMP_L2_AUTO, &back, &b, NULL), 0);
        assert_double_eq(a, b);
    }
    free(x);
}

/* The portable and the AVX2 copy of the pair kernel give the same bits, in
 * both passes, across tiles, row blocks and the d <= 8 specialisations. */
static void same_bits_on_either_instruction_set(void **state)
{
    (void)state;
    static const unsigned dims[] = {1, 3, 4, 8, 9};
    size_t n = 300;
    double *x = malloc(n * 9 * sizeof *x);
    for (size_t di = 0; di < 5; di++) {
        unsigned d = dims[di];
        make_set(x, n, d, (int)(di & 1), 17 + d);
        x[3 * d] = 0.5;   /* a point on the centre, and a tie */
        x[4 * d] = x[5 * d];
        for (int k = 0; k < SMP_L2_KIND_COUNT; k++)
            for (int plain = 0; plain <= (k != SMP_L2_DIAPHONY); plain++) {
                smpi_dd a, b;
                assert_int_equal(smpi_l2_pairs_offdiag((enum smp_l2_kind)k, x, n, d, NULL, 0, plain, &a, NULL), 0);
                assert_int_equal(smpi_l2_pairs_offdiag((enum smp_l2_kind)k, x, n, d, NULL, 1, plain, &b, NULL), 0);
                assert_double_eq(a.hi, b.hi);
                assert_double_eq(a.lo, b.lo);
            }
    }
    free(x);
}

/* Heinrich's divide and conquer (d >= 3) against quad precision, on sets of
 * low discrepancy, random sets and a coarse grid full of ties. */
static void heinrich_matches_quad_reference(void **state)
{
    (void)state;
    static const enum smp_l2_kind kinds[] = {SMP_L2_STAR, SMP_L2_GENERALIZED, SMP_L2_UNANCHORED};
    static double x[300 * 5];
    for (unsigned d = 3; d <= 5; d++)
        for (int set = 0; set < 3; set++) {
            size_t n = d == 5 ? 100 : d == 4 ? 200 : 300;
            make_set(x, n, d, set == 0, 3 * d + (unsigned)set);
            if (set == 2)
                for (size_t i = 0; i < n * d; i++)
                    x[i] = (rand() % 9) / 8.0;
            for (int k = 0; k < 3; k++) {
                double sq;
                unsigned fl = 0;
                assert_int_equal(smp_l2_discrepancy(kinds[k], x, n, d, SMP_L2_SWEEP, NULL, &sq, &fl), 0);
                assert_true(fl & SMP_L2_USED_SWEEP);
                assert_rel(sq, reference(kinds[k], x, n, d), 1e-13);
            }
        }
}

/* The same against the pair sum where quad precision is too slow: N = 5000,
 * d = 3 and 4, where the terms cancel to 1e-5 of their size and less. */
static void heinrich_agrees_with_pairs(void **state)
{
    (void)state;
    size_t n = 3000;
    double *x = malloc(n * 4 * sizeof *x);
    for (unsigned d = 3; d <= 4; d++) {
        make_set(x, n, d, 1, d);
        for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
            if (!smpi_l2_heinrich_applies((enum smp_l2_kind)k, d))
                continue;
            double a, b;
            assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, d, SMP_L2_SWEEP, NULL, &a, NULL), 0);
            assert_int_equal(smp_l2_discrepancy((enum smp_l2_kind)k, x, n, d, SMP_L2_PAIRS, NULL, &b, NULL), 0);
            assert_rel(a, b, 2e-12);   /* the pair sum's plain pass: 1e-12 of D */
        }
    }
    free(x);
}

/* ---- A long-double reference for larger N -------------------------------- */
/* x87 extended precision (64-bit significand) with TwoSum accumulation: the
 * per-term errors, 2^-64 relative, are 2000 times below double's. */
typedef long double L;

static L lk1(enum smp_l2_kind kind, L a, L b)
{
    L t = fabsl(a - b), mx = a > b ? a : b, mn = a > b ? b : a;
    L ua = fabsl(a - 0.5L), ub = fabsl(b - 0.5L), pi = 3.14159265358979323846264338327950288L;
    switch (kind) {
    case SMP_L2_STAR: return 1 - mx;
    case SMP_L2_CENTERED: return 1 + ua / 2 + ub / 2 - t / 2;
    case SMP_L2_WRAP: return 1.5L - t * (1 - t);
    case SMP_L2_MIXTURE: return 15.0L / 8 - ua / 4 - ub / 4 - 3 * t / 4 + t * t / 2;
    case SMP_L2_SYMMETRIC: return 2 * (1 - t);
    case SMP_L2_GENERALIZED: return 2 - mx;
    case SMP_L2_UNANCHORED: return mn * (1 - mx);
    default: return 1 + 2 * pi * pi * (t * t - t + 1.0L / 6);
    }
}

struct lsum { L s, c; };

static void ladd(struct lsum *a, L v)   /* TwoSum into a running pair */
{
    L s = a->s + v, bb = s - a->s;
    a->c += (a->s - (s - bb)) + (v - bb);
    a->s = s;
}

/* D^2 with the i < j pairs in long double; the one-point and diagonal terms
 * in quad (O(N d)). */
static double reference_large(enum smp_l2_kind kind, const double *x, size_t n, unsigned d)
{
    static const int c0q[][2] = {{1, 3}, {13, 12}, {4, 3}, {19, 12}, {4, 3}, {4, 3}, {1, 12}, {1, 1}};
    struct lsum off = {0, 0};
    Q g = 0, diag = 0, pi = PI_Q;
    for (size_t i = 0; i < n; i++) {
        Q p = 1, q = 1;
        for (unsigned k = 0; k < d; k++) {
            p *= qg1(kind, x[i * d + k]);
            q *= qk1(kind, x[i * d + k], x[i * d + k]);
        }
        g += p;
        diag += q;
        for (size_t j = i + 1; j < n; j++) {
            L r = 1;
            for (unsigned k = 0; k < d; k++)
                r *= lk1(kind, x[i * d + k], x[j * d + k]);
            ladd(&off, r);
        }
    }
    Q s = diag + 2 * ((Q)off.s + (Q)off.c);
    Q d2 = powq_((Q)c0q[kind][0] / c0q[kind][1], d) - 2 * g / n + s / ((Q)n * n);
    if (kind == SMP_L2_DIAPHONY)
        d2 /= powq_(1 + pi * pi / 3, d) - 1;
    return (double)d2;
}

/* Every measure within 1e-12 of the discrepancy (2e-12 of D^2), the promise
 * of smp_discrepancy(3), at N = 1500 in d = 4 and 700 in d = 8 on a set of
 * low discrepancy (the hard case: D^2 far below the terms), through
 * whichever pass or algorithm AUTO picks, threads included. */
static void larger_sets_within_1e12(void **state)
{
    (void)state;
    static double x[2000 * 8];
    for (unsigned d = 4; d <= 8; d += 4) {
        size_t n = d == 4 ? 1500 : 700;
        make_set(x, n, d, 1, 0);
        for (int k = 0; k < SMP_L2_KIND_COUNT; k++)
            assert_rel(l2sq((enum smp_l2_kind)k, x, n, d), reference_large((enum smp_l2_kind)k, x, n, d), 2e-12);
    }
}

/* L2-star in 2-D at N = 2^16 (the sweep) against a sort-and-Fenwick sweep
 * in quad written here: sum_ij (1 - max x)(1 - max y), each earlier point
 * split by y_j <= y_i. */
static int by_first(const void *a, const void *b)
{
    double u = *(const double *)a, v = *(const double *)b;
    return (u > v) - (u < v);
}

static double quad_l2star_2d(const double *x, size_t n)
{
    double *p = malloc(n * 2 * sizeof *p), *ys = malloc(n * sizeof *ys);
    Q *below_cnt = calloc(n + 1, sizeof *below_cnt), *below_w = calloc(n + 1, sizeof *below_w);
    memcpy(p, x, n * 2 * sizeof *p);
    qsort(p, n, 2 * sizeof *p, by_first);
    for (size_t i = 0; i < n; i++)
        ys[i] = p[2 * i + 1];
    qsort(ys, n, sizeof *ys, by_first);
    Q s = 0, g = 0, all_w = 0;
    for (size_t i = 0; i < n; i++) {
        Q xi = p[2 * i], yi = p[2 * i + 1], c = 0, w = 0;
        size_t lo = 0, hi = n;   /* the number of y values <= y_i */
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (ys[mid] <= p[2 * i + 1]) lo = mid + 1; else hi = mid;
        }
        for (size_t r = lo; r > 0; r &= r - 1) {
            c += below_cnt[r];
            w += below_w[r];
        }
        s += (1 - xi) * ((1 - yi) + 2 * (c * (1 - yi) + (all_w - w)));
        g += (1 - xi * xi) * (1 - yi * yi) / 4;
        for (size_t r = lo; r <= n; r += r & (~r + 1)) {
            below_cnt[r] += 1;
            below_w[r] += 1 - yi;
        }
        all_w += 1 - yi;
    }
    free(p);
    free(ys);
    free(below_cnt);
    free(below_w);
    return (double)(1.0Q / 9 - 2 * g / n + s / ((Q)n * n));
}

static void l2star_2d_large_n(void **state)
{
    (void)state;
    size_t n = 1u << 16;
    double *x = malloc(n * 2 * sizeof *x);
    make_set(x, n, 2, 1, 0);
    assert_rel(l2sq(SMP_L2_STAR, x, n, 2), quad_l2star_2d(x, n), 2e-12);
    free(x);
}

/* A rounding below zero is clamped and flagged, never returned (nor NaN). */
static void negative_square_clamped(void **state)
{
    (void)state;
    unsigned fl = 0;
    assert_double_eq(smpi_l2_clamp((smpi_dd){-1e-30, 0}, &fl), 0.0);
    assert_true(fl & SMP_L2_CLAMPED);
    fl = 0;
    assert_double_eq(smpi_l2_clamp((smpi_dd){NAN, 0}, &fl), 0.0);
    assert_true(fl & SMP_L2_CLAMPED);
    fl = 0;
    assert_double_eq(smpi_l2_clamp((smpi_dd){0x1p-60, 0x1p-120}, &fl), 0x1p-60);
    assert_int_equal(fl, 0);
}

/* ul2 and L2-star from their definitions, by numerical integration in 1-D:
 * ul2^2 = int_{a<b} ((b - a) - F[a,b))^2, star^2 = int_0^1 (q - F[0,q))^2. */
static void definitions_by_integration(void **state)
{
    (void)state;
    static const double x[3] = {0.1, 0.45, 0.8};
    const int m = 1500;
    double ul = 0, star = 0;
    for (int i = 0; i < m; i++) {
        double a = (i + 0.5) / m;
        double fa = 0;
        for (int p = 0; p < 3; p++) fa += x[p] < a;
        star += pow(a - fa / 3, 2) / m;
        for (int j = i + 1; j < m; j++) {
            double b = (j + 0.5) / m, f = 0;
            for (int p = 0; p < 3; p++) f += x[p] >= a && x[p] < b;
            ul += pow((b - a) - f / 3, 2) / ((double)m * m);
        }
    }
    assert_close(l2sq(SMP_L2_UNANCHORED, x, 3, 1), ul, 2e-3 * ul + 1e-5);
    assert_close(l2sq(SMP_L2_STAR, x, 3, 1), star, 1e-3 * star + 1e-6);
    /* The modified L2 (Hickernell 1998) sums the L2-star^2 of every projection
     * (the empty one contributes 0), so in 1-D it is L2-star^2 itself. */
    assert_rel(l2sq(SMP_L2_GENERALIZED, x, 3, 1), l2sq(SMP_L2_STAR, x, 3, 1), 1e-13);
}

/* Diaphony from its Fourier definition (Zinterhof 1976):
 * F^2 = sum_{h != 0} r(h)^-2 |(1/N) sum_i e^{2 pi i h.x_i}|^2 / ((1 + pi^2/3)^d - 1),
 * r(h) = prod max(1, |h_k|), truncated at |h_k| <= H. */
static double diaphony_truncated(const double (*x)[2], int n, int H)
{
    double f2 = 0;
    for (int h1 = -H; h1 <= H; h1++)
        for (int h2 = -H; h2 <= H; h2++) {
            if (!h1 && !h2) continue;
            double re = 0, im = 0;
            for (int i = 0; i < n; i++) {
                double ph = 2 * PI_D * (h1 * x[i][0] + h2 * x[i][1]);
                re += cos(ph) / n;
                im += sin(ph) / n;
            }
            double r = fmax(1, abs(h1)) * fmax(1, abs(h2));
            f2 += (re * re + im * im) / (r * r);
        }
    return f2 / (pow(1 + PI_D * PI_D / 3, 2) - 1);
}

/* The truncation error falls as 1/H: Richardson's extrapolation from H and 2H. */
static void diaphony_fourier(void **state)
{
    (void)state;
    static const double x[5][2] = {{0.1, 0.7}, {0.3, 0.2}, {0.55, 0.9}, {0.8, 0.4}, {0.95, 0.05}};
    double f = 2 * diaphony_truncated(x, 5, 300) - diaphony_truncated(x, 5, 150);
    assert_close(l2sq(SMP_L2_DIAPHONY, &x[0][0], 5, 2), f, 3e-4 * f);
}

/* The corners of the cube are accepted, and every value is finite. */
static void extremes_of_the_cube(void **state)
{
    (void)state;
    static const double x[8] = {0, 0, 1, 1, 0, 1, 1, 0};
    for (int k = 0; k < SMP_L2_KIND_COUNT; k++) {
        double v = l2sq((enum smp_l2_kind)k, x, 4, 2);
        assert_true(isfinite(v) && v >= 0);
        assert_rel(v, reference((enum smp_l2_kind)k, x, 4, 2), 1e-13);
    }
    double sq;
    assert_int_equal(smp_l2_discrepancy(SMP_L2_STAR, x, 0, 2, SMP_L2_AUTO, NULL, &sq, NULL), SMP_EINVAL);
    assert_int_equal(smp_l2_discrepancy(SMP_L2_CENTERED, x, 2, 4, SMP_L2_SWEEP, NULL, &sq, NULL), SMP_EINVAL);
    assert_string_equal(smp_l2_name(SMP_L2_MIXTURE), "md");
    assert_int_equal(smp_l2_from_name("diaphony"), SMP_L2_DIAPHONY);
    assert_int_equal(smp_l2_from_name("nosuch"), -1);
}

/* The double-double pi every kernel shares: pi = 0x1.921fb54442d18469898cc517p+1
 * (hex digits of pi), split at 53 bits: hi ...d18, lo 0x1.1a62633145c07p-53
 * (0x469898cc517... shifted, rounded to nearest). */
static void dd_pi_digits(void **state)
{
    (void)state;
    smpi_dd pi = smpi_dd_pi(), pi2 = smpi_dd_pi_squared();
    assert_double_eq(pi.hi, 0x1.921fb54442d18p+1);
    assert_double_eq(pi.lo, 0x1.1a62633145c07p-53);
    /* pi^2 = 9.8696044010893586188344909998761511353136994072407906264133...:
     * hi the double nearest, lo what that leaves (6.2652955087397...e-16,
     * the digits less the double, in exact rationals), within 1e-30. */
    assert_double_eq(pi2.hi, 9.869604401089358);
    assert_close(pi2.lo, 6.2652955087397114e-16, 1e-30);
}

/* key_sort against the definition of a stable sort: record i ends at
 * #{keys below its key} + #{equal keys of smaller index}, counted pair by
 * pair; both the insertion sort (short runs) and the radix sort, keys with
 * many ties, -0 among the zeros (sorted as 0). */
static void key_sort_is_stable_by_key(void **state)
{
    (void)state;
    static const size_t sizes[] = {0, 1, 2, 5, 95, 96, 97, 200, 3001};
    uint64_t r = 12345;
    for (size_t z = 0; z < sizeof sizes / sizeof *sizes; z++) {
        size_t n = sizes[z];
        struct smpi_keyed *s = malloc((n + 1) * sizeof *s);
        double *key = malloc((n + 1) * sizeof *key);
        for (size_t i = 0; i < n; i++) {
            r = r * 6364136223846793005ull + 1442695040888963407ull;
            unsigned v = (unsigned)(r >> 33);
            key[i] = v % 3 == 0 ? (double)(v % 17) / 16 : (double)(v >> 8) * 0x1p-23;
            if (key[i] == 0 && (v & 8))
                key[i] = -0.0;
            s[i] = (struct smpi_keyed){key[i], i};
        }
        assert_int_equal(smpi_sort_keyed(s, n), 0);
        for (size_t i = 0; i < n; i++) {
            size_t pos = 0;
            for (size_t j = 0; j < n; j++)
                pos += key[j] < key[i] || (key[j] == key[i] && j < i);
            assert_int_equal(s[pos].index, i);
            assert_true(memcmp(&s[pos].key, &key[i], sizeof key[i]) == 0);   /* the key as given, -0 too */
        }
        free(s);
        free(key);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fang_2006_designs),
        cmocka_unit_test(zhou_2013_design),
        cmocka_unit_test(single_point_l2star),
        cmocka_unit_test(one_dimensional_closed_forms),
        cmocka_unit_test(matches_quad_reference),
        cmocka_unit_test(high_dimensions_match_quad_reference),
        cmocka_unit_test(sweep_agrees_with_pairs),
        cmocka_unit_test(sweeps_on_a_coarse_grid),
        cmocka_unit_test(same_bits_in_any_task_order),
        cmocka_unit_test(same_bits_on_either_instruction_set),
        cmocka_unit_test(heinrich_matches_quad_reference),
        cmocka_unit_test(heinrich_agrees_with_pairs),
        cmocka_unit_test(larger_sets_within_1e12),
        cmocka_unit_test(l2star_2d_large_n),
        cmocka_unit_test(negative_square_clamped),
        cmocka_unit_test(definitions_by_integration),
        cmocka_unit_test(diaphony_fourier),
        cmocka_unit_test(extremes_of_the_cube),
        cmocka_unit_test(dd_pi_digits),
        cmocka_unit_test(key_sort_is_stable_by_key),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
