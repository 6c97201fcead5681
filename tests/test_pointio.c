/* Point-set I/O: every format round trips (bit-exact for text, .f64, .bin;
 * to float, rounded down, for .exr); files written here by hand are read as
 * their conventions say; damaged input is refused with one line naming the
 * file (and, for text, the line). */
#include "check.h"
#include "pointio/pointio.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char path[700];
static char err[512];

static const char *tmp(const char *name)
{
    snprintf(path, sizeof path, "%s/%s", make_tmpdir(), name);
    return path;
}

static void put_file(const char *file, const void *data, size_t len)
{
    FILE *fp = fopen(file, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(data, 1, len, fp), len);
    assert_int_equal(fclose(fp), 0);
}

static void put_text(const char *file, const char *text)
{
    put_file(file, text, strlen(text));
}

static uint64_t rng = 12345;
static uint64_t next64(void)
{
    uint64_t z = (rng += 0x9e3779b97f4a7c15u);   /* splitmix64 */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* Random doubles: half unit-interval, half any finite bit pattern. */
static double *random_points(size_t n)
{
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++) {
        uint64_t u = next64();
        if (i % 2) {
            x[i] = (double)(u >> 11) * 0x1p-53;
        } else {
            memcpy(&x[i], &u, 8);
            if (!isfinite(x[i]))
                x[i] = -0.0;
        }
    }
    return x;
}

/* Writes sets x per points of d coordinates with the streaming writer. */
static void write_sets(const char *file, enum ps_format fmt, const double *x, unsigned d,
                       size_t per, unsigned sets)
{
    FILE *fp = fopen(file, "wb");
    assert_non_null(fp);
    struct ps_writer *w = ps_writer_open(fp, fmt, d, per, sets, err, sizeof err);
    if (!w)
        fail_msg("open: %s", err);
    for (unsigned s = 0; s < sets; s++) {
        for (size_t i = 0; i < per; i += 1000) {   /* in pieces, as sampgen does */
            size_t cnt = per - i < 1000 ? per - i : 1000;
            assert_int_equal(ps_writer_points(w, x + (s * per + i) * d, cnt), 0);
        }
        if (s + 1 < sets)
            assert_int_equal(ps_writer_end_set(w), 0);
    }
    if (ps_writer_close(w, err, sizeof err))
        fail_msg("close: %s", err);
    assert_int_equal(fclose(fp), 0);
}

static void read_ok(const char *file, const struct ps_read_opts *opts, struct ps_list *list)
{
    *list = (struct ps_list){0};
    if (ps_read(file, opts, list, err, sizeof err))
        fail_msg("%s", err);
}

/* The read must fail with one line containing want. */
static void read_fails(const char *file, const struct ps_read_opts *opts, const char *want)
{
    struct ps_list list = {0};
    if (ps_read(file, opts, &list, err, sizeof err) == 0)
        fail_msg("%s was read; expected an error with '%s'", file, want);
    if (!strstr(err, want))
        fail_msg("error '%s' lacks '%s'", err, want);
    assert_null(strchr(err, '\n'));
    assert_int_equal(list.count, 0);
}

static void assert_sets(const struct ps_list *list, const double *x, unsigned d, size_t per,
                        unsigned sets)
{
    assert_int_equal(list->count, sets);
    for (unsigned s = 0; s < sets; s++) {
        assert_int_equal(list->sets[s].n, per);
        assert_int_equal(list->sets[s].d, d);
        assert_memory_equal(list->sets[s].x, x + s * per * d, per * d * sizeof *x);
    }
}

static void exact_round_trips(void **state)
{
    (void)state;
    static const struct { const char *name; enum ps_format fmt; unsigned sets; } cases[] = {
        {"rt.txt", PS_TEXT, 3}, {"rt.d3.f64", PS_F64, 1}, {"rt.bin", PS_BIN, 3},
    };
    size_t per = 2500;
    double *x = random_points(per * 3 * 3);
    for (int c = 0; c < 3; c++) {
        write_sets(tmp(cases[c].name), cases[c].fmt, x, 3, per, cases[c].sets);
        struct ps_list list;
        read_ok(path, NULL, &list);
        assert_sets(&list, x, 3, per, cases[c].sets);
        ps_list_free(&list);
    }
    free(x);
}

