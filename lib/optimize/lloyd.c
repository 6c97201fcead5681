/* Lloyd relaxation on the torus (optimize.h): each site moved to the
 * centroid of its Voronoi cell (Lloyd 1982, "Least squares quantization in
 * PCM", IEEE Trans. Inf. Theory 28; Du, Faber and Gunzburger 1999,
 * "Centroidal Voronoi tessellations", SIAM Review 41).
 *
 * 2-D, exact: the cells from the periodic Delaunay triangulation
 * (stratified/bluenoise/delaunay_torus.h).  The Voronoi cell of a site is
 * the convex polygon of the circumcentres of its Delaunay triangles, in
 * order round the site, and it holds the site; so it is the fan of the
 * triangles (site, c_prev, c_t), c_prev the circumcentre of the triangle
 * clockwise before t across t's edge from the site to its next vertex.
 * Each such edge belongs to exactly one triangle counterclockwise of it, so
 * walking every triangle's three corners visits every fan piece once.  Per
 * piece (0, a, b) relative to the site, area A = (a x b) / 2, centroid
 * (a + b) / 3, second moment about the site A (a.a + a.b + b.b) / 6 (the
 * triangle's moment of inertia about a vertex).  The energy E = sum over
 * cells of the second moment about their site is Lloyd's functional: the
 * move to the centroid lowers each cell's moment, and the new cells (the
 * nearest-site partition) lower it again, so E never increases.  The
 * triangulation needs every circumradius below 1/5 (about 25 points or
 * more, spread); a set that sparse at the start goes to the probes below,
 * and should an iteration's set become that sparse the relaxation stops
 * there (tried counts the iterations asked, kept those done).  The sites
 * are snapped to multiples of 2^-52 (the triangulation's exact predicates'
 * domain): a change below 2^-52.  They are inserted in the order of a
 * serpentine walk over a grid of about 2 per cell, so that each insertion's
 * walk is short.
 *
 * 3-D (and 2-D sets too sparse to triangulate), estimated: the cells on a
 * fixed quasi-random probe set, 64 n points of the Kronecker sequence
 * frac(s + j alpha) with alpha = (1/phi_d, ..., 1/phi_d^d), phi_d the real
 * root of x^(d+1) = x + 1 (Roberts 2018, the R_d sequence), s a shift drawn
 * from the seed; fixed over the iterations (on a finite probe set this is
 * k-means' alternation).  Each probe goes to its nearest site (a grid of
 * the sites, searched ring by ring until the ring is farther than the best
 * found: exact), each site to the mean of its probes' displacements wrapped
 * into [-1/2, 1/2)^d (a site without probes stays).  Neither step raises
 * the probe energy E = sum over probes of the squared toroidal distance to
 * the nearest site: the assignment picks the nearest, and the mean minimises
 * the squared distances to the images used, which bound the toroidal ones.
 * A quadrature on 64 probes per site, to about 1/64 of a cell.  Exact 3-D
 * cells (the periodic 3-D Delaunay triangulation) are not implemented. */
#include <math.h>
#include <stdlib.h>

#include "core/elementary.h"
#include "core/hash.h"
#include "sampling.h"
#include "stratified/bluenoise/delaunay_torus.h"

enum { PROBES_PER_SITE = 64, MAX_G = 1024 };

struct sites {
    unsigned d;
    uint32_t g;
    size_t n, stride[3];
    int64_t *head, *next;
};

static uint32_t cell_of(uint32_t g, double t)
{
    uint32_t c = (uint32_t)(t * g);
    return c < g ? c : g - 1;
}

static void sites_index(struct sites *S, const double *x)
{
    size_t cells = S->stride[S->d - 1] * S->g;
    for (size_t c = 0; c < cells; c++)
        S->head[c] = -1;
    for (size_t i = 0; i < S->n; i++) {
        size_t c = 0;
        for (unsigned k = 0; k < S->d; k++)
            c += cell_of(S->g, x[i * S->d + k]) * S->stride[k];
        S->next[i] = S->head[c];
        S->head[c] = (int64_t)i;
    }
}

static double wrap_diff(double a, double b)
{
    double t = a - b;          /* in (-1, 1) */
    if (t >= 0.5)
        t -= 1;
    else if (t < -0.5)
        t += 1;
    return t;
}

