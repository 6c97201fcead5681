/* sampgen end to end: usage errors, exit codes, no partial output. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <unistd.h>

#include "pointio/pointio.h"

static char out[512], err[512];

static int setup(void **state)
{
    (void)state;
    const char *d = make_tmpdir();
    snprintf(out, sizeof out, "%s/out", d);
    snprintf(err, sizeof err, "%s/err", d);
    return 0;
}


static void usage_errors_exit_2_with_one_line(void **state)
{
    (void)state;
    const char *bad[] = {
        "sampgen -s nosuch", "sampgen -n 0", "sampgen -n abc", "sampgen -n -5",
        "sampgen --frobnicate", "sampgen -d 0", "sampgen -s vdc -d 2",
        "sampgen -s vdc -d 1 --scramble bogus", "sampgen -m 0", "sampgen -n", "sampgen -j 0", "sampgen -j x",
        "sampgen extra-arg", "sampgen -o x.unknownext",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        int rc = run_tool(out, err, "%s", bad[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", bad[k], rc);
        assert_one_line_in(err);
    }
}

static void no_partial_file_on_error(void **state)
{
    (void)state;
    char target[600];
    snprintf(target, sizeof target, "%s/never.txt", make_tmpdir());
    assert_int_equal(run_tool(out, err, "sampgen -s nosuch -o '%s'", target), 2);
    assert_int_equal(access(target, F_OK), -1);
    /* and nothing else left in the directory but our own logs */
    assert_int_equal(run_tool(out, err, "ls '%s' | grep -v -e '^out$' -e '^err$' | wc -l", make_tmpdir()), 0);
    char *o = slurp(out, NULL);
    assert_int_equal(atoi(o), 0);
    free(o);
}

static void help_version_list_succeed(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "sampgen --help"), 0);
    assert_int_equal(run_tool(out, err, "sampgen --version"), 0);
    assert_int_equal(run_tool(out, err, "sampgen --list"), 0);
    char *o = slurp(out, NULL);
    assert_non_null(strstr(o, "vdc"));
    free(o);
}

static void writes_n_lines_of_d_numbers(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "sampgen -s vdc -d 1 -n 7"), 0);
    char *o = slurp(out, NULL);
    assert_string_equal(o, "0\n0.5\n0.25\n0.75\n0.125\n0.625\n0.375\n");
    free(o);
}

static char path_buf[8][600];

static const char *tmp_path(int k, const char *name)
{
    snprintf(path_buf[k], sizeof path_buf[k], "%s/%s", make_tmpdir(), name);
    return path_buf[k];
}

static struct ps_list read_points(const char *path)
{
    struct ps_list l = {0};
    char e[256];
    struct ps_read_opts o = {.dims = 3};
    if (ps_read(path, &o, &l, e, sizeof e) != 0)
        fail_msg("%s", e);
    return l;
}

/* --start I -n K gives lines I .. I+K-1 of -n I+K: ranges join. */
static void start_joins_ranges(void **state)
{
    (void)state;
    const char *cases[] = {"-s sobol --scramble owen -d 3", "-s halton --scramble xor -d 5",
                           "-s vdc -d 1", "-s sobol --scramble fastowen -d 2"};
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        const char *a = tmp_path(0, "a"), *b = tmp_path(1, "b");
        assert_int_equal(run_tool(a, err, "sampgen %s -n 1010 | sed -n '1001,1010p'", cases[k]), 0);
        assert_int_equal(run_tool(b, err, "sampgen %s --start 1000 -n 10", cases[k]), 0);
        char *x = slurp(a, NULL), *y = slurp(b, NULL);
        assert_true(strlen(x) > 20);
        assert_string_equal(x, y);
        free(x);
        free(y);
    }
}

/* Blocks filled by several threads are written in order: the same bytes
 * whatever -j, for sequences and whole sets, with and without --start. */
static void same_bytes_whatever_the_thread_count(void **state)
{
    (void)state;
    const char *cases[] = {"-s sobol --scramble owen -d 3 -n 300001 --start 7",
                           "-s halton --scramble xor -d 2 -n 200000",
                           "-s cmj -d 4 -n 150000", "-s bridson -n 5000"};
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        const char *a = tmp_path(0, "j1.f64"), *b = tmp_path(1, "j3.f64");
        assert_int_equal(run_tool(out, err, "sampgen -j 1 %s -o '%s'", cases[k], a), 0);
        assert_int_equal(run_tool(out, err, "sampgen -j 3 %s -o '%s'", cases[k], b), 0);
        assert_int_equal(run_tool(out, err, "cmp '%s' '%s'", a, b), 0);
    }
}

