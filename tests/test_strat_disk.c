/* poisson, bridson, bestcandidate: minimum distances by brute force over
 * all pairs, maximality by a fine grid of probe points, SMP_EFULL when N
 * cannot fit (an error, no sampler: run under ASan, SANITIZE=1, a set left
 * behind is a leak), n = 0 for as many as fit, the radius derived from N,
 * the tiling API. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"

#define PI 3.14159265358979323846

struct set { smp_sampler *s; uint64_t n; double *xy; int rc; };

/* smp_sampler_create with these parameters, *s preset to a pointer that
 * the call must overwrite (with NULL on every error). */
static int create_rc(const char *name, uint64_t n, double r, int torus, uint64_t seed,
                     smp_sampler **s)
{
    struct smp_params p;
    smp_params_default(&p);
    p.n = n;
    p.radius = r;
    p.torus = torus;
    p.seed = seed;
    *s = (smp_sampler *)&p;         /* a pointer that must be overwritten */
    return smp_sampler_create(name, &p, s);
}

static struct set make(const char *name, uint64_t n, double r, int torus, uint64_t seed)
{
    struct set st;
    st.rc = create_rc(name, n, r, torus, seed, &st.s);
    if (st.rc != SMP_OK)
        fail_msg("%s n=%llu r=%g: %s", name, (unsigned long long)n, r, smp_strerror(st.rc));
    st.n = smp_sampler_count(st.s);
    st.xy = malloc(2 * st.n * sizeof *st.xy);
    assert_int_equal(smp_sampler_fill(st.s, 0, st.n, st.xy), SMP_OK);
    for (uint64_t k = 0; k < 2 * st.n; k++)
        assert_unit(st.xy[k]);
    return st;
}

static void drop(struct set *st)
{
    smp_sampler_free(st->s);
    free(st->xy);
}

static double d2(const double *a, double x, double y, int torus)
{
    double dx = fabs(a[0] - x), dy = fabs(a[1] - y);
    if (torus) {
        dx = fmin(dx, 1 - dx);
        dy = fmin(dy, 1 - dy);
    }
    return dx * dx + dy * dy;
}

static double min_distance(const struct set *st, int torus)
{
    double m = 4;
    for (uint64_t i = 0; i < st->n; i++)
        for (uint64_t j = 0; j < i; j++)
            m = fmin(m, d2(st->xy + 2 * i, st->xy[2 * j], st->xy[2 * j + 1], torus));
    return sqrt(m);
}

/* Probes of a 500 x 500 grid farther than 2r from every point: places
 * where another point would still fit. */
static unsigned room_left(const struct set *st, double r, int torus)
{
    unsigned free_probes = 0;
    for (unsigned a = 0; a < 500; a++)
        for (unsigned b = 0; b < 500; b++) {
            double x = (a + 0.5) / 500, y = (b + 0.5) / 500;
            int covered = 0;
            for (uint64_t i = 0; i < st->n && !covered; i++)
                covered = d2(st->xy + 2 * i, x, y, torus) < 4 * r * r;
            free_probes += !covered;
        }
    return free_probes;
}

static void filled_disks_are_poisson_and_maximal(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson" };
    for (int k = 0; k < 2; k++)
        for (int torus = 0; torus <= 1; torus++) {
            double r = 0.02;
            struct set st = make(names[k], 0, r, torus, 3);   /* as many as fit */
            /* N pi r^2 of a filled set: 0.4 .. 0.7 (random packing jams near 0.55) */
            double phi = st.n * PI * r * r;
            if (phi < 0.4 || phi > 0.75)
                fail_msg("%s: %llu points, density %.3f", names[k], (unsigned long long)st.n, phi);
            if (min_distance(&st, torus) < 2 * r)
                fail_msg("%s torus=%d: min distance %.6f < 2r", names[k], torus, min_distance(&st, torus));
            unsigned room = room_left(&st, r, torus);
            if (room)
                fail_msg("%s torus=%d: %u probes have room for another point", names[k], torus, room);
            drop(&st);
        }
}

static void stops_at_n_with_the_distance_kept(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson" };
    for (int k = 0; k < 2; k++) {
        struct set st = make(names[k], 300, 0.01, 0, 5);
        assert_int_equal(st.rc, SMP_OK);
        assert_int_equal(st.n, 300);
        assert_true(min_distance(&st, 0) >= 0.02);
        drop(&st);
    }
}

