/* smp_optimize_lloyd against truth: a hand-built 2-D case whose Voronoi
 * cells on the torus are strips with closed-form centroids; a regular grid
 * (a fixed point: every cell a square centred on its site) moves by no more
 * than the probes' quadrature error; the energy over the test's own dense
 * random probe set (brute-force nearest sites) does not rise over the
 * iterations beyond that probe set's noise, and the library's own probe
 * energy never rises. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "sampling.h"

static double wrap(double t)
{
    t = fabs(t);
    return fmin(t, 1 - t);
}

/* Two sites at (0.2, 0.5) and (0.6, 0.5): on the torus the bisectors are
 * x = 0.4 and x = 0.9, the cells the strips (-0.1, 0.4) and (0.4, 0.9) of
 * full height, centroids (0.15, 0.5) and (0.65, 0.5). */
static void test_strips(void **state)
{
    (void)state;
    double x[4] = { 0.2, 0.5, 0.6, 0.5 };
    struct smp_optimize_report rep;
    assert_int_equal(smp_optimize_lloyd(x, 2, 2, 1, 3, &rep), SMP_OK);
    /* 128 probes: a quadrature to a few 1e-2 of the 0.5-wide cell */
    assert_close(x[0], 0.15, 0.02);
    assert_close(x[2], 0.65, 0.02);
    assert_close(x[1], 0.5, 0.03);
    assert_close(x[3], 0.5, 0.03);
    /* the energy of a strip of width w about its centre: w^2 / 12 + 1/12
     * (x and y); before, the sites are off centre by 0.05 */
    assert_close(rep.after, 0.25 / 12 + 1.0 / 12, 3e-3);
    assert_true(rep.after < rep.before);
}

static void test_grid_fixed(void **state)
{
    (void)state;
    for (unsigned d = 2; d <= 3; d++) {
        unsigned m = d == 2 ? 16 : 6;
        size_t n = d == 2 ? m * m : m * m * m;
        double *x = malloc(n * d * sizeof *x), *y = malloc(n * d * sizeof *y);
        for (size_t i = 0; i < n; i++) {
            size_t r = i;
            for (unsigned k = 0; k < d; k++, r /= m)
                x[i * d + k] = ((double)(r % m) + 0.5) / m;
        }
        for (size_t i = 0; i < n * d; i++)
            y[i] = x[i];
        assert_int_equal(smp_optimize_lloyd(y, n, d, 3, 1, NULL), SMP_OK);
        double worst = 0;
        for (size_t i = 0; i < n * d; i++)
            worst = fmax(worst, wrap(y[i] - x[i]));
        /* 64 probes a cell: their mean within a tenth of a cell of the
         * centre; a point off the grid would move by up to half a cell */
        if (!(worst < 0.1 / m))
            fail_msg("d=%u: a grid point moved by %.3g cells", d, worst * m);
        free(x);
        free(y);
    }
}

static uint64_t sm_state;

