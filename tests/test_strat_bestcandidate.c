/* bestcandidate against Mitchell's algorithm written out literally: for the
 * i-th point draw k*i independent uniform candidates on the torus and keep
 * the farthest from the points accepted.  The library reveals the same
 * experiment lazily on the Voronoi diagram (best_candidate.c); here the
 * distribution of the nearest distance of its i-th point, over a fixed set
 * of seeds, is compared with the brute force's by a two-sample
 * Kolmogorov-Smirnov test: for the first points (drawn literally), later
 * ones (the Fenwick tree of covers), and with settings that send a fifth to a
 * third of the points through the bands below the tree's threshold, or straight to
 * the whole torus.  A sampler drawing k instead of k*i candidates fails
 * every case clearly (checked below, with the same statistic). */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"
#include "stratified/bluenoise/best_candidate.h"

/* The test's own generator: SplitMix64 (Steele, Lea, Flood 2014). */
static uint64_t sm_state;

static uint64_t sm_next(void)
{
    uint64_t z = (sm_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static double sm_unit(void)
{
    return (double)(sm_next() >> 11) * 0x1p-53;
}

static double torus_d2(const double *a, const double *b)
{
    double dx = fabs(a[0] - b[0]), dy = fabs(a[1] - b[1]);
    dx = fmin(dx, 1 - dx);
    dy = fmin(dy, 1 - dy);
    return dx * dx + dy * dy;
}

static double nearest(const double *pts, uint64_t count, const double *x)
{
    double m = 4;
    for (uint64_t j = 0; j < count; j++)
        m = fmin(m, torus_d2(pts + 2 * j, x));
    return sqrt(m);
}

/* Appends point `count` to pts by brute force from `cands` candidates;
 * returns its nearest distance. */
static double brute_next(double *pts, uint64_t count, uint64_t cands)
{
    double best = -1, x[2], keep[2] = { 0, 0 };
    for (uint64_t c = 0; c < cands; c++) {
        x[0] = sm_unit();
        x[1] = sm_unit();
        double d = nearest(pts, count, x);
        if (d > best) {
            best = d;
            keep[0] = x[0];
            keep[1] = x[1];
        }
    }
    pts[2 * count] = keep[0];
    pts[2 * count + 1] = keep[1];
    return best;
}

/* The settings of the library's work for the next library_points, NULL:
 * its own. */
static const struct smpi_bc_tuning *tuning;

/* The library's points 0..n-1 for a seed and k. */
static void library_points(uint64_t n, unsigned k, uint64_t seed, double *pts)
{
    if (tuning) {
        assert_int_equal(smpi_best_candidate(n, k, seed, tuning, pts), SMP_OK);
        return;
    }
    struct smp_params p;
    smp_params_default(&p);
    p.n = n;
    p.seed = seed;
    p.candidates = k;
    smp_sampler *s;
    assert_int_equal(smp_sampler_create("bestcandidate", &p, &s), SMP_OK);
    assert_int_equal(smp_sampler_fill(s, 0, n, pts), SMP_OK);
    smp_sampler_free(s);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The two-sample Kolmogorov-Smirnov statistic sup |F_a - F_b| (sorts). */
static double ks_statistic(double *a, size_t na, double *b, size_t nb)
{
    qsort(a, na, sizeof *a, cmp_double);
    qsort(b, nb, sizeof *b, cmp_double);
    size_t i = 0, j = 0;
    double d = 0;
    while (i < na && j < nb) {
        double t = fmin(a[i], b[j]);
        while (i < na && a[i] <= t)
            i++;
        while (j < nb && b[j] <= t)
            j++;
        d = fmax(d, fabs((double)i / (double)na - (double)j / (double)nb));
    }
    return d;
}

/* The 0.1% critical value of the two-sample KS statistic (asymptotic,
 * c(0.001) = 1.949). */
static double ks_critical(size_t na, size_t nb)
{
    return 1.949 * sqrt((double)(na + nb) / ((double)na * (double)nb));
}

enum { SEEDS = 500 };

/* Nearest distances of point i: the library's (seeds 1..SEEDS), and the
 * brute force's, a whole brute-force pattern from scratch (full), or the
 * library's first i points of other seeds and a brute-force point i
 * (prefix: independent of the library's samples, as KS requires). */
static double compare(uint64_t i, unsigned k, int full, uint64_t brute_factor)
{
    double *lib = malloc(SEEDS * sizeof *lib), *ref = malloc(SEEDS * sizeof *ref);
    double *pts = malloc(2 * (i + 1) * sizeof *pts);
    sm_state = 0x5eed0000u + i;
    for (uint64_t s = 0; s < SEEDS; s++) {
        library_points(i + 1, k, s + 1, pts);
        lib[s] = nearest(pts, i, pts + 2 * i);
        if (full) {
            pts[0] = sm_unit();
            pts[1] = sm_unit();
            for (uint64_t j = 1; j < i; j++)
                brute_next(pts, j, k * j);
        } else {
            library_points(i, k, 1000003 + s, pts);
        }
        ref[s] = brute_next(pts, i, brute_factor * i);
    }
    double d = ks_statistic(lib, SEEDS, ref, SEEDS);
    print_message("point %llu, k %u, brute force %llu i candidates%s: KS %.4f (0.1%%: %.4f)\n",
                  (unsigned long long)i, k, (unsigned long long)brute_factor,
                  full ? " from scratch" : "", d, ks_critical(SEEDS, SEEDS));
    free(lib);
    free(ref);
    free(pts);
    return d;
}

static void matches_mitchell_small(void **state)
{
    (void)state;
    static const uint64_t points[] = { 1, 2, 5, 12 };
    for (size_t t = 0; t < sizeof points / sizeof points[0]; t++) {
        double d = compare(points[t], 10, 1, 10);
        if (d > ks_critical(SEEDS, SEEDS))
            fail_msg("point %llu: KS %.4f > %.4f", (unsigned long long)points[t], d,
                     ks_critical(SEEDS, SEEDS));
    }
}

/* Past the first 20 points (drawn literally) the candidates come from the
 * tree of covers: the same test on the i-th point given i library points;
 * k = 3, 5 and 40 too (other binomial means). */
static void matches_mitchell_later(void **state)
{
    (void)state;
    static const struct { uint64_t i; unsigned k; } cases[] = {
        { 60, 10 }, { 150, 10 }, { 80, 3 }, { 50, 40 }, { 250, 4 } };
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        double d = compare(cases[t].i, cases[t].k, 0, cases[t].k);
        if (d > ks_critical(SEEDS, SEEDS))
            fail_msg("point %llu, k %u: KS %.4f > %.4f", (unsigned long long)cases[t].i,
                     cases[t].k, d, ks_critical(SEEDS, SEEDS));
    }
}

/* Settings that make B(t*) expect 1 to 2 candidates: a fifth to a third of
 * the points need the bands below t* (4 of them, then the whole torus), or,
 * with no bands, the whole torus at once; the distribution is the same. */
static void bands_match_mitchell(void **state)
{
    (void)state;
    uint64_t seen = 0;
    struct smpi_bc_tuning banded = { 2.0, 1.0, 4, &seen }, whole = { 2.0, 1.0, 0, &seen };
    static const struct { uint64_t i; unsigned k; int whole; } cases[] = {
        { 60, 10, 0 }, { 150, 4, 0 }, { 60, 10, 1 } };
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        seen = 0;
        tuning = cases[t].whole ? &whole : &banded;
        double d = compare(cases[t].i, cases[t].k, 0, cases[t].k);
        tuning = NULL;
        print_message("  bands revealed: %llu over %d seeds x 2 patterns\n", (unsigned long long)seen, SEEDS);
        /* a band for at least a tenth of the points of the 2 SEEDS patterns */
        if ((double)seen < 0.1 * 2 * SEEDS * (double)(cases[t].i - 20))
            fail_msg("point %llu: only %llu bands revealed", (unsigned long long)cases[t].i,
                     (unsigned long long)seen);
        if (d > ks_critical(SEEDS, SEEDS))
            fail_msg("point %llu, k %u%s: KS %.4f > %.4f", (unsigned long long)cases[t].i, cases[t].k,
                     cases[t].whole ? ", whole torus" : "", d, ks_critical(SEEDS, SEEDS));
    }
}

/* The test has power: a brute force with k candidates instead of k*i is
 * told apart from the library at the same critical value. */
static void wrong_candidate_count_is_rejected(void **state)
{
    (void)state;
    double d = compare(12, 10, 0, 1);      /* 12 candidates, not 10 * 12 */
    if (d <= 2 * ks_critical(SEEDS, SEEDS))
        fail_msg("KS %.4f: k candidates not told apart from k*i", d);
    d = compare(60, 10, 0, 5);             /* half the candidates */
    if (d <= ks_critical(SEEDS, SEEDS))
        fail_msg("KS %.4f: k*i/2 candidates not told apart from k*i", d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(matches_mitchell_small),
        cmocka_unit_test(matches_mitchell_later),
        cmocka_unit_test(bands_match_mitchell),
        cmocka_unit_test(wrong_candidate_count_is_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
