/* bestcandidate: Mitchell's best-candidate sampling (Mitchell 1991,
 * "Spectrally optimal sampling for distribution ray tracing"; PBRT 7.5):
 * for the i-th point draw k*i uniform candidates (k = -k, default 10) and
 * keep the one farthest from the points already accepted.  Distances are
 * toroidal, so the pattern tiles the plane (smp_tile_point, tile.c); --torus
 * is implied.  Every prefix is itself a best-candidate pattern: progressive.
 *
 * Drawing the k*i candidates one by one costs k N^2 / 2 nearest-point
 * queries (10^5 points: 5 10^10).  Instead the same random experiment is
 * revealed lazily, exactly, on the Voronoi diagram of the points (the dual
 * of their Delaunay triangulation on the torus, delaunay_torus.c).
 *
 * Stars.  Each Delaunay triangle T owns the star round its circumcentre c:
 * for each edge, between points a and b, with c' the circumcentre across
 * it and m the midpoint of c c' (on the Voronoi edge of a and b), the two
 * triangles (a, c, m) and (b, c, m).  The stars partition the torus, and
 * in the piece (a, c, m) the distance to the nearest point is |x - a|
 * exactly: a candidate drawn there needs no search.  A star's largest
 * distance U is at c or at an m.
 *
 * The superlevel set.  For a threshold t, B_T(t) is a union of at most
 * twelve triangles covering the piece's points farther than t from its
 * site: the piece less the convex hull of its boundary inside the disk of
 * radius t (wedge_pieces), which shrinks as t grows.  The candidates in
 * B(t), the union of the B_T(t), are Binomial(m, |B(t)|) in number and
 * uniform in it; if the best of them is farther than t it is the winner,
 * since every point outside B(t) is nearer than t.  Otherwise the next
 * band B(t') \ B(t), t' < t, is revealed the same way (a multinomial
 * revealed sequentially, Devroye 1986, Non-Uniform Random Variate
 * Generation, ch. XI), down to t' = 0, the whole torus.  The winner has
 * Mitchell's distribution whatever the thresholds; they only set the work.
 *
 * The work.  The covers' triangles of the stars with U above a threshold
 * t* are kept in a Fenwick tree of their areas, updated as triangles are
 * made and destroyed, so a candidate costs a descent and a uniform point of
 * a triangle.  t* is a bucket edge (the stars are kept in buckets by U),
 * set so that B(t*) expects about refresh_to (32) of the m candidates --
 * the count of stars above it guessed from the last setting, then checked
 * on their covers -- and set again when the points placed since have taken
 * it below refresh_at (8; then B(t*) misses the winner with probability
 * about e^-8, and the bands are rare: 4 in 10^5 points).  Near the maximum
 * the distance is spread over thousands of small blobs round the highest
 * Voronoi vertices (10^5 points: ~2500 stars for 3 candidates); the tree
 * draws from them without visiting them.  Per point: an insertion (O(1)
 * triangles on average), O(log N) per candidate, and the amortised
 * resetting.  The distribution is Mitchell's up to the rounding of the
 * circumcentres and covers.
 *
 * The first points (until the Delaunay triangulation is that of the torus,
 * every circumradius below 1/5) are drawn literally, each candidate against
 * every point.  Points are snapped to multiples of 2^-52 (the exact
 * predicates' grid; a move of at most 2^-52).  Binomials by inversion in
 * IEEE +, -, *, / and sqrt only (and the exact floor and fabs), as is the
 * geometry, so the same bits on every platform. */
#include <math.h>
#include <stdlib.h>

#include "stratified/bluenoise/best_candidate.h"
#include "stratified/bluenoise/delaunay_torus.h"
#include "stratified/bluenoise/nd_disk.h"
#include "core/hash.h"
#include "stratified/strata.h"
#include "stratified/bluenoise/whole_set.h"

enum { BC_LITERAL = 20 };        /* points drawn literally, at least */

/* The work's settings (measured best at 10^5 points, bench_strat):
 * candidates expected in B(t*) when it is set and when it is set again,
 * bands below t* before the whole torus. */
const struct smpi_bc_tuning smpi_bc_default_tuning = { 32.0, 8.0, 4, NULL };

/* ---- Exact binomials --------------------------------------------------- */

