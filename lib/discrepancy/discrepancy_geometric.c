/* Geometric measures of a point set: the smallest pairwise distance and the
 * mean nearest-neighbour distance, Euclidean or on the unit torus, through a
 * k-d tree (Bentley 1975; Friedman, Bentley and Finkel 1977): every point's
 * nearest neighbour in O(log N) expected, O(N log N) in all.  The search
 * prunes a subtree by the distance from the query to the subtree's box,
 * measured around the torus when asked, so one search covers every image. */
#include <math.h>
#include <stdlib.h>

#include "sampling.h"

enum { LEAF = 12 };

struct kdtree {
    const double *x;
    size_t n;
    unsigned d;
    int torus;
    size_t *perm;          /* points in tree order */
    unsigned char *axis;   /* split axis of the node whose pivot sits at perm[mid] */
    double *xs;            /* once built: the coordinates in tree order */
};

static double coord(const struct kdtree *t, size_t slot, unsigned k)
{
    return t->x[t->perm[slot] * t->d + k];
}

/* Reorders perm[lo, hi) so that perm[mid] holds the median along axis k
 * (Hoare's selection). */
static void select_median(struct kdtree *t, size_t lo, size_t hi, size_t mid, unsigned k)
{
    while (hi - lo > 1) {
        double pivot = coord(t, lo + (hi - lo) / 2, k);
        size_t i = lo, j = hi - 1;
        while (i <= j) {
            while (coord(t, i, k) < pivot) i++;
            while (coord(t, j, k) > pivot) j--;
            if (i <= j) {
                size_t s = t->perm[i];
                t->perm[i] = t->perm[j];
                t->perm[j] = s;
                i++;
                if (j == 0) break;
                j--;
            }
        }
        if (mid <= j) hi = j + 1;
        else if (mid >= i) lo = i;
        else return;
    }
}

/* The axis along which perm[lo, hi) spreads widest. */
static unsigned widest_axis(const struct kdtree *t, size_t lo, size_t hi)
{
    unsigned best = 0;
    double spread = -1;
    for (unsigned k = 0; k < t->d; k++) {
        double mn = INFINITY, mx = -INFINITY;
        for (size_t i = lo; i < hi; i += 1 + (hi - lo) / 64) {
            double v = coord(t, i, k);
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
        }
        if (mx - mn > spread) {
            spread = mx - mn;
            best = k;
        }
    }
    return best;
}

static void build(struct kdtree *t, size_t lo, size_t hi)
{
    if (hi - lo <= LEAF)
        return;
    size_t mid = lo + (hi - lo) / 2;
    unsigned k = widest_axis(t, lo, hi);
    select_median(t, lo, hi, mid, k);
    t->axis[mid] = (unsigned char)k;
    build(t, lo, mid);
    build(t, mid + 1, hi);
}

static double axis_distance(double a, double b, int torus)
{
    double g = fabs(a - b);
    return torus && 1.0 - g < g ? 1.0 - g : g;
}

/* Distance from q to the interval [lo, hi], the short way round on a torus. */
static double interval_gap(double q, double lo, double hi, int torus)
{
    if (q >= lo && q <= hi)
        return 0;
    double g = q < lo ? lo - q : q - hi;
    if (torus) {
        double wrap = q < lo ? q + 1.0 - hi : lo + 1.0 - q;
        g = wrap < g ? wrap : g;
    }
    return g;
}

struct query {
    const double *q;
    size_t self;
    double best;           /* squared distance of the nearest so far */
    double *lo, *hi, *gap; /* the current box and the query's gap to it per axis */
};

static void consider(const struct kdtree *t, struct query *s, size_t slot)
{
    if (slot == s->self)
        return;
    const double *p = t->xs + slot * t->d, *q = s->q;
    double r = 0;
    unsigned k = 0;
    /* four axes between tests of the bound (the test is a branch), summed
     * in order, so the same bits as one at a time; the plane's loop apart
     * from the torus's, without the wrap's compare (one loop calling
     * axis_distance for both measured 5% slower in the plane and 12% on the
     * torus, 8-D, 2^14 points) */
    if (t->torus) {
        for (; k + 4 <= t->d && r < s->best; k += 4) {
            double a = axis_distance(q[k], p[k], 1), b = axis_distance(q[k + 1], p[k + 1], 1);
            double c = axis_distance(q[k + 2], p[k + 2], 1), e = axis_distance(q[k + 3], p[k + 3], 1);
            r = r + a * a + b * b + c * c + e * e;
        }
        for (; k < t->d && r < s->best; k++) {
            double g = axis_distance(q[k], p[k], 1);
            r += g * g;
        }
    } else {
        for (; k + 4 <= t->d && r < s->best; k += 4) {
            double a = q[k] - p[k], b = q[k + 1] - p[k + 1], c = q[k + 2] - p[k + 2],
                   e = q[k + 3] - p[k + 3];
            r = r + a * a + b * b + c * c + e * e;
        }
        for (; k < t->d && r < s->best; k++)
            r += (q[k] - p[k]) * (q[k] - p[k]);
    }
    if (r < s->best)
        s->best = r;
}

static void search(const struct kdtree *t, struct query *s, size_t lo, size_t hi, double box2);

