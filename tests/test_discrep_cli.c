/* discrep end to end: output lines, several sets and files, errors. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char out[600], err[600], dir[512];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    return 0;
}

static void write_file(const char *name, const char *text)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

static char *stdout_text(void)
{
    char *s = slurp(out, NULL);
    assert_non_null(s);
    return s;
}

/* Exactly one line on stderr, containing want. */
static void assert_one_error_line(const char *want)
{
    size_t len;
    char *e = slurp(err, &len);
    assert_non_null(e);
    assert_true(len > 0);
    assert_ptr_equal(strchr(e, '\n'), e + len - 1);
    if (!strstr(e, want))
        fail_msg("stderr '%s' does not name '%s'", e, want);
    free(e);
}

/* One point (0.5, 0.5): D* = 0.75 (closed box [0,1/2]^2), L2-star^2 =
 * 1/9 - (1/2)(3/4)^2 + 1/4 = 0.080902777..., in the order asked. */
static void values_and_order(void **state)
{
    (void)state;
    write_file("one.txt", "0.5 0.5\n");
    assert_int_equal(run_tool(out, err, "discrep -m star,l2star --squared %s/one.txt", dir), 0);
    char *s = stdout_text();
    double a, b;
    assert_int_equal(sscanf(s, "star %lf\nl2star %lf\n", &a, &b), 2);
    assert_close(a, 0.75, 1e-15);
    assert_rel(b, 1.0 / 9 - 0.5 * 0.5625 + 0.25, 1e-14);
    free(s);
}

/* Two sets in one file, then a second file: lines in input order. */
static void several_sets_and_files(void **state)
{
    (void)state;
    write_file("two.txt", "0.5\n#\n0.25\n0.75\n");
    write_file("three.txt", "0.1\n0.2\n0.9\n");
    assert_int_equal(run_tool(out, err, "discrep -m star %s/two.txt %s/three.txt", dir, dir), 0);
    char *s = stdout_text();
    double v[3];
    assert_int_equal(sscanf(s, "star %lf\nstar %lf\nstar %lf\n", &v[0], &v[1], &v[2]), 3);
    assert_close(v[0], 0.5, 1e-15);      /* one point at 1/2: 1/(2N) + 0 */
    assert_close(v[1], 0.25, 1e-15);     /* 1/(2N) */
    assert_close(v[2], 2.0 / 3 - 0.2, 1e-15);  /* the closed box [0, 0.2] */
    free(s);
}

/* The same bytes whatever the number of threads. */
static void same_bytes_for_any_thread_count(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/pts.txt", dir);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    srand(2);
    for (int i = 0; i < 700; i++)
        fprintf(fp, "%.17g %.17g %.17g\n", rand() / (RAND_MAX + 1.0), rand() / (RAND_MAX + 1.0),
                rand() / (RAND_MAX + 1.0));
    fclose(fp);
    char out1[600];
    snprintf(out1, sizeof out1, "%s/out1", dir);
    const char *m = "star,l2star,cd,wd,md,sd,gl2,ul2,diaphony,mindist,meandist";
    assert_int_equal(run_tool(out1, err, "discrep -m %s -j 1 %s", m, path), 0);
    assert_int_equal(run_tool(out, err, "discrep -m %s -j 3 < %s", m, path), 0);
    char *a = slurp(out1, NULL), *b = slurp(out, NULL);
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    int lines = 0;
    for (const char *p = a; *p; p++)
        lines += *p == '\n';
    assert_int_equal(lines, 11);
    free(a);
    free(b);
}

/* A star discrepancy that cannot finish in time gives rigorous bounds. */
static void bounds_when_too_slow(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/big.txt", dir);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    for (int i = 0; i < 3000; i++) {
        for (int k = 0; k < 6; k++)
            fprintf(fp, "%s%.17g", k ? " " : "", rand() / (RAND_MAX + 1.0));
        fputc('\n', fp);
    }
    fclose(fp);
    assert_int_equal(run_tool(out, err, "discrep -m star --time-limit 0.5 %s", path), 0);
    char *s = stdout_text();
    double lo, hi;
    assert_int_equal(sscanf(s, "star-bounds %lf %lf", &lo, &hi), 2);
    assert_true(0 < lo && lo <= hi && hi <= 1);
    free(s);
}

/* Every format sampgen writes gives the same lines (.exr stores 32-bit
 * floats, so only its measure names are compared). */
static void every_format(void **state)
{
    (void)state;
    static const char *const ext[] = {"txt", "bin", "exr", "f64"};
    char *first = NULL;
    for (size_t k = 0; k < 4; k++) {
        assert_int_equal(run_tool(NULL, err, "sampgen -s halton -n 300 -d 2 -o %s/p.%s", dir, ext[k]), 0);
        assert_int_equal(run_tool(out, err, "discrep -m star,l2star,cd,mindist %s/p.%s", dir, ext[k]), 0);
        char *s = stdout_text();
        if (!first) {
            first = s;
            continue;
        }
        if (strcmp(ext[k], "exr") == 0) {
            double v[4], w[4];
            const char *f = "star %lf\nl2star %lf\ncd %lf\nmindist %lf\n";
            assert_int_equal(sscanf(s, f, &v[0], &v[1], &v[2], &v[3]), 4);
            assert_int_equal(sscanf(first, f, &w[0], &w[1], &w[2], &w[3]), 4);
            for (int m = 0; m < 4; m++)
                assert_rel(v[m], w[m], 1e-5);
        } else {
            assert_string_equal(s, first);
        }
        free(s);
    }
    free(first);
}

static void bad_data_one_line_exit_1(void **state)
{
    (void)state;
    write_file("ragged.txt", "0.1 0.2\n0.3\n");
    write_file("range.txt", "0.1 0.2\n0.3 1.5\n");
    write_file("nan.txt", "0.1 0.2\n0.3 nan\n");
    write_file("inf.txt", "0.1 inf\n");
    write_file("empty.txt", "");
    static const char *const cases[][2] = {
        {"ragged.txt", "ragged.txt:2"}, {"range.txt", "range.txt:2"}, {"nan.txt", "nan.txt:2"},
        {"inf.txt", "inf.txt:1"}, {"empty.txt", "empty.txt"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        int rc = run_tool(out, err, "discrep -m l2star %s/%s", dir, cases[k][0]);
        if (rc != 1)
            fail_msg("%s: exit %d, expected 1", cases[k][0], rc);
        assert_one_error_line(cases[k][1]);
    }
    assert_int_equal(run_tool(out, err, "discrep %s/nosuch.txt", dir), 1);
    assert_one_error_line("nosuch.txt");
}

static void usage_errors_exit_2(void **state)
{
    (void)state;
    static const char *const bad[] = {
        "discrep -m nosuch", "discrep -m", "discrep -j 0", "discrep --time-limit -1",
        "discrep --frobnicate", "discrep x.unknownext",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        int rc = run_tool(out, err, "%s < /dev/null", bad[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", bad[k], rc);
        assert_one_error_line("discrep");
    }
    assert_int_equal(run_tool(out, err, "discrep --help"), 0);
    assert_int_equal(run_tool(out, err, "discrep --version"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(values_and_order, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(several_sets_and_files, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(same_bytes_for_any_thread_count, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(bounds_when_too_slow, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(every_format, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(bad_data_one_line_exit_1, setup, teardown_tmpdir),
        cmocka_unit_test_setup_teardown(usage_errors_exit_2, setup, teardown_tmpdir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