/* The largest float <= v, found here by stepping, not by rounding mode. */
static int is_float_below(double r, double v)
{
    float f = (float)r;
    return (double)f == r && r <= v && (double)nextafterf(f, INFINITY) > v;
}

static void exr_round_trip_rounds_down_to_float(void **state)
{
    (void)state;
    size_t per = 777;
    unsigned sets = 2, d = 12;   /* x10, x11 sort before x2: names matter */
    double *x = malloc(per * sets * d * sizeof *x);
    for (size_t i = 0; i < per * sets * d; i++)
        x[i] = (double)(next64() >> 11) * 0x1p-53;
    x[0] = 1 - 0x1p-53;   /* would round to 1.0f to nearest */
    x[1] = 0.0;
    write_sets(tmp("rt.exr"), PS_EXR, x, d, per, sets);
    struct ps_list list;
    read_ok(path, NULL, &list);
    assert_int_equal(list.count, sets);
    for (unsigned s = 0; s < sets; s++) {
        assert_int_equal(list.sets[s].n, per);
        assert_int_equal(list.sets[s].d, d);
        for (size_t i = 0; i < per * d; i++)
            if (!is_float_below(list.sets[s].x[i], x[s * per * d + i]))
                fail_msg("set %u value %zu: %.17g read as %.17g", s, i, x[s * per * d + i],
                         list.sets[s].x[i]);
    }
    assert_unit(list.sets[0].x[0]);
    ps_list_free(&list);
    free(x);
}

/* Text written here with printf's %.17g (not our formatter) reads back. */
static void text_reader_reads_printf_output_exactly(void **state)
{
    (void)state;
    size_t n = 5000;
    double *x = random_points(n * 2);
    FILE *fp = fopen(tmp("printf.txt"), "w");
    for (size_t i = 0; i < n; i++)
        fprintf(fp, "%.17g\t%.17g\n", x[2 * i], x[2 * i + 1]);
    fclose(fp);
    struct ps_list list;
    read_ok(path, NULL, &list);
    assert_sets(&list, x, 2, n, 1);
    ps_list_free(&list);
    free(x);
}

/* A random decimal token: sign, 1..22 digits, a point somewhere (or none),
 * an exponent sometimes. */
static void random_token(char *t)
{
    uint64_t u = next64();
    int n = 1 + (int)(u % 22), dot = (int)((u >> 8) % (n + 2)) - 1, k = 0;
    if (u >> 20 & 1)
        t[k++] = (u >> 21 & 1) ? '-' : '+';
    for (int i = 0; i < n; i++) {
        if (i == dot)
            t[k++] = '.';
        t[k++] = (char)('0' + (next64() >> 33) % 10);
    }
    if (u >> 22 & 1)
        k += sprintf(t + k, "e%d", (int)((u >> 24) % 61) - 30);
    t[k] = '\0';
}

/* The reader's own decimal conversion agrees with strtod, bit for bit. */
static void text_reader_agrees_with_strtod(void **state)
{
    (void)state;
    size_t n = 200000;
    double *want = malloc(n * sizeof *want);
    FILE *fp = fopen(tmp("tok.txt"), "w");
    for (size_t i = 0; i < n; i++) {
        char t[64];
        random_token(t);
        want[i] = strtod(t, NULL);
        fprintf(fp, "%s\n", t);
    }
    /* ties and near-ties at 2^-54, 2^53, and the smallest/largest kinds */
    static const char *hard[] = {"9007199254740993", "9007199254740992", "9007199254740995",
        "0.50000000000000005551115123125783", "0.5000000000000000555", "0.5000000000000000556",
        "1e-21", "9.999999999999999999e-22", "1234567890123456789", "0.000000000000000000001",
        "4.9e-324", "1.7976931348623157e308", "0.0", "-0.0", "000.000125", "1.e3", ".5e+1"};
    for (size_t i = 0; i < sizeof hard / sizeof *hard; i++)
        fprintf(fp, "%s\n", hard[i]);
    fclose(fp);
    struct ps_list list;
    read_ok(path, NULL, &list);
    assert_int_equal(list.sets[0].n, n + sizeof hard / sizeof *hard);
    for (size_t i = 0; i < n + sizeof hard / sizeof *hard; i++) {
        double w = i < n ? want[i] : strtod(hard[i - n], NULL);
        if (memcmp(&w, &list.sets[0].x[i], sizeof w))
            fail_msg("line %zu: %.17g, strtod says %.17g", i + 1, list.sets[0].x[i], w);
    }
    ps_list_free(&list);
    free(want);
}