static double sm_unit(void)
{
    uint64_t z = (sm_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}

static double brute_energy(const double *x, size_t n, unsigned d, const double *probe, size_t m)
{
    double e = 0;
    for (size_t j = 0; j < m; j++) {
        double b = 1e300;
        for (size_t i = 0; i < n; i++) {
            double s = 0;
            for (unsigned k = 0; k < d; k++) {
                double t = wrap(probe[j * d + k] - x[i * d + k]);
                s += t * t;
            }
            b = fmin(b, s);
        }
        e += b;
    }
    return e / (double)m;
}

static void test_energy(void **state)
{
    (void)state;
    for (unsigned d = 2; d <= 3; d++) {
        size_t n = 100, m = 20000;
        double *x0 = malloc(n * d * sizeof *x0), *x = malloc(n * d * sizeof *x);
        double *probe = malloc(m * d * sizeof *probe);
        sm_state = d;
        for (size_t i = 0; i < n * d; i++)
            x0[i] = sm_unit();
        for (size_t i = 0; i < m * d; i++)
            probe[i] = sm_unit();
        double last_brute = brute_energy(x0, n, d, probe, m), last_lib = INFINITY;
        double start = last_brute;
        for (unsigned it = 1; it <= 16; it *= 2) {
            for (size_t i = 0; i < n * d; i++)
                x[i] = x0[i];
            struct smp_optimize_report rep;
            assert_int_equal(smp_optimize_lloyd(x, n, d, it, 5, &rep), SMP_OK);
            for (size_t i = 0; i < n * d; i++)
                assert_unit(x[i]);
            assert_true(rep.after <= rep.before);
            assert_true(rep.after <= last_lib * (1 + 1e-12));
            last_lib = rep.after;
            double e = brute_energy(x, n, d, probe, m);
            /* 2e4 probes: the energy known to about 1% */
            assert_true(e <= last_brute * 1.02);
            assert_close(e, rep.after, 0.05 * rep.after);
            last_brute = e;
        }
        /* relaxed from uniform: the energy drops clearly */
        assert_true(last_brute < 0.8 * start);
        free(x0);
        free(x);
        free(probe);
    }
}

/* 2-D, exact cells.  A product set X x Y (8 x 8 uneven coordinates): the
 * nearest site separates by axis, so its Voronoi cells are the rectangles
 * of the two 1-D Voronoi diagrams (midpoints on the circle), with closed
 * forms: centroid x' = (x_prev + 2 x + x_next) / 4 (the middle of the
 * cell [(x_prev + x)/2, (x + x_next)/2]), and per rectangle
 * [l, r] x [lo, hi] about its site (a, b) the moment
 * h ((r - a)^3 - (l - a)^3) / 3 + w ((hi - b)^3 - (lo - b)^3) / 3.  Every
 * cell's corner is four-cocircular: the degenerate case of the
 * triangulation. */
static const double px[8] = { 0.03, 0.15, 0.24, 0.40, 0.52, 0.61, 0.77, 0.88 };
static const double py[8] = { 0.05, 0.20, 0.31, 0.42, 0.50, 0.66, 0.79, 0.90 };

static void cell_1d(const double *c, int i, double *l, double *r)
{
    double prev = i ? c[i - 1] : c[7] - 1, next = i < 7 ? c[i + 1] : c[0] + 1;
    *l = (prev + c[i]) / 2;
    *r = (c[i] + next) / 2;
}

static double product_energy(const double *cx, const double *cy)
{
    double e = 0;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            double l, r, lo, hi;
            cell_1d(cx, i, &l, &r);
            cell_1d(cy, j, &lo, &hi);
            double a = cx[i], b = cy[j];
            e += (hi - lo) * (pow(r - a, 3) - pow(l - a, 3)) / 3
               + (r - l) * (pow(hi - b, 3) - pow(lo - b, 3)) / 3;
        }
    return e;
}

static void test_exact_product(void **state)
{
    (void)state;
    double x[128], cx[8], cy[8];
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            x[2 * (8 * i + j)] = px[i];
            x[2 * (8 * i + j) + 1] = py[j];
        }
    struct smp_optimize_report rep;
    assert_int_equal(smp_optimize_lloyd(x, 64, 2, 1, 1, &rep), SMP_OK);
    assert_int_equal(rep.kept, 1);
    for (int i = 0; i < 8; i++) {
        double l, r;
        cell_1d(px, i, &l, &r);
        cx[i] = (l + r) / 2;
        cell_1d(py, i, &l, &r);
        cy[i] = (l + r) / 2;
    }
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            double wx = cx[i] - floor(cx[i]), wy = cy[j] - floor(cy[j]);
            assert_close(x[2 * (8 * i + j)], wx, 1e-14);
            assert_close(x[2 * (8 * i + j) + 1], wy, 1e-14);
        }
    assert_close(rep.before, product_energy(px, py), 1e-15);
    assert_close(rep.after, product_energy(cx, cy), 1e-15);
}

