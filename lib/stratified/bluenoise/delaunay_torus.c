/* The Delaunay triangulation of points on the unit torus (delaunay_torus.h).
 *
 * Insertion is Bowyer-Watson: locate the new point by a visibility walk
 * (it terminates in a Delaunay triangulation: Devillers, Pion, Teillaud
 * 2002, "Walking in a triangulation"), grow the cavity of triangles whose
 * open circumdisk holds it from the triangle found (the cavity is connected
 * and star-shaped from the point), and fan it.  On the torus a triangle's
 * frame can differ from its neighbour's by a whole translation; the cavity
 * is unrolled into the first triangle's frame as it grows.
 *
 * The first triangulation (smpi_dt_build) is planar scaffolding: the points'
 * 3 x 3 copies, inside a square of four far corners, triangulated by the
 * same insertion; the triangles having their least-indexed vertex in the
 * middle copy are, once every circle is small, exactly the torus's. */
#include <stdlib.h>

#include "stratified/bluenoise/delaunay_torus.h"
#include "stratified/bluenoise/exact_predicates.h"

struct smpi_dt_edge {
    int32_t a, b, nbr;   /* endpoints (counterclockwise round the cavity), outside */
    int oa[2], ob[2];    /* their offsets in the cavity's frame */
    uint8_t nbr_e;
};

static void circumcentre(struct smpi_dt *dt, int32_t t)
{
    double p[3][2];
    for (int k = 0; k < 3; k++)
        smpi_dt_vertex(dt, t, k, p[k]);
    /* relative to vertex 0 (differences of grid points are exact) */
    double ax = p[1][0] - p[0][0], ay = p[1][1] - p[0][1];
    double bx = p[2][0] - p[0][0], by = p[2][1] - p[0][1];
    double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, d = 2 * (ax * by - ay * bx);
    double ux = (by * a2 - ay * b2) / d, uy = (ax * b2 - bx * a2) / d;
    dt->t[t].c[0] = p[0][0] + ux;
    dt->t[t].c[1] = p[0][1] + uy;
    dt->t[t].r2 = ux * ux + uy * uy;
}

/* The copy of x nearest to (in each axis within 1/2 of) the point o. */
static void image_near(const double *x, const double *o, double img[2])
{
    for (int a = 0; a < 2; a++) {
        double d = x[a] - o[a];
        img[a] = d > 0.5 ? x[a] - 1 : d < -0.5 ? x[a] + 1 : x[a];
    }
}

/* The triangle holding x (in its closure), by a visibility walk from
 * start; xt gets x in that triangle's frame.  -1 if the walk leaves the
 * (planar) hull or does not end. */
static int32_t locate(const struct smpi_dt *dt, const double *x, int32_t t, double xt[2])
{
    double o[2];
    smpi_dt_vertex(dt, t, 0, o);
    if (dt->periodic)
        image_near(x, o, xt);
    else
        xt[0] = x[0], xt[1] = x[1];
    for (size_t steps = 0; steps <= dt->count + 8; steps++) {
        int e = 0;
        for (; e < 3; e++) {
            double a[2], b[2];
            smpi_dt_vertex(dt, t, (e + 1) % 3, a);
            smpi_dt_vertex(dt, t, (e + 2) % 3, b);
            if (smpi_orient2d_sign(a, b, xt) < 0)
                break;
        }
        if (e == 3)
            return t;
        if (dt->t[t].nbr[e] < 0)
            return -1;
        int s[2];
        smpi_dt_nbr_shift(dt, t, e, s);
        xt[0] -= s[0];
        xt[1] -= s[1];
        t = dt->t[t].nbr[e];
    }
    return -1;
}