/* SMP_EFULL: an error, *out NULL, nothing to free (under ASan a set kept
 * alive inside would show as a leak at exit). */
static void efull_when_n_cannot_fit(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson" };
    for (int k = 0; k < 2; k++) {
        /* r = 0.2: disks 0.4 apart, at most a handful fit in the square */
        smp_sampler *s;
        assert_int_equal(create_rc(names[k], 100, 0.2, 0, 1, &s), SMP_EFULL);
        assert_null(s);
        smp_sampler_free(s);                    /* free(NULL): harmless */
        struct set st = make(names[k], 0, 0.2, 0, 1);
        assert_true(st.n >= 1 && st.n < 20);
        assert_true(min_distance(&st, 0) >= 0.4);
        drop(&st);
    }
}

/* n = 0 at a radius: the maximal set, whose size M is exactly where the
 * error starts: n = M gives the same points, n = M + 1 SMP_EFULL. */
static void as_many_as_fit_is_where_efull_starts(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson" };
    const double radii[] = { 0.2, 0.05, 0.013 };
    for (int k = 0; k < 2; k++)
        for (int torus = 0; torus <= 1; torus++)
            for (size_t j = 0; j < sizeof radii / sizeof radii[0]; j++) {
                struct set all = make(names[k], 0, radii[j], torus, 11);
                struct set exact = make(names[k], all.n, radii[j], torus, 11);
                assert_int_equal(exact.n, all.n);
                assert_memory_equal(exact.xy, all.xy, 2 * all.n * sizeof(double));
                smp_sampler *s;
                assert_int_equal(create_rc(names[k], all.n + 1, radii[j], torus, 11, &s), SMP_EFULL);
                assert_null(s);
                assert_int_equal(smp_sampler_create_family(k ? &smp_family_bridson : &smp_family_poisson,
                                                           &(struct smp_params){ .dims = 2, .n = all.n + 7,
                                                               .seed = 11, .radius = radii[j],
                                                               .torus = torus, .jitter = 1 }, &s),
                                 SMP_EFULL);
                assert_null(s);
                drop(&all);
                drop(&exact);
            }
    /* n = 0 needs a radius, and is for the disk samplers only */
    smp_sampler *s;
    assert_int_equal(create_rc("poisson", 0, 0, 0, 1, &s), SMP_EINVAL);
    assert_null(s);
    assert_int_equal(create_rc("bridson", 0, 0, 1, 1, &s), SMP_EINVAL);
    assert_int_equal(create_rc("bestcandidate", 0, 0.1, 0, 1, &s), SMP_EINVAL);
    assert_int_equal(create_rc("jitter", 0, 0.1, 0, 1, &s), SMP_EINVAL);
    assert_null(s);
}

static void radius_from_n(void **state)
{
    (void)state;
    static const uint64_t ns[] = { 1, 2, 10, 1000, 3000 };
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        struct set a = make("poisson", ns[k], 0, 0, 2), b = make("bridson", ns[k], 0, 1, 2);
        assert_int_equal(a.rc, SMP_OK);
        assert_int_equal(b.rc, SMP_OK);
        assert_int_equal(a.n, ns[k]);
        assert_int_equal(b.n, ns[k]);
        if (ns[k] >= 1000) {
            /* documented: N pi r^2 = 0.5 (poisson), 0.60 (bridson), less 5%/3% a retry */
            assert_true(min_distance(&a, 0) >= 2 * 0.9 * sqrt(0.5 / (PI * ns[k])));
            assert_true(min_distance(&b, 1) >= 2 * 0.9 * sqrt(0.60 / (PI * ns[k])));
        }
        drop(&a);
        drop(&b);
    }
}

static void bad_parameters(void **state)
{
    (void)state;
    struct smp_params p;
    smp_params_default(&p);
    smp_sampler *s;
    p.dims = 1;
    assert_int_equal(smp_sampler_create("poisson", &p, &s), SMP_EINVAL);
    p.dims = 9;                  /* 3 to 8 are taken (nd_disk.c) */
    assert_int_equal(smp_sampler_create("bridson", &p, &s), SMP_ERANGE);
    p.dims = 2;
    p.radius = 0.5;
    assert_int_equal(smp_sampler_create("poisson", &p, &s), SMP_EINVAL);
    p.radius = 1e-7;                /* a grid far too large */
    assert_int_equal(smp_sampler_create("bridson", &p, &s), SMP_ERANGE);
}

