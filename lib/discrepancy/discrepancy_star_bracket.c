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
 * Thiemard's cover, built depth first (on an explicit stack): a box [a, b] whose gap vol(b) -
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

struct frame {
    size_t list, m, certain;   /* the box's undecided points and its count below a */
    double bracket;            /* its bracket: no sub-box has a larger one */
    unsigned next;             /* the next sub-box: 0 the corner box, 1 + j the j-th */
};

struct bracket {
    const double *x;
    size_t n;
    unsigned d;
    double inv_n, delta, up, down;
    double best;              /* the largest bracket of a finished box, or known */
    uint32_t *arena;          /* stacked lists of the undecided points */
    size_t arena_cap, arena_top;
    double *corners;          /* per level: a, b, c (3d doubles), grown on demand */
    size_t corner_levels;     /* the levels corners has room for */
    size_t levels;            /* the deepest level a box is split at, plus one */
    struct frame *stack;      /* the boxes being split, one a level (heap, grown) */
    size_t stack_cap, depth;
    uint64_t work;            /* coordinates compared since the last report */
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

/* Grows *p (elements of size sz, *cap of them) to hold at least need. */
static int grow(struct bracket *s, void **p, size_t *cap, size_t need, size_t sz)
{
    if (need <= *cap)
        return 1;
    size_t c = 2 * need;
    void *q = c <= SIZE_MAX / sz ? realloc(*p, c * sz) : NULL;
    if (!q) {
        s->nomem = 1;
        return 0;
    }
    *p = q;
    *cap = c;
    return 1;
}

/* Asks progress whether to go on, about every 2^18 coordinates compared
 * (a fraction of a millisecond): the work a box costs is set by n and d,
 * so counting boxes alone would leave long gaps on large sets. */
static void poll(struct bracket *s, uint64_t work)
{
    s->work += work;
    if (s->work < (1u << 18))
        return;
    s->work = 0;
    if (s->progress && s->progress->report &&
        s->progress->report(s->progress->ctx, fmin(s->done, 1.0)))
        s->stopped = 1;
}

/* A finished or skipped box: the cover is a partition of the cube, so the
 * volume of these is the fraction done. */
static void note_box(struct bracket *s, const double *a, const double *b)
{
    double v = 1;
    for (unsigned k = 0; k < s->d; k++)
        v *= b[k] - a[k];
    s->done += v;
}

/* The box [a, b] at `level` (A([0,a)) = certain, A([0,b]) = certain + m,
 * its m undecided points at arena[list]): finished, skipped, or split,
 * that is its corner c computed and the box pushed.  Returns 1 if pushed. */
static int open_box(struct bracket *s, size_t level, size_t list, size_t m, size_t certain)
{
    unsigned d = s->d;
    double *a = s->corners + level * 3 * d, *b = a + d;
    double va = volume(a, d), vb = volume(b, d);
    double open = vb * s->up - (double)certain * s->inv_n;
    double closed = (double)(certain + m) * s->inv_n - va * s->down;
    double bracket = open > closed ? open : closed;
    poll(s, 2 * (uint64_t)d);
    if (bracket <= s->best) {
        note_box(s, a, b);
        return 0;
    }
    if (vb - va <= s->delta || level + 1 >= s->levels) {
        s->best = bracket;
        note_box(s, a, b);
        return 0;
    }
    /* room for this level's c and the next level's a, b */
    if (!grow(s, (void **)&s->corners, &s->corner_levels, level + 2, 3 * (size_t)d * sizeof(double)) ||
        !grow(s, (void **)&s->stack, &s->stack_cap, s->depth + 1, sizeof *s->stack))
        return 0;
    a = s->corners + level * 3 * d;
    b = a + d;
    corner_box(a, b, d, vb - s->delta, a + 2 * d);
    poll(s, (uint64_t)d * d);
    s->stack[s->depth++] = (struct frame){list, m, certain, bracket, 0};
    return 1;
}

/* Filters the parent's undecided points (list, m) for the box a..b of
 * `level`: certain ones (x < a) join the count, impossible ones (x > b
 * somewhere) go; then opens the box.  Returns 1 if it was pushed. */
static int sub_box(struct bracket *s, size_t level, size_t list, size_t m, size_t certain)
{
    const double *a = s->corners + level * 3 * s->d, *b = a + s->d;
    if (!grow(s, (void **)&s->arena, &s->arena_cap, s->arena_top + m, sizeof *s->arena))
        return 0;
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
    poll(s, (uint64_t)m * s->d);
    s->arena_top += cm;
    if (open_box(s, level, mine, cm, certain))
        return 1;
    s->arena_top = mine;
    return 0;
}

/* The cover, depth first, on an explicit stack (a recursion would be as
 * deep as the longest chain of boxes, some d / delta: 30000 levels at d =
 * 60, delta = 1/512, past any thread's stack).  The stack holds the boxes
 * being split, the top one the deepest; each frame's next sub-box is built
 * into the next level's a, b. */
static void cover(struct bracket *s)
{
    unsigned d = s->d;
    if (!open_box(s, 0, 0, s->n, 0))
        return;
    while (s->depth > 0 && !s->stopped && !s->nomem) {
        struct frame *f = &s->stack[s->depth - 1];
        size_t level = s->depth - 1;
        const double *a = s->corners + level * 3 * d, *b = a + d, *c = b + d;
        double *na = s->corners + (level + 1) * 3 * d, *nb = na + d;
        unsigned j = f->next;
        if (j > 0)   /* the j-th box around the corner box, skipping empty ones */
            while (j - 1 < d && !(c[j - 1] > a[j - 1]))
                j++;
        if (j > d) {   /* every sub-box done: its list goes with it */
            s->arena_top = f->list;
            s->depth--;
            continue;
        }
        f->next = j + 1;
        if (j == 0) {   /* the corner box [c, b] */
            memcpy(na, c, d * sizeof *na);
            memcpy(nb, b, d * sizeof *nb);
        } else {
            unsigned k = j - 1;
            memcpy(na, c, k * sizeof *na);
            memcpy(na + k, a + k, (d - k) * sizeof *na);
            memcpy(nb, b, d * sizeof *nb);
            nb[k] = c[k];
        }
        sub_box(s, level + 1, f->list, f->m, f->certain);   /* may move s->stack */
    }
}

int smp_star_upper(const double *x, size_t n, unsigned d, double delta, double known,
                   const struct smp_progress *progress, double *upper)
{
    if (!x || n == 0 || d == 0 || d > 255 || !upper || !(delta > 0) || n >= UINT32_MAX)
        return SMP_EINVAL;
    /* a box's j-th sub-box has a top volume smaller by about delta / d, so
     * no chain of boxes is longer than about d / delta; deeper than the
     * levels kept (memory), a box keeps its bracket: still >= D*. */
    struct bracket s = {.x = x, .n = n, .d = d, .inv_n = 1.0 / (double)n, .delta = delta,
                        .up = 1 + 4.0 * d * 0x1p-53, .down = 1 - 4.0 * d * 0x1p-53,
                        .best = known > 0 ? known : 0, .progress = progress};
    s.levels = (size_t)fmin(20000.0, 4.0 + (double)d / delta * 4.0);
    s.corner_levels = s.levels < 64 ? s.levels : 64;
    s.corners = malloc(s.corner_levels * 3 * d * sizeof *s.corners);
    s.arena_cap = 4 * n + 16;
    s.arena = malloc(s.arena_cap * sizeof *s.arena);
    s.stack_cap = 64;
    s.stack = malloc(s.stack_cap * sizeof *s.stack);
    if (!s.corners || !s.arena || !s.stack) {
        free(s.corners);
        free(s.arena);
        free(s.stack);
        return SMP_ENOMEM;
    }
    for (unsigned k = 0; k < d; k++) {
        s.corners[k] = 0;
        s.corners[d + k] = 1;
    }
    for (size_t i = 0; i < n; i++)
        s.arena[i] = (uint32_t)i;
    s.arena_top = n;
    cover(&s);
    int rc = s.nomem ? SMP_ENOMEM : s.stopped ? SMP_ERANGE : SMP_OK;
    /* Stopped part way, every point of the cube not yet covered lies in a
     * sub-box still to come of a box on the stack, whose bracket bounds
     * it: the largest of those and best is an upper bound (without the
     * delta guarantee).  Out of memory: only the trivial 1. */
    double up = s.best;
    for (size_t i = 0; i < s.depth; i++)
        up = fmax(up, s.stack[i].bracket);
    *upper = s.nomem ? 1.0 : fmin(up, 1.0);   /* D* <= 1 always */
    free(s.corners);
    free(s.arena);
    free(s.stack);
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
