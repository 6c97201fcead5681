/* Poisson disk (dart throwing, Bridson 2007) and Mitchell's best candidate
 * in 3 to 8 dimensions (see nd_disk.h).
 *
 * The grid.  In 2-D (disk_grid.c) a cell of side r_min / sqrt(2) holds at
 * most one point and the conflict test reads the few cells of a 5 x 5
 * block.  In d dimensions such cells (side r_min / sqrt(d)) make the block
 * of cells that can hold a conflict grow like (2 ceil(sqrt d) + 1)^d minus
 * its far corners: about 10^5 cells in 8-D, most of them empty.  Here a
 * cell has side at least r_min, so every conflict lies in the 3^d cells
 * around the candidate's (6561 in 8-D, 27 in 3-D), and each cell keeps a
 * list of its points (a few at Poisson-disk densities).  The conflict test
 * is the exact comparison |x - p|^2 < r_min^2 evaluated in double over the
 * same coordinate differences as the tests' brute force, per axis the
 * toroidal image min(|dx|, 1 - |dx|) on the torus.
 *
 * poisson (d >= 3): uniform darts, rejected within r_min of a point, until
 * N are placed or --max-attempts K x 1000 darts in a row are rejected
 * (default K = 2).  Ebeida's maximal refinement (2-D) splits a square in
 * four; in 8-D a cube splits in 256 and the live cubes along the voids'
 * boundaries multiply, so the N-D sets are not claimed maximal.
 * bridson (d >= 3): Bridson's active list, candidates on the sphere of
 * radius r_min (1 + 1e-7) around the active point in uniform directions
 * (normal deviates normalised, Muller 1959), K = --max-attempts (default
 * 30, scipy's) tries before the point retires; the whole cube is grown and
 * N points kept at random when more fit.  Not claimed maximal either (K
 * tries leave holes).  With -r 0 the radius comes from N: N balls of
 * radius r (the half distance) fill the fraction phi_d of the cube,
 * N V_d r^d = phi_d, below the random sequential adsorption jamming
 * fractions (Torquato, Uche, Stillinger 2006, Phys. Rev. E 74, 061308:
 * 0.383, 0.255, 0.161, 0.094, 0.053, 0.030 for d = 3..8), shrunk and
 * retried when short.
 * bestcandidate (d >= 3): Mitchell's rule literally, k i candidates for
 * the i-th point, each one's nearest-point query cut short as soon as a
 * point nearer than the best so far is found: O(k N^2) candidates. */
#include <math.h>
#include <stdlib.h>

#include "core/elementary.h"
#include "stratified/bluenoise/nd_disk.h"
#include "stratified/strata.h"

#define ND_NONE 1e300

/* Cells at most 2^28: the 64-bit index products stay exact and a grid
 * costs at most 2 GB of heads. */
#define ND_MAX_CELLS ((uint64_t)1 << 28)
/* Cells per side at most 1024 (645 at 3-D under ND_MAX_CELLS): a box's
 * per-axis lists fit the stack. */
#define ND_MAX_G 1024

int smpi_ndg_init(struct smpi_ndg *G, unsigned d, uint32_t g, int torus)
{
    G->head = G->next = NULL;
    G->pts = NULL;
    G->count = G->cap = 0;
    if (d < 1 || d > SMPI_ND_MAX_DIMS || g < 1 || g > ND_MAX_G)
        return SMP_ERANGE;
    uint64_t cells = 1;
    for (unsigned k = 0; k < d; k++) {
        G->stride[k] = cells;
        if (cells > ND_MAX_CELLS / g)
            return SMP_ERANGE;
        cells *= g;
    }
    G->d = d;
    G->g = g;
    G->torus = torus;
    G->cell = 1.0 / g;
    G->ncell = cells;
    G->head = malloc(cells * sizeof *G->head);
    if (!G->head)
        return SMP_ENOMEM;
    for (uint64_t c = 0; c < cells; c++)
        G->head[c] = -1;
    return SMP_OK;
}

void smpi_ndg_free(struct smpi_ndg *G)
{
    free(G->head);
    free(G->next);
    free(G->pts);
    G->head = G->next = NULL;
    G->pts = NULL;
}

