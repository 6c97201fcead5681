/* Outputs through symbolic links and onto descriptors, end to end (issue
 * #15): every output of every tool written through a link writes the
 * link's target and leaves the link a link (to a file, dangling, into
 * another directory, to /dev/null, to /proc/self/fd/1); /dev/stdout and
 * /proc/self/fd/1 are written in place and /dev/stdout stays the system's
 * symbolic link.  And the .f64 sidecar: the data file's mode, beside a
 * link's target, an error when it cannot be read or is missing with no
 * dimension in the name, and a name that contradicts -d refused. */
#include "check.h"
#include "badinput.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int setup(void **state)
{
    (void)state;
    bi_dir();
    return 0;
}

/* Every output, its extension after the one %s (the file's name). */
static const char *const writers[] = {
    "sampgen -n 64 -o '%s.txt'",
    "sampgen -n 64 -o '%s.f64'",
    "sampgen -n 64 -o '%s.bin'",
    "sampgen -n 64 -o '%s.exr'",
    "recon -r 16x16 --sampler sobol --spp 1 -o '%s.exr'",
    "recon -r 16x16 --sampler sobol --spp 1 -o '%s.png'",
    "spectrum --filter mitchell -r 17 -o '%s.png'",
    "spectrum --filter mitchell -r 17 -o '%s.exr'",
    "spectrum --filter mitchell -r 17 --radial '%s.txt'",
};
enum { WRITERS = sizeof writers / sizeof writers[0] };

static const char *ext_of(const char *tmpl)
{
    const char *q = strstr(tmpl, "%s");
    static char ext[8];
    snprintf(ext, sizeof ext, "%.4s", q + 2);
    return ext;
}

static void assert_link(const char *path)
{
    struct stat st;
    assert_int_equal(lstat(path, &st), 0);
    if (!S_ISLNK(st.st_mode))
        print_error("%s is no longer a symbolic link\n", path);
    assert_true(S_ISLNK(st.st_mode));
}

static off_t file_size(const char *path)
{
    struct stat st;
    assert_int_equal(lstat(path, &st), 0);
    assert_true(S_ISREG(st.st_mode));
    return st.st_size;
}

static void run_ok(const char *fmt, const char *arg)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, fmt, arg);
    int rc = run_tool(NULL, bi_err(), "%s", cmd);
    if (rc != 0)
        print_error("command: %s: status %d\n", cmd, rc);
    assert_int_equal(rc, 0);
}

/* A link to an existing file, in the same directory: the target rewritten
 * (not the old bytes), the link kept, no temporary beside either. */
static void link_to_file(void **state)
{
    (void)state;
    for (int k = 0; k < WRITERS; k++) {
        char target[1100], link[1100], rel[64];
        snprintf(target, sizeof target, "%s%s", bi_path("tgt"), ext_of(writers[k]));
        snprintf(link, sizeof link, "%s%s", bi_path("lnk"), ext_of(writers[k]));
        snprintf(rel, sizeof rel, "tgt%s", ext_of(writers[k]));
        bi_write(strrchr(target, '/') + 1, "old", 0);
        unlink(link);
        assert_int_equal(symlink(rel, link), 0);
        run_ok(writers[k], bi_path("lnk"));
        assert_link(link);
        assert_true(file_size(target) > 3);
        unlink(link);
        unlink(target);
        char side[1200];
        snprintf(side, sizeof side, "%s.dims", target);
        unlink(side);
        bi_assert_no_outputs();
    }
}

/* A dangling link: its target is created; a link into another directory
 * (a relative target, taken from the link's directory): the file there. */
