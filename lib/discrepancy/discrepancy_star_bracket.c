/* An upper bound on the star discrepancy by bracketing, after Thiemard ("An
 * algorithm to compute bounds for the star discrepancy", J. Complexity 17,
 * 2001).
 *
 * A delta-bracketing cover is a set of boxes [a, b] covering [0,1]^d with
 * vol(b) - vol(a) <= delta.  Every upper corner q lies in one, and then
 *   vol(q) - A([0,q))/N <= vol(b) - A([0,a))/N,
 *   A([0,q])/N - vol(q) <= A([0,b])/N - vol(a),
 * so the largest such bracket over the cover is >= D*, and, because the
 * volumes differ by at most delta, at most D* + delta.
 *
 * Thiemard's cover, built recursively: a box [a, b] whose gap vol(b) -
 * vol(a) exceeds delta is split into the corner box [c, b] whose gap is
 * exactly delta, c_k = max(a_k, theta b_k) with theta chosen so that vol(c)
 * = vol(b) - delta, and the d boxes around it, the j-th
 *   [c_1..c_(j-1), a_j, a_(j+1)..a_d] x [b_1..b_(j-1), c_j, b_(j+1)..b_d]
 * (empty when c_j = a_j).  A sub-box's bracket is never larger than its
 * parent's (a grows, b shrinks), so a box whose bracket is at most the
 * best value already known to be reached or bounded is skipped with all
 * its sub-boxes: the result is still >= D* and <= D* + delta.  The counts
 * come down the recursion with the points that can still change them, as
 * Thiemard's range counting does (here: lists filtered per box).  Volumes
 * are rounded outwards: the bound is rigorous.  theta's root is
 * core/elementary.h's, not libm's pow: the same cover, hence the same bound,
 * on every platform. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
#include "sampling.h"

struct bracket {
    const double *x;
    size_t n;
    unsigned d;
    double inv_n, delta, up, down;
    double best;              /* the largest bracket of a finished box, or known */
    uint32_t *arena;          /* stacked lists of the undecided points */
    size_t arena_cap, arena_top;
    double *corners;          /* per recursion level: a, b, c (3d doubles) */
    size_t levels;
    uint64_t boxes;
    double done;              /* volume of the boxes finished or skipped */
    const struct smp_progress *progress;
    int stopped, nomem;
};

static double volume(const double *v, unsigned d)
{
    double p = 1;
    for (unsigned k = 0; k < d; k++)
        p *= v[k];
    return p;
}

/* c = max(a, theta b) with vol(c) = target: theta from the unclamped axes,
 * clamping those where theta b_k < a_k, until no new axis clamps (at most
 * d rounds: clamping raises the product, so theta only falls). */
static void corner_box(const double *a, const double *b, unsigned d, double target, double *c)
{
    unsigned char clamped[256] = {0};
    for (unsigned round = 0; round <= d; round++) {
        double fixed = 1, free_vol = 1;
        unsigned nfree = 0;
        for (unsigned k = 0; k < d; k++) {
            if (clamped[k]) {
                fixed *= a[k];
            } else {
                free_vol *= b[k];
                nfree++;
            }
        }
        double theta = nfree ? smpi_rootn(target / (fixed * free_vol), nfree) : 1.0;
        int changed = 0;
        for (unsigned k = 0; k < d; k++) {
            c[k] = clamped[k] ? a[k] : theta * b[k];
            if (!clamped[k] && c[k] <= a[k]) {
                clamped[k] = 1;
                changed = 1;
            }
        }
        if (!changed)
            break;
    }
    for (unsigned k = 0; k < d; k++)
        c[k] = c[k] < a[k] ? a[k] : c[k] > b[k] ? b[k] : c[k];
}

static int reserve(struct bracket *s, size_t m)
{
    if (s->arena_top + m <= s->arena_cap)
        return 1;
    size_t cap = 2 * (s->arena_top + m);
    uint32_t *p = realloc(s->arena, cap * sizeof *p);
    if (!p) {
        s->nomem = 1;
        return 0;
    }
    s->arena = p;
    s->arena_cap = cap;
    return 1;
}

/* A finished or skipped box: the cover is a partition of the cube, so the
 * volume of these is the fraction done. */
static void note_box(struct bracket *s, const double *a, const double *b)
{
    double v = 1;
    for (unsigned k = 0; k < s->d; k++)
        v *= b[k] - a[k];
    s->done += v;
    if (s->progress && s->progress->report && (++s->boxes & 1023) == 0 &&
        s->progress->report(s->progress->ctx, fmin(s->done, 1.0)))
        s->stopped = 1;
}

static void box(struct bracket *s, size_t level, size_t list, size_t m, size_t certain);

/* Filters the parent's undecided points for the box a..b of `level`:
 * certain ones (x < a) join the count, impossible ones (x > b somewhere) go. */
