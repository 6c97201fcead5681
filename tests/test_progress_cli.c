/* The progress line of the four tools (common/progress): on a terminal's
 * stderr a '\r'-redrawn line, cleared at the end; nothing with -q or when
 * stderr is a file; the outputs the same bytes either way.  And recon's
 * threads: the same image at -j 1, 2 and 3 on every path. */
#include "check.h"

#include <stdio.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>

static char dir[400], out[512], err[512], tty[512];
static int have_script;

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s", make_tmpdir());
    snprintf(out, sizeof out, "%s/stdout", dir);
    snprintf(err, sizeof err, "%s/stderr", dir);
    snprintf(tty, sizeof tty, "%s/tty", dir);
    /* util-linux script(1) gives the command a pseudo-terminal. */
    have_script = run_tool(NULL, NULL, "command -v script") == 0;
    return 0;
}

static int same_file(const char *a, const char *b)
{
    size_t la, lb;
    char *x = slurp(a, &la), *y = slurp(b, &lb);
    int same = x && y && la == lb && memcmp(x, y, la) == 0;
    free(x);
    free(y);
    return same;
}

/* cmd (its output to the file OUTFILE stands for) run three ways: on a
 * pseudo-terminal, where the line "\r<tool>: <what>" must show and be
 * cleared; on it with -q, where nothing may; with stderr a file, where
 * nothing may.  The three outputs must be the same bytes. */
static void check_tool(const char *tool, const char *what, const char *args, const char *ext)
{
    char o1[600], o2[600], o3[600], want[100];
    snprintf(o1, sizeof o1, "%s/%s-tty.%s", dir, tool, ext);
    snprintf(o2, sizeof o2, "%s/%s-q.%s", dir, tool, ext);
    snprintf(o3, sizeof o3, "%s/%s-file.%s", dir, tool, ext);
    /* stderr a file: no line. */
    assert_int_equal(run_tool(out, err, "%s %s -o '%s'", tool, args, o3), 0);
    size_t len;
    char *e = slurp(err, &len);
    assert_non_null(e);
    assert_int_equal(len, 0);
    free(e);
    if (!have_script) {
        print_message("script(1) missing: the terminal half of %s skipped\n", tool);
        return;
    }
    /* A terminal (its stdout, which the tool may write to, aside): the
     * line, then cleared. */
    assert_int_equal(run_tool(tty, NULL, "script -qec \"%s %s -o '%s' >/dev/null\" /dev/null", tool, args, o1), 0);
    char *t = slurp(tty, &len);
    assert_non_null(t);
    snprintf(want, sizeof want, "\r%s: %s", tool, what);
    if (!strstr(t, want))
        fail_msg("%s on a terminal: no \"\\r%s: %s\" in what it showed: %s", tool, tool, what, t);
    assert_true(len >= 4 && strcmp(t + len - 4, "\r\033[K") == 0);
    free(t);
    /* A terminal and -q: nothing. */
    assert_int_equal(run_tool(tty, NULL, "script -qec \"%s -q %s -o '%s' >/dev/null\" /dev/null", tool, args, o2), 0);
    t = slurp(tty, &len);
    assert_non_null(t);
    if (len != 0)
        fail_msg("%s -q on a terminal showed: %s", tool, t);
    free(t);
    assert_true(same_file(o1, o3));
    assert_true(same_file(o2, o3));
}

static void progress_lines(void **state)
{
    (void)state;
    char pts[600], args[1200];
    snprintf(pts, sizeof pts, "%s/pts.txt", dir);
    assert_int_equal(run_tool(NULL, NULL, "sampgen -s pmj02 -n 1024 -d 2 -o '%s'", pts), 0);
    check_tool("recon", "rows", "-r 64x64 --sampler sobol --spp 4", "exr");
    snprintf(args, sizeof args, "-r 64x64 '%s'", pts);
    check_tool("recon", "rows", args, "exr");
    check_tool("recon", "rows", "-r 32x32 --sampler sobol --spp 4 --ref-spp 4", "exr");
    snprintf(args, sizeof args, "-r 32 '%s'", pts);
    check_tool("spectrum", "frequencies", args, "exr");
    check_tool("sampgen", "bestcandidate", "-s bestcandidate -n 500 -d 2", "txt");
    check_tool("sampgen", "sobol", "-s sobol -n 500 -d 3", "txt");
}