/* q^n by squaring: the same multiplications, so the same bits, everywhere. */
static double int_pow(double q, uint64_t n)
{
    double r = 1;
    for (; n; n >>= 1, q *= q)
        if (n & 1)
            r *= q;
    return r;
}

/* Binomial(n, p), p <= 1/2, by inversion of the uniform u (pmf recurrence
 * from 0): O(np) steps, for np <= 16 (q^n >= e^-23, no underflow). */
static uint64_t binomial_inversion(uint64_t n, double p, double u)
{
    double q = 1 - p, pk = int_pow(q, n), f = pk, ratio = p / q;
    uint64_t k = 0;
    while (u >= f && k < n && pk > 0) {
        pk *= ratio * (double)(int64_t)(n - k) / (double)(int64_t)(k + 1);
        k++;
        f += pk;
    }
    return k;
}

/* Binomial(n, p), any n and p: by symmetry p <= 1/2; a mean above 16 is
 * split into pieces of mean at most 16 (Bin(n, p) = X + Bin(n - X, p'),
 * X ~ Bin(n, a), p' = (p - a) / (1 - a)), so the work is O(1 + np). */
static uint64_t binomial(uint64_t n, double p, struct smpi_pcg32 *rng)
{
    if (p >= 1 || n == 0)
        return n;
    if (!(p > 0))
        return 0;
    if (p > 0.5)
        return n - binomial(n, 1 - p, rng);
    uint64_t k = 0;
    while (n * p > 16) {
        double a = 16 / (double)(int64_t)n;
        uint64_t x = binomial_inversion(n, a, smpi_pcg32_unit(rng));
        k += x;
        n -= x;
        p = (p - a) / (1 - a);
    }
    return k + binomial_inversion(n, p, smpi_pcg32_unit(rng));
}

/* ---- The superlevel set of one piece ----------------------------------- */

/* The triangles covering {x in triangle (0, a, b) : |x| > t}, into tri
 * (corners relative to the site 0); their count (0, 1 or 2).  The piece
 * less the convex hull K of its boundary within the disk |x| <= t: K lies
 * in the disk and grows with t, so the cover does hold the set and shrinks
 * as t grows.  Where the circle meets ab: the roots of |a + s (b - a)| = t,
 * the smaller one as c / q (no cancellation). */
static int wedge_pieces(const double a[2], const double b[2], double t, double tri[2][3][2])
{
    double ra2 = a[0] * a[0] + a[1] * a[1], rb2 = b[0] * b[0] + b[1] * b[1];
    if (!(ra2 > t * t) && !(rb2 > t * t))
        return 0;                /* (most pieces, near the maximum) */
    double ra = sqrt(ra2), rb = sqrt(rb2);
    if (!(ra > t) && !(rb > t))
        return 0;
    double u[2] = { b[0] - a[0], b[1] - a[1] }, uu = u[0] * u[0] + u[1] * u[1];
    double h = -(a[0] * u[0] + a[1] * u[1]), c = (ra - t) * (ra + t);
    double disc = h * h - uu * c, sq = disc > 0 ? sqrt(disc) : 0;
    double q = h >= 0 ? h + sq : h - sq;               /* the root of larger size, times uu */
    double s1 = h >= 0 ? (q != 0 ? c / q : 0) : q / uu;
    double s2 = h >= 0 ? q / uu : (q != 0 ? c / q : 0);
    double p1[2] = { a[0] * (t / ra), a[1] * (t / ra) }, p2[2] = { b[0] * (t / rb), b[1] * (t / rb) };
    double q1[2] = { a[0] + s1 * u[0], a[1] + s1 * u[1] }, q2[2] = { a[0] + s2 * u[0], a[1] + s2 * u[1] };
    int n = 0;
#define BC_TRI(P, Q, R) (tri[n][0][0] = (P)[0], tri[n][0][1] = (P)[1], tri[n][1][0] = (Q)[0], \
                         tri[n][1][1] = (Q)[1], tri[n][2][0] = (R)[0], tri[n][2][1] = (R)[1], n++)
    if (ra > t && rb > t) {
        if (disc <= 0 || !(s1 > 0 && s2 < 1)) {        /* ab stays outside the disk */
            BC_TRI(p1, a, b);
            BC_TRI(p1, b, p2);
        } else {
            BC_TRI(p1, a, q1);
            BC_TRI(p2, b, q2);
        }
    } else if (ra > t) {
        BC_TRI(p1, a, q1);
    } else {
        BC_TRI(p2, b, q2);
    }
