/* The bad-input matrix for absurd sizes, end to end: -n 10^15 and sets
 * beyond any file system, recon -r 100000x100000, spectrum resolutions past
 * its limits or past memory, a .bin header claiming 2^32 points.  Fixed
 * limits are usage errors (2); what this machine cannot hold is refused
 * (1) before it is allocated or written -- checked under ulimit -v, where an
 * allocation attempted first would fail with another message or be killed. */
#include "check.h"
#include "badinput.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void limits_are_usage_errors(void **state)
{
    (void)state;
    bi_fails(2, "sampgen -n 18446744073709551616", "-n", (char *)NULL);
    bi_fails(2, "sampgen -s poisson -n 1000000000000000", "poisson", (char *)NULL);
    bi_fails(2, "sampgen -s bestcandidate -n 1000000000000000", "bestcandidate", (char *)NULL);
    bi_fails(2, "sampgen -s halton -d 1000000", "-d", (char *)NULL);
    bi_fails(2, "sampgen -m 10000000000", "-m", (char *)NULL);
    bi_fails(2, "sampgen -j 100000", "-j", (char *)NULL);
    bi_fails(2, "recon -r 100000x100000 --sampler sobol --spp 1 --stats", "-r 100000x100000", (char *)NULL);
    bi_fails(2, "recon -r 65536x65536 --sampler sobol --spp 1 --stats", "-r", (char *)NULL);
    bi_fails(2, "recon -r 8x8 --sampler sobol --spp 100000000 --stats", "--spp", (char *)NULL);
    bi_fails(2, "recon -r 8x8 --sampler sobol --spp 1 --ref-spp 100000000 --stats", "--ref-spp", (char *)NULL);
    bi_fails(2, "recon -r 8x8 --sampler sobol --spp 1 --stats --table 1e-300", "too small a tolerance",
             (char *)NULL);
    bi_fails(2, "spectrum --filter box -r 100000", "-r", (char *)NULL);
    bi_fails(2, "spectrum --filter box -r 4294967296", "-r", (char *)NULL);
    bi_fails(2, "spectrum --filter box --fmax 1e9", "--fmax", (char *)NULL);
    bi_fails(2, "spectrum -j 100000 --filter box", "-j", (char *)NULL);
    bi_fails(2, "discrep -j 100000 /dev/null", "-j", (char *)NULL);
    char cmd[2048];
    const char *p3 = bi_path("p3.txt");
    assert_int_equal(run_tool(NULL, NULL, "sampgen -d 3 -n 8 -o '%s'", p3), 0);
    snprintf(cmd, sizeof cmd, "spectrum -r 1000 '%s'", p3);
    bi_fails(2, cmd, "too many", (char *)NULL);
}

/* Files no disk holds: refused before a byte is written. */
static void beyond_the_disk(void **state)
{
    (void)state;
    static const char *const ext[] = {"txt", "f64", "bin", "exr"};
    for (int k = 0; k < 4; k++) {
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "sampgen -n 1000000000000000 -o '%s.%s'", bi_path("out"), ext[k]);
        bi_fails(1, cmd, "out.", (char *)NULL);
        snprintf(cmd, sizeof cmd, "sampgen -n 100 -m 4294967295 -o '%s.%s'", bi_path("out"), ext[k]);
        bi_fails(1, cmd, "out.", (char *)NULL);
    }
    /* to standard output it streams: a closed pipe ends it, in constant memory */
    char st[1100];
    snprintf(st, sizeof st, "%s", bi_path("status"));
    const char *lim = getenv("SAMPLING_SANITIZE") ? "" : "ulimit -v 200000; ";
    assert_int_equal(run_tool(NULL, bi_err(), "{ %s sampgen -n 1000000000000000; echo $? >'%s'; } | head -c 100 >/dev/null",
                              lim, st), 0);
    char *s = slurp(st, NULL);
    assert_non_null(s);
    assert_int_equal(atoi(s), 1);
    free(s);
}

/* More than memory (ulimit -v here, so that it does not depend on the
 * machine): one line "needs N of memory, M available", exit 1, nothing left. */
static void beyond_memory(void **state)
{
    (void)state;
    if (getenv("SAMPLING_SANITIZE"))   /* ASan reserves terabytes of address space */
        skip();
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "ulimit -v 400000; recon -r 20000x20000 --sampler sobol --spp 1 -o '%s'",
             bi_path("out.png"));
    bi_fails(1, cmd, "-r 20000x20000", "of memory", (char *)NULL);
    snprintf(cmd, sizeof cmd, "ulimit -v 400000; recon -r 4000x4000 -f gaussian --stats --ref-spp 1 --sampler sobol --spp 1");
    bi_fails(1, cmd, "-r 4000x4000", "of memory", (char *)NULL);
    const char *p3 = bi_path("p3.txt"), *p2 = bi_path("p2.txt");
    assert_int_equal(run_tool(NULL, NULL, "sampgen -d 3 -n 8 -o '%s' && sampgen -n 8 -o '%s'", p3, p2), 0);
    snprintf(cmd, sizeof cmd, "ulimit -v 400000; spectrum -r 700 '%s'", p3);
    bi_fails(1, cmd, "-r 700", "of memory", (char *)NULL);
    snprintf(cmd, sizeof cmd, "ulimit -v 400000; spectrum -r 16384 -o '%s' '%s'", bi_path("out.exr"), p2);
    bi_fails(1, cmd, "-r 16384", "of memory", (char *)NULL);
    snprintf(cmd, sizeof cmd, "ulimit -v 400000; spectrum --filter box -r 16384 -o '%s'", bi_path("out.png"));
    bi_fails(1, cmd, "-r 16384", "of memory", (char *)NULL);
    /* a whole set whose points alone do not fit: refused before the work
     * ("needs N of memory, M available"); one the library cannot finish:
     * its SMP_ENOMEM, "out of memory", both one line, exit 1 */
    bi_fails(1, "ulimit -v 200000; sampgen -s bestcandidate -n 16000000", "bestcandidate -n 16000000",
             "of memory", (char *)NULL);
    bi_fails(1, "ulimit -v 200000; sampgen -s bridson -n 3000000", "bridson -n 3000000",
             "out of memory", (char *)NULL);
}

/* discrep on a .bin whose header claims 2^32 - 1 points of 2^32 - 1
 * dimensions: refused from the header against the file's size. */
static void claimed_sizes(void **state)
{
    (void)state;
    unsigned char b[20 + 64] = {0x55, 0x54, 0x4b, 0x21, 5};
    for (int k = 8; k < 20; k++)
        b[k] = 0xff;
    const char *f = bi_write("claims.bin", b, sizeof b);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%sdiscrep '%s'", getenv("SAMPLING_SANITIZE") ? "" : "ulimit -v 100000; ", f);
    bi_fails(1, cmd, "claims.bin", "header claims", (char *)NULL);
    snprintf(cmd, sizeof cmd, "%sspectrum '%s'", getenv("SAMPLING_SANITIZE") ? "" : "ulimit -v 100000; ", f);
    bi_fails(1, cmd, "claims.bin", "header claims", (char *)NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(limits_are_usage_errors),
        cmocka_unit_test(beyond_the_disk),
        cmocka_unit_test(beyond_memory),
        cmocka_unit_test(claimed_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