static int scratch_room(struct smpi_dt *dt, size_t killed)
{
    size_t need = 3 * killed + 6;
    if (need <= dt->scratch_cap)
        return 0;
    size_t cap = 2 * need;
    int32_t *k = realloc(dt->killed, cap * sizeof *k);
    if (k)
        dt->killed = k;
    int32_t *c = realloc(dt->created, cap * sizeof *c);
    if (c)
        dt->created = c;
    int32_t *o = realloc(dt->outer, cap * sizeof *o);
    if (o)
        dt->outer = o;
    int32_t (*s)[2] = realloc(dt->shift, cap * sizeof *s);
    if (s)
        dt->shift = s;
    struct smpi_dt_edge *e = realloc(dt->edges, cap * sizeof *e);
    if (e)
        dt->edges = e;
    if (!k || !c || !o || !s || !e)
        return -1;
    dt->scratch_cap = cap;
    return 0;
}

/* A point's rank in the tie-break below, smaller first: on the torus its
 * index; in the scaffolding the torus index first, then the copy, the far
 * corners last, so that every copy of the plane ranks its points alike. */
static size_t tie_rank(const struct smpi_dt *dt, int32_t u)
{
    if (dt->periodic)
        return (size_t)u;
    if (u < 4)
        return SIZE_MAX - 4 + (size_t)u;
    size_t q = (size_t)u - 4;
    return q % dt->tori_n * 9 + q / dt->tori_n;
}

/* Does triangle t, translated by s, hold point x (index p) strictly inside
 * its circle?  Four cocircular points are told apart by a symbolic
 * perturbation: point i given the weight eps^rank(i) (a regular
 * triangulation with infinitesimal weights; Edelsbrunner and Muecke 1990,
 * "Simulation of simplicity").  On the lifted paraboloid the weight lowers
 * the point; x is inside when it lies below the plane through the lifted
 * a, b, c, and that plane at x moves by lambda_i(x) times vertex i's
 * weight, lambda the barycentric coordinates.  So with the test exactly 0
 * the largest weight decides: x's own says inside, vertex i's says inside
 * when lambda_i(x) < 0 (never 0: four distinct points on one circle have
 * no three collinear).  The ranks depend on the torus index only, so a
 * lattice's square cells are split the same way in every copy, and the
 * triangulation does not depend on the order of insertion. */
static int in_circle(const struct smpi_dt *dt, int32_t t, const int32_t s[2], const double *x,
                     int32_t p)
{
    double q[3][2];
    for (int k = 0; k < 3; k++) {
        smpi_dt_vertex(dt, t, k, q[k]);
        q[k][0] += s[0];
        q[k][1] += s[1];
    }
    int sign = smpi_incircle_sign(q[0], q[1], q[2], x);
    if (sign)
        return sign > 0;
    size_t best = tie_rank(dt, p);
    int who = -1;
    for (int k = 0; k < 3; k++) {
        size_t r = tie_rank(dt, dt->t[t].v[k]);
        if (r < best)
            best = r, who = k;
    }
    if (who < 0)
        return 1;
    /* lambda_who(x) has the sign of orient(x, next, next-next) */
    return smpi_orient2d_sign(x, q[(who + 1) % 3], q[(who + 2) % 3]) < 0;
}

/* The cavity of x from triangle t0 (whose frame is the cavity's) into
 * dt->killed, its boundary into dt->edges; the count of edges, -1 out of
 * memory. */
