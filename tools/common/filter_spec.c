/* Filters from command-line specifications. */
#include "common/filter_spec.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "common/cli.h"
#include "common/spec.h"

/* The numeric keys, their fields and the ranges smp_filter_create()
 * accepts (include/sampling/filter.h), checked here so that the message can
 * name the key and the range rather than "a parameter is out of range". */
static const struct number_key {
    const char *name;
    size_t offset;
    double lo, hi;
    int lo_open, hi_open;
    const char *range;
} numbers[] = {
    { "radius", offsetof(struct smp_filter_params, radius), 0, 1e6, 1, 1, "in (0, 1e6)" },
    { "sigma", offsetof(struct smp_filter_params, sigma), 0, 1e6, 1, 1, "in (0, 1e6)" },
    { "b", offsetof(struct smp_filter_params, b), -1e3, 1e3, 0, 0, "in [-1000, 1000]" },
    { "c", offsetof(struct smp_filter_params, c), -1e3, 1e3, 0, 0, "in [-1000, 1000]" },
    { "tau", offsetof(struct smp_filter_params, tau), 0, 1e6, 1, 1, "in (0, 1e6)" },
    { "alpha", offsetof(struct smp_filter_params, alpha), 0, 100, 0, 0, "in [0, 100]" },
};

/* The keys each family reads (struct smp_filter_params: "each family reads
 * only its own fields"); any other is refused rather than ignored.  The
 * Mitchell presets (catmull-rom, bspline) are Mitchell filters: b and c
 * apply to them. */
static const char *const family_keys[SMP_FILTER_KIND_COUNT] = {
    [SMP_FILTER_BOX] = "radius, shape",
    [SMP_FILTER_TENT] = "radius, shape",
    [SMP_FILTER_GAUSSIAN] = "radius, sigma, shape",
    [SMP_FILTER_MITCHELL] = "radius, b, c, shape",
    [SMP_FILTER_LANCZOS] = "radius, tau, shape",
    [SMP_FILTER_SINC] = "radius, window, alpha, shape",
    [SMP_FILTER_BLACKMAN_HARRIS] = "radius, shape",
    [SMP_FILTER_COSC] = "radius, window, alpha, shape",
};

/* Is key one of the comma-separated list? */
static int listed(const char *list, const char *key)
{
    size_t n = strlen(key);
    for (const char *p = list; p; p = strchr(p, ',')) {
        p += *p == ',' ? 2 : 0;
        if (!strncmp(p, key, n) && (p[n] == ',' || p[n] == '\0'))
            return 1;
    }
    return 0;
}

static int set_number(struct smp_filter_params *f, const struct number_key *k, const char *name,
                      const char *val, char *err, size_t errlen)
{
    double v;
    if (cli_parse_double(val, &v) || isnan(v)) {
        snprintf(err, errlen, "filter %s: %s=%s is not a number", name, k->name, val);
        return -1;
    }
    if (!(k->lo_open ? v > k->lo : v >= k->lo) || !(k->hi_open ? v < k->hi : v <= k->hi)) {
        snprintf(err, errlen, "filter %s: %s=%s is out of range: %s must be %s", name, k->name, val, k->name, k->range);
        return -1;
    }
    *(double *)((char *)f + k->offset) = v;
    return 0;
}

static int set_key(struct smp_filter_params *f, const char *name, const char *key, const char *val,
                   char *err, size_t errlen)
{
    if (!listed(family_keys[f->kind], key)) {
        snprintf(err, errlen, "filter %s takes no key '%s' (its keys: %s)", name, key, family_keys[f->kind]);
        return -1;
    }
    for (size_t k = 0; k < sizeof numbers / sizeof *numbers; k++)
        if (!strcmp(key, numbers[k].name))
            return set_number(f, &numbers[k], name, val, err, errlen);
    if (!strcmp(key, "window")) {
        int w = smp_window_from_name(val);
        if (w < 0) {
            snprintf(err, errlen, "filter %s: unknown window '%s' (none, hann, blackman, kaiser, blackman-harris)",
                     name, val);
            return -1;
        }
        f->window = (enum smp_window)w;
        return 0;
    }
    /* shape, the only key left */
    if (strcmp(val, "separable") && strcmp(val, "radial")) {
        snprintf(err, errlen, "filter %s: unknown shape '%s' (separable, radial)", name, val);
        return -1;
    }
    f->shape = !strcmp(val, "radial") ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE;
    return 0;
}

int filter_from_spec(const char *text, smp_filter **out, char *err, size_t errlen)
{
    struct spec sp;
    struct smp_filter_params p, *f = &p;
    if (spec_parse(text, &sp, err, errlen))
        return -1;
    if (smp_filter_params_default(f, sp.name) != SMP_OK) {
        snprintf(err, errlen, "unknown filter '%s' (see recon --help)", sp.name);
        return -1;
    }
    int alpha = 0;
    for (size_t k = 0; k < sp.nkeys; k++) {
        if (set_key(f, sp.name, sp.key[k], sp.value[k], err, errlen))
            return -1;
        alpha |= !strcmp(sp.key[k], "alpha");
    }
    /* alpha is the Kaiser window's shape: with another window it would be
     * read by nothing. */
    if (alpha && f->window != SMP_WINDOW_KAISER) {
        snprintf(err, errlen, "filter %s: alpha is the kaiser window's parameter: it needs window=kaiser",
                 sp.name);
        return -1;
    }
    int rc = smp_filter_create(f, out);
    if (rc != SMP_OK) {
        if (rc == SMP_ENOMEM)
            snprintf(err, errlen, "filter '%s': out of memory", text);
        else
            snprintf(err, errlen, "filter '%s': a parameter is out of range", text);
        return -1;
    }
    return 0;
}