#undef BC_TRI
    return n;
}

static double tri_area(const double t[3][2])
{
    double d = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]);
    return fabs(d) / 2;
}

/* ---- Stars ------------------------------------------------------------- */

/* Triangle T's star in T's frame: its vertices, its circumcentre, the
 * midpoints of its three Voronoi edges. */
struct bc_star {
    double p[3][2], c[2], m[3][2];
};

static void star_of(const struct smpi_dt *dt, int32_t t, struct bc_star *s)
{
    const struct smpi_dt_tri *tr = dt->t + t;
    for (int k = 0; k < 3; k++)
        smpi_dt_vertex(dt, t, k, s->p[k]);
    s->c[0] = tr->c[0];
    s->c[1] = tr->c[1];
    for (int e = 0; e < 3; e++) {
        int sh[2];
        smpi_dt_nbr_shift(dt, t, e, sh);
        const double *cn = dt->t[tr->nbr[e]].c;
        s->m[e][0] = (tr->c[0] + (cn[0] + sh[0])) / 2;
        s->m[e][1] = (tr->c[1] + (cn[1] + sh[1])) / 2;
    }
}

/* Piece j (0..5) of a star: site p (vertex (j/2 + 1 + j%2) % 3), the
 * circumcentre and edge j/2's midpoint, relative to the site. */
static const double *piece_of(const struct bc_star *s, int j, double a[2], double b[2])
{
    const double *p = s->p[(j / 2 + 1 + j % 2) % 3];
    a[0] = s->c[0] - p[0];
    a[1] = s->c[1] - p[1];
    b[0] = s->m[j / 2][0] - p[0];
    b[1] = s->m[j / 2][1] - p[1];
    return p;
}

/* The largest distance over the star: at the circumcentre or a midpoint. */
static double star_bound(const struct bc_star *s)
{
    double u = 0;
    for (int j = 0; j < 6; j++) {
        double a[2], b[2];
        piece_of(s, j, a, b);
        double a2 = a[0] * a[0] + a[1] * a[1], b2 = b[0] * b[0] + b[1] * b[1];
        u = a2 > u ? a2 : u;
        u = b2 > u ? b2 : u;
    }
    return sqrt(u);
}

/* The cover B_T(t) of the star: up to 12 triangles relative to their
 * sites, with the piece each belongs to; the total area. */
struct bc_cover {
    int n, piece[12];
    double tri[12][3][2], area[12], total;
};

static void star_cover(const struct bc_star *s, double t, struct bc_cover *cv)
{
    cv->n = 0;
    cv->total = 0;
    for (int j = 0; j < 6; j++) {
        double a[2], b[2];
        piece_of(s, j, a, b);
        int k = wedge_pieces(a, b, t, cv->tri + cv->n);
        for (int q = 0; q < k; q++, cv->n++) {
            cv->piece[cv->n] = j;
            cv->area[cv->n] = tri_area(cv->tri[cv->n]);
            cv->total += cv->area[cv->n];
        }
    }
}

/* Is x (relative to piece j's site) in the piece's cover at t? */
static int in_cover(const struct bc_star *s, int j, double t, const double x[2])
{
    double a[2], b[2], tri[2][3][2];
    piece_of(s, j, a, b);
    int k = wedge_pieces(a, b, t, tri);
    for (int q = 0; q < k; q++) {
        int neg = 0, pos = 0;
        for (int e = 0; e < 3; e++) {
            const double *u = tri[q][e], *v = tri[q][(e + 1) % 3];
            double d = (v[0] - u[0]) * (x[1] - u[1]) - (v[1] - u[1]) * (x[0] - u[0]);
            neg |= d < 0;
            pos |= d > 0;
        }
        if (!(neg && pos))
            return 1;
    }
    return 0;
}

/* A candidate: its distance, its triangle, where it is in that frame. */
struct bc_cand {
    double f;
    int32_t t;
    double x[2];
};

/* A uniform point of a triangle, by folding the unit square onto it
 * (Turk 1990, "Generating random points in triangles", Graphics Gems). */