static void text_reader_tolerance(void **state)
{
    (void)state;
    put_text(tmp("tol.txt"),
             "# a comment before the first set\r\n"
             "#another\n"
             "\n"
             "  0.5\t0.25 \r\n"
             "\t0.125   0.75\t\r\n"
             "   \t \r\n"
             "#\n"
             "# comments between sets\n"
             "#\n"
             "1e-3 +0.5\n"
             "-0 .5\n"
             "#\n");
    struct ps_list list;
    read_ok(path, NULL, &list);
    assert_int_equal(list.count, 2);
    assert_int_equal(list.sets[0].n, 2);
    assert_int_equal(list.sets[1].n, 2);
    assert_double_eq(list.sets[0].x[0], 0.5);
    assert_double_eq(list.sets[0].x[3], 0.75);
    assert_double_eq(list.sets[1].x[0], 0.001);
    assert_double_eq(list.sets[1].x[1], 0.5);
    assert_true(signbit(list.sets[1].x[2]));
    assert_double_eq(list.sets[1].x[3], 0.5);
    /* a second file appends its sets */
    put_text(tmp("more.txt"), "0.1 0.2 0.3\n");
    assert_int_equal(ps_read(path, NULL, &list, err, sizeof err), 0);
    assert_int_equal(list.count, 3);
    assert_int_equal(list.sets[2].d, 3);
    /* and a failing one leaves the list as it was */
    put_text(tmp("bad.txt"), "0.1\n#\n0.2\nzzz\n");
    assert_int_equal(ps_read(path, NULL, &list, err, sizeof err), -1);
    assert_int_equal(list.count, 3);
    ps_list_free(&list);
}

