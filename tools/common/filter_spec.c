/* Filters from command-line specifications. */
#include "common/filter_spec.h"

#include <stdio.h>
#include <string.h>

#include "common/cli.h"
#include "common/spec.h"

static double *number_key(struct smp_filter_params *f, const char *key)
{
    if (!strcmp(key, "radius")) return &f->radius;
    if (!strcmp(key, "sigma")) return &f->sigma;
    if (!strcmp(key, "b")) return &f->b;
    if (!strcmp(key, "c")) return &f->c;
    if (!strcmp(key, "tau")) return &f->tau;
    if (!strcmp(key, "alpha")) return &f->alpha;
    return NULL;
}

static int set_key(struct smp_filter_params *f, const char *key, const char *val, char *err, size_t errlen)
{
    double *d = number_key(f, key);
    if (d) {
        if (cli_parse_double(val, d)) {
            snprintf(err, errlen, "filter: %s=%s is not a number", key, val);
            return -1;
        }
        return 0;
    }
    if (!strcmp(key, "window")) {
        int w = smp_window_from_name(val);
        if (w < 0) {
            snprintf(err, errlen, "filter: unknown window '%s' (none, hann, blackman, kaiser, blackman-harris)", val);
            return -1;
        }
        f->window = (enum smp_window)w;
        return 0;
    }
    if (!strcmp(key, "shape") && (!strcmp(val, "separable") || !strcmp(val, "radial"))) {
        f->shape = !strcmp(val, "radial") ? SMP_FILTER_RADIAL : SMP_FILTER_SEPARABLE;
        return 0;
    }
    snprintf(err, errlen, "filter: unknown parameter %s=%s", key, val);
    return -1;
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
    for (size_t k = 0; k < sp.nkeys; k++)
        if (set_key(f, sp.key[k], sp.value[k], err, errlen))
            return -1;
    /* Windows and their parameters belong to sinc and cosc only. */
    if (f->window != SMP_WINDOW_NONE && f->kind != SMP_FILTER_SINC && f->kind != SMP_FILTER_COSC) {
        snprintf(err, errlen, "filter %s takes no window", sp.name);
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
