/* Whole files into memory. */
#include "common/slurp.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The size of a regular file, or 0 when fp is a pipe or terminal (grow). */
static size_t size_hint(FILE *fp)
{
    struct stat st;
    if (fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0)
        return (size_t)st.st_size;
    return 0;
}

int io_slurp(FILE *fp, const char *name, unsigned char **data, size_t *len,
             char *err, size_t errlen)
{
    size_t cap = size_hint(fp) + 1, n = 0;
    unsigned char *buf = malloc(cap);
    for (;;) {
        if (!buf) {
            snprintf(err, errlen, "%s: out of memory", name);
            return -1;
        }
        n += fread(buf + n, 1, cap - n, fp);
        if (n < cap)
            break;
        unsigned char *nb = cap > (size_t)-1 / 2 ? NULL : realloc(buf, cap * 2);
        if (!nb)
            free(buf);
        buf = nb;
        cap *= 2;
    }
    if (ferror(fp)) {
        snprintf(err, errlen, "%s: read error: %s", name, strerror(errno));
        free(buf);
        return -1;
    }
    *data = buf;
    *len = n;
    return 0;
}

int io_slurp_path(const char *path, unsigned char **data, size_t *len,
                  char *err, size_t errlen)
{
    int is_stdin = strcmp(path, "-") == 0;
    FILE *fp = is_stdin ? stdin : fopen(path, "rb");
    if (!fp) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    int rc = io_slurp(fp, is_stdin ? "<stdin>" : path, data, len, err, errlen);
    if (!is_stdin)
        fclose(fp);
    return rc;
}