static void text_reader_errors_name_file_and_line(void **state)
{
    (void)state;
    static const struct { const char *text, *want; } cases[] = {
        {"0.1 0.2\n0.3 0.4\n0.5 0.6 0.7\n", "e.txt:3: 3 coordinates, expected 2"},
        {"0.1 0.2\n\n0.3\n", "e.txt:3: 1 coordinates, expected 2"},
        {"0.1 abc\n", "e.txt:1: 'abc' is not a number"},
        {"0.1 0x1p-3\n", "e.txt:1: '0x1p-3' hexadecimal floats are not accepted"},
        {"-0X.8p0\n", "e.txt:1: '-0X.8p0' hexadecimal"},
        {"0.5\nnan\n", "e.txt:2: 'nan' nan and inf are not accepted"},
        {"0.5\n-inf\n", "e.txt:2: '-inf' nan and inf"},
        {"0.5\nInfinity\n", "e.txt:2: 'Infinity' nan and inf"},
        {"1e999\n", "e.txt:1: '1e999' is out of the range of doubles"},
        {"1e\n", "e.txt:1: '1e' is not a number"},
        {"0.5 # trailing\n", "e.txt:1: '#' is not a number"},
        {"0.1,0.2\n", "e.txt:1: '0.1,0.2' is not a number"},
        {"", "e.txt: no points"},
        {"# only\n# comments\n\n", "e.txt: no points"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        put_text(tmp("e.txt"), cases[k].text);
        read_fails(path, NULL, cases[k].want);
    }
    put_file(tmp("e.txt"), "0.5\n0.25\0 0.5\n", 15);
    read_fails(path, NULL, "e.txt:2: a NUL byte in the line");
    put_text(tmp("e.txt"), "0.5\n0.\001\002x\n");
    read_fails(path, NULL, "e.txt:2: '0.??x' is not a number");
    read_fails(tmp("missing.txt"), NULL, "missing.txt: No such file");
}

static void range_checks(void **state)
{
    (void)state;
    struct ps_read_opts unit = {.lo = 0, .hi = 1, .hi_open = 1, .check_range = 1};
    put_text(tmp("r.txt"), "0 0.5\n0.25 1\n");
    read_fails(path, &unit, "r.txt:2: '1' is outside [0, 1)");
    put_text(tmp("r.txt"), "0 0.5\n-1e-300 0.5\n");
    read_fails(path, &unit, "r.txt:2: '-1e-300' is outside [0, 1)");
    struct ps_read_opts closed = unit;
    closed.hi_open = 0;
    put_text(tmp("r.txt"), "0 0.5\n0.25 1\n");
    struct ps_list list;
    read_ok(path, &closed, &list);
    ps_list_free(&list);
    double x[4] = {0.5, 0.5, 0.5, 1.0};
    write_sets(tmp("r.bin"), PS_BIN, x, 2, 2, 1);
    read_fails(path, &unit, "r.bin: set 0, point 1, coordinate 1: 1 is outside [0, 1)");
}

/* A line of 10^6 characters: one point of 125000 coordinates. */
static void very_long_line(void **state)
{
    (void)state;
    size_t d = 125000;
    char *text = malloc(d * 8 + 2);
    for (size_t j = 0; j < d; j++)
        memcpy(text + 8 * j, "0.12345 ", 8);
    strcpy(text + 8 * d, "\n");
    put_text(tmp("long.txt"), text);
    free(text);
    struct ps_list list;
    read_ok(path, NULL, &list);
    assert_int_equal(list.count, 1);
    assert_int_equal(list.sets[0].n, 1);
    assert_int_equal(list.sets[0].d, d);
    assert_double_eq(list.sets[0].x[d - 1], 0.12345);
    ps_list_free(&list);
}

static void f64_dimension_conventions(void **state)
{
    (void)state;
    double x[12];
    for (int i = 0; i < 12; i++)
        x[i] = i / 16.0;
    struct ps_list list;
    /* the name says 3 */
    put_file(tmp("a.d3.f64"), x, sizeof x);
    read_ok(path, NULL, &list);
    assert_sets(&list, x, 3, 4, 1);
    ps_list_free(&list);
    /* no name, no sidecar: opts->dims, else an error (no guess of 2) */
    put_file(tmp("b.f64"), x, sizeof x);
    read_fails(path, NULL, "b.f64: no dimension known");
    struct ps_read_opts o4 = {.dims = 4};
    read_ok(path, &o4, &list);
    assert_sets(&list, x, 4, 3, 1);
    ps_list_free(&list);
    /* a sidecar: "D" or "D N" (N points per set) */
    put_text(tmp("b.f64.dims"), "6\n");
    read_ok(tmp("b.f64"), &o4, &list);
    assert_sets(&list, x, 6, 2, 1);
    ps_list_free(&list);
    put_text(tmp("b.f64.dims"), "2 3\n");
    read_ok(tmp("b.f64"), NULL, &list);
    assert_sets(&list, x, 2, 3, 2);
    ps_list_free(&list);
    put_text(tmp("b.f64.dims"), "2 4\n");
    read_fails(tmp("b.f64"), NULL, "not a whole number of sets");
    put_text(tmp("b.f64.dims"), "two\n");
    read_fails(tmp("b.f64"), NULL, "b.f64.dims: expected");
    put_text(tmp("a.d3.f64.dims"), "4\n");
    read_fails(tmp("a.d3.f64"), NULL, "the name says 3");
    /* sizes that are no whole number of points */
    put_file(tmp("c.d5.f64"), x, sizeof x);
    read_fails(path, NULL, "c.d5.f64: 96 bytes, 5 dimensions: not a whole number of points");
    put_file(tmp("c.d2.f64"), x, 20);
    read_fails(path, NULL, "not a whole number of points");
    put_file(tmp("e.d2.f64"), x, 0);
    read_fails(path, NULL, "e.d2.f64: 0 bytes, 2 dimensions: no points");
}

/* A UTK .bin written here byte by byte: header, then values of the type. */
static size_t make_bin(unsigned char *b, unsigned type, unsigned sets, unsigned pts, unsigned dims)
{
    static const unsigned char magic[4] = {'U', 'T', 'K', '!'};
    memcpy(b, magic, 4);
    b[4] = (unsigned char)type;
    b[5] = b[6] = b[7] = 0;
    unsigned v[3] = {sets, pts, dims};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 4; i++)
            b[8 + 4 * k + i] = (unsigned char)(v[k] >> (8 * i));
    return 20;
}