static uint32_t cell_of(const struct smpi_ndg *G, double t)
{
    uint32_t c = (uint32_t)(t * G->g);
    return c < G->g ? c : G->g - 1;
}

int smpi_ndg_insert(struct smpi_ndg *G, const double *x)
{
    unsigned d = G->d;
    if (G->count == G->cap) {
        uint64_t cap = G->cap ? 2 * G->cap : 1024;
        double *p = realloc(G->pts, cap * d * sizeof *p);
        if (!p)
            return SMP_ENOMEM;
        G->pts = p;
        int64_t *nx = realloc(G->next, cap * sizeof *nx);
        if (!nx)
            return SMP_ENOMEM;
        G->next = nx;
        G->cap = cap;
    }
    uint64_t i = G->count++, c = 0;
    for (unsigned k = 0; k < d; k++) {
        G->pts[i * d + k] = x[k];
        c += cell_of(G, x[k]) * G->stride[k];
    }
    G->next[i] = G->head[c];
    G->head[c] = (int64_t)i;
    return SMP_OK;
}

/* The squared distance, per axis the toroidal image on the torus. */
static double dist2(const double *a, const double *b, unsigned d, int torus)
{
    double s = 0;
    for (unsigned k = 0; k < d; k++) {
        double t = fabs(a[k] - b[k]);
        if (torus && 1 - t < t)
            t = 1 - t;
        s += t * t;
    }
    return s;
}

/* Per axis the cells of the box of half width R around cell c, each with
 * its ring (cell distance, toroidal on the torus); 1 when that is every
 * cell of the axis. */
static int axis_cells(const struct smpi_ndg *G, uint32_t c, uint32_t R, uint16_t *idx,
                      uint16_t *ring, unsigned *m)
{
    int64_t g = G->g;
    *m = 0;
    if (G->torus && 2 * (int64_t)R + 1 >= g) {
        for (int64_t j = 0; j < g; j++) {
            int64_t o = j > (int64_t)c ? j - c : c - j;
            idx[*m] = (uint16_t)j;
            ring[(*m)++] = (uint16_t)(o < g - o ? o : g - o);
        }
        return 1;
    }
    for (int64_t o = -(int64_t)R; o <= (int64_t)R; o++) {
        int64_t j = (int64_t)c + o;
        if (G->torus)
            j = (j + g) % g;
        else if (j < 0 || j >= g)
            continue;
        idx[*m] = (uint16_t)j;
        ring[(*m)++] = (uint16_t)(o < 0 ? -o : o);
    }
    return *m == (unsigned)g;
}

/* Every point, for a grid too empty for its cells to pay. */
static double nearest2_all(const struct smpi_ndg *G, const double *x, double lo2)
{
    double best = ND_NONE;
    for (uint64_t i = 0; i < G->count; i++) {
        double e = dist2(G->pts + i * G->d, x, G->d, G->torus);
        best = e < best ? e : best;
        if (best < lo2)
            break;
    }
    return best;
}

double smpi_ndg_nearest2(const struct smpi_ndg *G, const double *x, double lo2, int exact)
{
    unsigned d = G->d;
    uint32_t c[SMPI_ND_MAX_DIMS];
    for (unsigned k = 0; k < d; k++)
        c[k] = cell_of(G, x[k]);
    double best = ND_NONE;
    /* box by box, R = 1, 2, ...: each pass reads only its outer ring */
    for (uint32_t R = 1, inner = 0;; inner = R, R++) {
        uint16_t idx[SMPI_ND_MAX_DIMS][ND_MAX_G], ring[SMPI_ND_MAX_DIMS][ND_MAX_G];
        unsigned m[SMPI_ND_MAX_DIMS], pos[SMPI_ND_MAX_DIMS];
        int whole = 1;
        double box = 1;
        for (unsigned k = 0; k < d; k++) {
            whole &= axis_cells(G, c[k], R, idx[k], ring[k], &m[k]);
            box *= m[k];
            pos[k] = 0;
        }
        /* fewer points than cells to read: every point instead (exact) */
        if (box > (double)G->count)
            return nearest2_all(G, x, lo2);
        for (;;) {
            uint32_t rmax = 0;
            uint64_t cell = 0;
            for (unsigned k = 0; k < d; k++) {
                uint32_t r = ring[k][pos[k]];
                rmax = r > rmax ? r : rmax;
                cell += idx[k][pos[k]] * G->stride[k];
            }
            if (inner == 0 || rmax > inner)
                for (int64_t i = G->head[cell]; i >= 0; i = G->next[i]) {
                    double e = dist2(G->pts + (uint64_t)i * d, x, d, G->torus);
                    best = e < best ? e : best;
                    if (best < lo2)
                        return best;
                }
            unsigned k = 0;
            while (k < d && ++pos[k] == m[k])
                pos[k++] = 0;
            if (k == d)
                break;
        }
        /* every point within R cells of x's cell is read: within R / g */
        double reach = (double)R * G->cell;
        if (whole || best <= reach * reach || (!exact && lo2 <= reach * reach))
            return best;
    }
}

