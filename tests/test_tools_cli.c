/* What the four tools share (issue #15), end to end: -j/--jobs N and
 * -q/--quiet in all four with one range and one message; the same
 * unknown-option message; numeric options out of range refused; -o - and
 * reading - (recon -o - | spectrum --image - gives the spectrum of the
 * same image written to a file); -o - of a binary image refused on a
 * terminal; a notice when points are read from a terminal; echoed bytes
 * escaped; and the tool-side checks on results: recon refuses a filter
 * whose integral is 0 and values beyond the float range, discrep refuses a
 * measure that cannot apply before computing any, spectrum refuses
 * coordinates outside [0,1) unless --wrap. */
#include "check.h"
#include "badinput.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char pts[1024], pts8[1024];

static int setup(void **state)
{
    (void)state;
    snprintf(pts, sizeof pts, "%s", bi_path("pts.txt"));
    snprintf(pts8, sizeof pts8, "%s", bi_path("pts8.txt"));
    if (run_tool(NULL, NULL, "sampgen -n 64 -o '%s' && sampgen -n 16 -d 8 -o '%s'", pts, pts8))
        return -1;
    return 0;
}

/* Each tool with a command line that works, the common options added. */
static const char *const tools[][2] = {
    {"sampgen", "sampgen -n 16 %s"},
    {"discrep", "discrep -m l2star %s PTS"},
    {"recon", "recon -r 8x8 --sampler sobol --spp 1 --stats %s"},
    {"spectrum", "spectrum -r 8 %s PTS"},
};

static void tool_cmd(char *cmd, size_t len, int k, const char *opts)
{
    char line[2048];
    snprintf(line, sizeof line, tools[k][1], opts);
    char *at = strstr(line, "PTS");
    if (at) {
        *at = '\0';
        snprintf(cmd, len, "%s'%s'%s", line, pts, at + 3);
    } else {
        snprintf(cmd, len, "%s", line);
    }
}

static void common_options(void **state)
{
    (void)state;
    static const char *const good[] = {"-q", "--quiet", "-j 2", "--jobs 2", "-j 1", "--jobs=256"};
    for (int k = 0; k < 4; k++) {
        char cmd[4096];
        for (size_t g = 0; g < sizeof good / sizeof good[0]; g++) {
            tool_cmd(cmd, sizeof cmd, k, good[g]);
            bi_succeeds(cmd);
        }
        tool_cmd(cmd, sizeof cmd, k, "-j 0");
        bi_fails(2, cmd, "-j 0: N must be in 1..256", (char *)NULL);
        tool_cmd(cmd, sizeof cmd, k, "--jobs 257");
        bi_fails(2, cmd, "-j 257: N must be in 1..256", (char *)NULL);
        tool_cmd(cmd, sizeof cmd, k, "--bogus");
        char want[128];
        snprintf(want, sizeof want, "%s: unknown option '--bogus' (see %s --help)", tools[k][0], tools[k][0]);
        bi_fails(2, cmd, want, (char *)NULL);
        snprintf(cmd, sizeof cmd, "%s -j", tools[k][0]);   /* nothing after it */
        snprintf(want, sizeof want, "option '-j' needs a value (see %s --help)", tools[k][0]);
        bi_fails(2, cmd, want, (char *)NULL);
        /* --help names both forms */
        snprintf(cmd, sizeof cmd, "%s --help | grep -q -- '-q|--quiet' && %s --help | grep -q -- '-j|--jobs N'",
                 tools[k][0], tools[k][0]);
        bi_succeeds(cmd);
    }
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "spectrum -r 8 --threads 2 '%s'", pts);   /* the old name, kept */
    bi_succeeds(cmd);
}