/* A square lattice and a near-hexagonal one (rows of 16 a sixteenth apart,
 * odd rows shifted half a step, 14 rows of pitch 1/14: every cell a
 * point-symmetric hexagon round its site) are fixed points to rounding. */
static void test_exact_lattices(void **state)
{
    (void)state;
    for (int hex = 0; hex < 2; hex++) {
        size_t rows = hex ? 14 : 16, n = 16 * rows;
        double *x = malloc(2 * n * sizeof *x), *y = malloc(2 * n * sizeof *y);
        for (size_t r = 0, i = 0; r < rows; r++)
            for (size_t c = 0; c < 16; c++, i++) {
                x[2 * i] = ((double)c + (hex && r % 2 ? 0.75 : 0.25)) / 16;
                x[2 * i + 1] = ((double)r + 0.5) / (double)rows;
            }
        for (size_t i = 0; i < 2 * n; i++)
            y[i] = x[i];
        struct smp_optimize_report rep;
        assert_int_equal(smp_optimize_lloyd(y, n, 2, 5, 1, &rep), SMP_OK);
        assert_int_equal(rep.kept, 5);
        for (size_t i = 0; i < 2 * n; i++)
            assert_close(y[i], x[i], 1e-14);
        if (!hex)   /* a square of side h: h^4 / 6 about its centre */
            assert_close(rep.after, n * pow(1.0 / 16, 4) / 6, 1e-15);
        free(x);
        free(y);
    }
}

/* Random points: the exact energy never rises, iteration by iteration
 * (each run of `it` iterations from the same start is the previous run
 * continued), and it starts at the uniform set's value. */
static void test_exact_monotone(void **state)
{
    (void)state;
    size_t n = 500;
    double *x0 = malloc(2 * n * sizeof *x0), *x = malloc(2 * n * sizeof *x);
    sm_state = 77;
    for (size_t i = 0; i < 2 * n; i++)
        x0[i] = sm_unit();
    double last = INFINITY, first = 0;
    for (unsigned it = 1; it <= 12; it++) {
        for (size_t i = 0; i < 2 * n; i++)
            x[i] = x0[i];
        struct smp_optimize_report rep;
        assert_int_equal(smp_optimize_lloyd(x, n, 2, it, 9, &rep), SMP_OK);
        assert_int_equal(rep.kept, it);
        if (it == 1)
            first = rep.before;
        assert_close(rep.before, first, 0);
        if (!(rep.after <= last * (1 + 1e-13)))
            fail_msg("iteration %u: energy %.17g after %.17g", it, rep.after, last);
        last = rep.after;
    }
    /* the hexagonal optimum, 5 sqrt(3) / 54 / n (Fejes Toth's bound on the
     * normalised second moment, 0.0801875 per unit cell): approached, not passed */
    double hex = 5 * sqrt(3) / 54 / (double)n;
    assert_true(last >= hex);
    assert_true(last < 1.1 * hex);
    assert_true(first > 1.5 * hex);
    free(x0);
    free(x);
}

static void test_errors(void **state)
{
    (void)state;
    double x[6] = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 };
    assert_int_equal(smp_optimize_lloyd(x, 2, 4, 1, 1, NULL), SMP_EINVAL);
    assert_int_equal(smp_optimize_lloyd(x, 0, 2, 1, 1, NULL), SMP_EINVAL);
    assert_int_equal(smp_optimize_lloyd(NULL, 2, 2, 1, 1, NULL), SMP_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strips),
        cmocka_unit_test(test_grid_fixed),
        cmocka_unit_test(test_energy),
        cmocka_unit_test(test_exact_product),
        cmocka_unit_test(test_exact_lattices),
        cmocka_unit_test(test_exact_monotone),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
