/* cmj: correlated multi-jittered sampling (Kensler 2013, "Correlated
 * Multi-Jittered Sampling", Pixar TM 13-01, section 4).  N = m x n (the most
 * balanced exact factorisation, m >= n), so every N works and the pattern is
 * always complete: each of the m x n 2-D cells holds one point and each axis
 * is also split into N fine strata, one point in each (N-rooks).  Kensler's
 * correlation: the sub-stratum of a point inside its cell depends only on its
 * column (for y) or its row (for x), through a hashed permutation of the
 * rows / columns.  Point i is first sent to sample s = pi(i), so the order
 * is random (a Feistel shuffle of the cell digits, see cmj_order, where
 * Kensler uses his hashed permutation); each pair of dimensions uses its own
 * seed, so pairs are randomly associated.  Random access, O(1); the row
 * and column permutations are tabulated at creation (O(m + n) memory per
 * pair of dimensions, up to 2^22 entries; larger ones are computed).
 * smp_cmj (below) is the same pattern as a pure function, no tables. */
#include <stdlib.h>

#include "core/compiler.h"
#include "core/sampler_impl.h"
#include "stratified/strata.h"

struct cmj_pair {
    struct smpi_perm order, cols, rows;   /* pi(i), column perm (m), row perm (n) */
    uint64_t key;                        /* jitter hash key */
    uint32_t *col_table, *row_table;     /* cols and rows tabulated (m <= 2^22) */
    uint32_t *ord_col, *ord_row;         /* the order's own permutations of them */
    uint32_t *shift_col, *shift_row;     /* its Feistel round functions, tabulated */
};

struct cmj_state {
    uint64_t m, n;
    double inv_m;                        /* 1/m for the fast quotient */
    double inv_n_total;                  /* 1/N */
    unsigned pairs;
    struct cmj_pair pair[];
};

enum { CMJ_TABLE_MAX = 1 << 22 };

static void cmj_fini(smp_sampler *s)
{
    struct cmj_state *c = s->state;
    for (unsigned p = 0; c && p < c->pairs; p++) {
        free(c->pair[p].col_table);
        free(c->pair[p].row_table);
        free(c->pair[p].ord_col);
        free(c->pair[p].ord_row);
        free(c->pair[p].shift_col);
        free(c->pair[p].shift_row);
    }
    free(c);
}

/* n hashed values in [0, bound), or NULL when n is too large. */
static uint32_t *offset_table(uint64_t n, uint64_t bound, uint64_t key, int *oom)
{
    if (n > CMJ_TABLE_MAX || bound > CMJ_TABLE_MAX)
        return NULL;
    uint32_t *t = malloc(n * sizeof *t);
    if (!t) {
        *oom = 1;
        return NULL;
    }
    for (uint64_t k = 0; k < n; k++)
        t[k] = (uint32_t)smpi_bounded(smpi_hash3(key, k, 0x6f6666u), bound);
    return t;
}

/* The permutation tabulated, or NULL when too large (computed then). */
static uint32_t *perm_table(const struct smpi_perm *pm, uint64_t n, int *oom)
{
    if (n > CMJ_TABLE_MAX)
        return NULL;
    uint32_t *t = malloc(n * sizeof *t);
    if (!t) {
        *oom = 1;
        return NULL;
    }
    for (uint64_t k = 0; k < n; k++)
        t[k] = (uint32_t)smpi_perm_apply(pm, k);
    return t;
}

static int cmj_init(smp_sampler *s)
{
    unsigned pairs = (s->params.dims + 1) / 2;
    struct cmj_state *c = calloc(1, sizeof *c + pairs * sizeof c->pair[0]);
    if (!c)
        return SMP_ENOMEM;
    c->pairs = pairs;
    s->state = c;
    int oom = 0;
    uint64_t f[2];
    smpi_balanced_factors(s->params.n, 2, f);
    c->m = f[0];
    c->n = f[1];
    c->inv_m = 1.0 / (double)c->m;
    c->inv_n_total = 1.0 / (double)s->params.n;
    for (unsigned p = 0; p < pairs; p++) {
        uint64_t k = smpi_hash3(s->params.seed, p, 0x636d6au);
        smpi_perm_init(&c->pair[p].order, s->params.n, k + 1);
        smpi_perm_init(&c->pair[p].cols, c->m, k + 2);
        smpi_perm_init(&c->pair[p].rows, c->n, k + 3);
        c->pair[p].key = k + 4;
        c->pair[p].col_table = perm_table(&c->pair[p].cols, c->m, &oom);
        c->pair[p].row_table = perm_table(&c->pair[p].rows, c->n, &oom);
        struct smpi_perm oc, orr;
        smpi_perm_init(&oc, c->m, k + 9);
        smpi_perm_init(&orr, c->n, k + 10);
        c->pair[p].ord_col = perm_table(&oc, c->m, &oom);
        c->pair[p].ord_row = perm_table(&orr, c->n, &oom);
        c->pair[p].shift_col = offset_table(c->n, c->m, k + 11, &oom);
        c->pair[p].shift_row = offset_table(c->m, c->n, k + 12, &oom);
    }
    return oom ? SMP_ENOMEM : SMP_OK;
}