/* Numeric options outside their range: refused (status 2) naming the option. */
static void option_ranges(void **state)
{
    (void)state;
    static const char *const bad[][2] = {
        {"spectrum --fmax 0 PTS", "--fmax"},
        {"spectrum --fmax 8193 PTS", "--fmax"},
        {"spectrum -r 0 PTS", "-r"},
        {"spectrum -r 1 PTS", "-r"},
        {"spectrum --tol 0 PTS", "--tol"},
        {"spectrum --tol 1 PTS", "--tol"},
        {"recon -r 8x8 --sampler sobol --spp 1 --stats --table 0", "--table"},
        {"recon -r 8x8 --sampler sobol --spp 1 --stats --table -1", "--table"},
        {"recon -r 8x8 --sampler sobol --spp 1 --stats --ref-spp 0", "--ref-spp"},
        {"recon -r 8x8 --sampler sobol --spp 1 --stats --ref-spp 65537", "--ref-spp"},
        {"recon -r 8x8 --sampler sobol --spp 0 --stats", "--spp"},
        {"recon -r 0x8 --sampler sobol --spp 1 --stats", "-r"},
        {"recon -r 8x8 --sampler sobol --spp 1 --adaptive -1 --stats", "--adaptive"},
        {"sampgen -s bestcandidate -k 0", "-k"},
        {"sampgen -s poisson --max-attempts 0", "--max-attempts"},
        {"recon -r 8x8 --sampler sobol --spp 1 --adaptive 0 --stats", "--adaptive"},
        {"sampgen -n 0", "-n"},
        {"sampgen -d 0", "-d"},
        {"sampgen -m 0", "-m"},
        {"sampgen --jitter 2 -s jitter", "--jitter"},
        {"sampgen -r 0.5 -s poisson", "-r"},
        {"discrep --time-limit 0 PTS", "--time-limit"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        char cmd[4096], *at;
        snprintf(cmd, sizeof cmd, "%s", bad[k][0]);
        if ((at = strstr(cmd, "PTS")) != NULL)
            snprintf(at, sizeof cmd - (size_t)(at - cmd), "'%s'", pts);
        bi_fails(2, cmd, bad[k][1], (char *)NULL);
    }
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "spectrum --fmax 4 '%s' && spectrum -r 2 '%s' && sampgen -s bestcandidate -k 1 -n 4",
             pts, pts);
    bi_succeeds(cmd);
}

/* recon -o - | spectrum --image -: EXR through the pipe, the same radial
 * spectrum as through a file; spectrum -o - the same bytes as -o FILE.exr;
 * a PNG on standard input read as well. */
static void pipes(void **state)
{
    (void)state;
    const char *a = bi_path("via_pipe.txt"), *b = bi_path("via_file.txt");
    assert_int_equal(run_tool(a, bi_err(), "recon --scene edge -r 64x64 --sampler sobol --spp 4 -o - | "
                              "spectrum --image -"), 0);
    assert_int_equal(run_tool(b, bi_err(), "recon --scene edge -r 64x64 --sampler sobol --spp 4 -o '%s' && "
                              "spectrum --image '%s'", bi_path("e.exr"), bi_path("e.exr")), 0);
    char *x = slurp(a, NULL), *y = slurp(b, NULL);
    assert_non_null(x);
    assert_non_null(y);
    assert_true(strlen(x) > 100);
    assert_string_equal(x, y);
    free(x);
    free(y);
    /* the pipe into a picture */
    assert_int_equal(run_tool(NULL, bi_err(), "recon --scene edge -r 64x64 --sampler sobol --spp 4 -o - | "
                              "spectrum --image - -o '%s'", bi_path("s.png")), 0);
    assert_int_equal(run_tool(NULL, NULL, "head -c 8 '%s' | od -An -tx1 | grep -q '89 50 4e 47'",
                              bi_path("s.png")), 0);
    /* spectrum -o - is the EXR -o FILE.exr writes */
    assert_int_equal(run_tool(NULL, bi_err(), "spectrum -r 16 -o - '%s' > '%s' && spectrum -r 16 -o '%s' '%s' && "
                              "cmp '%s' '%s'", pts, bi_path("p1.exr"), bi_path("p2.exr"), pts,
                              bi_path("p1.exr"), bi_path("p2.exr")), 0);
    /* a PNG on standard input */
    assert_int_equal(run_tool(a, bi_err(), "recon -r 32x32 --sampler sobol --spp 1 -o '%s' && "
                              "spectrum --image - < '%s'", bi_path("i.png"), bi_path("i.png")), 0);
    assert_int_equal(run_tool(b, bi_err(), "spectrum --image '%s'", bi_path("i.png")), 0);
    x = slurp(a, NULL);
    y = slurp(b, NULL);
    assert_string_equal(x, y);
    free(x);
    free(y);
    bi_fails(1, "echo hello | spectrum --image -", "<stdin>", "not an EXR or PNG", (char *)NULL);
    bi_fails(2, "recon -r 8x8 --sampler sobol --spp 1 -o - --stats", "standard output", (char *)NULL);
    bi_fails(2, "spectrum --filter box -r 9 -o - --radial -", "standard output", (char *)NULL);
}