/* ---- poisson and bridson ------------------------------------------------ */

/* The volume of the unit ball in d dimensions, pi^(d/2) / Gamma(d/2 + 1). */
static double unit_ball_volume(unsigned d)
{
    static const double v[SMPI_ND_MAX_DIMS + 1] = {
        1, 2, 3.14159265358979323846, 4.18879020478639098462, 4.93480220054467930942,
        5.26378901352414500155, 5.16771278004997002925, 4.72476597033140191120,
        4.05871212641676821819 };
    return v[d];
}

/* The fractions phi_d of the cube the N balls of radius r fill when r is
 * derived from N (see the top; about 70% of the jamming fraction for
 * poisson's darts, measured below what bridson's growth fills). */
static const double phi_poisson[SMPI_ND_MAX_DIMS + 1] = {
    0, 0, 0, 0.27, 0.18, 0.11, 0.065, 0.037, 0.021 };
static const double phi_bridson[SMPI_ND_MAX_DIMS + 1] = {
    0, 0, 0, 0.27, 0.18, 0.11, 0.065, 0.037, 0.021 };

/* A uniform direction in d dimensions: d normal deviates (Marsaglia's polar
 * method, in smpi_log and sqrt: the same bits everywhere), normalised. */
static void random_direction(struct smpi_pcg32 *rng, unsigned d, double *u)
{
    double q;
    do {
        q = 0;
        for (unsigned k = 0; k < d; k += 2) {
            double a, b, s;
            do {
                a = 2 * smpi_pcg32_unit(rng) - 1;
                b = 2 * smpi_pcg32_unit(rng) - 1;
                s = a * a + b * b;
            } while (s >= 1 || s == 0);
            double f = sqrt(-2 * smpi_log(s) / s);
            u[k] = a * f;
            if (k + 1 < d)
                u[k + 1] = b * f;
        }
        for (unsigned k = 0; k < d; k++)
            q += u[k] * u[k];
    } while (q < 1e-30);
    q = 1 / sqrt(q);
    for (unsigned k = 0; k < d; k++)
        u[k] *= q;
}

static void uniform_point(struct smpi_pcg32 *rng, unsigned d, double *x)
{
    for (unsigned k = 0; k < d; k++)
        x[k] = smpi_pcg32_unit(rng);
}

/* Darts until n placed or `misses` in a row rejected. */
static int nd_darts(struct smpi_ndg *G, struct smpi_pcg32 *rng, double min2, uint64_t stop,
                    uint64_t misses)
{
    double x[SMPI_ND_MAX_DIMS];
    for (uint64_t run = 0; run < misses && G->count < stop;) {
        uniform_point(rng, G->d, x);
        if (smpi_ndg_nearest2(G, x, min2, 0) < min2) {
            run++;
            continue;
        }
        if (smpi_ndg_insert(G, x))
            return SMP_ENOMEM;
        run = 0;
    }
    return SMP_OK;
}

