/* The bad-input matrix of the key=value specifications (issue #15): recon's
 * -f and --scene, spectrum's --filter.  Each malformed or inapplicable one
 * is a usage error (2) in one line naming the key at fault (and, for a key
 * the family does not read, the keys it does); every key a family is
 * documented to take (recon(1), smp_filter(3)) is accepted.  The truth is
 * the documentation's table, written out here, not the parser's own. */
#include "check.h"
#include "badinput.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RECON "recon -r 4x4 --sampler sobol --spp 1 --stats "

/* recon -f SPEC and spectrum --filter SPEC: both must refuse it alike. */
static void filter_fails(const char *spec, const char *a, const char *b)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, RECON "-f '%s'", spec);
    bi_fails(2, cmd, a, b, (char *)NULL);
    snprintf(cmd, sizeof cmd, "spectrum -r 9 --filter '%s'", spec);
    bi_fails(2, cmd, a, b, (char *)NULL);
}

static void malformed(void **state)
{
    (void)state;
    filter_fails("gaussian:sigma=1,sigma=2", "sigma", "twice");
    filter_fails("gaussian:radius=2,sigma=1,radius=3", "radius", "twice");
    filter_fails("gaussian:sigma=", "sigma", "no value");
    filter_fails("gaussian:sigma=1,", "empty key=value", "comma");
    filter_fails("gaussian:,sigma=1", "empty key=value", "comma");
    filter_fails("gaussian:sigma=1,,radius=2", "empty key=value", "comma");
    filter_fails("gaussian:", "gaussian:", "after the colon");
    filter_fails("gaussian:=1", "without a key", "=1");
    filter_fails("gaussian:sigma", "'sigma'", "not key=value");
    filter_fails(":sigma=1", "name", "missing");
    filter_fails("mitchell:b=1,c=0,radius=2,b=0", "b", "twice");
    char cmd[1024];
    static const char *const scenes[][3] = {
        {"zoneplate:f=1,f=2", "f", "twice"},      {"zoneplate:f=", "f", "no value"},
        {"zoneplate:f=1,", "empty key=value", "comma"}, {"checker:", "checker:", "after the colon"},
        {"edge:angle", "'angle'", "not key=value"}, {"disk:=0.2", "without a key", "=0.2"},
    };
    for (size_t k = 0; k < sizeof scenes / sizeof *scenes; k++) {
        snprintf(cmd, sizeof cmd, RECON "--scene '%s'", scenes[k][0]);
        bi_fails(2, cmd, scenes[k][1], scenes[k][2], (char *)NULL);
    }
}

/* The keys of each filter name (recon(1) -f: radius and shape for all,
 * sigma for gaussian, b and c for mitchell and its presets, tau for
 * lanczos, window and alpha for sinc and cosc), a value of each in range. */
static const char *const keys[] = {"radius", "sigma", "b", "c", "tau", "window", "alpha", "shape"};
static const char *const values[] = {"1.5", "0.4", "0.2", "0.4", "2", "hann", "3", "radial"};
static const struct {
    const char *name, *takes;
} families[] = {
    {"box", "radius shape"},
    {"tent", "radius shape"},
    {"triangle", "radius shape"},
    {"gaussian", "radius sigma shape"},
    {"mitchell", "radius b c shape"},
    {"catmull-rom", "radius b c shape"},
    {"bspline", "radius b c shape"},
    {"lanczos", "radius tau shape"},
    {"sinc", "radius window alpha shape"},
    {"blackman-harris", "radius shape"},
    {"cosc", "radius window alpha shape"},
};