static void tri_draw(const double tr[3][2], struct smpi_pcg32 *rng, double out[2])
{
    double r = smpi_pcg32_unit(rng), s = smpi_pcg32_unit(rng);
    if (r + s > 1) {
        r = 1 - r;
        s = 1 - s;
    }
    out[0] = tr[0][0] + r * (tr[1][0] - tr[0][0]) + s * (tr[2][0] - tr[0][0]);
    out[1] = tr[0][1] + r * (tr[1][1] - tr[0][1]) + s * (tr[2][1] - tr[0][1]);
}

/* A uniform point of the cover: a triangle by area, a point in it.  Its
 * piece in *j, its place relative to the piece's site in rel. */
static void cover_draw(const struct bc_cover *cv, struct smpi_pcg32 *rng, int *j, double rel[2])
{
    double u = smpi_pcg32_unit(rng) * cv->total;
    int q = 0;
    while (q + 1 < cv->n && u >= cv->area[q]) {
        u -= cv->area[q];
        q++;
    }
    tri_draw(cv->tri[q], rng, rel);
    *j = cv->piece[q];
}

static void keep_best(struct bc_cand *best, const struct bc_star *s, int32_t t, int j, const double rel[2])
{
    double f = sqrt(rel[0] * rel[0] + rel[1] * rel[1]);
    if (f > best->f) {
        double a[2], b[2];
        const double *p = piece_of(s, j, a, b);
        *best = (struct bc_cand){ f, t, { p[0] + rel[0], p[1] + rel[1] } };
    }
}

/* ---- The state --------------------------------------------------------- */

/* A triangle of a star's cover at t*, for the tree: its site, its
 * corners relative to the site, its star. */
struct bc_piece {
    double site[2], tri[3][2];
    int32_t t;
};

struct bc {
    struct smpi_dt dt;
    double *u;                   /* per triangle: its star's bound U */
    int32_t *slot;               /* per triangle: its first piece in the tree, or -1 */
    uint8_t *nslot;              /* ... and how many */
    int32_t *next, *prev, *head; /* buckets of triangles by U */
    uint32_t *key, nb, top;
    /* the tree: the covers' triangles of the stars with U > t*, by area */
    double thr, total, *w, *fen;
    struct bc_piece *piece;
    size_t count, cap, fen_top;
    int stale;
    /* a list of stars down the buckets, their geometry, running sums of
     * their areas (refresh, bands) */
    int32_t *list;
    struct bc_star *stars;
    double *acc;
    size_t nlist, list_cap;
    int64_t listed;
    size_t ref_n;                /* the last refresh: its stars, m |B(t*)| */
    double ref_expect;
    struct smpi_bc_tuning tune;
};

static uint32_t bucket_of(const struct bc *st, double u)
{
    double q = u * 4 * st->nb;           /* U < 1/4 */
    return q < st->nb - 1 ? (uint32_t)q : st->nb - 1;
}

static void bucket_unlink(struct bc *st, int32_t c)
{
    if (st->prev[c] >= 0)
        st->next[st->prev[c]] = st->next[c];
    else
        st->head[st->key[c]] = st->next[c];
    if (st->next[c] >= 0)
        st->prev[st->next[c]] = st->prev[c];
}

static void bucket_link(struct bc *st, int32_t c)
{
    uint32_t k = st->key[c] = bucket_of(st, st->u[c]);
    st->prev[c] = -1;
    st->next[c] = st->head[k];
    if (st->head[k] >= 0)
        st->prev[st->head[k]] = c;
    st->head[k] = c;
    st->top = k > st->top ? k : st->top;
}

/* ---- The Fenwick tree of the covers above t* --------------------------- */

static void fen_add(struct bc *st, size_t i, double d)
{
    st->total += d;
    for (i++; i <= st->cap; i += i & (~i + 1))
        st->fen[i] += d;
}

/* The slot where the running sum passes u, by descent. */
static size_t fen_find(const struct bc *st, double u)
{
    size_t pos = 0;
    for (size_t step = st->fen_top; step; step >>= 1)
        if (pos + step <= st->cap && st->fen[pos + step] <= u) {
            pos += step;
            u -= st->fen[pos];
        }
    return pos;
}