static void dangling_and_other_directory(void **state)
{
    (void)state;
    assert_int_equal(run_tool(NULL, NULL, "mkdir -p '%s' '%s'", bi_path("da"), bi_path("db")), 0);
    for (int k = 0; k < WRITERS; k++) {
        char link[1100], target[1100], rel[64];
        const char *ext = ext_of(writers[k]);
        snprintf(link, sizeof link, "%s%s", bi_path("dangling"), ext);
        snprintf(target, sizeof target, "%s%s", bi_path("made"), ext);
        snprintf(rel, sizeof rel, "made%s", ext);
        assert_int_equal(symlink(rel, link), 0);
        run_ok(writers[k], bi_path("dangling"));
        assert_link(link);
        assert_true(file_size(target) > 0);
        unlink(link);

        snprintf(link, sizeof link, "%s/l%s", bi_path("da"), ext);
        snprintf(target, sizeof target, "%s/t%s", bi_path("db"), ext);
        snprintf(rel, sizeof rel, "../db/t%s", ext);
        assert_int_equal(symlink(rel, link), 0);
        char base[1100];
        snprintf(base, sizeof base, "%s/l", bi_path("da"));
        run_ok(writers[k], base);
        assert_link(link);
        assert_true(file_size(target) > 0);
        /* nothing but the link in its directory, nothing but t.* in the other */
        assert_int_equal(run_tool(NULL, NULL, "test $(ls -A '%s' | wc -l) -eq 1", bi_path("da")), 0);
        unlink(link);
        assert_int_equal(run_tool(NULL, NULL, "rm -f '%s'/t*", bi_path("db")), 0);
    }
    /* the .f64 sidecar went beside the target, and the reader finds it
     * through the link */
    assert_int_equal(symlink("../db/p.f64", bi_path("da/p.f64")), 0);
    run_ok("sampgen -n 16 -d 4 -o '%s'", bi_path("da/p.f64"));
    assert_true(file_size(bi_path("db/p.f64.dims")) > 0);
    assert_int_equal(run_tool(bi_path("stdout"), bi_err(), "discrep -m l2star '%s'", bi_path("da/p.f64")), 0);
}

/* /dev/stdout, /proc/self/fd/1 and /dev/null, named or through a link:
 * written in place, the system's /dev/stdout still a link afterwards. */
static void descriptors_in_place(void **state)
{
    (void)state;
    const char *got = bi_path("stdout");
    assert_int_equal(run_tool(got, bi_err(), "sampgen -n 2 -o /dev/stdout"), 0);
    char *text = slurp(got, NULL);
    assert_string_equal(text, "0 0\n0.5 0.5\n");
    free(text);
    assert_link("/dev/stdout");
    assert_int_equal(run_tool(got, bi_err(), "sampgen -n 2 -o /proc/self/fd/1"), 0);
    text = slurp(got, NULL);
    assert_string_equal(text, "0 0\n0.5 0.5\n");
    free(text);
    assert_int_equal(run_tool(got, bi_err(), "spectrum --filter box -r 9 --radial /dev/stdout"), 0);
    assert_true(file_size(got) > 0);
    assert_link("/dev/stdout");
    /* links named .exr/.png to the descriptors, for every writer */
    static const char *const dev[] = {"/dev/stdout", "/proc/self/fd/1", "/dev/null"};
    for (int d = 0; d < 3; d++)
        for (int k = 0; k < WRITERS; k++) {
            char link[1100];
            snprintf(link, sizeof link, "%s%s", bi_path("dev"), ext_of(writers[k]));
            unlink(link);
            assert_int_equal(symlink(dev[d], link), 0);
            char cmd[4096];
            snprintf(cmd, sizeof cmd, writers[k], bi_path("dev"));
            int rc = run_tool(got, bi_err(), "%s", cmd);
            if (rc)
                print_error("%s through %s: status %d\n", cmd, dev[d], rc);
            assert_int_equal(rc, 0);
            assert_link(link);
            if (d < 2)
                assert_true(file_size(got) > 0);
            unlink(link);
            bi_assert_no_outputs();
        }
    assert_link("/dev/stdout");
    struct stat st;
    assert_int_equal(stat("/dev/null", &st), 0);
    assert_true(S_ISCHR(st.st_mode));
    /* no sidecar for a device */
    assert_int_equal(symlink("/dev/null", bi_path("null.f64")), 0);
    run_ok("sampgen -n 4 -o '%s'", bi_path("null.f64"));
    assert_int_equal(access("/dev/null.dims", F_OK), -1);
    assert_int_equal(access(bi_path("null.f64.dims"), F_OK), -1);
}

