/* Parsing of "NAME:k=v,k=v" specifications. */
#include "common/spec.h"

#include <stdio.h>
#include <string.h>

static int copy_token(char *dst, size_t cap, const char *src, size_t len)
{
    if (len == 0 || len >= cap)
        return -1;
    memcpy(dst, src, len);
    dst[len] = '\0';
    return 0;
}

int spec_parse(const char *s, struct spec *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    const char *colon = strchr(s, ':');
    size_t nlen = colon ? (size_t)(colon - s) : strlen(s);
    if (copy_token(out->name, sizeof out->name, s, nlen)) {
        snprintf(err, errlen, "'%s': a name is missing or too long", s);
        return -1;
    }
    for (const char *p = colon ? colon + 1 : NULL; p && *p;) {
        const char *comma = strchr(p, ','), *end = comma ? comma : p + strlen(p);
        const char *eq = memchr(p, '=', (size_t)(end - p));
        if (out->nkeys == SPEC_MAX_KEYS || !eq ||
            copy_token(out->key[out->nkeys], sizeof out->key[0], p, (size_t)(eq - p)) ||
            copy_token(out->value[out->nkeys], sizeof out->value[0], eq + 1, (size_t)(end - eq - 1))) {
            snprintf(err, errlen, "'%s': expected key=value pairs after '%s:'", s, out->name);
            return -1;
        }
        out->nkeys++;
        p = comma ? comma + 1 : NULL;
    }
    return 0;
}