static void bin_reads_every_type(void **state)
{
    (void)state;
    unsigned char b[256];
    struct ps_list list;
    /* int32: -3, 7; int64: -2^40; uint32: 4e9; uint64: 2^63; float32: 0.375 */
    static const unsigned char vals[6][16] = {
        {0xfd, 0xff, 0xff, 0xff, 7, 0, 0, 0},
        {0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 1, 0, 0, 0, 0, 0, 0, 0},
        {0x00, 0x28, 0x6b, 0xee, 1, 0, 0, 0},
        {0, 0, 0, 0, 0, 0, 0, 0x80, 1, 0, 0, 0, 0, 0, 0, 0},
        {0, 0, 0xc0, 0x3e, 0, 0, 0x80, 0x3f},
        {0, 0, 0, 0, 0, 0, 0xd8, 0x3f, 0, 0, 0, 0, 0, 0, 0xf0, 0xbf},
    };
    static const double want[6][2] = {{-3, 7}, {-1099511627776.0, 1}, {4e9, 1},
                                      {9223372036854775808.0, 1}, {0.375, 1}, {0.375, -1}};
    for (unsigned t = 0; t < 6; t++) {
        size_t len = make_bin(b, t, 1, 1, 2), size = t % 2 ? 8 : 4;
        memcpy(b + len, vals[t], 2 * size);
        put_file(tmp("t.bin"), b, len + 2 * size);
        read_ok(path, NULL, &list);
        assert_int_equal(list.count, 1);
        assert_double_eq(list.sets[0].x[0], want[t][0]);
        assert_double_eq(list.sets[0].x[1], want[t][1]);
        ps_list_free(&list);
    }
}

static void bin_damage_is_refused(void **state)
{
    (void)state;
    unsigned char b[256] = {0};
    size_t len = make_bin(b, 5, 2, 3, 2);
    put_file(tmp("d.bin"), b, len + 2 * 3 * 2 * 8 - 1);   /* one byte short */
    read_fails(path, NULL, "d.bin: header claims 2 sets of 3 points of 2 dimensions");
    make_bin(b, 5, 100000, 100000, 100000);               /* 8e15 bytes claimed */
    put_file(path, b, 120);
    read_fails(path, NULL, "header claims 100000 sets");
    make_bin(b, 5, 0xffffffffu, 0xffffffffu, 0xffffffffu);
    put_file(path, b, 120);
    read_fails(path, NULL, "header claims");
    make_bin(b, 9, 1, 1, 1);
    put_file(path, b, 28);
    read_fails(path, NULL, "unknown data type");
    make_bin(b, 5, 0, 1, 1);
    put_file(path, b, 20);
    read_fails(path, NULL, "no points");
    make_bin(b, 5, 1, 1, 0);
    put_file(path, b, 20);
    read_fails(path, NULL, "zero dimensions");
    put_file(path, "UTK", 3);
    read_fails(path, NULL, "not a UTK binary point set");
    put_file(path, "not a point set at all, no", 26);
    read_fails(path, NULL, "not a UTK binary point set");
}

static void exr_damage_is_refused(void **state)
{
    (void)state;
    double x[8] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
    write_sets(tmp("d.exr"), PS_EXR, x, 2, 4, 1);
    size_t len;
    char *data = slurp(path, &len);
    put_file(path, data, len / 2);
    free(data);
    read_fails(path, NULL, "d.exr:");
    put_file(path, "garbage", 7);
    read_fails(path, NULL, "d.exr:");
}

