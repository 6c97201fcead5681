/* Stratified warps: area-preserving maps from the unit square [0,1)^2 to the
 * disk, the triangle, the sphere and the hemisphere, and the cosine-weighted
 * hemisphere, with their inverses.  An area-preserving map carries equal-area
 * strata of the square to equal-area regions of the target, so a stratified
 * or low-discrepancy point set stays stratified there (the seed's question,
 * "stratify circles or spheres?").  Pure functions, the same bits on every
 * target (sinpi/cospi and an arctangent of +, -, *, /, sqrt only).
 * See smp_warp(3).  Included by <sampling.h>. */
#ifndef SAMPLING_WARP_H
#define SAMPLING_WARP_H

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

enum smp_warp {
    SMP_WARP_DISK = 0,    /* unit disk, Shirley-Chiu concentric map: (x, y) */
    SMP_WARP_TRIANGLE,    /* triangle (0,0),(1,0),(0,1), Heitz 2019: (x, y) */
    SMP_WARP_SPHERE,      /* unit sphere, Lambert cylindrical equal-area: (x, y, z) */
    SMP_WARP_HEMISPHERE,  /* upper unit hemisphere z >= 0, the same map: (x, y, z) */
    SMP_WARP_COSINE,      /* hemisphere, density cos(theta)/pi (Malley): (x, y, z) */
    SMP_WARP_COUNT
};

/* Name <-> value ("disk", "triangle", "sphere", "hemisphere", "cosine"):
 * NULL / -1 when unknown. */
const char *smp_warp_name(enum smp_warp w);
int smp_warp_from_name(const char *name);
/* Coordinates of the target: 2 (disk, triangle) or 3; 0 when unknown. */
unsigned smp_warp_dims(enum smp_warp w);

/* u in [0,1]^2 to the target point p (smp_warp_dims(w) values); and back,
 * p on the target to u in [0,1)^2.  Unknown w: p (or u) set to 0. */
void smp_warp(enum smp_warp w, const double u[2], double *p);
void smp_warp_inverse(enum smp_warp w, const double *p, double u[2]);

/* The maps one by one (smp_warp with the matching w). */
void smp_warp_disk(const double u[2], double p[2]);
void smp_warp_disk_inverse(const double p[2], double u[2]);
void smp_warp_triangle(const double u[2], double p[2]);
void smp_warp_triangle_inverse(const double p[2], double u[2]);
void smp_warp_sphere(const double u[2], double p[3]);
void smp_warp_sphere_inverse(const double p[3], double u[2]);
void smp_warp_hemisphere(const double u[2], double p[3]);
void smp_warp_hemisphere_inverse(const double p[3], double u[2]);
void smp_warp_cosine(const double u[2], double p[3]);
void smp_warp_cosine_inverse(const double p[3], double u[2]);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
