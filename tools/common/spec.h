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

/* Splits s; -1 with a message in err when malformed (empty name, a key
 * without "=", too many or too long keys). */
int spec_parse(const char *s, struct spec *out, char *err, size_t errlen);

#endif