static long cavity(struct smpi_dt *dt, int32_t t0, const double *x, int32_t p)
{
    uint32_t in = 2 * ++dt->stamp + 1, out = in - 1;
    size_t ne = 0;
    dt->nkilled = 0;
    if (scratch_room(dt, 1))
        return -1;
    dt->killed[dt->nkilled] = t0;
    dt->shift[dt->nkilled][0] = dt->shift[dt->nkilled][1] = 0;
    dt->nkilled++;
    dt->mark[t0] = in;
    for (size_t i = 0; i < dt->nkilled; i++) {
        int32_t t = dt->killed[i], st[2] = { dt->shift[i][0], dt->shift[i][1] };
        for (int e = 0; e < 3; e++) {
            int32_t n = dt->t[t].nbr[e];
            if (n >= 0 && dt->mark[n] == in)
                continue;
            if (n >= 0 && dt->mark[n] != out) {
                int s[2];
                smpi_dt_nbr_shift(dt, t, e, s);
                int32_t sn[2] = { st[0] + s[0], st[1] + s[1] };
                if (in_circle(dt, n, sn, x, p)) {
                    if (scratch_room(dt, dt->nkilled + 1))
                        return -1;
                    dt->mark[n] = in;
                    dt->killed[dt->nkilled] = n;
                    dt->shift[dt->nkilled][0] = sn[0];
                    dt->shift[dt->nkilled][1] = sn[1];
                    dt->nkilled++;
                    continue;
                }
                dt->mark[n] = out;
            }
            const struct smpi_dt_tri *tr = dt->t + t;
            int ka = (e + 1) % 3, kb = (e + 2) % 3;
            dt->edges[ne++] = (struct smpi_dt_edge){
                tr->v[ka], tr->v[kb], n,
                { tr->off[ka][0] + st[0], tr->off[ka][1] + st[1] },
                { tr->off[kb][0] + st[0], tr->off[kb][1] + st[1] }, tr->nbr_e[e] };
        }
    }
    return (long)ne;
}

/* The fan of p over the cavity's ne boundary edges; xo is p's offset in
 * the cavity's frame. */
static void fan(struct smpi_dt *dt, int32_t p, const int xo[2], size_t ne)
{
    dt->ncreated = dt->nouter = 0;
    for (size_t i = 0; i < ne; i++)
        dt->created[dt->ncreated++] = i < dt->nkilled ? dt->killed[i] : (int32_t)dt->count++;
    for (size_t i = 0; i < ne; i++) {
        const struct smpi_dt_edge *ed = dt->edges + i;
        int32_t id = dt->created[i];
        struct smpi_dt_tri *tr = dt->t + id;
        *tr = (struct smpi_dt_tri){ { p, ed->a, ed->b }, { ed->nbr, -1, -1 }, { ed->nbr_e, 0, 0 },
                                   { { 0, 0 },
                                     { (int8_t)(ed->oa[0] - xo[0]), (int8_t)(ed->oa[1] - xo[1]) },
                                     { (int8_t)(ed->ob[0] - xo[0]), (int8_t)(ed->ob[1] - xo[1]) } },
                                   { 0, 0 }, 0 };
        if (ed->nbr >= 0) {
            dt->t[ed->nbr].nbr[ed->nbr_e] = id;
            dt->t[ed->nbr].nbr_e[ed->nbr_e] = 0;
            size_t o = 0;        /* once, if it borders the cavity twice */
            while (o < dt->nouter && dt->outer[o] != ed->nbr)
                o++;
            if (o == dt->nouter)
                dt->outer[dt->nouter++] = ed->nbr;
        }
    }
    for (size_t i = 0; i < ne; i++) {
        const struct smpi_dt_edge *ed = dt->edges + i;
        int32_t id = dt->created[i];
        struct smpi_dt_tri *tr = dt->t + id;
        /* the new triangle starting where this one ends shares (p, b) */
        for (size_t k = 0; k < ne; k++)
            if (dt->edges[k].a == ed->b && dt->edges[k].oa[0] == ed->ob[0] &&
                dt->edges[k].oa[1] == ed->ob[1]) {
                tr->nbr[1] = dt->created[k];
                tr->nbr_e[1] = 2;
                dt->t[dt->created[k]].nbr[2] = id;
                dt->t[dt->created[k]].nbr_e[2] = 1;
                break;
            }
    }
    for (size_t i = 0; i < ne; i++)
        circumcentre(dt, dt->created[i]);
}

