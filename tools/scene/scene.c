/* The scene registry and the parsing of scene specifications. */
#include "scene/scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "common/cli.h"
#include "common/spec.h"

static const struct scene_kind *const kinds[] = {
    &scene_zoneplate, &scene_checker, &scene_edge, &scene_disk, &scene_constant,
    &scene_image, &scene_defocus, &scene_motion,
};

size_t scene_kind_count(void) { return sizeof kinds / sizeof *kinds; }

const struct scene_kind *scene_kind_at(size_t k)
{
    return k < scene_kind_count() ? kinds[k] : NULL;
}

/* The values each parameter can take, where not every finite one can:
 * sizes and frequencies are positive (f=0 is a constant, r=0 an empty
 * disk, size=0 a board of no squares), the field of view is an angle of a
 * pinhole camera, a circle of
 * confusion at least 0 (0 is in focus).  Any other parameter is any finite
 * number. */
static const struct range {
    const char *scene, *key;
    double lo, hi;
    int lo_open, hi_open;
    const char *text;
} ranges[] = {
    { "zoneplate", "f", 0, HUGE_VAL, 1, 1, "above 0" },
    { "disk", "r", 0, HUGE_VAL, 1, 1, "above 0" },
    { "defocus", "r", 0, HUGE_VAL, 1, 1, "above 0" },
    { "motion", "r", 0, HUGE_VAL, 1, 1, "above 0" },
    { "defocus", "coc", 0, HUGE_VAL, 0, 1, "at least 0" },
    { "checker", "height", 0, HUGE_VAL, 1, 1, "above 0" },
    { "checker", "fov", 0, 180, 1, 1, "in (0, 180) degrees" },
    { "checker", "size", 0, HUGE_VAL, 1, 1, "above 0" },
};

static const struct range *range_of(const char *scene, const char *key)
{
    for (size_t k = 0; k < sizeof ranges / sizeof *ranges; k++)
        if (!strcmp(ranges[k].scene, scene) && !strcmp(ranges[k].key, key))
            return &ranges[k];
    return NULL;
}

static int set_params(struct scene *s, const struct spec *sp, char *err, size_t errlen)
{
    for (size_t k = 0; k < sp->nkeys; k++) {
        size_t j = 0;
        while (s->kind->keys[j] && strcmp(s->kind->keys[j], sp->key[k]))
            j++;
        if (!s->kind->keys[j]) {
            char list[128] = "";
            for (size_t i = 0; s->kind->keys[i]; i++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "",
                         s->kind->keys[i]);
            snprintf(err, errlen, "scene %s has no parameter '%s' (its parameters: %s)", s->kind->name,
                     sp->key[k], list);
            return -1;
        }
        if (cli_parse_double(sp->value[k], &s->p[j]) || !isfinite(s->p[j])) {
            snprintf(err, errlen, "scene %s: %s=%s is not a number", s->kind->name, sp->key[k], sp->value[k]);
            return -1;
        }
        const struct range *r = range_of(s->kind->name, sp->key[k]);
        double v = s->p[j];
        if (r && (!(r->lo_open ? v > r->lo : v >= r->lo) || !(r->hi_open ? v < r->hi : v <= r->hi))) {
            snprintf(err, errlen, "scene %s: %s=%s is out of range: %s must be %s", s->kind->name,
                     sp->key[k], sp->value[k], sp->key[k], r->text);
            return -1;
        }
    }
    return 0;
}

int scene_create(const char *text, int w, int h, struct scene *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    out->w = w;
    out->h = h;
    out->inv_half_w = 2.0 / w;
    if (!strncmp(text, "image:", 6)) {
        out->kind = &scene_image;
        if (image_read(text + 6, &out->tex, err, errlen))
            return -1;
        return 0;
    }
    struct spec sp;
    if (spec_parse(text, &sp, err, errlen))
        return -1;
    for (size_t k = 0; k < scene_kind_count(); k++)
        if (!strcmp(sp.name, kinds[k]->name) && kinds[k] != &scene_image)
            out->kind = kinds[k];
    if (!out->kind) {
        snprintf(err, errlen, "unknown scene '%s' (see recon --help)", sp.name);
        return -1;
    }
    for (size_t j = 0; j < 6 && out->kind->keys[j]; j++)
        out->p[j] = out->kind->defaults[j];
    return set_params(out, &sp, err, errlen);
}

void scene_free(struct scene *s)
{
    if (s->kind == &scene_image)
        image_free(&s->tex);
}
