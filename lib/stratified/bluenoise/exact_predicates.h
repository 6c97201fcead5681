/* Internal: the exact signs of the two geometric predicates of a 2-D
 * Delaunay triangulation, orientation and incircle, for points snapped to
 * the grid of multiples of 2^-52 in (-4, 4)^2.  A double evaluation with
 * Shewchuk's static forward error bound decides almost every call; the rest
 * are evaluated exactly in 256-bit integers (see exact_predicates.c).
 *
 * Domain: every coordinate a finite double that is an integer multiple of
 * 2^-52 with |v| < 4 (the caller snaps to that grid; near |v| >= 2 the
 * doubles themselves are multiples of 2^-51).  Outside it the result is
 * undefined: a coordinate off the grid is truncated to it, and larger
 * coordinates overflow the 64-bit differences or the 256-bit determinant
 * (signed overflow, undefined behaviour in C).  NaN and infinities are
 * outside the domain.  No state, no allocation: safe from any thread. */
#ifndef SMP_EXACT_PREDICATES_H
#define SMP_EXACT_PREDICATES_H

/* The exact sign of | bx-ax  by-ay ; cx-ax  cy-ay |: +1 when a, b, c turn
 * counterclockwise, -1 clockwise, 0 when they are collinear. */
int smpi_orient2d_sign(const double a[2], const double b[2], const double c[2]);

/* The exact sign of the incircle determinant
 *     | adx  ady  adx^2 + ady^2 |
 *     | bdx  bdy  bdx^2 + bdy^2 |     adx = ax - dx, ady = ay - dy, ...
 *     | cdx  cdy  cdx^2 + cdy^2 |
 * For a, b, c counterclockwise: +1 when d is strictly inside their
 * circumcircle, -1 strictly outside, 0 on it.  For a, b, c clockwise the
 * sign is reversed, as the determinant's is (swapping any two of the four
 * points negates it). */
int smpi_incircle_sign(const double a[2], const double b[2], const double c[2],
                      const double d[2]);

#endif