/* Bridson's growth from one uniform point (see the top). */
static int nd_bridson(struct smpi_ndg *G, struct smpi_pcg32 *rng, double dist, unsigned k)
{
    enum { WINDOW = 64 };
    unsigned d = G->d;
    double x[SMPI_ND_MAX_DIMS], u[SMPI_ND_MAX_DIMS], min2 = dist * dist;
    double rho = dist * (1 + 1e-7);
    uint64_t *active = NULL, acap = 0, live = 0;
    uniform_point(rng, d, x);
    if (smpi_ndg_insert(G, x))
        return SMP_ENOMEM;
    int rc = SMP_OK;
    acap = 1024;
    active = malloc(acap * sizeof *active);
    if (!active)
        return SMP_ENOMEM;
    active[live++] = 0;
    while (live) {
        /* among the 64 most recent, as in 2-D: the grid read where it was
         * just written */
        uint64_t a = live - 1 - smpi_bounded((uint64_t)smpi_pcg32_next(rng) << 32,
                                             live < WINDOW ? live : WINDOW);
        uint64_t pi = active[a];
        unsigned t;
        for (t = 0; t < k; t++) {
            random_direction(rng, d, u);
            const double *p = G->pts + pi * d;
            int inside = 1;
            for (unsigned j = 0; j < d; j++) {
                x[j] = p[j] + rho * u[j];
                if (G->torus) {
                    x[j] = x[j] < 0 ? x[j] + 1 : x[j];
                    x[j] = x[j] >= 1 ? x[j] - 1 : x[j];
                } else if (!(x[j] >= 0 && x[j] < 1)) {
                    inside = 0;
                }
            }
            if (inside && !(smpi_ndg_nearest2(G, x, min2, 0) < min2))
                break;
        }
        if (t == k) {
            active[a] = active[--live];
            continue;
        }
        if (live == acap) {
            uint64_t *grown = realloc(active, 2 * acap * sizeof *grown);
            if (!grown) {
                rc = SMP_ENOMEM;
                break;
            }
            active = grown;
            acap *= 2;
        }
        active[live++] = G->count;
        if ((rc = smpi_ndg_insert(G, x)) != SMP_OK)
            break;
    }
    free(active);
    return rc;
}

/* Keeps n of the count d-tuples, chosen uniformly (partial Fisher-Yates). */
static void keep_random_subset(double *pts, unsigned d, uint64_t count, uint64_t n,
                               struct smpi_pcg32 *rng)
{
    for (uint64_t i = 0; i < n; i++) {
        uint64_t bits = smpi_pcg32_next64(rng);
        uint64_t j = i + smpi_bounded(bits, count - i);
        for (unsigned k = 0; k < d; k++) {
            double t = pts[i * d + k];
            pts[i * d + k] = pts[j * d + k];
            pts[j * d + k] = t;
        }
    }
}

/* One placement at half distance r: SMP_OK, SMP_EFULL (short), SMP_ERANGE
 * (a grid too large), SMP_ENOMEM. */
static int nd_run(smp_sampler *s, int bridson, double r, double **pts)
{
    const struct smp_params *p = &s->params;
    unsigned d = p->dims;
    double dist = 2 * r;
    /* cells of side 1/g >= the distance; past ND_MAX_G the limit error,
     * before any allocation */
    double gd = floor(1 / dist);
    if (!(gd >= 1))
        gd = 1;
    if (gd > ND_MAX_G)
        return SMP_ERANGE;
    struct smpi_ndg G;
    int rc = smpi_ndg_init(&G, d, (uint32_t)gd, p->torus);
    if (rc != SMP_OK)
        return rc;
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, p->seed, bridson ? 0x6e646272u : 0x6e64706fu);
    uint64_t n = p->n ? p->n : UINT64_MAX;
    if (bridson) {
        rc = nd_bridson(&G, &rng, dist, p->max_attempts ? p->max_attempts : 30);
        if (rc == SMP_OK && G.count > n)
            keep_random_subset(G.pts, d, G.count, n, &rng);
    } else {
        uint64_t k = p->max_attempts ? p->max_attempts : 2;
        rc = nd_darts(&G, &rng, dist * dist, n, 1000 * k);
    }
    if (rc == SMP_OK) {
        s->count = G.count < n ? G.count : n;
        *pts = G.pts;
        G.pts = NULL;
        rc = p->n == 0 || s->count == p->n ? SMP_OK : SMP_EFULL;
    }
    smpi_ndg_free(&G);
    return rc;
}