/* On a terminal (a pseudo-terminal from script(1)): binary -o - refused,
 * and reading points from it announced. */
static void terminals(void **state)
{
    (void)state;
    if (run_tool(NULL, NULL, "command -v script >/dev/null"))
        skip();
    const char *got = bi_path("tty.txt");
    assert_int_equal(run_tool(got, NULL, "script -qec 'recon -r 8x8 --sampler sobol --spp 1 -o -; echo rc=$?' /dev/null"), 0);
    char *t = slurp(got, NULL);
    assert_non_null(strstr(t, "will not write a binary EXR image to a terminal"));
    assert_non_null(strstr(t, "rc=2"));
    free(t);
    assert_int_equal(run_tool(got, NULL, "script -qec 'spectrum --filter box -r 9 -o -; echo rc=$?' /dev/null"), 0);
    t = slurp(got, NULL);
    assert_non_null(strstr(t, "rc=2"));
    free(t);
    static const char *const readers[] = {"discrep", "spectrum", "recon --stats -r 4x4"};
    for (int k = 0; k < 3; k++) {
        /* the terminal's end of file at once (^D): the notice, then "no points" */
        assert_int_equal(run_tool(got, NULL, "printf '\\004' | script -qec '%s; echo rc=$?' /dev/null", readers[k]), 0);
        t = slurp(got, NULL);
        if (!strstr(t, "from standard input"))
            print_error("%s on a terminal said: %s\n", readers[k], t);
        assert_non_null(strstr(t, "points from standard input (end with Ctrl-D"));
        assert_non_null(strstr(t, "rc=1"));
        free(t);
    }
    /* not a terminal: no notice */
    bi_fails(1, "discrep < /dev/null", "<stdin>", "no points", (char *)NULL);
}

/* Echoed bytes escaped: a PNG renamed .txt. */
static void escaped(void **state)
{
    (void)state;
    const char *png = bi_path("pic.png");
    assert_int_equal(run_tool(NULL, NULL, "recon -r 8x8 --sampler sobol --spp 1 -o '%s' && cp '%s' '%s'",
                              png, png, bi_path("pic.txt")), 0);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "discrep '%s'", bi_path("pic.txt"));
    bi_fails(1, cmd, "pic.txt:1:", "\\x89PNG", (char *)NULL);
    size_t len;
    char *e = slurp(bi_err(), &len);
    for (size_t i = 0; i < len; i++)   /* printable ASCII and the newline only */
        assert_true((e[i] >= 0x20 && e[i] < 0x7f) || (e[i] == '\n' && i == len - 1));
    free(e);
    /* a file name holding a control byte and a byte that is not UTF-8;
     * a UTF-8 name passes as it is */
    bi_fails(1, "discrep \"$(printf 'nx\\033[31m\\377.txt')\"", "nx\\x1b[31m\\xff.txt", (char *)NULL);
    bi_fails(1, "discrep 'caf\303\251.txt'", "caf\303\251.txt", (char *)NULL);
}

