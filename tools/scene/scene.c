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

static int set_params(struct scene *s, const struct spec *sp, char *err, size_t errlen)
{
    for (size_t k = 0; k < sp->nkeys; k++) {
        size_t j = 0;
        while (s->kind->keys[j] && strcmp(s->kind->keys[j], sp->key[k]))
            j++;
        if (!s->kind->keys[j]) {
            snprintf(err, errlen, "scene %s has no parameter '%s'", s->kind->name, sp->key[k]);
            return -1;
        }
        if (cli_parse_double(sp->value[k], &s->p[j]) || !isfinite(s->p[j])) {
            snprintf(err, errlen, "scene %s: %s=%s is not a number", s->kind->name, sp->key[k], sp->value[k]);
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