/* Triangle t's pieces leave the tree. */
static void star_untree(struct bc *st, int32_t t)
{
    for (int32_t k = st->slot[t], e = k + st->nslot[t]; k >= 0 && k < e; k++) {
        fen_add(st, (size_t)k, -st->w[k]);
        st->w[k] = 0;
        st->piece[k].t = -1;
    }
    st->slot[t] = -1;
    st->nslot[t] = 0;
}

/* Star s of triangle t, with U above t*, puts its cover's triangles in
 * the tree (at the end; the stale flag when there is no room, for the
 * next draw to reset the tree). */
static void star_tree(struct bc *st, int32_t t, const struct bc_star *s)
{
    struct bc_cover cv;
    star_cover(s, st->thr, &cv);
    if (st->count + (size_t)cv.n > st->cap) {
        st->stale = 1;
        return;
    }
    st->slot[t] = (int32_t)st->count;
    st->nslot[t] = (uint8_t)cv.n;
    for (int q = 0; q < cv.n; q++, st->count++) {
        struct bc_piece *pc = st->piece + st->count;
        double a[2], b[2];
        const double *p = piece_of(s, cv.piece[q], a, b);
        pc->site[0] = p[0];
        pc->site[1] = p[1];
        for (int v = 0; v < 3; v++)
            pc->tri[v][0] = cv.tri[q][v][0], pc->tri[v][1] = cv.tri[q][v][1];
        pc->t = t;
        st->w[st->count] = cv.area[q];
        fen_add(st, st->count, cv.area[q]);
    }
}

/* Triangle t's star has changed (or is new): its bucket, its pieces. */
static void star_update(struct bc *st, int32_t t)
{
    struct bc_star s;
    star_of(&st->dt, t, &s);
    st->u[t] = star_bound(&s);
    bucket_link(st, t);
    star_untree(st, t);
    if (st->u[t] > st->thr)
        star_tree(st, t, &s);
}

static void star_remove(struct bc *st, int32_t t)
{
    bucket_unlink(st, t);
    star_untree(st, t);
}

static int list_room(struct bc *st, size_t n)
{
    if (n <= st->list_cap)
        return 0;
    size_t cap = 2 * n;
    int32_t *l = realloc(st->list, cap * sizeof *l);
    if (l)
        st->list = l;
    double *a = realloc(st->acc, cap * sizeof *a);
    if (a)
        st->acc = a;
    struct bc_star *g = realloc(st->stars, cap * sizeof *g);
    if (g)
        st->stars = g;
    if (!l || !a || !g)
        return -1;
    st->list_cap = cap;
    return 0;
}

/* Appends to st->list the stars of the buckets from st->top down to q
 * (st->listed, the bucket reached), their geometry to st->stars.  0, or -1
 * (memory). */
static int list_down_to(struct bc *st, uint32_t q)
{
    for (; st->listed >= (int64_t)q; st->listed--)
        for (int32_t c = st->head[st->listed]; c >= 0; c = st->next[c]) {
            if (list_room(st, st->nlist + 1))
                return -1;
            st->list[st->nlist] = c;
            star_of(&st->dt, c, st->stars + st->nlist);
            st->nlist++;
        }
    return 0;
}

static void list_reset(struct bc *st)
{
    while (st->top > 0 && st->head[st->top] < 0)
        st->top--;
    st->listed = st->top;
    st->nlist = 0;
}

/* The listed stars of bucket q and above (a prefix of the list, which
 * goes down the buckets): their count, their areas at t summed into
 * st->acc, the total. */
static double listed_areas(struct bc *st, uint32_t q, double t, size_t *n)
{
    double sum = 0;
    size_t i = 0;
    for (; i < st->nlist && st->key[st->list[i]] >= q; i++) {
        struct bc_cover cv;
        cv.total = 0;
        if (st->u[st->list[i]] > t)
            star_cover(st->stars + i, t, &cv);
        st->acc[i] = sum += cv.total;
    }
    *n = i;
    return sum;
}

/* The stars with U > t listed, their areas at t summed: the count, or -1. */
static long stars_above(struct bc *st, double t)
{
    uint32_t q = bucket_of(st, t);
    size_t n;
    list_reset(st);
    if (list_down_to(st, q))
        return -1;
    listed_areas(st, q, t, &n);
    return (long)n;
}

