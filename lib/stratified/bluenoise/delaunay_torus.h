/* Internal: the Delaunay triangulation of points on the flat unit torus,
 * grown one point at a time (Bowyer 1981, Watson 1981: the triangles whose
 * circumcircle holds the new point are removed and their cavity is fanned
 * from it), with exact predicates (exact_predicates.h), so that it never
 * breaks however close to degenerate the points come.
 *
 * A triangle is three point indices, counterclockwise, and an integer
 * offset per vertex: vertex k sits at xy[v[k]] + off[k] in the triangle's
 * own frame (off[0] = 0), which is how a triangle straddling the square's
 * edge is told from its copies.  The triangulation is a valid one of the
 * torus while every circumradius is below 1/4 (then no circumdisk wraps onto
 * itself: Caroli and Teillaud 2016, "Delaunay triangulations of closed
 * Euclidean d-orbifolds"); smpi_dt_build refuses a point set that is not
 * that dense, and insertions only shrink the circles.
 *
 * The points must be multiples of 2^-52 in [0,1) (the predicates' domain;
 * the caller snaps them). */
#ifndef SMP_DELAUNAY_TORUS_H
#define SMP_DELAUNAY_TORUS_H

#include <stddef.h>
#include <stdint.h>

struct smpi_dt_tri {
    int32_t v[3];        /* point indices, counterclockwise */
    int32_t nbr[3];      /* the triangle across the edge opposite v[k] */
    uint8_t nbr_e[3];    /* that edge's index in the neighbour */
    int8_t off[3][2];    /* vertex k at xy[v[k]] + off[k] */
    double c[2], r2;     /* circumcentre (in this frame), squared radius */
};

struct smpi_dt_edge;      /* a cavity's boundary edge (delaunay_torus.c) */

struct smpi_dt {
    const double *xy;    /* the points, the caller's */
    int periodic;        /* 0: the plane (smpi_dt_build's scaffolding) */
    size_t tori_n;       /* the scaffolding's: points per copy (tie ranks) */
    struct smpi_dt_tri *t;
    size_t count, cap;   /* triangles: 2 per point on the torus */
    uint32_t *mark;      /* per triangle: 2 stamp + (in the cavity) */
    uint32_t stamp;
    /* what the last insertion did: the triangles removed (their ids are
     * reused first by the new ones), made, and the old triangles that
     * border the cavity (a neighbour of theirs changed) */
    int32_t *killed, *created, *outer;
    size_t nkilled, ncreated, nouter, scratch_cap;
    int32_t (*shift)[2];          /* per cavity triangle, its frame's shift */
    struct smpi_dt_edge *edges;
};

/* The triangulation of the first n points of xy (n >= 1), room for
 * triangles of up to max_points points.  0 on success, 1 when the points
 * are not yet dense enough (a circumradius of 1/5 or more), -1 when out of
 * memory. */
int smpi_dt_build(struct smpi_dt *dt, const double *xy, size_t n, size_t max_points);

/* Inserts point p (xy[p], not yet in the triangulation), searching for it
 * from triangle start.  0, or -1 when out of memory. */
int smpi_dt_insert(struct smpi_dt *dt, int32_t p, int32_t start);

void smpi_dt_free(struct smpi_dt *dt);

/* Vertex k of triangle t in t's frame. */
static inline void smpi_dt_vertex(const struct smpi_dt *dt, int32_t t, int k, double out[2])
{
    const struct smpi_dt_tri *tr = dt->t + t;
    out[0] = dt->xy[2 * tr->v[k]] + tr->off[k][0];
    out[1] = dt->xy[2 * tr->v[k] + 1] + tr->off[k][1];
}

/* The translation that takes the frame of t's neighbour across edge e
 * to t's frame (the same point is at q + shift in t's frame). */
static inline void smpi_dt_nbr_shift(const struct smpi_dt *dt, int32_t t, int e, int shift[2])
{
    const struct smpi_dt_tri *a = dt->t + t, *b = dt->t + a->nbr[e];
    int ka = (e + 1) % 3, kb = (a->nbr_e[e] + 2) % 3;   /* the same vertex in both */
    shift[0] = a->off[ka][0] - b->off[kb][0];
    shift[1] = a->off[ka][1] - b->off[kb][1];
}

#endif