/* The nearest site of p and its squared toroidal distance. */
static size_t nearest_site(const struct sites *S, const double *x, const double *p, double *best2)
{
    unsigned d = S->d;
    int64_t g = S->g, c[3];
    for (unsigned k = 0; k < d; k++)
        c[k] = cell_of(S->g, p[k]);
    double best = 1e300;
    size_t arg = 0;
    for (int64_t R = 0;; R++) {
        int whole = 2 * R + 1 >= g;
        int64_t lo = whole ? 0 : -R, hi = whole ? g - 1 : R;
        int64_t o[3] = { lo, lo, lo };
        for (;;) {
            int64_t ring = 0;
            for (unsigned k = 0; k < d; k++) {
                int64_t a = o[k] < 0 ? -o[k] : o[k];
                ring = a > ring ? a : ring;
            }
            /* whole: every cell once (offsets 0..g-1); else the outer ring */
            if (whole || ring == R) {
                size_t cell = 0;
                for (unsigned k = 0; k < d; k++)
                    cell += (size_t)(((c[k] + o[k]) % g + g) % g) * S->stride[k];
                for (int64_t i = S->head[cell]; i >= 0; i = S->next[i]) {
                    double e = 0;
                    for (unsigned k = 0; k < d; k++) {
                        double t = wrap_diff(p[k], x[(size_t)i * d + k]);
                        e += t * t;
                    }
                    if (e < best || (e == best && (size_t)i < arg)) {
                        best = e;
                        arg = (size_t)i;
                    }
                }
            }
            unsigned k = 0;
            while (k < d && ++o[k] > hi)
                o[k++] = lo;
            if (k == d)
                break;
        }
        /* every site within R cells of p's cell is read: within R / g */
        double reach = (double)R / (double)g;
        if (whole || (best < 1e300 && best <= reach * reach))
            break;
    }
    *best2 = best;
    return arg;
}

static double snap_unit(double v)
{
    v -= floor(v);
    v = v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
    return floor(v * 0x1p52) * 0x1p-52;
}

/* The sites in a serpentine order over a g x g grid (counting sort by
 * cell): consecutive ones are near, so the triangulation's walks are short. */
static void order_sites(const double *w, size_t n, uint32_t g, size_t *count, size_t *perm)
{
    size_t cells = (size_t)g * g;
    for (size_t c = 0; c <= cells; c++)
        count[c] = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < n; i++) {
            uint32_t cx = cell_of(g, w[2 * i]), cy = cell_of(g, w[2 * i + 1]);
            size_t c = (size_t)cy * g + (cy & 1 ? g - 1 - cx : cx);
            if (pass == 0)
                count[c + 1]++;
            else
                perm[count[c]++] = i;
        }
        for (size_t c = 0; pass == 0 && c < cells; c++)
            count[c + 1] += count[c];
    }
}

/* The exact 2-D relaxation (see the top).  w: the snapped sites, moved in
 * place; e[0], e[1]: the energy before and after; *done: the iterations
 * done.  SMP_OK, SMP_ENOMEM, or 1 when the first set is too sparse. */
static int lloyd_exact(double *w, size_t n, unsigned iterations, double e[2], unsigned *done)
{
    double gd = floor(sqrt((double)n / 2));
    uint32_t g = (uint32_t)(gd < 1 ? 1 : gd > MAX_G ? MAX_G : gd);
    size_t *count = malloc(((size_t)g * g + 1) * sizeof *count);
    size_t *perm = malloc(n * sizeof *perm);
    double *pw = malloc(2 * n * sizeof *pw), *acc = malloc(4 * n * sizeof *acc);
    int rc = count && perm && pw && acc ? SMP_OK : SMP_ENOMEM;
    *done = 0;
    for (unsigned it = 0; rc == SMP_OK && it <= iterations; it++) {
        order_sites(w, n, g, count, perm);
        for (size_t j = 0; j < n; j++) {
            pw[2 * j] = w[2 * perm[j]];
            pw[2 * j + 1] = w[2 * perm[j] + 1];
        }
        struct smpi_dt dt;
        int b = smpi_dt_build(&dt, pw, n, n);
        if (b) {
            rc = b < 0 ? SMP_ENOMEM : it == 0 ? 1 : SMP_OK;
            break;                       /* too sparse after it - 1: stop */
        }
        /* per site (in pw's order): area, area-weighted centroid, moment */
        for (size_t i = 0; i < 4 * n; i++)
            acc[i] = 0;
        for (size_t t = 0; t < dt.count; t++) {
            const struct smpi_dt_tri *tr = dt.t + t;
            for (int k = 0; k < 3; k++) {
                int edge = (k + 2) % 3;  /* opposite v[k+2]: from v[k] to v[k+1] */
                int sh[2];
                double p[2];
                smpi_dt_vertex(&dt, (int32_t)t, k, p);
                smpi_dt_nbr_shift(&dt, (int32_t)t, edge, sh);
                const double *cn = dt.t[tr->nbr[edge]].c;
                double ax = cn[0] + sh[0] - p[0], ay = cn[1] + sh[1] - p[1];
                double bx = tr->c[0] - p[0], by = tr->c[1] - p[1];
                double area = (ax * by - ay * bx) / 2;
                double *a = acc + 4 * (size_t)tr->v[k];
                a[0] += area;
                a[1] += area * (ax + bx) / 3;
                a[2] += area * (ay + by) / 3;
                a[3] += area * (ax * ax + ax * bx + bx * bx + ay * ay + ay * by + by * by) / 6;
            }
        }
        smpi_dt_free(&dt);
        double energy = 0;
        for (size_t j = 0; j < n; j++)
            energy += acc[4 * j + 3];
        if (it == 0)
            e[0] = energy;
        e[1] = energy;
        if (it == iterations)
            break;                       /* the last pass only measures */
        for (size_t j = 0; j < n; j++) {
            const double *a = acc + 4 * j;
            size_t i = perm[j];
            if (a[0] > 0) {
                w[2 * i] = snap_unit(w[2 * i] + a[1] / a[0]);
                w[2 * i + 1] = snap_unit(w[2 * i + 1] + a[2] / a[0]);
            }
        }
        *done = it + 1;
    }
    free(count);
    free(perm);
    free(pw);
    free(acc);
    return rc;
}