/* s / m and s % m through a double reciprocal, corrected to exact (s < 2^53). */
static inline uint64_t cmj_div(const struct cmj_state *c, uint64_t s, uint64_t *rem)
{
    /* the product is within one of the quotient for s < 2^52: one
     * branch-free correction each way */
    uint64_t q = (uint64_t)(int64_t)((double)(int64_t)s * c->inv_m);
    q -= q * c->m > s;
    q += (q + 1) * c->m <= s;
    *rem = s - q * c->m;
    return q;
}

#define CMJ_INLINE SMPI_ALWAYS_INLINE

/* The sample order pi(i), as its cell (col, row): with n >= 8 rows and
 * the tables built, two Feistel half-rounds on the mixed-radix digits
 * (col, row) of i -- col += S[row] mod m, row += T[col] mod n, S and T
 * tabulated hashes -- each followed by a tabulated random permutation of
 * the digit.  Every step is a bijection of Z_m x Z_n: no cycle walking, no
 * second division, no hashing per sample (hashed rounds cost 3x the rest
 * of the pattern).  Otherwise the hashed permutation of [0,N). */
static CMJ_INLINE void cmj_order(const struct cmj_state *c, const struct cmj_pair *pr, uint64_t i,
                             uint64_t a, uint64_t b, uint64_t *col, uint64_t *row)
{
    /* (a, b) are the digits of i: i = b m + a */
    if (c->n < 8 || !pr->ord_col || !pr->shift_col) {
        *row = cmj_div(c, smpi_perm_apply(&pr->order, i), col);
        return;
    }
    a += pr->shift_col[b];
    a = pr->ord_col[a >= c->m ? a - c->m : a];
    b += pr->shift_row[a];
    b = pr->ord_row[b >= c->n ? b - c->n : b];
    *col = a;
    *row = b;
}

/* The point of cell (col, row) of an m x n pattern of N = m n points:
 * x in column col, sub-column sub_x; y in row row, sub-row sub_y; jittered
 * by one hash of the cell, 32 bits of jitter per axis (2^-32 of a stratum
 * is plenty), of amplitude amp.  Shared by the sampler and smp_cmj. */
static CMJ_INLINE void cmj_cell_point(uint64_t key, uint64_t m, uint64_t n, double inv_total,
                                      double amp, uint64_t col, uint64_t row, uint64_t sub_x,
                                      uint64_t sub_y, double xy[2])
{
    uint64_t h = smpi_mix64(key ^ ((row * m + col) * 0x9e3779b97f4a7c15u));
    double jx = 0.5 + amp * ((double)(uint32_t)(h >> 32) * 0x1p-32 - 0.5);
    double jy = 0.5 + amp * ((double)(uint32_t)h * 0x1p-32 - 0.5);
    /* times 1/N: the jitter stays 2^-32 of a stratum from its edge, far
     * beyond the rounding, so the strata are kept; below 1 as ever */
    double x = ((double)(int64_t)(col * n + sub_x) + jx) * inv_total;
    double y = ((double)(int64_t)(row * m + sub_y) + jy) * inv_total;
    xy[0] = x < SMP_ONE_MINUS_EPSILON ? x : SMP_ONE_MINUS_EPSILON;
    xy[1] = y < SMP_ONE_MINUS_EPSILON ? y : SMP_ONE_MINUS_EPSILON;
}

/* Kensler's pattern for the sample in cell (col, row) of pair p: x in
 * column col, sub-column rows(row); y in row row, sub-row cols(col). */