/* Mitchell's pattern, toroidal: documented bound, min distance at least 0.6
 * of the hexagonal-packing distance sqrt(2 / (sqrt(3) N)) (measured 0.70 to
 * 0.74 for N = 250..2000, k = 10). */
static void bestcandidate_spacing(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 3; seed++) {
        struct set st = make("bestcandidate", 800, 0, 0, seed);
        assert_int_equal(st.rc, SMP_OK);
        double hex = sqrt(2 / (sqrt(3.0) * 800));
        double m = min_distance(&st, 1);
        if (m < 0.6 * hex)
            fail_msg("seed %llu: min distance %.5f < 0.6 x %.5f", (unsigned long long)seed, m, hex);
        /* random points would do far worse: the expected minimum over N^2/2
         * pairs is about 1 / (N sqrt(pi/2)) ~ 1e-3 here */
        drop(&st);
    }
    /* progressive: the first 100 points are a best-candidate pattern too */
    struct set st = make("bestcandidate", 800, 0, 0, 1);
    st.n = 100;
    assert_true(min_distance(&st, 1) >= 0.6 * sqrt(2 / (sqrt(3.0) * 100)));
    st.n = 800;
    drop(&st);
}

static void tiled_pattern(void **state)
{
    (void)state;
    struct set st = make("bestcandidate", 64, 0, 0, 4);
    double xy[2];
    assert_int_equal(smp_tile_point(st.s, 2.0, 3, -2, 5, xy), SMP_OK);
    assert_double_eq(xy[0], (3 + st.xy[10]) * 2.0);
    assert_double_eq(xy[1], (-2 + st.xy[11]) * 2.0);
    assert_int_equal(smp_tile_point(st.s, 2.0, 0, 0, 64, xy), SMP_ERANGE);
    assert_int_equal(smp_tile_point(st.s, 0.0, 0, 0, 0, xy), SMP_EINVAL);
    /* a window of 3 x 2 tiles holds 6 N points; across the seams the
     * toroidal spacing holds */
    double out[2 * 6 * 64];
    uint64_t found;
    assert_int_equal(smp_tile_window(st.s, 1.0, -1, 0, 2, 2, out, 6 * 64, &found), SMP_OK);
    assert_int_equal(found, 6 * 64);
    double m = 4;
    for (uint64_t i = 0; i < found; i++)
        for (uint64_t j = 0; j < i; j++) {
            double dx = out[2 * i] - out[2 * j], dy = out[2 * i + 1] - out[2 * j + 1];
            m = fmin(m, dx * dx + dy * dy);
        }
    assert_close(sqrt(m), min_distance(&st, 1), 1e-12);
    assert_int_equal(smp_tile_window(st.s, 1.0, 0, 0, 1, 1, out, 10, &found), SMP_ERANGE);
    assert_int_equal(found, 64);
    drop(&st);
}

static void deterministic(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson", "bestcandidate" };
    for (int k = 0; k < 3; k++) {
        struct set a = make(names[k], 200, 0, 0, 8), b = make(names[k], 200, 0, 0, 8);
        struct set c = make(names[k], 200, 0, 0, 9);
        assert_memory_equal(a.xy, b.xy, 400 * sizeof(double));
        assert_memory_not_equal(a.xy, c.xy, 400 * sizeof(double));
        drop(&a);
        drop(&b);
        drop(&c);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(filled_disks_are_poisson_and_maximal),
        cmocka_unit_test(stops_at_n_with_the_distance_kept),
        cmocka_unit_test(efull_when_n_cannot_fit),
        cmocka_unit_test(as_many_as_fit_is_where_efull_starts),
        cmocka_unit_test(radius_from_n),
        cmocka_unit_test(bad_parameters),
        cmocka_unit_test(bestcandidate_spacing),
        cmocka_unit_test(tiled_pattern),
        cmocka_unit_test(deterministic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