int smp_optimize_lloyd(double *x, size_t n, unsigned d, unsigned iterations, uint64_t seed,
                       struct smp_optimize_report *rep)
{
    if (!x || n == 0 || (d != 2 && d != 3) || n > ((size_t)1 << 26))
        return SMP_EINVAL;
    if (d == 2) {
        double *w = malloc(2 * n * sizeof *w), e[2] = { 0, 0 };
        unsigned done = 0;
        if (!w)
            return SMP_ENOMEM;
        for (size_t i = 0; i < 2 * n; i++)
            w[i] = snap_unit(x[i]);
        int rc = lloyd_exact(w, n, iterations, e, &done);
        if (rc == SMP_OK) {
            for (size_t i = 0; i < 2 * n; i++)
                x[i] = w[i];
            if (rep)
                *rep = (struct smp_optimize_report){ e[0], e[1], iterations, done };
        }
        free(w);
        if (rc != 1)
            return rc;
    }
    static const double phi[4] = { 0, 0, 1.32471795724474602596, 1.22074408460575947536 };
    double alpha[3], s[3], gd = floor(smpi_rootn((double)n / 2, d));
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, seed, 0x6c6c6f79u);
    for (unsigned k = 0; k < d; k++) {
        alpha[k] = 1 / smpi_pown(phi[d], k + 1);
        s[k] = smpi_pcg32_unit(&rng);
    }
    struct sites S = { d, (uint32_t)(gd < 1 ? 1 : gd > MAX_G ? MAX_G : gd), n, { 1, 1, 1 }, NULL, NULL };
    for (unsigned k = 1; k < d; k++)
        S.stride[k] = S.stride[k - 1] * S.g;
    size_t m = PROBES_PER_SITE * n;
    S.head = malloc(S.stride[d - 1] * S.g * sizeof *S.head);
    S.next = malloc(n * sizeof *S.next);
    double *sum = malloc(n * (d + 1) * sizeof *sum);
    int rc = S.head && S.next && sum ? SMP_OK : SMP_ENOMEM;
    double first = 0, energy = 0;
    for (unsigned it = 0; rc == SMP_OK && it <= iterations; it++) {
        sites_index(&S, x);
        for (size_t i = 0; i < n * (d + 1); i++)
            sum[i] = 0;
        energy = 0;
        for (size_t j = 0; j < m; j++) {
            double p[3], e;
            for (unsigned k = 0; k < d; k++) {
                /* frac(s + j alpha): j alpha's fraction first, exact in
                 * its integer part for j < 2^52 */
                double t = (double)j * alpha[k];
                t = t - floor(t) + s[k];
                p[k] = t >= 1 ? t - 1 : t;
            }
            size_t i = nearest_site(&S, x, p, &e);
            energy += e;
            for (unsigned k = 0; k < d; k++)
                sum[i * (d + 1) + k] += wrap_diff(p[k], x[i * d + k]);
            sum[i * (d + 1) + d] += 1;
        }
        if (it == 0)
            first = energy;
        if (it == iterations)
            break;               /* the last pass only measures */
        for (size_t i = 0; i < n; i++) {
            double c = sum[i * (d + 1) + d];
            for (unsigned k = 0; c > 0 && k < d; k++) {
                double t = x[i * d + k] + sum[i * (d + 1) + k] / c;
                t = t < 0 ? t + 1 : t >= 1 ? t - 1 : t;
                x[i * d + k] = t < 1 ? t : 0;
            }
        }
    }
    free(S.head);
    free(S.next);
    free(sum);
    if (rc == SMP_OK && rep) {
        rep->before = first / (double)m;
        rep->after = energy / (double)m;
        rep->tried = iterations;
        rep->kept = iterations;
    }
    return rc;
}