/* The bucket below the top `want` stars (0 when fewer). */
static uint32_t bucket_below(const struct bc *st, size_t want)
{
    uint32_t q = st->top;
    size_t seen = 0;
    for (; q > 0 && seen < want; q--)
        for (int32_t c = st->head[q]; c >= 0; c = st->next[c])
            seen++;
    return q;
}

/* m |B(t)|, t the lower edge of bucket q: the candidates B(t) expects.
 * The stars are listed down to q on the way; -1 out of memory. */
static double expected_at(struct bc *st, uint32_t q, uint64_t m, size_t *n)
{
    if (list_down_to(st, q))
        return -1;
    double t = (double)q / (4.0 * st->nb);
    return (double)m * listed_areas(st, q, t, n);
}

/* A new t*: a bucket edge where B(t*) expects about refresh_to of m
 * candidates, and the tree rebuilt on its stars' covers.  The count of
 * stars above it is guessed from the last refresh (the area grows faster
 * than the count: by its square root), cut by 1.5 while B(t*) expects more
 * than 2 refresh_to, then raised by 1.25 while it expects fewer than half. */
static int refresh(struct bc *st, uint64_t m)
{
    for (size_t k = 0; k < st->count; k++)
        if (st->piece[k].t >= 0) {
            st->slot[st->piece[k].t] = -1;
            st->nslot[st->piece[k].t] = 0;
        }
    list_reset(st);
    double want = 64, e;
    if (st->ref_n > 0 && st->ref_expect > 0)
        want = (double)st->ref_n * sqrt(st->tune.refresh_to / st->ref_expect);
    want = want < 1 ? 1 : want;
    size_t n = 0;
    uint32_t q;
    for (int down = 1;; want = down ? want / 1.5 : want * 1.25) {
        q = bucket_below(st, (size_t)want);
        if ((e = expected_at(st, q, m, &n)) < 0)
            return -1;
        if (down && e > 2 * st->tune.refresh_to && want >= 2)
            continue;            /* far too many: fewer stars */
        down = 0;
        if (q == 0 || e >= st->tune.refresh_to / 2)
            break;
    }
    st->ref_n = n;
    st->ref_expect = e;
    size_t cap = 24 * n + 256;    /* room for the pieces of 2n stars */
    if (cap > st->cap) {
        double *w = realloc(st->w, cap * sizeof *w), *f = realloc(st->fen, (cap + 1) * sizeof *f);
        struct bc_piece *pc = realloc(st->piece, cap * sizeof *pc);
        st->w = w ? w : st->w;
        st->fen = f ? f : st->fen;
        st->piece = pc ? pc : st->piece;
        if (!w || !f || !pc)
            return -1;
        st->cap = cap;
    }
    for (st->fen_top = 1; 2 * st->fen_top <= st->cap; st->fen_top *= 2) {
    }
    st->thr = (double)q / (4.0 * st->nb);
    st->count = 0;
    st->total = 0;
    for (size_t i = 0; i <= st->cap; i++)
        st->fen[i] = 0;
    st->stale = 0;
    for (size_t i = 0; i < n; i++)
        if (st->u[st->list[i]] > st->thr)
            star_tree(st, st->list[i], st->stars + i);
    return 0;
}

/* ---- One point --------------------------------------------------------- */

/* A candidate uniform in B(t*): a star by the tree, a point of its cover. */
static void draw_from_tree(struct bc *st, struct smpi_pcg32 *rng, struct bc_cand *best)
{
    for (;;) {
        size_t k = fen_find(st, smpi_pcg32_unit(rng) * st->total);
        if (k >= st->count || !(st->w[k] > 0))
            continue;            /* rounding of the sums: draw again */
        const struct bc_piece *pc = st->piece + k;
        double rel[2];
        tri_draw(pc->tri, rng, rel);
        double f = sqrt(rel[0] * rel[0] + rel[1] * rel[1]);
        if (f > best->f)
            *best = (struct bc_cand){ f, pc->t, { pc->site[0] + rel[0], pc->site[1] + rel[1] } };
        return;
    }
}

/* One candidate uniform in B(next) \ B(t), from the n listed stars (their
 * areas at next summed in st->acc, the last `area`): a star by area, a
 * point of its cover at next, drawn again while it lies in the cover at t
 * (revealed in an earlier band). */
