/* hexjitter: jittered hexagonal lattice, the seed's FIGURE 10.20 algorithm
 * (Glassner, "Principles of Digital Image Synthesis", 10.x): a hexagon is
 * twelve copies of a primary triangle I; pick a point in I, perhaps flip it
 * into its mirror F, rotate it into one of six sixths, add it to the centre.
 *
 * Lattice: flat-topped hexagons of apothem 1, w columns sqrt(3) apart and h
 * rows 2 apart, odd columns raised by 1 (the seed's figure has 2(r + c mod 2),
 * which does not tile; r*2 + (c mod 2) does).  N = w x h exactly, w and h the
 * factorisation of N whose periodic w*sqrt(3) x 2h rectangle is closest to a
 * square, preferring w even (then the lattice is periodic and the hexagons
 * tile the torus exactly).  The rectangle is scaled onto [0,1)^2, wrapping
 * around, so the cells are hexagons stretched by at most that aspect error.
 * For odd N, w is odd: at the seam x = 0 two unraised columns meet and those
 * two columns of cells overlap (stated in smp_stratified(3)).
 *
 * Exactness: the primary point is drawn uniformly in the triangle by the
 * fold u + v > 1 -> (1-u, 1-v) (area-uniform, unlike the seed's uniform
 * distance along a random angle), and the rotations by k pi/3 use the exact
 * constants 1/2 and sqrt(3)/2: no sin or cos, the same bits everywhere. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "core/hash.h"
#include "stratified/strata.h"

#define SQRT3 1.7320508075688772935

struct hex_state {
    uint64_t w, h;
};

/* max(a/b, b/a) of the rectangle w sqrt(3) x 2h. */
static double hex_aspect(uint64_t w, uint64_t h)
{
    double r = (double)w * SQRT3 / (2.0 * (double)h);
    return r >= 1 ? r : 1 / r;
}

static void hex_shape(uint64_t n, uint64_t *w, uint64_t *h)
{
    double best = 0;
    *w = n;
    *h = 1;
    for (uint64_t a = 1; a <= n / a; a++) {
        if (n % a)
            continue;
        uint64_t cand[2][2] = { { a, n / a }, { n / a, a } };
        for (int k = 0; k < 2; k++) {
            uint64_t cw = cand[k][0], ch = cand[k][1];
            double score = hex_aspect(cw, ch) + (cw % 2 ? 1e6 : 0);
            if (best == 0 || score < best) {
                best = score;
                *w = cw;
                *h = ch;
            }
        }
    }
}

static int hex_init(smp_sampler *s)
{
    struct hex_state *hs = malloc(sizeof *hs);
    if (!hs)
        return SMP_ENOMEM;
    hex_shape(s->params.n, &hs->w, &hs->h);
    s->state = hs;
    return SMP_OK;
}

/* The jitter vector of point i, in lattice units, scaled by A. */
static void hex_offset(uint64_t seed, uint64_t i, double amplitude, double *dx, double *dy)
{
    static const double cosk[6] = { 1, 0.5, -0.5, -1, -0.5, 0.5 };
    static const double sink[6] = { 0, SQRT3 / 2, SQRT3 / 2, 0, -SQRT3 / 2, -SQRT3 / 2 };
    uint64_t h = smpi_hash3(seed, i, 0x686578u);
    double u = smpi_unit_from_bits(h), v = smpi_unit_from_bits(smpi_mix64(h + 1));
    if (u + v > 1) {                       /* fold the square onto the triangle */
        u = 1 - u;
        v = 1 - v;
    }
    /* u * (0,1) + v * (1/sqrt3, 1): the triangle centre, edge midpoint, vertex */
    double x = v / SQRT3, y = u + v;
    uint64_t c = smpi_mix64(h + 2);
    if (c & 1)                             /* flip into F */
        x = -x;
    unsigned k = (unsigned)smpi_bounded(c, 6);
    *dx = amplitude * (x * cosk[k] - y * sink[k]);
    *dy = amplitude * (x * sink[k] + y * cosk[k]);
}

static double wrap_unit(double t)
{
    t -= (double)(int64_t)t;
    if (t < 0)
        t += 1;
    return t < SMP_ONE_MINUS_EPSILON ? t : SMP_ONE_MINUS_EPSILON;
}

static double hex_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct hex_state *hs = s->state;
    i %= s->params.n;                       /* past N: wraps */
    uint64_t c = i % hs->w, r = (i / hs->w) % hs->h;
    double dx, dy;
    hex_offset(s->params.seed, i, s->params.jitter, &dx, &dy);
    if (dim == 0)
        return wrap_unit((SQRT3 * (double)c + dx) / (SQRT3 * (double)hs->w));
    return wrap_unit((2.0 * (double)r + (double)(c & 1) + dy) / (2.0 * (double)hs->h));
}

const struct smp_family smp_family_hexjitter = {
    .info = { "hexjitter", NULL, "jittered hexagonal lattice (Glassner; seed fig. 10.20)",
              SMP_KIND_SEQUENCE, 2, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 32 },
    .init = hex_init,
    .value = hex_value,
};