static void sub_box(struct bracket *s, size_t level, size_t list, size_t m, size_t certain)
{
    const double *a = s->corners + level * 3 * s->d, *b = a + s->d;
    if (!reserve(s, m))
        return;
    size_t mine = s->arena_top, cm = 0;
    for (size_t i = 0; i < m; i++) {
        uint32_t p = s->arena[list + i];
        const double *v = s->x + (size_t)p * s->d;
        int below = 1, within = 1;
        for (unsigned k = 0; k < s->d && within; k++) {
            below &= v[k] < a[k];
            within &= v[k] <= b[k];
        }
        if (!within)
            continue;
        if (below)
            certain++;
        else
            s->arena[mine + cm++] = p;
    }
    s->arena_top += cm;
    box(s, level, mine, cm, certain);
    s->arena_top = mine;
}

/* The box [a, b] at `level`: A([0,a)) = certain, A([0,b]) = certain + m. */
static void box(struct bracket *s, size_t level, size_t list, size_t m, size_t certain)
{
    if (s->stopped || s->nomem)
        return;
    unsigned d = s->d;
    double *a = s->corners + level * 3 * d, *b = a + d;
    double va = volume(a, d), vb = volume(b, d);
    double open = vb * s->up - (double)certain * s->inv_n;
    double closed = (double)(certain + m) * s->inv_n - va * s->down;
    double bracket = open > closed ? open : closed;
    if (bracket <= s->best) {
        note_box(s, a, b);
        return;
    }
    if (vb - va <= s->delta || level + 1 >= s->levels) {
        s->best = bracket;
        note_box(s, a, b);
        return;
    }
    double *c = a + 2 * d, *na = c + d, *nb = na + d;
    corner_box(a, b, d, vb - s->delta, c);
    memcpy(na, c, d * sizeof *na);   /* the corner box [c, b] */
    memcpy(nb, b, d * sizeof *nb);
    sub_box(s, level + 1, list, m, certain);
    for (unsigned j = 0; j < d; j++) {   /* the j-th box around it */
        if (!(c[j] > a[j]))
            continue;
        memcpy(na, c, j * sizeof *na);
        memcpy(na + j, a + j, (d - j) * sizeof *na);
        memcpy(nb, b, d * sizeof *nb);
        nb[j] = c[j];
        sub_box(s, level + 1, list, m, certain);
    }
}

int smp_star_upper(const double *x, size_t n, unsigned d, double delta, double known,
                   const struct smp_progress *progress, double *upper)
{
    if (!x || n == 0 || d == 0 || d > 255 || !upper || !(delta > 0) || n >= UINT32_MAX)
        return SMP_EINVAL;
    /* a box's j-th sub-box has a top volume smaller by about delta / d, so
     * no chain of boxes is longer than about d / delta; deeper than the
     * levels kept (stack depth), a box keeps its bracket: still >= D*. */
    struct bracket s = {.x = x, .n = n, .d = d, .inv_n = 1.0 / (double)n, .delta = delta,
                        .up = 1 + 4.0 * d * 0x1p-53, .down = 1 - 4.0 * d * 0x1p-53,
                        .best = known > 0 ? known : 0, .progress = progress};
    s.levels = (size_t)fmin(20000.0, 4.0 + (double)d / delta * 4.0);
    s.corners = malloc(s.levels * 3 * d * sizeof *s.corners);
    s.arena_cap = 4 * n + 16;
    s.arena = malloc(s.arena_cap * sizeof *s.arena);
    if (!s.corners || !s.arena) {
        free(s.corners);
        free(s.arena);
        return SMP_ENOMEM;
    }
    for (unsigned k = 0; k < d; k++) {
        s.corners[k] = 0;
        s.corners[d + k] = 1;
    }
    for (size_t i = 0; i < n; i++)
        s.arena[i] = (uint32_t)i;
    s.arena_top = n;
    box(&s, 0, 0, n, 0);
    int rc = s.nomem ? SMP_ENOMEM : s.stopped ? SMP_ERANGE : SMP_OK;
    *upper = s.best;
    free(s.corners);
    free(s.arena);
    return rc;
}

int smp_star_bounds(const double *x, size_t n, unsigned d, double delta, uint64_t iterations,
                    uint64_t seed, const struct smp_progress *progress, double *lower,
                    double *upper)
{
    if (!lower || !upper)
        return SMP_EINVAL;
    int rc = smp_star_lower(x, n, d, iterations, seed, lower);
    if (rc == SMP_OK)
        rc = smp_star_upper(x, n, d, delta, *lower, progress, upper);
    if (rc == SMP_OK && *upper < *lower)   /* only by rounding: keep the bracket */
        *upper = *lower;
    return rc;
}
