/* The pair sum in O(N log N) for d <= 2 of the kernels that are polynomials
 * in t = |a - b| and u = |b - 1/2|: centred, wrap-around, mixture, symmetric
 * and diaphony.  Per coordinate
 *   k1(a, b) = A(a) + B t + C t^2 + D u_b,
 * and once the order of b against a (t = s (b - a), s = +-1) and the side of
 * b against 1/2 (u_b = r (b - 1/2), r = +-1) are known, k1 is the quadratic
 *   c0 + c1 b + c2 b^2,  c0 = A - B s a + C a^2 - D r/2,  c1 = B s - 2 C a + D r,
 *   c2 = C.
 * So sum over earlier points j (sorted by x) of k1(x_i, x_j) k1(y_i, y_j) is a
 * combination of the moments sum x_j^p y_j^q (p, q <= 2) over the points of
 * each (side of 1/2 in x) x (y range) class: kept in Fenwick trees over the
 * ranks of y, one per side of 1/2 in x (the same reduction as Heinrich 1996
 * for L2-star).  All in double-double: the expansion cancels little (every
 * quantity is O(1) per point). */
#include "discrepancy/discrepancy_l2_impl.h"
#include "core/key_sort.h"

#include <stdlib.h>

enum { MOM = 9 };   /* x^p y^q, p, q in 0..2, index 3p + q */

struct kernel_poly { smpi_dd a_const; double a_u, b, c, dcoef; };

/* A(a) = a_const + a_u |a - 1/2|, and B, C, D. */
static struct kernel_poly kernel_of(enum smp_l2_kind kind)
{
    smpi_dd pi2 = smpi_dd_pi_squared();
    struct kernel_poly k = {smpi_dd_make(0), 0, 0, 0, 0};
    switch (kind) {
    case SMP_L2_CENTERED: k.a_const = smpi_dd_make(1); k.a_u = 0.5; k.b = -0.5; k.dcoef = 0.5; break;
    case SMP_L2_MIXTURE: k.a_const = smpi_dd_make(1.875); k.a_u = -0.25; k.b = -0.75; k.c = 0.5;
        k.dcoef = -0.25; break;
    case SMP_L2_WRAP: k.a_const = smpi_dd_make(1.5); k.b = -1; k.c = 1; break;
    case SMP_L2_SYMMETRIC: k.a_const = smpi_dd_make(2); k.b = -2; break;
    default: break;   /* diaphony: B and C are multiples of pi^2, see poly_coeffs */
    }
    if (kind == SMP_L2_DIAPHONY)
        k.a_const = smpi_dd_add_d(smpi_dd_div(pi2, smpi_dd_make(3)), 1.0);
    return k;
}

/* c0, c1, c2 of k1(a, .) for order s and side r, as double-doubles. */
static void poly_coeffs(enum smp_l2_kind kind, const struct kernel_poly *k, double a, int s,
                        int r, smpi_dd c[3])
{
    smpi_dd ua;
    ua.hi = smpi_two_sum(a, -0.5, &ua.lo);
    if (ua.hi < 0)
        ua = smpi_dd_neg(ua);
    smpi_dd A = smpi_dd_add(k->a_const, smpi_dd_mul_d(ua, k->a_u));
    smpi_dd B = smpi_dd_make(k->b), C = smpi_dd_make(k->c);
    if (kind == SMP_L2_DIAPHONY) {   /* 1 + 2 pi^2 (t^2 - t + 1/6) */
        C = smpi_dd_mul_d(smpi_dd_pi_squared(), 2.0);
        B = smpi_dd_neg(C);
    }
    smpi_dd aa = smpi_dd_mul_d(smpi_dd_make(a), a);
    c[0] = smpi_dd_add(smpi_dd_add(A, smpi_dd_mul_d(B, -s * a)), smpi_dd_mul(C, aa));
    c[0] = smpi_dd_add_d(c[0], -k->dcoef * r * 0.5);
    c[1] = smpi_dd_add_d(smpi_dd_add(smpi_dd_mul_d(B, s), smpi_dd_mul_d(C, -2 * a)), k->dcoef * r);
    c[2] = C;
}

struct moments { smpi_dd m[MOM]; };

static void mom_add(struct moments *a, const struct moments *b, int sign)
{
    for (int q = 0; q < MOM; q++)
        a->m[q] = smpi_dd_add(a->m[q], sign > 0 ? b->m[q] : smpi_dd_neg(b->m[q]));
}

static void fen_add(struct moments *t, size_t n, size_t pos, const struct moments *v)
{
    for (size_t p = pos + 1; p <= n; p += p & (~p + 1))
        mom_add(&t[p - 1], v, 1);
}

static struct moments fen_prefix(const struct moments *t, size_t pos)
{
    struct moments s = {{{0, 0}}};
    for (size_t p = pos; p > 0; p &= p - 1)
        mom_add(&s, &t[p - 1], 1);
    return s;
}

/* sum_pq cx_p cy_q M_pq. */
static smpi_dd contract(const smpi_dd cx[3], const smpi_dd cy[3], const struct moments *m)
{
    smpi_dd s = smpi_dd_make(0);
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++)
            s = smpi_dd_add(s, smpi_dd_mul(smpi_dd_mul(cx[p], cy[q]), m->m[3 * p + q]));
    return s;
}