/* discrep writes its values on stdout: those, not a file, compared. */
static void discrep_progress(void **state)
{
    (void)state;
    char pts[600], o1[600], o2[600];
    snprintf(pts, sizeof pts, "%s/d.txt", dir);
    snprintf(o1, sizeof o1, "%s/d1", dir);
    snprintf(o2, sizeof o2, "%s/d2", dir);
    assert_int_equal(run_tool(NULL, NULL, "sampgen -s halton -n 200 -d 3 -o '%s'", pts), 0);
    assert_int_equal(run_tool(o1, err, "discrep -m l2star,star '%s'", pts), 0);
    size_t len;
    char *e = slurp(err, &len);
    assert_int_equal(len, 0);
    free(e);
    if (!have_script)
        return;
    assert_int_equal(run_tool(tty, NULL, "script -qec \"discrep -m l2star,star '%s' > '%s'\" /dev/null",
                              pts, o2), 0);
    char *t = slurp(tty, &len);
    assert_non_null(strstr(t, "\rdiscrep: l2star"));
    assert_non_null(strstr(t, "\rdiscrep: star"));
    free(t);
    assert_true(same_file(o1, o2));
    assert_int_equal(run_tool(tty, NULL, "script -qec \"discrep -q -m l2star '%s' > '%s'\" /dev/null",
                              pts, o2), 0);
    t = slurp(tty, &len);
    assert_int_equal(len, 0);
    free(t);
}

/* recon at -j 1, 2 and 3 on every path: the same bytes (each pixel sums
 * its samples in one order whatever the threads). */
static void recon_jobs(void **state)
{
    (void)state;
    static const char *paths[] = {
        "-r 40x150 --sampler sobol --spp 4 -f lanczos",
        "-r 40x150 --sampler pmj02 --spp 16 -f mitchell --table 1e-6",
        "-r 40x150 --sampler sobol --spp 32 --adaptive 0.02 -f gaussian:shape=radial",
        "-r 40x150 --sampler halton --spp 8 --fis -f catmull-rom",
        "-r 40x150 --sampler independent --spp 1 -f mitchell --ref-spp 9 --stats",
        "-r 40x150 -f gaussian PTS",
    };
    char pts[600], a[600], b[600], ta[600], tb[600], args[1200];
    snprintf(pts, sizeof pts, "%s/j.txt", dir);
    assert_int_equal(run_tool(NULL, NULL, "sampgen -s random -n 20000 -d 2 -o '%s'", pts), 0);
    for (size_t k = 0; k < sizeof paths / sizeof *paths; k++) {
        const char *at = strstr(paths[k], "PTS");
        snprintf(args, sizeof args, "%.*s%s", at ? (int)(at - paths[k]) : (int)strlen(paths[k]),
                 paths[k], at ? pts : "");
        snprintf(a, sizeof a, "%s/j1.exr", dir);
        snprintf(ta, sizeof ta, "%s/j1.txt", dir);
        assert_int_equal(run_tool(ta, NULL, "recon -j 1 %s -o '%s' | { grep -v -e time -e samples/s || :; }", args, a), 0);
        /* the pipe hides recon's status: the image must be there */
        struct stat st;
        if (stat(a, &st) != 0 || st.st_size == 0)
            fail_msg("recon %s: wrote no image", args);
        for (int j = 2; j <= 3; j++) {
            snprintf(b, sizeof b, "%s/j%d.exr", dir, j);
            snprintf(tb, sizeof tb, "%s/j%d.txt", dir, j);
            assert_int_equal(run_tool(tb, NULL, "recon -j %d %s -o '%s' | { grep -v -e time -e samples/s || :; }", j, args, b), 0);
            if (!same_file(a, b) || !same_file(ta, tb))
                fail_msg("recon %s: -j %d differs from -j 1", args, j);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(progress_lines),
        cmocka_unit_test(discrep_progress),
        cmocka_unit_test(recon_jobs),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
