/* bcc: jittered body-centred cubic lattice in 3-D.  The seed's notes name the
 * optimal sampling lattices: the hexagonal one in 2-D (hexjitter) and in 3-D
 * the BCC lattice, whose Voronoi cell is the truncated octahedron (Petersen
 * and Middleton 1962; Entezari, Van De Ville and Moeller 2008, "Practical
 * box splines for reconstruction on the body centered cubic lattice").
 *
 * Lattice: BCC as layers along z, half a cube apart: layer k holds an a x b
 * square grid of unit spacing, shifted by (1/2, 1/2) when k is odd.  With L
 * layers the box is a x b x L/2 cube units and N = a b L exactly, (a, b, L)
 * the factorisation of N whose box is closest to a cube (the ratio of its
 * longest to its shortest side), preferring L even: then the box is a
 * period of the lattice and the cells tile the torus exactly, the analogue
 * of hexjitter's even column count.  With L odd (N odd, or no even L) two
 * unshifted layers meet at the seam z = 0 and their cells overlap there
 * (stated in smp_stratified(3)).  The box is scaled onto [0,1)^3, wrapping
 * around: the cells are truncated octahedra stretched by that aspect error.
 *
 * Jitter, exactly uniform in the cell: the truncated octahedron of the lattice
 * point 0 is T = { |x|,|y|,|z| <= 1/2, |x|+|y|+|z| <= 3/4 }, volume 1/2.  The
 * cube C = [-1/2,1/2)^3 is a fundamental domain of Z^3, a sublattice of index
 * 2 of BCC, so C reduced modulo BCC covers T exactly twice: a point u of C
 * with |x|+|y|+|z| > 3/4 is nearer the corner c = (sgn x, sgn y, sgn z)/2
 * than 0 (|u - c|^2 < |u|^2 is exactly x sgn x + y sgn y + z sgn z > 3/4)
 * and nearer than any other lattice point, so u - c lies in T.  A uniform
 * point of C so reduced is uniform in T: three draws, no rejection, no
 * transcendental function.  The jitter amplitude A scales the offset. */
#include <stdlib.h>

#include "core/sampler_impl.h"
#include "core/hash.h"
#include "stratified/strata.h"

struct bcc_state {
    uint64_t a, b, l;
};

/* longest / shortest side of the a x b x L/2 box */
static double bcc_aspect(uint64_t a, uint64_t b, uint64_t l)
{
    double s[3] = { (double)a, (double)b, 0.5 * (double)l };
    double lo = s[0], hi = s[0];
    for (int k = 1; k < 3; k++) {
        lo = s[k] < lo ? s[k] : lo;
        hi = s[k] > hi ? s[k] : hi;
    }
    return hi / lo;
}

static int bcc_shape(uint64_t n, struct bcc_state *st)
{
    /* the divisors of n by trial division up to sqrt(n) */
    size_t cap = 64, cnt = 0;
    uint64_t *dv = malloc(cap * sizeof *dv);
    if (!dv)
        return SMP_ENOMEM;
    for (uint64_t q = 1; q <= n / q; q++) {
        if (n % q)
            continue;
        for (int k = 0; k < 2; k++) {
            uint64_t v = k ? n / q : q;
            if (k && v == q)
                break;
            if (cnt == cap) {
                uint64_t *t = realloc(dv, 2 * cap * sizeof *dv);
                if (!t) {
                    free(dv);
                    return SMP_ENOMEM;
                }
                dv = t;
                cap *= 2;
            }
            dv[cnt++] = v;
        }
    }
    double best = 0;
    st->a = st->b = 1;
    st->l = n;
    for (size_t x = 0; x < cnt; x++)
        for (size_t y = 0; y < cnt; y++) {
            uint64_t a = dv[x], b = dv[y];
            if ((n / a) % b)
                continue;
            uint64_t l = n / a / b;
            double score = bcc_aspect(a, b, l) + (l % 2 ? 1e6 : 0);
            /* ties: the first in the divisor order (a deterministic choice) */
            if (best == 0 || score < best) {
                best = score;
                st->a = a;
                st->b = b;
                st->l = l;
            }
        }
    free(dv);
    return SMP_OK;
}

static int bcc_init(smp_sampler *s)
{
    struct bcc_state *st = malloc(sizeof *st);
    if (!st)
        return SMP_ENOMEM;
    int rc = bcc_shape(s->params.n, st);
    if (rc != SMP_OK) {
        free(st);
        return rc;
    }
    s->state = st;
    return SMP_OK;
}

/* The jitter of point i in cube units: uniform in the truncated octahedron. */
static void bcc_offset(uint64_t seed, uint64_t i, double o[3])
{
    uint64_t h = smpi_hash3(seed, i, 0x626363u);
    double sum = 0;
    for (int k = 0; k < 3; k++) {
        o[k] = smpi_unit_from_bits(k ? smpi_mix64(h + (uint64_t)k) : h) - 0.5;  /* exact */
        sum += o[k] < 0 ? -o[k] : o[k];
    }
    if (sum > 0.75)
        for (int k = 0; k < 3; k++)
            o[k] -= o[k] < 0 ? -0.5 : 0.5;   /* exact: both in [-1/2, 1/2] */
}

static double wrap_unit(double t)
{
    t -= (double)(int64_t)t;
    if (t < 0)
        t += 1;
    return t < SMP_ONE_MINUS_EPSILON ? t : SMP_ONE_MINUS_EPSILON;
}

static double bcc_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct bcc_state *st = s->state;
    i %= s->params.n;                       /* past N: wraps */
    uint64_t ix = i % st->a, iy = (i / st->a) % st->b, iz = i / st->a / st->b;
    double o[3];
    bcc_offset(s->params.seed, i, o);
    double half = (double)(iz & 1) * 0.5, A = s->params.jitter;
    if (dim == 0)
        return wrap_unit(((double)ix + half + A * o[0]) / (double)st->a);
    if (dim == 1)
        return wrap_unit(((double)iy + half + A * o[1]) / (double)st->b);
    return wrap_unit((0.5 * (double)iz + A * o[2]) / (0.5 * (double)st->l));
}

const struct smp_family smp_family_bcc = {
    .info = { "bcc", NULL, "jittered body-centred cubic lattice, truncated-octahedron cells",
              SMP_KIND_SEQUENCE, 3, 1, 0, SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE),
              (uint64_t)1 << 32 },
    .init = bcc_init,
    .value = bcc_value,
};