static unsigned mode_of(const char *path)
{
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    return (unsigned)st.st_mode & 0777;
}

/* The sidecar: the data file's mode under two umasks; cp without it, a
 * sidecar that cannot be read, a name that contradicts -d. */
static void sidecars(void **state)
{
    (void)state;
    static const char *const masks[] = {"022", "027", "002"};
    for (int k = 0; k < 3; k++) {
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "umask %s; sampgen -n 32 -d 4 -o '%%s'", masks[k]);
        run_ok(cmd, bi_path("m.f64"));
        unsigned want = 0666 & ~(unsigned)strtoul(masks[k], NULL, 8);
        assert_int_equal(mode_of(bi_path("m.f64")), want);
        assert_int_equal(mode_of(bi_path("m.f64.dims")), want);
    }
    /* the sidecar read: 32 4-D points, not 64 2-D ones */
    const char *got = bi_path("stdout");
    assert_int_equal(run_tool(got, bi_err(), "discrep -m mindist '%s' && sampgen -n 32 -d 4 | discrep -m mindist",
                              bi_path("m.f64")), 0);
    char *text = slurp(got, NULL);
    char *nl = strchr(text, '\n');
    assert_non_null(nl);
    assert_int_equal(strncmp(text, nl + 1, (size_t)(nl - text + 1)), 0);
    free(text);
    /* copied without its sidecar: no guess */
    assert_int_equal(run_tool(NULL, NULL, "cp '%s' '%s'", bi_path("m.f64"), bi_path("c.f64")), 0);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "discrep '%s'", bi_path("c.f64"));
    bi_fails(1, cmd, "c.f64", "no dimension", ".dims", (char *)NULL);
    snprintf(cmd, sizeof cmd, "spectrum '%s'", bi_path("c.f64"));
    bi_fails(1, cmd, "c.f64", "no dimension", (char *)NULL);
    /* a sidecar that exists and cannot be read (a directory: root reads
     * any mode) is an error, not "none" */
    assert_int_equal(run_tool(NULL, NULL, "mkdir '%s'", bi_path("c.f64.dims")), 0);
    snprintf(cmd, sizeof cmd, "discrep '%s'", bi_path("c.f64"));
    bi_fails(1, cmd, "c.f64.dims", (char *)NULL);
    /* unreadable by mode, for a user the mode applies to */
    if (getuid() == 0 && run_tool(NULL, NULL, "command -v setpriv >/dev/null") == 0) {
        assert_int_equal(run_tool(NULL, NULL, "cp '%s' '%s' && cp '%s' '%s' && chmod 0644 '%s' && "
                                  "chmod 0600 '%s' && chmod 0755 '%s'",
                                  bi_path("m.f64"), bi_path("u.f64"), bi_path("m.f64.dims"),
                                  bi_path("u.f64.dims"), bi_path("u.f64"), bi_path("u.f64.dims"),
                                  bi_dir()), 0);
        snprintf(cmd, sizeof cmd, "setpriv --reuid=65534 --regid=65534 --clear-groups "
                 "\"$(command -v discrep)\" '%s'", bi_path("u.f64"));
        bi_fails(1, cmd, "u.f64.dims", "Permission denied", (char *)NULL);
    }
    /* the name says 3, -d says 2: refused before anything is written */
    snprintf(cmd, sizeof cmd, "sampgen -n 4 -d 2 -o '%s'", bi_path("outpts.d3.f64"));
    bi_fails(2, cmd, "outpts.d3.f64", "-d", (char *)NULL);
    snprintf(cmd, sizeof cmd, "sampgen -n 4 -d 3 -o '%s'", bi_path("pts.d3.f64"));
    bi_succeeds(cmd);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(link_to_file),
        cmocka_unit_test(dangling_and_other_directory),
        cmocka_unit_test(descriptors_in_place),
        cmocka_unit_test(sidecars),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
