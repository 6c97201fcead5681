/* The Delaunay triangulation of the torus (lib/stratified/bluenoise/delaunay_torus.c) against
 * its definition: every triangle counterclockwise, 2 n triangles for n
 * points (Euler's formula on the torus, V - E + F = 0 with E = 3F/2), every
 * edge met by its twin across it, areas summing to the square's, and no
 * point strictly inside any triangle's circumcircle, checked against every
 * point's nine images by brute force.  Random points, then points of a
 * regular grid (four on every small circle: the degenerate case the exact
 * predicates exist for) inserted among them. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "stratified/bluenoise/delaunay_torus.h"
#include "stratified/bluenoise/exact_predicates.h"

static uint64_t rng_state;

static double unit_on_grid(void)
{
    rng_state = rng_state * 6364136223846793005u + 1442695040888963407u;
    return (double)(rng_state >> 12) * 0x1p-52;      /* a multiple of 2^-52 */
}

/* The checks of the header over the first n points. */
static void check_triangulation(const struct smpi_dt *dt, const double *xy, size_t n)
{
    assert_int_equal(dt->count, 2 * n);
    double area = 0;
    for (size_t t = 0; t < dt->count; t++) {
        const struct smpi_dt_tri *tr = dt->t + t;
        double p[3][2];
        for (int k = 0; k < 3; k++)
            smpi_dt_vertex(dt, (int32_t)t, k, p[k]);
        assert_int_equal(smpi_orient2d_sign(p[0], p[1], p[2]), 1);
        area += ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0])) / 2;
        for (int e = 0; e < 3; e++) {
            int32_t nb = tr->nbr[e];
            assert_true(nb >= 0 && (size_t)nb < dt->count);
            assert_int_equal(dt->t[nb].nbr[tr->nbr_e[e]], (int32_t)t);
            /* the shared edge, reversed, at the same place once shifted */
            int s[2], j = tr->nbr_e[e];
            smpi_dt_nbr_shift(dt, (int32_t)t, e, s);
            double a[2], b[2];
            smpi_dt_vertex(dt, nb, (j + 2) % 3, a);
            smpi_dt_vertex(dt, nb, (j + 1) % 3, b);
            assert_double_eq(a[0] + s[0], p[(e + 1) % 3][0]);
            assert_double_eq(a[1] + s[1], p[(e + 1) % 3][1]);
            assert_double_eq(b[0] + s[0], p[(e + 2) % 3][0]);
            assert_double_eq(b[1] + s[1], p[(e + 2) % 3][1]);
        }
        for (size_t i = 0; i < n; i++)
            for (int dx = -1; dx <= 1; dx++)
                for (int dy = -1; dy <= 1; dy++) {
                    double q[2] = { xy[2 * i] + dx, xy[2 * i + 1] + dy };
                    if (smpi_incircle_sign(p[0], p[1], p[2], q) > 0)
                        fail_msg("point %zu (%+d, %+d) inside the circle of triangle %zu", i, dx, dy, t);
                }
    }
    assert_close(area, 1.0, 1e-12);
}

static void random_points(void **state)
{
    (void)state;
    enum { N = 600, FIRST = 100 };
    double *xy = malloc(2 * N * sizeof *xy);
    rng_state = 12345;
    for (size_t i = 0; i < 2 * N; i++)
        xy[i] = unit_on_grid();
    struct smpi_dt dt;
    assert_int_equal(smpi_dt_build(&dt, xy, FIRST, N), 0);
    check_triangulation(&dt, xy, FIRST);
    for (size_t i = FIRST; i < N; i++) {
        assert_int_equal(smpi_dt_insert(&dt, (int32_t)i, (int32_t)(i % dt.count)), 0);
        /* the bookkeeping of the insertion: two triangles more */
        assert_int_equal(dt.ncreated, dt.nkilled + 2);
    }
    check_triangulation(&dt, xy, N);
    smpi_dt_free(&dt);
    free(xy);
}

static void cocircular_grid(void **state)
{
    (void)state;
    enum { FIRST = 60, G = 16, N = FIRST + G * G };
    double *xy = malloc(2 * N * sizeof *xy);
    rng_state = 777;
    for (size_t i = 0; i < 2 * FIRST; i++)
        xy[i] = unit_on_grid();
    for (size_t i = 0; i < G * G; i++) {
        xy[2 * (FIRST + i)] = (double)(i % G) / G + 1.0 / 64;     /* exact */
        xy[2 * (FIRST + i) + 1] = (double)(i / G) / G + 1.0 / 64;
    }
    struct smpi_dt dt;
    assert_int_equal(smpi_dt_build(&dt, xy, FIRST, N), 0);
    for (size_t i = FIRST; i < N; i++)
        assert_int_equal(smpi_dt_insert(&dt, (int32_t)i, 0), 0);
    check_triangulation(&dt, xy, N);
    smpi_dt_free(&dt);
    free(xy);
}

/* Too few points for the torus (a circumradius of 1/5 or more): refused. */
static void sparse_points_refused(void **state)
{
    (void)state;
    double xy[6] = { 0.1, 0.1, 0.6, 0.3, 0.3, 0.7 };
    struct smpi_dt dt;
    assert_int_equal(smpi_dt_build(&dt, xy, 3, 3), 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_points),
        cmocka_unit_test(cocircular_grid),
        cmocka_unit_test(sparse_points_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
