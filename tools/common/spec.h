/* "NAME:key=value,key=value" specifications of recon's -f and --scene. */
#ifndef SPEC_H
#define SPEC_H

#include <stddef.h>

#define SPEC_MAX_KEYS 8

struct spec {
    char name[64];
    size_t nkeys;
    char key[SPEC_MAX_KEYS][32];
    char value[SPEC_MAX_KEYS][256];
};

/* Splits s; -1 with one line in err when malformed: an empty or too long
 * name, a colon with nothing after it, an empty pair (a trailing or doubled
 * comma), a pair without "=", an empty key or value, a key given twice, too
 * many or too long keys or values.  Whether a key belongs to the family is
 * the caller's to check. */
int spec_parse(const char *s, struct spec *out, char *err, size_t errlen);

#endif