static int takes(const char *list, const char *key)
{
    size_t n = strlen(key);
    for (const char *p = list; (p = strstr(p, key)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

static void keys_of_families(void **state)
{
    (void)state;
    for (size_t f = 0; f < sizeof families / sizeof *families; f++)
        for (size_t k = 0; k < sizeof keys / sizeof *keys; k++) {
            char spec[128], cmd[1024];
            /* alpha is read with window=kaiser only: given with it */
            if (!strcmp(keys[k], "alpha"))
                snprintf(spec, sizeof spec, "%s:window=kaiser,alpha=%s", families[f].name, values[k]);
            else
                snprintf(spec, sizeof spec, "%s:%s=%s", families[f].name, keys[k], values[k]);
            snprintf(cmd, sizeof cmd, "spectrum -r 9 --filter '%s' >/dev/null", spec);
            int takes_it = takes(families[f].takes, keys[k]);
            if (!takes_it) {
                char quoted[64];
                snprintf(quoted, sizeof quoted, "'%s'", !strcmp(keys[k], "alpha") ? "window" : keys[k]);
                bi_fails(2, cmd, quoted, families[f].name, (char *)NULL);
                continue;
            }
            /* cosc integrates to 0: spectrum refuses it for that, after its
             * keys (its radial form does not: k(r) is not odd in r) */
            if (!strcmp(families[f].name, "cosc") && strcmp(keys[k], "shape")) {
                bi_fails(2, cmd, "integrates to 0", (char *)NULL);
                continue;
            }
            bi_succeeds(cmd);
        }
    /* the message lists what the family takes */
    filter_fails("gaussian:tau=0", "'tau'", "radius, sigma, shape");
    filter_fails("box:b=1", "'b'", "radius, shape");
    filter_fails("box:window=hann", "'window'", "radius, shape");
    filter_fails("mitchell:q=1", "'q'", "radius, b, c, shape");
    filter_fails("lanczos:sigma=1", "'sigma'", "radius, tau, shape");
    filter_fails("sinc:tau=3", "'tau'", "radius, window, alpha, shape");
    /* alpha with no window, or another one, is read by nothing */
    filter_fails("sinc:alpha=3", "alpha", "window=kaiser");
    filter_fails("sinc:window=hann,alpha=3", "alpha", "window=kaiser");
    filter_fails("cosc:alpha=3", "alpha", "window=kaiser");
}

/* The ranges of struct smp_filter_params (include/sampling/filter.h). */
static void filter_ranges(void **state)
{
    (void)state;
    static const char *const bad[][3] = {
        {"mitchell:radius=0", "radius=0", "(0, 1e6)"},
        {"box:radius=-1", "radius=-1", "(0, 1e6)"},
        {"tent:radius=1e6", "radius=1e6", "(0, 1e6)"},
        {"tent:radius=inf", "radius=inf", "not a number"},
        {"gaussian:sigma=0", "sigma=0", "(0, 1e6)"},
        {"gaussian:sigma=-1", "sigma=-1", "(0, 1e6)"},
        {"gaussian:sigma=nan", "sigma=nan", "not a number"},
        {"gaussian:sigma=x", "sigma=x", "not a number"},
        {"mitchell:b=1000.5", "b=1000.5", "[-1000, 1000]"},
        {"catmull-rom:c=-2000", "c=-2000", "[-1000, 1000]"},
        {"lanczos:tau=0", "tau=0", "(0, 1e6)"},
        {"sinc:window=kaiser,alpha=-1", "alpha=-1", "[0, 100]"},
        {"sinc:window=kaiser,alpha=100.5", "alpha=100.5", "[0, 100]"},
        {"sinc:window=hamming", "hamming", "hann"},
        {"box:shape=diagonal", "diagonal", "separable, radial"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++)
        filter_fails(bad[k][0], bad[k][1], bad[k][2]);
    /* the ends of the closed ranges, and inside the open ones, are accepted */
    static const char *const good[] = {
        "mitchell:b=1000,c=-1000", "sinc:window=kaiser,alpha=0", "sinc:window=kaiser,alpha=100",
        "box:radius=1e-3", "tent:radius=999999", "gaussian:sigma=1e-3",
    };
    for (size_t k = 0; k < sizeof good / sizeof *good; k++) {
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "spectrum -r 9 --filter '%s' >/dev/null", good[k]);
        bi_succeeds(cmd);
    }
}

/* Scenes: unknown keys name the scene's parameters (recon(1) --scene),
 * values out of range name the range. */
static void scenes(void **state)
{
    (void)state;
    static const char *const bad[][3] = {
        {"checker:foo=1", "'foo'", "height, fov, horizon, size"},
        {"zoneplate:r=1", "'r'", "(its parameters: f)"},
        {"constant:f=1", "'f'", "(its parameters: v)"},
        {"edge:v=1", "'v'", "angle, lo, hi"},
        {"defocus:dist=1", "'dist'", "r, coc"},
        {"motion:coc=1", "'coc'", "r, dist"},
        {"zoneplate:f=0", "f=0", "above 0"},
        {"zoneplate:f=-0.5", "f=-0.5", "above 0"},
        {"disk:r=0", "r=0", "above 0"},
        {"defocus:r=-1", "r=-1", "above 0"},
        {"motion:r=0", "r=0", "above 0"},
        {"defocus:coc=-1", "coc=-1", "at least 0"},
        {"checker:height=0", "height=0", "above 0"},
        {"checker:size=-1", "size=-1", "above 0"},
        {"checker:fov=0", "fov=0", "(0, 180)"},
        {"checker:fov=180", "fov=180", "(0, 180)"},
        {"constant:v=1e400", "v=1e400", "not a number"},
        {"edge:angle=nan", "angle=nan", "not a number"},
    };
    char cmd[1024];
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        snprintf(cmd, sizeof cmd, RECON "--scene '%s'", bad[k][0]);
        bi_fails(2, cmd, bad[k][1], bad[k][2], (char *)NULL);
    }
    static const char *const good[] = {
        "defocus:coc=0", "motion:dist=-5", "motion:dist=0", "edge:angle=-30,lo=2,hi=-1",
        "checker:horizon=1.5,fov=179", "constant:v=-3", "zoneplate:f=1e-9",
    };
    for (size_t k = 0; k < sizeof good / sizeof *good; k++) {
        snprintf(cmd, sizeof cmd, RECON "--scene '%s' >/dev/null", good[k]);
        bi_succeeds(cmd);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(malformed),
        cmocka_unit_test(keys_of_families),
        cmocka_unit_test(filter_ranges),
        cmocka_unit_test(scenes),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