/* The results checked on the tool side. */
static void results(void **state)
{
    (void)state;
    /* cosc integrates to 0 (its kernel is odd): no normalised image; every
     * other family, at its defaults, integrates to 1 and is taken */
    bi_fails(2, "recon -f cosc --sampler stratified --spp 16 -r 16x16 --stats", "-f 'cosc'", "integrates to 0",
             (char *)NULL);
    static const char *const fine[] = {"box", "tent", "gaussian", "mitchell", "catmull-rom", "bspline",
                                       "lanczos", "sinc", "blackman-harris"};
    for (size_t k = 0; k < sizeof fine / sizeof fine[0]; k++) {
        char cmd[256];
        snprintf(cmd, sizeof cmd, "recon -f %s --sampler sobol --spp 1 -r 8x8 --stats", fine[k]);
        bi_succeeds(cmd);
    }
    assert_int_equal(run_tool(NULL, bi_err(), "spectrum --filter cosc -r 9 --radial /dev/null"), 2);
    /* the library still has it for spectrum's pictures of other filters */
    bi_succeeds("spectrum --filter mitchell -r 9 --radial /dev/null");

    /* values beyond the float range: bad data, file and line */
    const char *v = bi_write("vals.txt", "0.5 0.5 1\n0.25 0.25 1e39\n", 0);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "recon --values -r 4x4 -o '%s' '%s'", bi_path("out.exr"), v);
    bi_fails(1, cmd, "vals.txt:2:", "1e39", (char *)NULL);
    v = bi_write("vals2.txt", "0.5 0.5 1\n0.25 0.25 -3e38\n", 0);
    snprintf(cmd, sizeof cmd, "recon --values -r 4x4 -o '%s' '%s'", bi_path("ok.exr"), v);
    bi_succeeds(cmd);

    /* discrep: extreme does not apply to 8-D points: refused before star
     * is computed (nothing on stdout) */
    snprintf(cmd, sizeof cmd, "discrep -m star,extreme '%s'", pts8);
    bi_fails(1, cmd, "extreme: exact for d = 1 and 2 only", (char *)NULL);
    size_t len;
    char *o = slurp(bi_path("stdout"), &len);
    assert_int_equal(len, 0);
    free(o);
    snprintf(cmd, sizeof cmd, "discrep -m l2star,nmindist '%s'", pts8);
    bi_fails(1, cmd, "nmindist", (char *)NULL);
    o = slurp(bi_path("stdout"), &len);
    assert_int_equal(len, 0);
    free(o);

    /* spectrum: coordinates outside [0,1) refused as discrep and recon
     * refuse them; --wrap takes them modulo 1 -- the same spectrum as the
     * wrapped points (1.5 -> 0.5, -0.25 -> 0.75, 1 -> 0) */
    const char *out = bi_write("beyond.txt", "1.5 0.25\n-0.25 0.5\n0.125 1\n", 0);
    const char *in = bi_write("inside.txt", "0.5 0.25\n0.75 0.5\n0.125 0\n", 0);
    snprintf(cmd, sizeof cmd, "spectrum -r 8 '%s'", out);
    bi_fails(1, cmd, "beyond.txt:1:", "1.5", "[0, 1)", (char *)NULL);
    snprintf(cmd, sizeof cmd, "discrep '%s'", out);
    bi_fails(1, cmd, "beyond.txt:1:", "1.5", (char *)NULL);
    snprintf(cmd, sizeof cmd, "recon -r 4x4 --stats '%s'", out);
    bi_fails(1, cmd, "beyond.txt:1:", "1.5", (char *)NULL);
    assert_int_equal(run_tool(bi_path("w1.txt"), bi_err(), "spectrum -r 8 --wrap '%s'", out), 0);
    assert_int_equal(run_tool(bi_path("w2.txt"), bi_err(), "spectrum -r 8 '%s'", in), 0);
    char *x = slurp(bi_path("w1.txt"), NULL), *y = slurp(bi_path("w2.txt"), NULL);
    assert_string_equal(x, y);
    free(x);
    free(y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(common_options),
        cmocka_unit_test(option_ranges),
        cmocka_unit_test(pipes),
        cmocka_unit_test(terminals),
        cmocka_unit_test(escaped),
        cmocka_unit_test(results),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