struct sweep_state {
    enum smp_l2_kind kind;
    struct kernel_poly k;
    size_t n, half;      /* half: number of y ranks below 1/2 */
    int one_d;           /* d = 1: y is absent and its factor is 1 */
    struct moments *tree[2], total[2];
};

/* The y factor's coefficients for a y range: order s, side r (1-D: 1). */
static void y_coeffs(const struct sweep_state *w, double y, int s, int r, smpi_dd cy[3])
{
    if (w->one_d) {
        cy[0] = smpi_dd_make(1);
        cy[1] = cy[2] = smpi_dd_make(0);
        return;
    }
    poly_coeffs(w->kind, &w->k, y, s, r, cy);
}

/* Sum over earlier points of side sx (in x) of K(point, earlier point). */
static smpi_dd earlier_sum(const struct sweep_state *w, int sx, double x, double y, size_t rank)
{
    smpi_dd cx[3], cy[3], s = smpi_dd_make(0);
    poly_coeffs(w->kind, &w->k, x, -1, sx, cx);
    /* y ranges: [0, e) below-or-equal, [e, n) above; each split at half. */
    size_t e = rank + 1;
    struct moments pre_e = fen_prefix(w->tree[sx > 0], e), pre_h = fen_prefix(w->tree[sx > 0], w->half);
    const struct moments *tot = &w->total[sx > 0];
    struct moments part;
    /* below-or-equal y_i: side left = ranks [0, min(e, half)), right = [half, e) */
    if (e <= w->half) {
        y_coeffs(w, y, -1, -1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &pre_e));
        part = pre_h; mom_add(&part, &pre_e, -1);            /* above, left: [e, half) */
        y_coeffs(w, y, 1, -1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &part));
        part = *tot; mom_add(&part, &pre_h, -1);             /* above, right: [half, n) */
        y_coeffs(w, y, 1, 1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &part));
    } else {
        y_coeffs(w, y, -1, -1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &pre_h));          /* below, left: [0, half) */
        part = pre_e; mom_add(&part, &pre_h, -1);            /* below, right: [half, e) */
        y_coeffs(w, y, -1, 1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &part));
        part = *tot; mom_add(&part, &pre_e, -1);             /* above, right: [e, n) */
        y_coeffs(w, y, 1, 1, cy);
        s = smpi_dd_add(s, contract(cx, cy, &part));
    }
    return s;
}

static struct moments moments_of(double x, double y)
{
    struct moments m;
    smpi_dd x2 = smpi_dd_mul_d(smpi_dd_make(x), x), y2 = smpi_dd_mul_d(smpi_dd_make(y), y);
    smpi_dd X[3] = {smpi_dd_make(1), smpi_dd_make(x), x2}, Y[3] = {smpi_dd_make(1), smpi_dd_make(y), y2};
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++)
            m.m[3 * p + q] = smpi_dd_mul(X[p], Y[q]);
    return m;
}

int smpi_l2_poly_sweep_offdiag(enum smp_l2_kind kind, const double *x, size_t n, unsigned d,
                              smpi_dd *sum)
{
    struct smpi_keyed *sx = malloc(n * sizeof *sx), *sy = malloc(n * sizeof *sy);
    size_t *rank = malloc(n * sizeof *rank);
    struct sweep_state w = {kind, kernel_of(kind), n, 0, d == 1, {NULL, NULL}, {{{{0, 0}}}, {{{0, 0}}}}};
    w.tree[0] = calloc(2 * n, sizeof(struct moments));
    w.tree[1] = w.tree[0] ? w.tree[0] + n : NULL;
    int rc = sx && sy && rank && w.tree[0] ? SMP_OK : SMP_ENOMEM;
    if (rc == SMP_OK) {
        for (size_t i = 0; i < n; i++) {
            sx[i] = (struct smpi_keyed){x[i * d], i};
            sy[i] = (struct smpi_keyed){d == 2 ? x[i * d + 1] : 0.0, i};
        }
        /* made in index order, so the stable sort leaves ties by index */
        if (smpi_sort_keyed(sx, n) != 0 || smpi_sort_keyed(sy, n) != 0)
            rc = SMP_ENOMEM;
    }
    if (rc == SMP_OK) {
        for (size_t m = n; m-- > 0;)
            rank[sy[m].index] = m + 1 < n && sy[m + 1].key == sy[m].key ? rank[sy[m + 1].index] : m;
        while (w.half < n && sy[w.half].key < 0.5)
            w.half++;
        smpi_dd s = smpi_dd_make(0);
        for (size_t m = 0; m < n; m++) {
            size_t i = sx[m].index;
            double xi = x[i * d], yi = d == 2 ? x[i * d + 1] : 0.0;
            s = smpi_dd_add(s, earlier_sum(&w, -1, xi, yi, rank[i]));
            s = smpi_dd_add(s, earlier_sum(&w, 1, xi, yi, rank[i]));
            struct moments mi = moments_of(xi, yi);
            int side = xi >= 0.5;
            fen_add(w.tree[side], n, rank[i], &mi);
            mom_add(&w.total[side], &mi, 1);
        }
        *sum = s;
    }
    free(sx);
    free(sy);
    free(rank);
    free(w.tree[0]);
    return rc;
}
