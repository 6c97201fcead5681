/* smpi_orient2d_sign, smpi_incircle_sign: exact signs checked against closed
 * forms (collinear points c = a + q u, Pythagorean points on a circle, one
 * grid step in or out), against a reference written here (the 3 x 3 and
 * 4 x 4 determinants with rows (x, y, 1) and (x, y, x^2 + y^2, 1) of the
 * absolute coordinates, by Laplace expansion in sign-magnitude base-2^16
 * integers: neither the differences nor the arithmetic of the library), and
 * by their antisymmetry.  Each group also counts the cases where the plain
 * double determinant has the wrong sign, and requires some: the exact path
 * is exercised, not only the filter. */
#include "check.h"

#include <math.h>
#include <stdlib.h>

#include "stratified/bluenoise/exact_predicates.h"

/* Points in grid units (multiples of 2^-52), as the predicates see them. */
struct gp { int64_t x, y; };

static uint64_t rng = 0x9e3779b97f4a7c15u;

static uint64_t next_u64(void)
{
    uint64_t z = (rng += 0x9e3779b97f4a7c15u);   /* splitmix64 */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* Uniform in [-m, m]. */
static int64_t uniform(int64_t m)
{
    return (int64_t)(next_u64() % (uint64_t)(2 * m + 1)) - m;
}

static int sgn(double v)
{
    return (v > 0) - (v < 0);
}

/* k 2^-52, which the test requires to be a double (|k| < 2^54, even when
 * |k| >= 2^53). */
static double grid(int64_t k)
{
    double v = (double)k * 0x1p-52;
    assert_true(v * 0x1p52 == (double)k && (int64_t)(v * 0x1p52) == k);
    assert_true(v > -4.0 && v < 4.0);
    return v;
}

static void to_xy(struct gp p, double out[2])
{
    out[0] = grid(p.x);
    out[1] = grid(p.y);
}

static int orient(struct gp a, struct gp b, struct gp c)
{
    double pa[2], pb[2], pc[2];
    to_xy(a, pa);
    to_xy(b, pb);
    to_xy(c, pc);
    return smpi_orient2d_sign(pa, pb, pc);
}

static int incircle(struct gp a, struct gp b, struct gp c, struct gp d)
{
    double pa[2], pb[2], pc[2], pd[2];
    to_xy(a, pa);
    to_xy(b, pb);
    to_xy(c, pc);
    to_xy(d, pd);
    return smpi_incircle_sign(pa, pb, pc, pd);
}

/* The determinants evaluated plainly in double: what a filter-only
 * predicate would answer. */
static int naive_orient(struct gp a, struct gp b, struct gp c)
{
    double ax = grid(a.x), ay = grid(a.y), bx = grid(b.x), by = grid(b.y);
    double cx = grid(c.x), cy = grid(c.y);
    return sgn((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

static int naive_incircle(struct gp a, struct gp b, struct gp c, struct gp d)
{
    double dx = grid(d.x), dy = grid(d.y);
    double adx = grid(a.x) - dx, ady = grid(a.y) - dy;
    double bdx = grid(b.x) - dx, bdy = grid(b.y) - dy;
    double cdx = grid(c.x) - dx, cdy = grid(c.y) - dy;
    double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy;
    double cl = cdx * cdx + cdy * cdy;
    return sgn(adx * (bdy * cl - cdy * bl) - ady * (bdx * cl - cdx * bl)
               + al * (bdx * cdy - cdx * bdy));
}

/* ---- The reference: sign-magnitude integers of 16 base-2^16 digits. ---- */

enum { DIGITS = 16 };
struct big { int neg; uint32_t d[DIGITS]; };

static struct big big_from(int64_t v)
{
    struct big r = {0, {0}};
    uint64_t m = v < 0 ? 0 - (uint64_t)v : (uint64_t)v;
    r.neg = v < 0;
    for (int i = 0; i < 4; i++)
        r.d[i] = (uint32_t)(m >> (16 * i)) & 0xffffu;
    return r;
}

static struct big big_mul(struct big a, struct big b)
{
    uint64_t acc[2 * DIGITS] = {0};
    for (int i = 0; i < DIGITS; i++)
        for (int j = 0; j < DIGITS; j++)
            acc[i + j] += (uint64_t)a.d[i] * b.d[j];
    struct big r = {a.neg != b.neg, {0}};
    uint64_t carry = 0;
    for (int k = 0; k < 2 * DIGITS; k++) {
        uint64_t t = acc[k] + carry;
        if (k < DIGITS)
            r.d[k] = (uint32_t)(t & 0xffffu);
        else
            assert_true((t & 0xffffu) == 0);   /* no overflow of the reference */
        carry = t >> 16;
    }
    return r;
}

static int mag_cmp(const struct big *a, const struct big *b)
{
    for (int i = DIGITS - 1; i >= 0; i--)
        if (a->d[i] != b->d[i])
            return a->d[i] < b->d[i] ? -1 : 1;
    return 0;
}

/* a + b: magnitudes added for equal signs, else the smaller subtracted from
 * the larger, which gives the sign. */
static struct big big_add(struct big a, struct big b)
{
    int same = a.neg == b.neg;
    if (!same && mag_cmp(&a, &b) < 0) {
        struct big t = a;
        a = b;
        b = t;
    }
    int64_t carry = 0;
    for (int i = 0; i < DIGITS; i++) {
        int64_t t = (int64_t)a.d[i] + (same ? (int64_t)b.d[i] : -(int64_t)b.d[i]) + carry;
        carry = t < 0 ? -1 : t >> 16;
        a.d[i] = (uint32_t)(t & 0xffff);
    }
    assert_true(carry == 0);
    return a;
}

static int big_sign(struct big a)
{
    for (int i = 0; i < DIGITS; i++)
        if (a.d[i])
            return a.neg ? -1 : 1;
    return 0;
}

/* det of the n x n matrix m (n <= 4), rows from `row` on, columns in
 * `cols` (a bit mask): Laplace expansion along the first remaining row. */
static struct big laplace(struct big m[4][4], int n, int row, unsigned cols)
{
    if (row == n)
        return big_from(1);
    struct big sum = big_from(0);
    int position = 0;
    for (int j = 0; j < n; j++) {
        if (!(cols & (1u << j)))
            continue;
        struct big t = big_mul(m[row][j], laplace(m, n, row + 1, cols & ~(1u << j)));
        t.neg ^= position++ & 1;
        sum = big_add(sum, t);
    }
    return sum;
}

/* | ax ay 1 ; bx by 1 ; cx cy 1 | = (bx-ax)(cy-ay) - (by-ay)(cx-ax). */
static int ref_orient(struct gp a, struct gp b, struct gp c)
{
    struct gp p[3] = {a, b, c};
    struct big m[4][4];
    for (int r = 0; r < 3; r++) {
        m[r][0] = big_from(p[r].x);
        m[r][1] = big_from(p[r].y);
        m[r][2] = big_from(1);
    }
    return big_sign(laplace(m, 3, 0, 7u));
}

/* | x y x^2+y^2 1 | over a, b, c, d: subtracting row d from the others and
 * 2 dx col1 + 2 dy col2 from col3 leaves the 3 x 3 incircle determinant. */
static int ref_incircle(struct gp a, struct gp b, struct gp c, struct gp d)
{
    struct gp p[4] = {a, b, c, d};
    struct big m[4][4];
    for (int r = 0; r < 4; r++) {
        m[r][0] = big_from(p[r].x);
        m[r][1] = big_from(p[r].y);
        m[r][2] = big_add(big_mul(m[r][0], m[r][0]), big_mul(m[r][1], m[r][1]));
        m[r][3] = big_from(1);
    }
    return big_sign(laplace(m, 4, 0, 15u));
}

/* ---- Helpers over permutations. ---- */

static const int perm4[24][4] = {
    {0,1,2,3},{0,1,3,2},{0,2,1,3},{0,2,3,1},{0,3,1,2},{0,3,2,1},
    {1,0,2,3},{1,0,3,2},{1,2,0,3},{1,2,3,0},{1,3,0,2},{1,3,2,0},
    {2,0,1,3},{2,0,3,1},{2,1,0,3},{2,1,3,0},{2,3,0,1},{2,3,1,0},
    {3,0,1,2},{3,0,2,1},{3,1,0,2},{3,1,2,0},{3,2,0,1},{3,2,1,0},
};

/* +1 for an even permutation, -1 for an odd one (inversions counted). */
static int parity(const int *p, int n)
{
    int inv = 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            inv += p[i] > p[j];
    return inv & 1 ? -1 : 1;
}

/* Every permutation of the four points gives parity * s (s = the sign for
 * the given order); those of the first three, for orient, too. */
static void assert_antisymmetric(const struct gp p[4], int s_in, int s_or)
{
    for (int k = 0; k < 24; k++) {
        const int *q = perm4[k];
        assert_int_equal(incircle(p[q[0]], p[q[1]], p[q[2]], p[q[3]]), parity(q, 4) * s_in);
        if (q[3] == 3)
            assert_int_equal(orient(p[q[0]], p[q[1]], p[q[2]]), parity(q, 4) * s_or);
    }
}

/* ---- Collinear points and one step off. ---- */

/* Extended Euclid on a, b >= 0: a x + b y = gcd, |x| <= b, |y| <= a (no
 * int64 overflow for inputs below 2^62). */
static int64_t egcd(int64_t a, int64_t b, int64_t *x, int64_t *y)
{
    int64_t r0 = a, r1 = b, s0 = 1, s1 = 0, t0 = 0, t1 = 1;
    while (r1 != 0) {
        int64_t q = r0 / r1, t;
        t = r0 - q * r1; r0 = r1; r1 = t;
        t = s0 - q * s1; s0 = s1; s1 = t;
        t = t0 - q * t1; t0 = t1; t1 = t;
    }
    *x = s0;
    *y = t0;
    return r0;
}

/* a, b = a + p u, c = a + q u are collinear: orient is 0 in every order.
 * Moving c by one grid step in y gives det = p ux (q uy + e) - p uy q ux =
 * e p ux; in x, -e p uy.  Moving it by the lattice vector w with
 * ux wy - uy wx = 1 (u coprime, w from extended Euclid) gives det = e p:
 * products near 2^100 square units and a determinant of 1 or 2, where the
 * plain double sign is mostly wrong. */
static void orient_collinear_and_one_step_off(void **state)
{
    (void)state;
    int naive_wrong = 0, cases = 0;
    for (int t = 0; t < 4000; t++) {
        struct gp a = {uniform(1LL << 51), uniform(1LL << 51)};
        struct gp u = {uniform(1LL << 50), uniform(1LL << 50)}, w;
        int64_t p = 1 + (int64_t)(next_u64() % 2), q = -1 - (int64_t)(next_u64() % 2);
        struct gp b = {a.x + p * u.x, a.y + p * u.y}, c = {a.x + q * u.x, a.y + q * u.y};
        struct gp abc[4] = {a, b, c, a};
        assert_antisymmetric(abc, 0, 0);
        naive_wrong += naive_orient(a, b, c) != 0;
        int64_t gx, gy;
        int coprime = egcd(llabs(u.x), llabs(u.y), &gx, &gy) == 1;
        w.y = u.x < 0 ? -gx : gx;                  /* ux wy - uy wx = 1 */
        w.x = u.y < 0 ? gy : -gy;
        for (int e = -1; e <= 1; e += 2) {
            struct gp cy = {c.x, c.y + e}, cx = {c.x + e, c.y};
            struct gp cw = {c.x + e * w.x, c.y + e * w.y};
            int want_y = e * sgn((double)(p * u.x)), want_x = -e * sgn((double)(p * u.y));
            assert_int_equal(orient(a, b, cy), want_y);
            assert_int_equal(orient(a, b, cx), want_x);
            naive_wrong += (naive_orient(a, b, cy) != want_y) + (naive_orient(a, b, cx) != want_x);
            cases += 2;
            if (!coprime)
                continue;
            assert_int_equal(orient(a, b, cw), e);
            assert_int_equal(ref_orient(a, b, cw), e);
            naive_wrong += naive_orient(a, b, cw) != e;
            cases++;
        }
    }
    print_message("orient: plain double wrong in %d of %d cases\n", naive_wrong, cases + 4000);
    assert_true(naive_wrong > 100);
}

/* Odd, of magnitude in [2^52, 2^54 - 2^51), random sign. */
static int64_t long_odd(void)
{
    int64_t m = (1LL << 52) + (int64_t)(next_u64() % ((1LL << 54) - (1LL << 51) - (1LL << 52)));
    return (m | 1) * (next_u64() % 2 ? 1 : -1);
}

/* k 2^-52 is a double of the domain. */
static int on_grid(int64_t k)
{
    int64_t m = k < 0 ? -k : k;
    return m < (1LL << 54) && (m < (1LL << 53) || m % 2 == 0);
}

/* a = m - v, b = m + v with m and v odd: a and b are even (doubles), their
 * midpoint m is on the line, and the differences 2v and v (not multiples of
 * the spacing of doubles there) are rounded.  Off the line: (0, e) gives
 * det = 2v x (v + (0, e)) = 2 e vx, (e, 0) gives -2 e vy, and e w with
 * v x w = 1 (extended Euclid, w reduced along v) gives det = 2 e, tiny
 * next to the rounding errors (near 2^54 square units): the plain double
 * sign is then a coin toss. */
static void orient_across_the_domain(void **state)
{
    (void)state;
    int naive_wrong = 0, naive_reversed = 0, cases = 0;
    for (int t = 0; t < 4000; t++) {
        struct gp m = {uniform(1LL << 49) * 2 + 1, uniform(1LL << 49) * 2 + 1};
        struct gp v = {long_odd(), long_odd()}, w;
        struct gp a = {m.x - v.x, m.y - v.y}, b = {m.x + v.x, m.y + v.y};
        struct gp amb[4] = {a, m, b, a};
        assert_antisymmetric(amb, 0, 0);
        naive_wrong += naive_orient(a, b, m) != 0;
        int64_t gx, gy;
        int coprime = egcd(llabs(v.x), llabs(v.y), &gx, &gy) == 1;
        w.y = v.x < 0 ? -gx : gx;                  /* vx wy - vy wx = 1 */
        w.x = v.y < 0 ? gy : -gy;
        double along = ((double)w.x * v.x + (double)w.y * v.y) / ((double)v.x * v.x + (double)v.y * v.y);
        int64_t k = (int64_t)floor(along + 0.5);
        w.x -= k * v.x;
        w.y -= k * v.y;
        for (int e = -1; e <= 1; e += 2) {
            struct gp cy = {m.x, m.y + e}, cx = {m.x + e, m.y};
            struct gp cw = {m.x + e * w.x, m.y + e * w.y};
            int want_y = e * sgn((double)v.x), want_x = -e * sgn((double)v.y);
            int ny = naive_orient(a, b, cy), nx = naive_orient(a, b, cx);
            assert_int_equal(orient(a, b, cy), want_y);
            assert_int_equal(orient(a, b, cx), want_x);
            assert_int_equal(ref_orient(a, b, cy), want_y);
            naive_wrong += (ny != want_y) + (nx != want_x);
            naive_reversed += (ny == -want_y) + (nx == -want_x);
            cases += 2;
            if (!coprime || !on_grid(cw.x) || !on_grid(cw.y))
                continue;
            int nw = naive_orient(a, b, cw);
            assert_int_equal(orient(a, b, cw), e);
            assert_int_equal(ref_orient(a, b, cw), e);
            naive_wrong += nw != e;
            naive_reversed += nw == -e;
            cases++;
        }
    }
    print_message("orient across the domain: plain double wrong in %d of %d cases, "
                  "reversed in %d\n", naive_wrong, cases + 4000, naive_reversed);
    assert_true(naive_wrong > 100 && naive_reversed > 100);
}

/* ---- Cocircular points and one step in or out. ---- */

/* The integer points of the circle x^2 + y^2 = r^2, found by brute force. */
static int circle_points(int64_t r, struct gp *out, int cap)
{
    int n = 0;
    for (int64_t x = -r; x <= r; x++)
        for (int64_t y = -r; y <= r; y++)
            if (x * x + y * y == r * r && n < cap)
                out[n++] = (struct gp){x, y};
    return n;
}

/* The sign of the orientation of small integer points, in int64. */
static int small_orient(struct gp a, struct gp b, struct gp c)
{
    int64_t det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (det > 0) - (det < 0);
}

/* Four distinct points of the circle of radius 65 (36 integer points),
 * scaled by s and shifted to centre o: the incircle sign is 0 in all 24
 * orders.  d moved one grid step towards the centre along an axis where its
 * coordinate is nonzero is inside (+1 times the orientation of a, b, c),
 * one step away outside: (s X -+ 1)^2 = s^2 X^2 -+ 2 s |X| + 1. */
static void incircle_cocircular_and_one_step_off(void **state)
{
    (void)state;
    struct gp c65[64];
    int n = circle_points(65, c65, 64);
    assert_int_equal(n, 36);
    int naive_wrong = 0, cases = 0;
    for (int t = 0; t < 600; t++) {
        int64_t s = (1LL << 46) + uniform(1LL << 44);       /* radius near 1 */
        struct gp o = {uniform(1LL << 51), uniform(1LL << 51)};
        int i[4];
        for (int k = 0; k < 4; k++) {
            int again;
            do {
                i[k] = (int)(next_u64() % (uint64_t)n);
                again = 0;
                for (int j = 0; j < k; j++)
                    again |= i[j] == i[k];
            } while (again);
        }
        struct gp p[4];
        for (int k = 0; k < 4; k++)
            p[k] = (struct gp){o.x + s * c65[i[k]].x, o.y + s * c65[i[k]].y};
        assert_antisymmetric(p, 0, small_orient(c65[i[0]], c65[i[1]], c65[i[2]]));
        naive_wrong += naive_incircle(p[0], p[1], p[2], p[3]) != 0;
        int ccw = small_orient(c65[i[0]], c65[i[1]], c65[i[2]]);
        struct gp X = c65[i[3]];
        int64_t ix = X.x > 0 ? -1 : 1, iy = X.y > 0 ? -1 : 1;
        for (int out = 0; out <= 1; out++) {
            int64_t step = out ? -1 : 1;                     /* away : towards */
            struct gp d = p[3];
            if (X.x != 0) d.x += step * ix;
            else d.y += step * iy;
            int want = out ? -ccw : ccw;
            assert_int_equal(incircle(p[0], p[1], p[2], d), want);
            assert_int_equal(ref_incircle(p[0], p[1], p[2], d), want);
            naive_wrong += naive_incircle(p[0], p[1], p[2], d) != want;
            cases++;
        }
    }
    print_message("incircle: plain double wrong in %d of %d cases\n", naive_wrong, cases + 600);
    assert_true(naive_wrong > 100);
}

/* ---- Random points against the reference. ---- */

/* A random coordinate of the whole domain: |k| < 2^54, even past 2^53. */
static int64_t domain_coord(void)
{
    int64_t k = uniform((1LL << 54) - 1);
    if (k >= (1LL << 53) || k <= -(1LL << 53))
        k &= ~(int64_t)1;
    return k;
}

/* Kind 0: uniform over the domain.  Kind 1: a 4 x 4 lattice base + i h,
 * full of exactly collinear and cocircular quadruples.  Kind 2: nearly
 * collinear, points base + t h of a line moved by up to two grid steps. */
static struct gp random_point(int kind, struct gp base, struct gp h)
{
    if (kind == 0)
        return (struct gp){domain_coord(), domain_coord()};
    if (kind == 1)
        return (struct gp){base.x + (int64_t)(next_u64() % 4) * h.x,
                           base.y + (int64_t)(next_u64() % 4) * h.y};
    int64_t t = uniform(3);
    return (struct gp){base.x + t * h.x + uniform(2), base.y + t * h.y + uniform(2)};
}

static void random_points_match_the_reference(void **state)
{
    (void)state;
    int zeros_or = 0, zeros_in = 0, naive_wrong = 0;
    for (int t = 0; t < 6000; t++) {
        int kind = t % 3;
        struct gp base = {uniform(1LL << 51), uniform(1LL << 51)};
        struct gp h = {uniform(1LL << 49), uniform(1LL << 49)};
        if (kind == 1 && next_u64() % 2)
            h.y = h.x;                                       /* a square lattice */
        struct gp p[4];
        for (int k = 0; k < 4; k++)
            p[k] = random_point(kind, base, h);
        int so = ref_orient(p[0], p[1], p[2]), si = ref_incircle(p[0], p[1], p[2], p[3]);
        assert_int_equal(orient(p[0], p[1], p[2]), so);
        assert_int_equal(incircle(p[0], p[1], p[2], p[3]), si);
        zeros_or += so == 0;
        zeros_in += si == 0;
        naive_wrong += (naive_orient(p[0], p[1], p[2]) != so)
                     + (naive_incircle(p[0], p[1], p[2], p[3]) != si);
    }
    print_message("random: %d collinear, %d cocircular, plain double wrong %d times\n",
                  zeros_or, zeros_in, naive_wrong);
    assert_true(zeros_or > 50 && zeros_in > 50 && naive_wrong > 50);
}

/* Swapping two points negates both signs; checked on generic and on
 * near-degenerate (kind 2) quadruples. */
static void swapping_two_points_negates(void **state)
{
    (void)state;
    for (int t = 0; t < 400; t++) {
        int kind = t % 2 ? 2 : 0;
        struct gp base = {uniform(1LL << 51), uniform(1LL << 51)};
        struct gp h = {uniform(1LL << 49), uniform(1LL << 49)};
        struct gp p[4];
        for (int k = 0; k < 4; k++)
            p[k] = random_point(kind, base, h);
        assert_antisymmetric(p, ref_incircle(p[0], p[1], p[2], p[3]),
                             ref_orient(p[0], p[1], p[2]));
    }
}

/* ---- The extremes of the domain. ---- */

/* M = 2^54 - 2 units is the largest coordinate, 4 - 2^-51 (doubles past 2
 * are multiples of 2^-51, so a step there is 2 units); differences reach
 * 2 M, just under 2^55. */
static void extremes_of_the_domain(void **state)
{
    (void)state;
    const int64_t M = (1LL << 54) - 2, L = M - 2;
    int naive_wrong = 0;
    /* The diagonal through (-M,-M), (0,0), (M,M); (0, e) is off it by
     * det = 2M (M + e) - 2M M = 2 M e. */
    struct gp a = {-M, -M}, b = {M, M}, o = {0, 0};
    struct gp diag[4] = {a, b, o, a};
    assert_antisymmetric(diag, 0, 0);
    for (int e = -1; e <= 1; e += 2) {
        struct gp c = {0, e};
        assert_int_equal(orient(a, b, c), e);
        assert_int_equal(ref_orient(a, b, c), e);
        naive_wrong += naive_orient(a, b, c) != e;
    }
    /* The anti-diagonal from (-M, M) to (M, -M) and points a double or two
     * from its end (M, -M), against the reference. */
    struct gp q = {-M, M}, r = {M, -M};
    for (int64_t dx = -2; dx <= 2; dx += 2)
        for (int64_t dy = -2; dy <= 0; dy += 2) {
            struct gp c = {M - 2 + dx, -M + 2 + dy};
            assert_int_equal(orient(q, r, c), ref_orient(q, r, c));
        }
    /* The square of side 2L: its corners are cocircular; the fourth corner
     * one double (2 units) inside is inside, outside (at -M) outside. */
    struct gp sq[4] = {{-L, -L}, {L, -L}, {L, L}, {-L, L}};
    assert_antisymmetric(sq, 0, 1);
    for (int out = 0; out <= 1; out++) {
        struct gp d = {out ? -M : -L + 2, L};
        int want = out ? -1 : 1;
        assert_int_equal(incircle(sq[0], sq[1], sq[2], d), want);
        assert_int_equal(ref_incircle(sq[0], sq[1], sq[2], d), want);
        naive_wrong += naive_incircle(sq[0], sq[1], sq[2], d) != want;
    }
    assert_int_equal(incircle(sq[0], sq[1], sq[2], o), 1);
    /* The 3-4-5 circle of radius near 4 (s even, so every point is a
     * double): 12 points, every quadruple of the first few cocircular. */
    int64_t s = ((M / 5) & ~(int64_t)1);
    struct gp c5[16];
    int n = circle_points(5, c5, 16);
    assert_int_equal(n, 12);
    for (int k = 0; k + 3 < n; k++) {
        struct gp p[4];
        for (int j = 0; j < 4; j++)
            p[j] = (struct gp){s * c5[(k + 3 * j) % n].x, s * c5[(k + 3 * j) % n].y};
        assert_antisymmetric(p, 0, small_orient(c5[k], c5[(k + 3) % n], c5[(k + 6) % n]));
        naive_wrong += naive_incircle(p[0], p[1], p[2], p[3]) != 0;
    }
    print_message("extremes: plain double wrong in %d cases\n", naive_wrong);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(orient_collinear_and_one_step_off),
        cmocka_unit_test(orient_across_the_domain),
        cmocka_unit_test(incircle_cocircular_and_one_step_off),
        cmocka_unit_test(random_points_match_the_reference),
        cmocka_unit_test(swapping_two_points_negates),
        cmocka_unit_test(extremes_of_the_domain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