static void band_candidate(struct bc *st, size_t n, double area, double t, double next,
                           struct smpi_pcg32 *rng, struct bc_cand *best)
{
    for (;;) {
        double u = smpi_pcg32_unit(rng) * area;
        size_t lo = 0, hi = n - 1;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (st->acc[mid] <= u)
                lo = mid + 1;
            else
                hi = mid;
        }
        const struct bc_star *s = st->stars + lo;
        struct bc_cover cv;
        star_cover(s, next, &cv);
        if (!(cv.total > 0))
            continue;
        int j;
        double rel[2];
        cover_draw(&cv, rng, &j, rel);
        if (!in_cover(s, j, t, rel)) {
            keep_best(best, s, st->list[lo], j, rel);
            return;
        }
    }
}

/* The bands below t*: B(t') \ B(t), t' = t (1 - 3% 2^j), then the whole
 * torus, until the best is beyond a band's threshold. */
static int draw_bands(struct bc *st, uint64_t rem, struct smpi_pcg32 *rng, struct bc_cand *best)
{
    double t = st->thr;
    for (int band = 0; rem > 0 && t > 0 && !(best->f > t); band++) {
        double next = band < st->tune.bands ? t * (1 - 0.03 * (double)(1 << band)) : 0;
        long n = stars_above(st, next);
        if (n < 0)
            return -1;
        double have = 0;             /* |B(t)|: revealed already */
        for (long i = 0; i < n; i++) {
            struct bc_cover cv;
            star_cover(st->stars + i, t, &cv);
            have += cv.total;
        }
        double area = n ? st->acc[n - 1] : 0;
        if (st->tune.bands_seen)
            ++*st->tune.bands_seen;
        double p = next == 0 ? 1 : (area - have) / (1 - have);
        uint64_t cnt = area > 0 ? binomial(rem, p, rng) : 0;
        rem -= cnt;
        for (uint64_t c = 0; c < cnt; c++)
            band_candidate(st, (size_t)n, area, t, next, rng, best);
        t = next;
    }
    return 0;
}

/* The best of m candidates, exactly distributed as Mitchell's. */
static int bc_select(struct bc *st, uint64_t m, struct smpi_pcg32 *rng, struct bc_cand *best)
{
    if (st->stale || (double)m * st->total < st->tune.refresh_at)
        if (refresh(st, m))
            return -1;
    *best = (struct bc_cand){ -1, -1, { 0, 0 } };
    uint64_t c = binomial(m, st->total, rng);
    for (uint64_t k = 0; k < c; k++)
        draw_from_tree(st, rng, best);
    if (best->f > st->thr)
        return 0;
    return draw_bands(st, m - c, rng, best);
}

/* Snapped to the predicates' grid, multiples of 2^-52 in [0,1). */
static double snap_unit(double v)
{
    v -= floor(v);
    v = v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    return floor(v * 0x1p52) * 0x1p-52;
}

/* The toroidal distance along one axis, |a - b| wrapped into [0, 1/2]. */
static inline double wrap_abs(double a, double b)
{
    double d = fabs(a - b), e = 1 - d;
    return e < d ? e : d;
}

/* Point i drawn literally: k i candidates, each against every point. */
static void literal_point(double *xy, uint64_t i, uint64_t k, struct smpi_pcg32 *rng)
{
    double best = -1, bx = 0, by = 0;
    for (uint64_t c = 0; c < (i ? k * i : 1); c++) {
        double x = smpi_pcg32_unit(rng), y = smpi_pcg32_unit(rng), d2 = 4;
        for (uint64_t j = 0; j < i; j++) {
            double dx = wrap_abs(xy[2 * j], x), dy = wrap_abs(xy[2 * j + 1], y);
            double e2 = dx * dx + dy * dy;
            d2 = e2 < d2 ? e2 : d2;
        }
        if (d2 > best) {
            best = d2;
            bx = x;
            by = y;
        }
    }
    xy[2 * i] = snap_unit(bx);
    xy[2 * i + 1] = snap_unit(by);
}

static void bc_free(struct bc *st)
{
    smpi_dt_free(&st->dt);
    free(st->u); free(st->slot); free(st->nslot); free(st->next); free(st->prev);
    free(st->head); free(st->key); free(st->w); free(st->fen); free(st->piece); free(st->list);
    free(st->acc); free(st->stars);
}