/* Visits the child of axis k on [nlo, nhi] if its box can hold a nearer point. */
static void visit_child(const struct kdtree *t, struct query *s, size_t lo, size_t hi,
                        unsigned k, double nlo, double nhi, double box2)
{
    double olo = s->lo[k], ohi = s->hi[k], og = s->gap[k];
    double g = interval_gap(s->q[k], nlo, nhi, t->torus);
    double nbox = box2 - og * og + g * g;
    if (nbox < s->best) {
        s->lo[k] = nlo;
        s->hi[k] = nhi;
        s->gap[k] = g;
        search(t, s, lo, hi, nbox);
        s->lo[k] = olo;
        s->hi[k] = ohi;
        s->gap[k] = og;
    }
}

static void search(const struct kdtree *t, struct query *s, size_t lo, size_t hi, double box2)
{
    if (hi - lo <= LEAF) {
        for (size_t i = lo; i < hi; i++)
            consider(t, s, i);
        return;
    }
    size_t mid = lo + (hi - lo) / 2;
    unsigned k = t->axis[mid];
    double pv = t->xs[mid * t->d + k];
    consider(t, s, mid);
    double klo = s->lo[k], khi = s->hi[k];
    if (s->q[k] < pv) {    /* the near side first */
        visit_child(t, s, lo, mid, k, klo, pv, box2);
        visit_child(t, s, mid + 1, hi, k, pv, khi, box2);
    } else {
        visit_child(t, s, mid + 1, hi, k, pv, khi, box2);
        visit_child(t, s, lo, mid, k, klo, pv, box2);
    }
}

/* A share of the searches: the slots of task k, in tree order. */
struct nn_tasks {
    const struct kdtree *t;
    size_t chunk;
    double *dist;
};

static void nn_task(void *arg, size_t k)
{
    const struct nn_tasks *a = arg;
    const struct kdtree *t = a->t;
    unsigned d = t->d;
    double box[3 * 255];           /* d <= 255: this task's box, its own */
    struct query s = {.lo = box, .hi = box + d, .gap = box + 2 * d};
    size_t end = (k + 1) * a->chunk < t->n ? (k + 1) * a->chunk : t->n;
    for (size_t i = k * a->chunk; i < end; i++) {
        for (unsigned j = 0; j < d; j++) {
            s.lo[j] = 0;
            s.hi[j] = 1;
            s.gap[j] = 0;
        }
        s.q = t->xs + i * d;
        s.self = i;
        s.best = INFINITY;
        search(t, &s, 0, t->n, 0.0);
        a->dist[t->perm[i]] = sqrt(s.best);
    }
}

/* dist[i] = distance from point i to its nearest other point.  The
 * coordinates are copied in tree order and the points queried in that
 * order: the leaves a query reads are contiguous, and mostly those the
 * query before it read.  The queries are split into tasks of consecutive
 * slots for par; each writes its own entries of dist. */
static int nearest_distances(const double *x, size_t n, unsigned d, int torus,
                             const struct smp_parallel *par, double *dist)
{
    struct kdtree t = {x, n, d, torus, malloc(n * sizeof(size_t)), malloc(n),
                       malloc(n * (size_t)d * sizeof(double))};
    int rc = t.perm && t.axis && t.xs ? SMP_OK : SMP_ENOMEM;
    if (rc == SMP_OK) {
        for (size_t i = 0; i < n; i++)
            t.perm[i] = i;
        build(&t, 0, n);
        for (size_t i = 0; i < n; i++)
            for (unsigned k = 0; k < d; k++)
                t.xs[i * d + k] = x[t.perm[i] * d + k];
        size_t tasks = par ? 64 : 1;
        struct nn_tasks a = {&t, (n + tasks - 1) / tasks, dist};
        tasks = (n + a.chunk - 1) / a.chunk;
        if (par)
            par->run(par->ctx, tasks, nn_task, &a);
        else
            nn_task(&a, 0);
    }
    free(t.perm);
    free(t.axis);
    free(t.xs);
    return rc;
}

int smp_nn_stats_parallel(const double *x, size_t n, unsigned d, int torus,
                          const struct smp_parallel *par, double *min_out, double *mean_out)
{
    if (!x || n < 2 || d == 0 || d > 255)
        return SMP_EINVAL;
    double *dist = malloc(n * sizeof *dist);
    if (!dist)
        return SMP_ENOMEM;
    int rc = nearest_distances(x, n, d, torus, par, dist);
    if (rc == SMP_OK) {
        double mn = INFINITY, sum = 0, comp = 0;
        for (size_t i = 0; i < n; i++) {      /* in the points' order: any threads */
            mn = dist[i] < mn ? dist[i] : mn;
            double y = dist[i] - comp, s = sum + y;   /* Kahan's summation */
            comp = (s - sum) - y;
            sum = s;
        }
        if (min_out) *min_out = mn;
        if (mean_out) *mean_out = sum / (double)n;
    }
    free(dist);
    return rc;
}

int smp_nn_stats(const double *x, size_t n, unsigned d, int torus, double *min_out,
                 double *mean_out)
{
    return smp_nn_stats_parallel(x, n, d, torus, NULL, min_out, mean_out);
}

int smp_min_distance(const double *x, size_t n, unsigned d, int torus, double *dist)
{
    return dist ? smp_nn_stats(x, n, d, torus, dist, NULL) : SMP_EINVAL;
}

int smp_mean_nn_distance(const double *x, size_t n, unsigned d, int torus, double *mean)
{
    return mean ? smp_nn_stats(x, n, d, torus, NULL, mean) : SMP_EINVAL;
}

double smp_hex_spacing(size_t n)
{
    /* n hexagonal cells of side-to-side spacing s tile the unit area:
     * n (sqrt(3)/2) s^2 = 1 (Lagae and Dutre 2008, PSA's normalisation). */
    return sqrt(2.0 / (sqrt(3.0) * (double)n));
}