static void writer_checks_declared_counts(void **state)
{
    (void)state;
    double x[6] = {0};
    static const enum ps_format fmts[] = {PS_BIN, PS_EXR};
    for (int f = 0; f < 2; f++) {
        FILE *fp = fopen(tmp("w.out"), "wb");
        struct ps_writer *w = ps_writer_open(fp, fmts[f], 2, 2, 2, err, sizeof err);
        assert_non_null(w);
        assert_int_equal(ps_writer_points(w, x, 2), 0);
        assert_int_equal(ps_writer_end_set(w), 0);
        assert_int_equal(ps_writer_points(w, x, 1), 0);   /* one short */
        assert_int_equal(ps_writer_close(w, err, sizeof err), -1);
        assert_non_null(strstr(err, "2 sets of 2 points declared"));
        w = ps_writer_open(fp, fmts[f], 2, 2, 1, err, sizeof err);
        assert_int_equal(ps_writer_points(w, x, 3), -1);  /* too many */
        assert_int_equal(ps_writer_close(w, err, sizeof err), -1);
        assert_null(ps_writer_open(fp, fmts[f], 2, 0, 1, err, sizeof err));
        fclose(fp);
    }
    assert_null(ps_writer_open(stdout, PS_TEXT, 0, 1, 1, err, sizeof err));
}

/* The text writer's output, exactly: one point a line, '#' between sets. */
/* The sidecar the writer side leaves is what the reader understands. */
static void f64_sidecar_round_trip(void **state)
{
    (void)state;
    size_t per = 300;
    double *x = random_points(per * 4 * 5);
    char f64[700];
    write_sets(tmp("s.f64"), PS_F64, x, 5, per, 4);
    snprintf(f64, sizeof f64, "%s", path);
    assert_int_equal(ps_f64_write_sidecar(f64, 5, per, 4, err, sizeof err), 0);
    struct ps_list list;
    read_ok(f64, NULL, &list);
    assert_sets(&list, x, 5, per, 4);
    ps_list_free(&list);
    char *side = slurp(tmp("s.f64.dims"), NULL);
    assert_string_equal(side, "5 300\n");
    free(side);
    assert_int_equal(ps_f64_write_sidecar(f64, 3, per * 4 * 5 / 3, 1, err, sizeof err), 0);
    read_ok(f64, NULL, &list);
    assert_sets(&list, x, 3, per * 4 * 5 / 3, 1);
    ps_list_free(&list);
    free(x);
    assert_int_equal(ps_f64_write_sidecar("/nonexistent/dir/a.f64", 2, 1, 1, err, sizeof err), -1);
    assert_non_null(strstr(err, "a.f64.dims"));
}

static void text_writer_layout(void **state)
{
    (void)state;
    double x[6] = {0.5, 0.25, 1e-7, 0.0, 0.1, 0.75};
    write_sets(tmp("lay.txt"), PS_TEXT, x, 2, 1, 3);
    char *t = slurp(path, NULL);
    assert_string_equal(t, "0.5 0.25\n#\n1e-07 0\n#\n0.1 0.75\n");
    free(t);
    assert_int_equal(ps_format_of("a.TXT"), PS_TEXT);
    assert_int_equal(ps_format_of("-"), PS_TEXT);
    assert_int_equal(ps_format_of("noext"), PS_TEXT);
    assert_int_equal(ps_format_of("a.d3.f64"), PS_F64);
    assert_int_equal(ps_format_of("a.bin"), PS_BIN);
    assert_int_equal(ps_format_of("a.exr"), PS_EXR);
    assert_int_equal(ps_format_of("a.png"), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_round_trips),
        cmocka_unit_test(exr_round_trip_rounds_down_to_float),
        cmocka_unit_test(text_reader_reads_printf_output_exactly),
        cmocka_unit_test(text_reader_agrees_with_strtod),
        cmocka_unit_test(text_reader_tolerance),
        cmocka_unit_test(text_reader_errors_name_file_and_line),
        cmocka_unit_test(range_checks),
        cmocka_unit_test(very_long_line),
        cmocka_unit_test(f64_dimension_conventions),
        cmocka_unit_test(bin_reads_every_type),
        cmocka_unit_test(bin_damage_is_refused),
        cmocka_unit_test(exr_damage_is_refused),
        cmocka_unit_test(writer_checks_declared_counts),
        cmocka_unit_test(f64_sidecar_round_trip),
        cmocka_unit_test(text_writer_layout),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
