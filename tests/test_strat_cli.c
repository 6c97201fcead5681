/* sampgen with the stratified and blue-noise samplers, end to end: the
 * SMP_EFULL exit 1 with its one-line message and no output file, usage
 * errors (exit 2), and N lines of D numbers on success. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char out[600], err[600], dir[512];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    return 0;
}

/* stderr is exactly one line; returns it (caller frees). */
static char *one_line(void)
{
    size_t len;
    char *e = slurp(err, &len);
    assert_non_null(e);
    assert_true(len > 0);
    assert_ptr_equal(strchr(e, '\n'), e + len - 1);
    return e;
}

static void full_disk_exits_1_without_output(void **state)
{
    (void)state;
    const char *names[] = { "poisson", "bridson" };
    for (int k = 0; k < 2; k++) {
        char target[700];
        snprintf(target, sizeof target, "%s/never-%s.txt", dir, names[k]);
        int rc = run_tool(out, err, "sampgen -s %s -n 1000 -r 0.1 -o '%s'", names[k], target);
        assert_int_equal(rc, 1);
        char *e = one_line();
        assert_non_null(strstr(e, "placed only"));
        assert_non_null(strstr(e, "of 1000"));
        free(e);
        assert_int_equal(access(target, F_OK), -1);
    }
}

static void usage_errors_exit_2(void **state)
{
    (void)state;
    const char *bad[] = {
        "sampgen -s bridson -r 0.6", "sampgen -s poisson -r -1", "sampgen -s jitter --jitter 2",
        "sampgen -s poisson -d 9", "sampgen -s hexjitter -d 3", "sampgen -s cmj -n 0",
        "sampgen -s bestcandidate --start 5", "sampgen -s lhs --scramble owen",
        "sampgen -s bestcandidate -k x", "sampgen -s poisson --max-attempts -3",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        int rc = run_tool(out, err, "%s", bad[k]);
        if (rc != 2)
            fail_msg("'%s' exited %d, expected 2", bad[k], rc);
        free(one_line());
    }
}

/* Lines and numbers per line of the output. */
static void count_output(unsigned *lines, unsigned *fields)
{
    char *o = slurp(out, NULL);
    *lines = *fields = 0;
    for (char *p = o; *p; p++) {
        if (*p == '\n')
            ++*lines;
        if ((p == o || p[-1] == ' ' || p[-1] == '\n') && *p != '\n' && *p != ' ')
            ++*fields;
    }
    free(o);
}

static void writes_n_points(void **state)
{
    (void)state;
    static const struct { const char *cmd; unsigned n, d; } ok[] = {
        { "sampgen -s lhs -n 10 -d 3", 10, 3 },
        { "sampgen -s poisson -n 50", 50, 2 },
        { "sampgen -s bridson -n 50 --torus --max-attempts 10", 50, 2 },
        { "sampgen -s bestcandidate -n 40 -k 4", 40, 2 },
        { "sampgen -s pmj02 -n 16 -d 4 --start 16", 16, 4 },
        { "sampgen -s jitter -n 12 -d 5 --jitter 0.5", 12, 5 },
        { "sampgen -s cmj -n 7", 7, 2 },
        { "sampgen -s hexjitter -n 12", 12, 2 },
        { "sampgen -s grid -n 6 -m 2", 13, 2 },    /* two sets and the '#' between */
        { "sampgen -s random -n 5 -d 7", 5, 7 },
    };
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++) {
        assert_int_equal(run_tool(out, err, "%s", ok[k].cmd), 0);
        unsigned lines, fields;
        count_output(&lines, &fields);
        if (lines != ok[k].n)
            fail_msg("'%s': %u lines, expected %u", ok[k].cmd, lines, ok[k].n);
        if (strstr(ok[k].cmd, "-m 2") == NULL && fields != ok[k].n * ok[k].d)
            fail_msg("'%s': %u numbers, expected %u", ok[k].cmd, fields, ok[k].n * ok[k].d);
    }
    /* same command, same bytes */
    assert_int_equal(run_tool(out, err, "sampgen -s bridson -n 200 > '%s/a'", dir), 0);
    assert_int_equal(run_tool(out, err, "sampgen -s bridson -n 200 > '%s/b'", dir), 0);
    assert_int_equal(run_tool(out, err, "cmp -s '%s/a' '%s/b'", dir, dir), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(full_disk_exits_1_without_output),
        cmocka_unit_test(usage_errors_exit_2),
        cmocka_unit_test(writes_n_points),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