static CMJ_INLINE void cmj_point(const smp_sampler *s, const struct cmj_state *c, unsigned p,
                             uint64_t i, uint64_t a, uint64_t b, double xy[2])
{
    const struct cmj_pair *pr = &c->pair[p];
    uint64_t col, row;
    cmj_order(c, pr, i, a, b, &col, &row);
    uint64_t sub_x = pr->row_table ? pr->row_table[row] : smpi_perm_apply(&pr->rows, row);
    uint64_t sub_y = pr->col_table ? pr->col_table[col] : smpi_perm_apply(&pr->cols, col);
    cmj_cell_point(pr->key, c->m, c->n, c->inv_n_total, s->params.jitter, col, row, sub_x, sub_y,
                   xy);
}

static double cmj_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct cmj_state *c = s->state;
    double xy[2];
    i %= s->params.n;                       /* past N: wraps (tables are N wide) */
    uint64_t a, b = cmj_div(c, i, &a);
    cmj_point(s, c, dim / 2, i, a, b, xy);
    return xy[dim % 2];
}

/* The fast path: a pair at a time, point-major; the digits of i are
 * counted rather than divided out. */
static void cmj_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct cmj_state *c = s->state;
    unsigned d = s->params.dims;
    uint64_t a, b = cmj_div(c, start, &a);
    for (uint64_t k = 0; k < count; k++, out += d) {
        uint64_t i = start + k;
        double xy[2];
        for (unsigned j = 0; j + 1 < d; j += 2)
            cmj_point(s, c, j / 2, i, a, b, out + j);
        if (d % 2) {
            cmj_point(s, c, d / 2, i, a, b, xy);
            out[d - 1] = xy[0];
        }
        if (++a == c->m) {
            a = 0;
            b++;
        }
    }
}

/*
 * The pure function: Kensler's cmj(s, m, n, p) (2013, listing 2 with the
 * sample shuffle of listing 3) in this library's construction, every table
 * entry of the sampler computed where it is needed -- the keys of pair
 * dim / 2, the order (the two Feistel half-rounds or the hashed
 * permutation, chosen as cmj_order chooses), the row and column
 * permutations, the jitter at amplitude 1.  So smp_cmj(i, m, n, seed, dim)
 * is the cmj sampler's value(i, dim) for N = m n points, seed and the
 * default jitter, where m x n is the sampler's factorisation of N (the
 * most balanced, m >= n); any m, n >= 1 give a complete pattern.  About
 * ten hashed permutations a call instead of table look-ups.
 */
double smp_cmj(uint64_t i, uint32_t m, uint32_t n, uint64_t seed, unsigned dim)
{
    uint64_t total = (uint64_t)m * n;
    if (!total || total > (UINT64_C(1) << 52))
        return 0.0;
    i %= total;
    uint64_t k = smpi_hash3(seed, dim / 2, 0x636d6au), col, row;
    if (n < 8 || m > CMJ_TABLE_MAX || n > CMJ_TABLE_MAX) {
        struct smpi_perm order;
        smpi_perm_init(&order, total, k + 1);
        uint64_t o = smpi_perm_apply(&order, i);
        row = o / m;
        col = o % m;
    } else {
        /* cmj_order's rounds: shift_col[b] and shift_row[a] are the entries
         * of offset_table, ord_col and ord_row those of perm_table */
        struct smpi_perm oc, orr;
        smpi_perm_init(&oc, m, k + 9);
        smpi_perm_init(&orr, n, k + 10);
        uint64_t a = i % m, b = i / m;
        a += smpi_bounded(smpi_hash3(k + 11, b, 0x6f6666u), m);
        a = smpi_perm_apply(&oc, a >= m ? a - m : a);
        b += smpi_bounded(smpi_hash3(k + 12, a, 0x6f6666u), n);
        b = smpi_perm_apply(&orr, b >= n ? b - n : b);
        col = a;
        row = b;
    }
    struct smpi_perm cols, rows;
    smpi_perm_init(&cols, m, k + 2);
    smpi_perm_init(&rows, n, k + 3);
    double xy[2];
    cmj_cell_point(k + 4, m, n, 1.0 / (double)total, 1.0, col, row, smpi_perm_apply(&rows, row),
                   smpi_perm_apply(&cols, col), xy);
    return xy[dim % 2];
}

const struct smp_family smp_family_cmj = {
    .info = { "cmj", NULL, "correlated multi-jittered (Kensler 2013), any N, random access",
              SMP_KIND_SEQUENCE, 1024, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 40 },
    .init = cmj_init,
    .value = cmj_value,
    .fill = cmj_fill,
    .fini = cmj_fini,
};