/* -m sets are separated by '#' and differ by seed; each set alone equals the
 * one made with that seed. */
static void sets_differ_by_seed(void **state)
{
    (void)state;
    const char *all = tmp_path(0, "all.txt"), *one = tmp_path(1, "one.txt");
    assert_int_equal(run_tool(out, err, "sampgen -s sobol --scramble owen -n 8 -m 3 --seed 5 -o '%s'", all), 0);
    assert_int_equal(run_tool(out, err, "sampgen -s sobol --scramble owen -n 8 --seed 6 -o '%s'", one), 0);
    struct ps_list l = read_points(all), m = read_points(one);
    assert_int_equal(l.count, 3);
    assert_int_equal(m.count, 1);
    for (size_t k = 0; k < 3; k++)
        assert_int_equal(l.sets[k].n, 8);
    assert_memory_equal(l.sets[1].x, m.sets[0].x, 16 * sizeof(double));
    assert_memory_not_equal(l.sets[0].x, l.sets[1].x, 16 * sizeof(double));
    ps_list_free(&l);
    ps_list_free(&m);
}

/* The same points in every format: exact in text, .f64 and .bin; rounded
 * down to float in .exr, so still below 1. */
static void every_format_carries_the_same_points(void **state)
{
    (void)state;
    const char *ext[] = {"txt", "f64", "bin", "exr"};
    struct ps_list l[4];
    for (int k = 0; k < 4; k++) {
        char name[32];
        snprintf(name, sizeof name, "p.%s", ext[k]);
        const char *p = tmp_path(k, name);
        assert_int_equal(run_tool(out, err, "sampgen -s halton --scramble owen -d 3 -n 100 -m 2 -o '%s'", p), 0);
        l[k] = read_points(p);
        assert_int_equal(l[k].count, 2);
        assert_int_equal(l[k].sets[1].n, 100);
        assert_int_equal(l[k].sets[1].d, 3);
    }
    for (size_t s = 0; s < 2; s++)
        for (size_t i = 0; i < 300; i++) {
            double v = l[0].sets[s].x[i];
            assert_double_eq(l[1].sets[s].x[i], v);
            assert_double_eq(l[2].sets[s].x[i], v);
            double f = l[3].sets[s].x[i];
            assert_true(f <= v && v - f < 0x1p-24 && f < 1.0);
            assert_double_eq(f, (double)(float)f);
        }
    for (int k = 0; k < 4; k++)
        ps_list_free(&l[k]);
}

/* I/O failures are data errors (exit 1), one line, nothing left behind. */
static void io_failures_exit_1(void **state)
{
    (void)state;
    assert_int_equal(run_tool(out, err, "sampgen -n 100000 -o /dev/full"), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "sampgen -o /nonexistent-dir/x.txt"), 1);
    assert_one_line_in(err);
    assert_int_equal(run_tool(out, err, "mkdir -p '%s/adir' && sampgen -o '%s/adir'", make_tmpdir(), make_tmpdir()), 1);
    assert_one_line_in(err);
    if (getuid() != 0) { /* root writes anywhere: only a user sees EACCES */
        assert_int_equal(run_tool(out, err, "mkdir -p '%s/ro' && chmod 555 '%s/ro' && sampgen -o '%s/ro/x.txt'",
                                  make_tmpdir(), make_tmpdir(), make_tmpdir()), 1);
        assert_one_line_in(err);
    }
}

/* Sequences stream: a long run needs no more memory than a short one. */
static void long_runs_stream_in_constant_memory(void **state)
{
    (void)state;
    if (getenv("SAMPLING_SANITIZE")) /* ASan reserves terabytes of address space */
        skip();
    assert_int_equal(run_tool(out, err, "ulimit -v 200000; sampgen -s sobol -d 2 -n 3000000 -o /dev/null"), 0);
    assert_int_equal(run_tool(out, err, "ulimit -v 200000; sampgen -s sobol -d 2 -n 3000000 | tail -n 1"), 0);
    char *o = slurp(out, NULL);
    assert_true(strlen(o) > 3);
    free(o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(usage_errors_exit_2_with_one_line),
        cmocka_unit_test(no_partial_file_on_error),
        cmocka_unit_test(help_version_list_succeed),
        cmocka_unit_test(writes_n_lines_of_d_numbers),
        cmocka_unit_test(start_joins_ranges),
        cmocka_unit_test(sets_differ_by_seed),
        cmocka_unit_test(same_bytes_whatever_the_thread_count),
        cmocka_unit_test(every_format_carries_the_same_points),
        cmocka_unit_test(io_failures_exit_1),
        cmocka_unit_test(long_runs_stream_in_constant_memory),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
