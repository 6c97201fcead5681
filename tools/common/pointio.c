/* Point-set readers and writers.  Placeholder implementation (text and .f64);
 * the foundation issue's I/O work replaces it behind the same interface. */
#include "pointio.h"
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int ps_format_of(const char *path)
{
    char ext[16];
    if (!path || strcmp(path, "-") == 0)
        return PS_TEXT;
    cli_extension(path, ext, sizeof ext);
    if (!*ext || !strcmp(ext, "txt") || !strcmp(ext, "dat") || !strcmp(ext, "pts"))
        return PS_TEXT;
    if (!strcmp(ext, "f64")) return PS_F64;
    if (!strcmp(ext, "bin")) return PS_BIN;
    if (!strcmp(ext, "exr")) return PS_EXR;
    return -1;
}

static void seterr(char *err, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
}

void ps_list_free(struct ps_list *list)
{
    for (size_t k = 0; k < list->count; k++)
        free(list->sets[k].x);
    free(list->sets);
    list->sets = NULL;
    list->count = 0;
}

static int push_set(struct ps_list *list, struct ps_set s)
{
    struct ps_set *p = realloc(list->sets, (list->count + 1) * sizeof *p);
    if (!p)
        return -1;
    p[list->count++] = s;
    list->sets = p;
    return 0;
}

int ps_read(const char *path, const struct ps_read_opts *opts, struct ps_list *list,
            char *err, size_t errlen)
{
    FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    const char *name = fp == stdin ? "<stdin>" : path;
    if (!fp) {
        seterr(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    char *line = NULL;
    size_t cap = 0, lineno = 0;
    struct ps_set cur = {0};
    size_t curcap = 0;
    int rc = 0;
    ssize_t got;
    while ((got = getline(&line, &cap, fp)) >= 0) {
        lineno++;
        char *p = line;
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '#' || *p == '\n' || *p == '\r' || *p == '\0') {
            if (*p == '#' && cur.n) {
                if (push_set(list, cur)) { rc = -1; seterr(err, errlen, "%s: out of memory", name); break; }
                cur = (struct ps_set){0};
                curcap = 0;
            }
            continue;
        }
        unsigned d = 0;
        double vals[64];
        while (*p && *p != '\n' && *p != '\r') {
            char *end;
            double v = strtod(p, &end);
            if (end == p || (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')) {
                seterr(err, errlen, "%s:%zu: not a number", name, lineno);
                rc = -1;
                goto done;
            }
            if (!isfinite(v) || (opts && opts->check_range &&
                                 (v < opts->lo || v > opts->hi || (opts->hi_open && v == opts->hi)))) {
                seterr(err, errlen, "%s:%zu: coordinate %g out of range", name, lineno, v);
                rc = -1;
                goto done;
            }
            if (d < 64) vals[d] = v;
            d++;
            p = end;
            while (*p == ' ' || *p == '\t') p++;
        }
        if (d > 64) { seterr(err, errlen, "%s:%zu: too many coordinates", name, lineno); rc = -1; goto done; }
        if (cur.n == 0) cur.d = d;
        else if (d != cur.d) {
            seterr(err, errlen, "%s:%zu: %u coordinates, expected %u", name, lineno, d, cur.d);
            rc = -1;
            goto done;
        }
        if ((cur.n + 1) * d > curcap) {
            size_t nc = curcap ? curcap * 2 : 1024;
            double *nx = realloc(cur.x, nc * sizeof *nx);
            if (!nx) { seterr(err, errlen, "%s: out of memory", name); rc = -1; goto done; }
            cur.x = nx;
            curcap = nc;
        }
        memcpy(cur.x + cur.n * d, vals, d * sizeof *vals);
        cur.n++;
    }
    if (ferror(fp)) {
        seterr(err, errlen, "%s: read error: %s", name, strerror(errno));
        rc = -1;
    } else if (cur.n) {
        if (push_set(list, cur)) { seterr(err, errlen, "%s: out of memory", name); rc = -1; }
        else cur = (struct ps_set){0};
    }
done:
    free(cur.x);
    free(line);
    if (fp != stdin)
        fclose(fp);
    return rc;
}

struct ps_writer {
    FILE *fp;
    enum ps_format fmt;
    unsigned dims;
    int sets_done;
};

struct ps_writer *ps_writer_open(FILE *fp, enum ps_format fmt, unsigned dims,
                                 uint64_t points_per_set, unsigned sets,
                                 char *err, size_t errlen)
{
    (void)points_per_set; (void)sets;
    if (fmt != PS_TEXT && fmt != PS_F64) {
        seterr(err, errlen, "this output format is not supported yet");
        return NULL;
    }
    struct ps_writer *w = calloc(1, sizeof *w);
    if (!w) { seterr(err, errlen, "out of memory"); return NULL; }
    w->fp = fp;
    w->fmt = fmt;
    w->dims = dims;
    return w;
}

int ps_writer_points(struct ps_writer *w, const double *x, size_t n)
{
    if (w->fmt == PS_F64)
        return fwrite(x, sizeof *x, n * w->dims, w->fp) == n * w->dims ? 0 : -1;
    char buf[32];
    for (size_t i = 0; i < n; i++)
        for (unsigned j = 0; j < w->dims; j++) {
            ps_format_double(x[i * w->dims + j], buf);
            fputs(buf, w->fp);
            fputc(j + 1 < w->dims ? ' ' : '\n', w->fp);
        }
    return ferror(w->fp) ? -1 : 0;
}

int ps_writer_end_set(struct ps_writer *w)
{
    if (w->fmt == PS_TEXT)
        fputs("#\n", w->fp);
    return ferror(w->fp) ? -1 : 0;
}

int ps_writer_close(struct ps_writer *w, char *err, size_t errlen)
{
    int bad = ferror(w->fp);
    free(w);
    if (bad)
        seterr(err, errlen, "write error");
    return bad ? -1 : 0;
}
