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

/* One pair p[0, len) into slot k of out; a message naming what is wrong
 * with it otherwise (each malformation its own words: "expected key=value"
 * alone did not say which of the pairs, or why). */
static int parse_pair(const char *s, const char *p, size_t len, struct spec *out, char *err, size_t errlen)
{
    size_t k = out->nkeys;
    const char *eq = memchr(p, '=', len);
    if (len == 0) {
        snprintf(err, errlen, "'%s': an empty key=value pair (a comma too many)", s);
        return -1;
    }
    if (!eq) {
        snprintf(err, errlen, "'%s': '%.*s' is not key=value", s, (int)len, p);
        return -1;
    }
    if (eq == p) {
        snprintf(err, errlen, "'%s': a value without a key ('%.*s')", s, (int)len, p);
        return -1;
    }
    if (k == SPEC_MAX_KEYS) {
        snprintf(err, errlen, "'%s': more than %d keys", s, SPEC_MAX_KEYS);
        return -1;
    }
    if (copy_token(out->key[k], sizeof out->key[0], p, (size_t)(eq - p))) {
        snprintf(err, errlen, "'%s': the key '%.*s' is too long", s, (int)(eq - p), p);
        return -1;
    }
    size_t vlen = len - (size_t)(eq - p) - 1;
    if (vlen == 0) {
        snprintf(err, errlen, "'%s': %s has no value", s, out->key[k]);
        return -1;
    }
    if (copy_token(out->value[k], sizeof out->value[0], eq + 1, vlen)) {
        snprintf(err, errlen, "'%s': the value of %s is too long", s, out->key[k]);
        return -1;
    }
    for (size_t j = 0; j < k; j++)
        if (!strcmp(out->key[j], out->key[k])) {
            snprintf(err, errlen, "'%s': %s is given twice", s, out->key[k]);
            return -1;
        }
    out->nkeys++;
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
    if (colon && !colon[1]) {
        snprintf(err, errlen, "'%s': no key=value after the colon", s);
        return -1;
    }
    /* Every pair up to the end: a trailing comma leaves an empty last one,
     * refused like any other empty pair. */
    for (const char *p = colon ? colon + 1 : NULL; p;) {
        const char *comma = strchr(p, ','), *end = comma ? comma : p + strlen(p);
        if (parse_pair(s, p, (size_t)(end - p), out, err, errlen))
            return -1;
        p = comma ? comma + 1 : NULL;
    }
    return 0;
}