int smpi_dt_insert(struct smpi_dt *dt, int32_t p, int32_t start)
{
    const double *x = dt->xy + 2 * p;
    double xt[2];
    int32_t t0 = locate(dt, x, start, xt);
    if (t0 < 0)
        return -1;
    long ne = cavity(dt, t0, xt, p);
    if (ne < 0 || dt->count + (size_t)ne - dt->nkilled > dt->cap)
        return -1;
    int xo[2] = { (int)(xt[0] - x[0]), (int)(xt[1] - x[1]) };
    fan(dt, p, xo, (size_t)ne);
    return 0;
}

void smpi_dt_free(struct smpi_dt *dt)
{
    free(dt->t);
    free(dt->mark);
    free(dt->killed);
    free(dt->created);
    free(dt->outer);
    free(dt->shift);
    free(dt->edges);
    *dt = (struct smpi_dt){ 0 };
}

static int dt_alloc(struct smpi_dt *dt, const double *xy, size_t cap, int periodic)
{
    *dt = (struct smpi_dt){ 0 };
    dt->xy = xy;
    dt->periodic = periodic;
    dt->cap = cap;
    dt->t = malloc(cap * sizeof *dt->t);
    dt->mark = calloc(cap, sizeof *dt->mark);
    return dt->t && dt->mark && scratch_room(dt, 16) == 0 ? 0 : -1;
}

/* ---- The first triangulation ------------------------------------------ */

/* The planar triangulation of the n points' 3 x 3 copies (copy c at
 * offset (c % 3 - 1, c / 3 - 1), point 4 + c n + i) inside the square of
 * corners -2 and 3 (points 0..3); pts gets the coordinates. */
static int scaffold(struct smpi_dt *pl, const double *xy, size_t n, double *pts)
{
    static const double corner[4][2] = { { -2, -2 }, { 3, -2 }, { 3, 3 }, { -2, 3 } };
    size_t np = 9 * n + 4;
    for (int k = 0; k < 4; k++)
        pts[2 * k] = corner[k][0], pts[2 * k + 1] = corner[k][1];
    for (size_t c = 0; c < 9; c++)
        for (size_t i = 0; i < n; i++) {
            pts[2 * (4 + c * n + i)] = xy[2 * i] + (double)((int)(c % 3) - 1);
            pts[2 * (4 + c * n + i) + 1] = xy[2 * i + 1] + (double)((int)(c / 3) - 1);
        }
    if (dt_alloc(pl, pts, 2 * np + 8, 0))
        return -1;
    pl->tori_n = n;
    pl->t[0] = (struct smpi_dt_tri){ { 0, 1, 2 }, { -1, 1, -1 }, { 0, 2, 0 }, { { 0 } }, { 0, 0 }, 0 };
    pl->t[1] = (struct smpi_dt_tri){ { 0, 2, 3 }, { -1, -1, 0 }, { 0, 0, 1 }, { { 0 } }, { 0, 0 }, 0 };
    pl->count = 2;
    circumcentre(pl, 0);
    circumcentre(pl, 1);
    int32_t last = 0;
    for (size_t c = 0; c < 9; c++)            /* the middle copy first */
        for (size_t i = 0; i < n; i++) {
            size_t copy = (c + 4) % 9;
            if (smpi_dt_insert(pl, (int32_t)(4 + copy * n + i), last))
                return -1;
            last = pl->created[0];
        }
    return 0;
}

/* Half-edges (a -> b, b's offset from a) hashed to their triangle. */
struct half_edge { int32_t a, b, t; int8_t dx, dy; uint8_t e; };

static size_t half_edge_hash(int32_t a, int32_t b, int dx, int dy, size_t mask)
{
    uint64_t h = (uint64_t)(uint32_t)a * 0x9e3779b97f4a7c15u ^ (uint64_t)(uint32_t)b * 0xc2b2ae3d27d4eb4fu;
    h ^= (uint64_t)(dx + 2) * 0x165667b19e3779f9u ^ (uint64_t)(dy + 2) * 0x27d4eb2f165667c5u;
    return (size_t)(h ^ (h >> 29)) & mask;
}

