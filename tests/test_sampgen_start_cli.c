/* sampgen --start and out of memory, end to end.
 *
 * Truth: sampgen(1) says ranges made apart join.  For every progressive
 * sampler of sampgen --list (and every randomization it takes), the bytes of
 * -n a followed by --start a -n b must be those of -n a+b (cmp, .f64, and
 * text); every sampler whose set depends on N (N-first = yes, or a whole
 * set) must refuse --start with exit 2 and one line, since its ranges would
 * not join.  And a set too large for the memory there is is an out-of-memory
 * error (exit 1), never "beyond the sampler's limits" (exit 2). */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct entry {
    char name[64], scr[64];
    int needs_n, whole, progressive;
    unsigned maxd;
};

static struct entry list[64];
static size_t nlist;

/* The sampgen --list table: name|alias kind max-d N-first progressive scrambles ... */
static void read_list(void)
{
    const char *dir = make_tmpdir();
    char path[512];
    snprintf(path, sizeof path, "%s/list", dir);
    assert_int_equal(run_tool(path, NULL, "sampgen --list"), 0);
    FILE *fp = fopen(path, "r");
    assert_non_null(fp);
    char line[512];
    assert_non_null(fgets(line, sizeof line, fp));   /* the heading */
    while (fgets(line, sizeof line, fp) && nlist < 64) {
        struct entry *e = &list[nlist];
        char name[64], kind[16], nfirst[16], prog[16];
        if (sscanf(line, "%63s %15s %u %15s %15s %63s", name, kind, &e->maxd, nfirst, prog,
                   e->scr) != 6)
            continue;
        char *bar = strchr(name, '|');
        if (bar)
            *bar = '\0';
        snprintf(e->name, sizeof e->name, "%s", name);
        e->whole = strcmp(kind, "set") == 0;
        e->needs_n = strcmp(nfirst, "yes") == 0;
        e->progressive = strcmp(prog, "yes") == 0;
        nlist++;
    }
    fclose(fp);
    assert_true(nlist >= 10);
}

static int same_file(const char *a, const char *b)
{
    size_t la, lb;
    char *x = slurp(a, &la), *y = slurp(b, &lb);
    assert_non_null(x);
    assert_non_null(y);
    int same = la == lb && memcmp(x, y, la) == 0 && la > 0;
    free(x);
    free(y);
    return same;
}

static void progressive_ranges_join(void **state)
{
    (void)state;
    read_list();
    const char *dir = make_tmpdir();
    char a[512], b[512], ab[512], err[512];
    snprintf(a, sizeof a, "%s/a.f64", dir);
    snprintf(b, sizeof b, "%s/b.f64", dir);
    snprintf(ab, sizeof ab, "%s/ab.f64", dir);
    snprintf(err, sizeof err, "%s/err", dir);
    /* (a, b): small, unaligned, across a power of two, and far out */
    static const unsigned long long ranges[][2] = { { 1, 1 }, { 37, 100 }, { 1000, 48 },
                                                    { 1023, 1025 } };
    size_t joined = 0, refused = 0;
    for (size_t k = 0; k < nlist; k++) {
        const struct entry *e = &list[k];
        unsigned d = e->maxd < 3 ? e->maxd : 3;
        char scr[64];
        snprintf(scr, sizeof scr, "%s", e->scr);
        for (char *r = strtok(scr, ","); r; r = strtok(NULL, ",")) {
            if (e->needs_n || e->whole || !e->progressive) {
                /* its set depends on N: refused, one line, exit 2 */
                int rc = run_tool(NULL, err, "sampgen -s %s -d %u --scramble %s --start 10 -n 5",
                                  e->name, d, r);
                if (rc != 2)
                    fail_msg("sampgen -s %s --scramble %s --start 10 -n 5: exit %d, want 2",
                             e->name, r, rc);
                assert_one_line_in(err);
                char *msg = slurp(err, NULL);
                assert_non_null(strstr(msg, "--start"));
                free(msg);
                refused++;
                continue;
            }
            for (size_t q = 0; q < sizeof ranges / sizeof ranges[0]; q++) {
                unsigned long long na = ranges[q][0], nb = ranges[q][1];
                char o[256];
                snprintf(o, sizeof o, "-s %.60s -d %u --scramble %.60s --seed 3", e->name, d, r);
                assert_int_equal(run_tool(NULL, err, "sampgen %s -n %llu -o '%s'", o, na, a), 0);
                assert_int_equal(run_tool(NULL, err, "sampgen %s --start %llu -n %llu -o '%s'", o,
                                          na, nb, b), 0);
                assert_int_equal(run_tool(NULL, err, "sampgen %s -n %llu -o '%s'", o, na + nb, ab),
                                 0);
                char cat[512];
                snprintf(cat, sizeof cat, "%s/cat.f64", dir);
                assert_int_equal(run_tool(NULL, err, "cat '%s' '%s' > '%s'", a, b, cat), 0);
                if (!same_file(cat, ab))
                    fail_msg("sampgen %s: -n %llu then --start %llu -n %llu is not -n %llu", o,
                             na, na, nb, na + nb);
                joined++;
            }
            /* text too, as sampgen(1)'s example */
            char t1[512], t2[512];
            snprintf(t1, sizeof t1, "%s/t1.txt", dir);
            snprintf(t2, sizeof t2, "%s/t2.txt", dir);
            assert_int_equal(run_tool(t1, err, "{ sampgen -s %s -d %u --scramble %s -n 20; "
                                      "sampgen -s %s -d %u --scramble %s --start 20 -n 30; }",
                                      e->name, d, r, e->name, d, r), 0);
            assert_int_equal(run_tool(t2, err, "sampgen -s %s -d %u --scramble %s -n 50", e->name,
                                      d, r), 0);
            assert_true(same_file(t1, t2));
        }
    }
    print_message("--start: %zu ranges joined, %zu refusals\n", joined, refused);
    assert_true(joined >= 20);
    assert_true(refused >= 10);
}

/* Out of memory is exit 1 and says so, for every whole set (the sanitizers'
 * run-times reserve more address space than ulimit -v leaves: not there). */
static void out_of_memory_is_a_data_error(void **state)
{
    (void)state;
    if (getenv("SAMPLING_SANITIZE")) {
        print_message("skipped: ulimit -v does not apply to an instrumented run\n");
        return;
    }
    const char *dir = make_tmpdir();
    char err[512], out[512];
    snprintf(err, sizeof err, "%s/err", dir);
    snprintf(out, sizeof out, "%s/x.f64", dir);
    static const char *const names[] = { "bridson", "poisson", "bestcandidate" };
    for (size_t k = 0; k < 3; k++) {
        int rc = run_tool(NULL, err, "ulimit -v 200000; sampgen -s %s -n 3000000 -o '%s'",
                          names[k], out);
        char *msg = slurp(err, NULL);
        assert_non_null(msg);
        if (rc != 1 || strstr(msg, "limits") || !strstr(msg, "memory"))
            fail_msg("sampgen -s %s -n 3000000 under ulimit -v 200000: exit %d, '%s'", names[k],
                     rc, msg);
        free(msg);
        assert_one_line_in(err);
        FILE *fp = fopen(out, "rb");   /* never a partial output file */
        assert_null(fp);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(progressive_ranges_join),
        cmocka_unit_test(out_of_memory_is_a_data_error),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
