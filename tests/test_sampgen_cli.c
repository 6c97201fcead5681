/* sampgen end to end: usage errors, exit codes, no partial output. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char out[512], err[512];

static int setup(void **state)
{
    (void)state;
    const char *d = make_tmpdir();
    snprintf(out, sizeof out, "%s/out", d);
    snprintf(err, sizeof err, "%s/err", d);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    cleanup_tmpdir();
    return 0;
}

/* Exactly one line on stderr. */
static void assert_one_line(void)
{
    size_t len;
    char *e = slurp(err, &len);
    assert_non_null(e);
    assert_true(len > 0);
    assert_ptr_equal(strchr(e, '\n'), e + len - 1);
    free(e);
}

static void usage_errors_exit_2_with_one_line(void **state)
{
    (void)state;
    const char *bad[] = {
        "sampgen -s nosuch", "sampgen -n 0", "sampgen -n abc", "sampgen -n -5",
        "sampgen --frobnicate", "sampgen -d 0", "sampgen -s vdc -d 2",
        "sampgen -s vdc -d 1 --scramble bogus", "sampgen -m 0", "sampgen -n",
        "sampgen extra-arg", "sampgen -o x.unknownext",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        int rc = run_tool(out, err, "%s", bad[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", bad[k], rc);
        assert_one_line();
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(usage_errors_exit_2_with_one_line),
        cmocka_unit_test(no_partial_file_on_error),
        cmocka_unit_test(help_version_list_succeed),
        cmocka_unit_test(writes_n_lines_of_d_numbers),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