/* Neighbours of the torus triangles: each edge meets its twin. */
static int link_twins(struct smpi_dt *dt)
{
    size_t size = 1;
    while (size < 6 * dt->count)
        size *= 2;
    struct half_edge *h = malloc(size * sizeof *h);
    if (!h)
        return -1;
    for (size_t s = 0; s < size; s++)
        h[s].t = -1;
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t t = 0; t < dt->count; t++)
            for (int e = 0; e < 3; e++) {
                struct smpi_dt_tri *tr = dt->t + t;
                int ka = (e + 1) % 3, kb = (e + 2) % 3;
                int dx = tr->off[kb][0] - tr->off[ka][0], dy = tr->off[kb][1] - tr->off[ka][1];
                int32_t a = pass ? tr->v[kb] : tr->v[ka], b = pass ? tr->v[ka] : tr->v[kb];
                dx = pass ? -dx : dx;
                dy = pass ? -dy : dy;
                size_t s = half_edge_hash(a, b, dx, dy, size - 1);
                while (h[s].t >= 0 && !(h[s].a == a && h[s].b == b && h[s].dx == dx && h[s].dy == dy))
                    s = (s + 1) & (size - 1);
                if (!pass) {
                    h[s] = (struct half_edge){ a, b, (int32_t)t, (int8_t)dx, (int8_t)dy, (uint8_t)e };
                } else if (h[s].t < 0) {
                    free(h);
                    return 1;    /* no twin: not a triangulation of the torus */
                } else {
                    tr->nbr[e] = h[s].t;
                    tr->nbr_e[e] = h[s].e;
                }
            }
    free(h);
    return 0;
}

/* The torus triangles among the scaffolding's: all vertices real, the
 * least-indexed in the middle copy (rotated to be vertex 0). */
static int extract(struct smpi_dt *dt, const struct smpi_dt *pl, size_t n)
{
    dt->count = 0;
    for (size_t t = 0; t < pl->count; t++) {
        const int32_t *u = pl->t[t].v;
        if (u[0] < 4 || u[1] < 4 || u[2] < 4)
            continue;
        int k = 0;
        for (int j = 1; j < 3; j++)
            if ((size_t)(u[j] - 4) % n < (size_t)(u[k] - 4) % n)
                k = j;
        if ((size_t)(u[k] - 4) / n != 4)
            continue;
        if (dt->count == 2 * n)
            return 1;
        struct smpi_dt_tri *tr = dt->t + dt->count++;
        for (int j = 0; j < 3; j++) {
            size_t q = (size_t)u[(k + j) % 3] - 4, c = q / n;
            tr->v[j] = (int32_t)(q % n);
            tr->off[j][0] = (int8_t)((int)(c % 3) - 1);
            tr->off[j][1] = (int8_t)((int)(c / 3) - 1);
        }
    }
    return dt->count == 2 * n ? 0 : 1;
}

int smpi_dt_build(struct smpi_dt *dt, const double *xy, size_t n, size_t max_points)
{
    struct smpi_dt pl = { 0 };
    *dt = (struct smpi_dt){ 0 };
    double *pts = malloc(2 * (9 * n + 4) * sizeof *pts);
    int rc = pts ? scaffold(&pl, xy, n, pts) : -1;
    if (rc == 0)
        rc = dt_alloc(dt, xy, 2 * (max_points > n ? max_points : n) + 8, 1);
    if (rc == 0)
        rc = extract(dt, &pl, n);
    if (rc == 0)
        rc = link_twins(dt);
    for (size_t t = 0; rc == 0 && t < dt->count; t++) {
        circumcentre(dt, (int32_t)t);
        if (!(dt->t[t].r2 < 0.04))       /* R < 1/5: margin below 1/4 */
            rc = 1;
    }
    if (pts)
        smpi_dt_free(&pl);
    free(pts);
    if (rc)
        smpi_dt_free(dt);
    return rc;
}