int smpi_nd_disk_init(smp_sampler *s, int bridson)
{
    unsigned d = s->params.dims;
    if (d < SMPI_ND_MIN_DIMS || d > SMPI_ND_MAX_DIMS ||
        !(s->params.radius >= 0 && s->params.radius < 0.5))
        return SMP_EINVAL;
    int derived = s->params.radius == 0;
    const double *phi = bridson ? phi_bridson : phi_poisson;
    double r = derived ? smpi_rootn(phi[d] / (unit_ball_volume(d) * (double)s->params.n), d)
                       : s->params.radius;
    for (int tries = 0;; tries++) {
        double *pts = NULL;
        int rc = nd_run(s, bridson, r, &pts);
        free(s->state);
        s->state = pts;
        if (rc != SMP_EFULL || !derived || tries == 40)
            return rc;
        r *= 0.97;
    }
}

/* ---- best candidate ----------------------------------------------------- */

/* Best candidate's query: the exact squared distance from x to its nearest
 * point when that is above lo2, else any value at most lo2 (the candidate
 * loses).  Both passes go ring by ring from x's own cell (R = 0, 1, ...)
 * and read a cell only when its lower bound, the squared distance from x
 * to the cell's box, is below a threshold; the box of rings 0..R holds
 * every point within its margin (the least distance from x to its faces).
 * First the test: the threshold lo2, done once a point at most lo2 is
 * found (it loses) or the margin passes sqrt(lo2) (none is that near); for
 * nearly every candidate only the few cells near x.  Then, for the
 * candidates that pass, the exact nearest: the threshold the nearest found
 * so far, done when that is within the margin.  The minimum is over the
 * same dist2 values as any exhaustive search, so the same bits; bounds are
 * shrunk by 2^-40 (relative) against rounding in dist2. */
struct bc_axes {
    uint32_t idx[SMPI_ND_MAX_DIMS][ND_MAX_G];
    double gap[SMPI_ND_MAX_DIMS][ND_MAX_G];
    uint8_t outer[SMPI_ND_MAX_DIMS][ND_MAX_G];
    unsigned m[SMPI_ND_MAX_DIMS];
    double box, margin;
    int whole;
};

/* The box of rings 0..R round x (in cell c): per axis its cells (index,
 * squared gap to x, on the outer ring), the whole axis once when the box
 * wraps onto itself. */
static void bc_axes_of(const struct smpi_ndg *G, const double *x, const uint32_t *c, int64_t R,
                       struct bc_axes *A)
{
    int64_t g = G->g;
    A->box = 1;
    A->margin = ND_NONE;
    A->whole = 1;
    for (unsigned k = 0; k < G->d; k++) {
        int all = 2 * R + 1 >= g;
        int64_t lo = all ? 0 : -R, hi = all ? g - 1 : R, ck = c[k];
        unsigned m = 0;
        for (int64_t o = lo; o <= hi; o++) {
            int64_t j = all ? o : (ck + o + g) % g;
            int64_t u = all ? o - ck : o;            /* offset from c, unwrapped */
            if (all && 2 * u > g)
                u -= g;
            else if (all && 2 * u < -g)
                u += g;
            double a = u > 0 ? (double)(ck + u) * G->cell - x[k]
                     : u < 0 ? x[k] - (double)(ck + u + 1) * G->cell : 0;
            if (all && u != 0) {                     /* the other image */
                int64_t v = u > 0 ? u - g : u + g;
                double b = v > 0 ? (double)(ck + v) * G->cell - x[k]
                                 : x[k] - (double)(ck + v + 1) * G->cell;
                a = b < a ? b : a;
            }
            a = a > 0 ? a : 0;
            A->idx[k][m] = (uint32_t)j;
            A->gap[k][m] = a * a;
            A->outer[k][m] = (uint8_t)(u == R || u == -R);
            m++;
        }
        A->m[k] = m;
        A->whole &= all;
        A->box *= m;
        if (!all) {
            double below = x[k] - (double)(ck - R) * G->cell;
            double above = (double)(ck + R + 1) * G->cell - x[k];
            below = below < above ? below : above;
            A->margin = below < A->margin ? below : A->margin;
        }
    }
}

/* The ring R of A (every cell when whole), the cells below the threshold
 * (*best itself when fixed is 0) read into *best; stops early once *best
 * is at most stop. */