/* The stars of a fresh triangulation of max_points points at most. */
static int bc_start(struct bc *st, uint64_t max_points)
{
    size_t tris = st->dt.cap;
    st->u = malloc(tris * sizeof *st->u);
    st->slot = malloc(tris * sizeof *st->slot);
    st->nslot = calloc(tris, sizeof *st->nslot);
    st->next = malloc(tris * sizeof *st->next);
    st->prev = malloc(tris * sizeof *st->prev);
    st->key = malloc(tris * sizeof *st->key);
    for (st->nb = 1024; st->nb < (1u << 22) && (double)st->nb < 1024 * sqrt((double)max_points);)
        st->nb *= 2;
    st->head = malloc(st->nb * sizeof *st->head);
    if (!st->u || !st->slot || !st->nslot || !st->next || !st->prev || !st->key || !st->head)
        return -1;
    for (uint32_t q = 0; q < st->nb; q++)
        st->head[q] = -1;
    st->thr = 1;                     /* above every star: the tree is empty */
    for (size_t t = 0; t < st->dt.count; t++) {
        st->slot[t] = -1;
        star_update(st, (int32_t)t);
    }
    st->stale = 1;
    return 0;
}

/* Point i placed: the triangulation and the stars it changed. */
static int bc_insert(struct bc *st, int32_t i, int32_t near)
{
    if (smpi_dt_insert(&st->dt, i, near))
        return -1;
    const struct smpi_dt *dt = &st->dt;
    for (size_t k = 0; k < dt->nkilled; k++)
        star_remove(st, dt->killed[k]);
    for (size_t k = 0; k < dt->ncreated; k++) {
        int32_t t = dt->created[k];
        if (k >= dt->nkilled) {
            st->slot[t] = -1;        /* a new id */
            st->nslot[t] = 0;
        }
        star_update(st, t);
    }
    for (size_t k = 0; k < dt->nouter; k++) {
        bucket_unlink(st, dt->outer[k]);
        star_update(st, dt->outer[k]);
    }
    return 0;
}

int smpi_best_candidate(uint64_t n, uint64_t k, uint64_t seed, const struct smpi_bc_tuning *tune,
                       double *xy)
{
    struct bc st = { 0 };
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, seed, 0x62657374u);
    st.tune = *tune;
    int rc = SMP_OK, built = 0;
    for (uint64_t i = 0, literal = BC_LITERAL; i < n && rc == SMP_OK; i++) {
        if (!built && i == literal) {
            int b = smpi_dt_build(&st.dt, xy, i, n);
            built = b == 0;
            if (b < 0 || (built && bc_start(&st, n)))
                rc = SMP_ENOMEM;
            literal *= 2;                /* not yet dense: later */
        }
        if (!built) {
            literal_point(xy, i, k, &rng);
            continue;
        }
        struct bc_cand b;
        if (rc != SMP_OK || bc_select(&st, k * i, &rng, &b)) {
            rc = SMP_ENOMEM;
            break;
        }
        xy[2 * i] = snap_unit(b.x[0]);
        xy[2 * i + 1] = snap_unit(b.x[1]);
        if (bc_insert(&st, (int32_t)i, b.t))
            rc = SMP_ENOMEM;
    }
    if (built)
        bc_free(&st);
    return rc;
}

static int bc_init(smp_sampler *s)
{
    uint64_t n = s->params.n, k = s->params.candidates ? s->params.candidates : 10;
    unsigned d = s->params.dims;
    if (d == 1 || d > SMPI_ND_MAX_DIMS)
        return SMP_EINVAL;
    double *xy = malloc(d * n * sizeof *xy);
    int rc = !xy ? SMP_ENOMEM
           : d == 2 ? smpi_best_candidate(n, k, s->params.seed, &smpi_bc_default_tuning, xy)
                    : smpi_nd_best_candidate(d, n, k, s->params.seed, xy);
    if (rc != SMP_OK) {
        free(xy);
        return rc;
    }
    s->state = xy;
    return SMP_OK;
}

const struct smp_family smp_family_bestcandidate = {
    .info = { "bestcandidate", NULL, "Mitchell's best candidate, k*i candidates, toroidal (tiles)",
              SMP_KIND_WHOLE_SET, SMPI_ND_MAX_DIMS, 1, 1, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 24 },
    .init = bc_init,
    .value = whole_set_value,
};
