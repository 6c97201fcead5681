/* cmj: correlated multi-jittered sampling (Kensler 2013, "Correlated
 * Multi-Jittered Sampling", Pixar TM 13-01, section 4).  N = m x n (the most
 * balanced exact factorisation, m >= n), so every N works and the pattern is
 * always complete: each of the m x n 2-D cells holds one point and each axis
 * is also split into N fine strata, one point in each (N-rooks).  Kensler's
 * correlation: the sub-stratum of a point inside its cell depends only on its
 * column (for y) or its row (for x), through a hashed permutation of the
 * rows / columns.  Point i is first sent to sample s = pi(i), so the order
 * is random; each pair of dimensions uses its own seed, so pairs are
 * randomly associated.  Random access, O(1), no storage beyond the keys. */
#include <stdlib.h>

#include "sampler_impl.h"
#include "strata.h"

struct cmj_pair {
    struct smp_perm order, cols, rows;   /* pi(i), column perm (m), row perm (n) */
    uint64_t key;                        /* jitter hash key */
};

struct cmj_state {
    uint64_t m, n;
    double inv_m;                        /* 1/m for the fast quotient */
    struct cmj_pair pair[];
};

static int cmj_init(smp_sampler *s)
{
    unsigned pairs = (s->params.dims + 1) / 2;
    struct cmj_state *c = malloc(sizeof *c + pairs * sizeof c->pair[0]);
    if (!c)
        return SMP_ENOMEM;
    uint64_t f[2];
    smp_balanced_factors(s->params.n, 2, f);
    c->m = f[0];
    c->n = f[1];
    c->inv_m = 1.0 / (double)c->m;
    for (unsigned p = 0; p < pairs; p++) {
        uint64_t k = smp_hash3(s->params.seed, p, 0x636d6au);
        smp_perm_init(&c->pair[p].order, s->params.n, k + 1);
        smp_perm_init(&c->pair[p].cols, c->m, k + 2);
        smp_perm_init(&c->pair[p].rows, c->n, k + 3);
        c->pair[p].key = k + 4;
    }
    s->state = c;
    return SMP_OK;
}

/* s / m and s % m through a double reciprocal, corrected to exact (s < 2^53). */
static inline uint64_t cmj_div(const struct cmj_state *c, uint64_t s, uint64_t *rem)
{
    uint64_t q = (uint64_t)((double)s * c->inv_m);
    while (q * c->m > s)
        q--;
    while ((q + 1) * c->m <= s)
        q++;
    *rem = s - q * c->m;
    return q;
}

/* Kensler's pattern for sample s of pair p: x in column s % m, sub-column
 * rows(s / m); y in row s / m, sub-row cols(s % m). */
static inline void cmj_point(const smp_sampler *s, const struct cmj_state *c, unsigned p,
                             uint64_t i, double xy[2])
{
    const struct cmj_pair *pr = &c->pair[p];
    uint64_t smp = smp_perm_apply(&pr->order, i), col, row = cmj_div(c, smp, &col);
    uint64_t h = smp_hash3(pr->key, smp, 0), h2 = smp_mix64(h ^ 0x5851f42d4c957f2du);
    double jx = smp_jitter_offset(s->params.jitter, h), jy = smp_jitter_offset(s->params.jitter, h2);
    uint64_t N = s->params.n;
    xy[0] = smp_stratum_value(col * c->n + smp_perm_apply(&pr->rows, row), jx, N);
    xy[1] = smp_stratum_value(row * c->m + smp_perm_apply(&pr->cols, col), jy, N);
}

static double cmj_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    double xy[2];
    cmj_point(s, s->state, dim / 2, i, xy);
    return xy[dim % 2];
}

/* The fast path: a pair at a time, point-major. */
static void cmj_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct cmj_state *c = s->state;
    unsigned d = s->params.dims;
    for (uint64_t k = 0; k < count; k++, out += d) {
        double xy[2];
        for (unsigned j = 0; j + 1 < d; j += 2)
            cmj_point(s, c, j / 2, start + k, out + j);
        if (d % 2) {
            cmj_point(s, c, d / 2, start + k, xy);
            out[d - 1] = xy[0];
        }
    }
}

const struct smp_family smp_family_cmj = {
    .info = { "cmj", NULL, "correlated multi-jittered (Kensler 2013), any N, random access",
              SMP_KIND_SEQUENCE, 1024, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 40 },
    .init = cmj_init,
    .value = cmj_value,
    .fill = cmj_fill,
};