static void bc_scan(const struct smpi_ndg *G, const double *x, struct bc_axes *A, int64_t R,
                    double fixed, double stop, double *best)
{
    unsigned d = G->d, pos[SMPI_ND_MAX_DIMS] = { 0 };
    /* a fixed threshold: first per axis the cells whose own gap is below
     * it (the sum's terms are each at most the sum), in place */
    for (unsigned k = 0; fixed > 0 && k < d; k++) {
        unsigned m = 0;
        for (unsigned j = 0; j < A->m[k]; j++)
            if (A->gap[k][j] * (1 - 0x1p-40) < fixed) {
                A->idx[k][m] = A->idx[k][j];
                A->gap[k][m] = A->gap[k][j];
                A->outer[k][m] = A->outer[k][j];
                m++;
            }
        if (!(A->m[k] = m))
            return;
    }
    for (;;) {
        double lb = 0;
        int ring = R == 0 || A->whole;
        uint64_t cell = 0;
        for (unsigned k = 0; k < d; k++) {
            lb += A->gap[k][pos[k]];
            ring |= A->outer[k][pos[k]];
            cell += A->idx[k][pos[k]] * G->stride[k];
        }
        if (ring && lb * (1 - 0x1p-40) < (fixed > 0 ? fixed : *best))
            for (int64_t i = G->head[cell]; i >= 0; i = G->next[i]) {
                double e = dist2(G->pts + (uint64_t)i * d, x, d, 1);
                *best = e < *best ? e : *best;
            }
        if (*best <= stop)
            return;
        unsigned k = 0;
        while (k < d && ++pos[k] == A->m[k])
            pos[k++] = 0;
        if (k == d)
            return;
    }
}

static double nearest2_bc(const struct smpi_ndg *G, const double *x, double lo2, struct bc_axes *A)
{
    uint32_t c[SMPI_ND_MAX_DIMS];
    for (unsigned k = 0; k < G->d; k++)
        c[k] = cell_of(G, x[k]);
    double best = ND_NONE;
    for (int64_t R = 0; lo2 > 0; R++) {      /* the test */
        bc_axes_of(G, x, c, R, A);
        if (A->box > (double)G->count)
            return nearest2_all(G, x, lo2);
        bc_scan(G, x, A, R, lo2, lo2, &best);
        if (best <= lo2)
            return best;
        if (A->whole || lo2 < A->margin * A->margin * (1 - 0x1p-40))
            break;
    }
    best = ND_NONE;
    for (int64_t R = 0;; R++) {               /* the exact nearest */
        bc_axes_of(G, x, c, R, A);
        if (A->box > (double)G->count)
            return nearest2_all(G, x, lo2);
        bc_scan(G, x, A, R, 0, -1, &best);
        if (A->whole || best <= A->margin * A->margin * (1 - 0x1p-40))
            return best;
    }
}

int smpi_nd_best_candidate(unsigned d, uint64_t n, uint64_t k, uint64_t seed, double *pts)
{
    /* about one point per cell at the end */
    double gd = floor(smpi_rootn((double)n, d));
    gd = gd < 1 ? 1 : gd > ND_MAX_G ? ND_MAX_G : gd;
    while (smpi_pown(gd, d) > (double)ND_MAX_CELLS)
        gd--;
    struct smpi_ndg G;
    int rc = smpi_ndg_init(&G, d, (uint32_t)gd, 1);
    if (rc != SMP_OK) {
        smpi_ndg_free(&G);
        return rc;
    }
    struct bc_axes *A = malloc(sizeof *A);      /* 100 KB: not on the stack */
    if (!A) {
        smpi_ndg_free(&G);
        return SMP_ENOMEM;
    }
    struct smpi_pcg32 rng;
    smpi_pcg32_seed(&rng, seed, 0x6e646263u);
    double x[SMPI_ND_MAX_DIMS];
    for (uint64_t i = 0; i < n && rc == SMP_OK; i++) {
        double best = -1;
        uint64_t m = i ? k * i : 1;
        for (uint64_t c = 0; c < m; c++) {
            uniform_point(&rng, d, x);
            double e = nearest2_bc(&G, x, best, A);
            if (e > best) {
                best = e;
                for (unsigned j = 0; j < d; j++)
                    pts[i * d + j] = x[j];
            }
        }
        rc = smpi_ndg_insert(&G, pts + i * d);
    }
    free(A);
    smpi_ndg_free(&G);
    return rc;
}
