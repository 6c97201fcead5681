/* The text point-set reader, UTK-compatible: one point a line, coordinates
 * separated by spaces or tabs; CRLF accepted; blank lines ignored; '#' lines
 * before a set are comments, a '#' line after points ends the set.  Numbers
 * are C decimal floats (strtod's syntax without hex floats, nan and inf,
 * which are refused); every line of a set has the same count; lines of any
 * length.  Errors name the file and line ("pts.txt:12: 3 coordinates,
 * expected 2"). */
#include "pointio_impl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/types.h>

struct text_reader {
    const char *name;
    size_t line;
    const struct ps_read_opts *opts;
    struct ps_set cur;
    size_t cap;          /* doubles allocated in cur.x */
    size_t nvals;        /* doubles used in cur.x */
    char *err;
    size_t errlen;
};

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* Why a token is not a number accepted here, or NULL. */
static const char *token_problem(const char *t, size_t n)
{
    size_t k = (*t == '+' || *t == '-');
    if (strspn(t, "0123456789.eE+-") >= n)
        return NULL;
    if (n > k + 1 && t[k] == '0' && (t[k + 1] == 'x' || t[k + 1] == 'X'))
        return "hexadecimal floats are not accepted";
    if (n >= k + 3 && (!strncasecmp(t + k, "nan", 3) || !strncasecmp(t + k, "inf", 3)))
        return "nan and inf are not accepted";
    return "is not a number";
}

static int fail_at(struct text_reader *r, const char *what, const char *tok, size_t n)
{
    if (tok)
        ps_seterr(r->err, r->errlen, "%s:%zu: '%.*s' %s", r->name, r->line,
                  (int)(n < 24 ? n : 24), tok, what);
    else
        ps_seterr(r->err, r->errlen, "%s:%zu: %s", r->name, r->line, what);
    return -1;
}

static int append(struct text_reader *r, double v)
{
    if (r->nvals == r->cap) {
        size_t nc = r->cap ? r->cap * 2 : 4096;
        double *nx = nc > (size_t)-1 / sizeof *nx ? NULL : realloc(r->cur.x, nc * sizeof *nx);
        if (!nx)
            return fail_at(r, "out of memory", NULL, 0);
        r->cur.x = nx;
        r->cap = nc;
    }
    r->cur.x[r->nvals++] = v;
    return 0;
}

/* One number: the token t[0..n-1], NUL-terminated in place for strtod. */
static int parse_token(struct text_reader *r, char *t, size_t n)
{
    const char *why = token_problem(t, n);
    if (why)
        return fail_at(r, why, t, n);
    char save = t[n], *end;
    t[n] = '\0';
    double v = strtod(t, &end);
    t[n] = save;
    if (end != t + n)
        return fail_at(r, "is not a number", t, n);
    if (isinf(v))
        return fail_at(r, "is out of the range of doubles", t, n);
    if (!ps_in_range(r->opts, v)) {
        char range[80], msg[120];
        snprintf(msg, sizeof msg, "is outside %s", ps_range_text(r->opts, range, sizeof range));
        return fail_at(r, msg, t, n);
    }
    return append(r, v);
}

/* A line of coordinates: appended to the current set, its count checked. */
static int parse_point(struct text_reader *r, char *p)
{
    size_t before = r->nvals;
    while (*p) {
        size_t n = 0;
        while (p[n] && !is_blank(p[n]))
            n++;
        if (parse_token(r, p, n))
            return -1;
        p += n;
        while (is_blank(*p))
            p++;
    }
    size_t d = r->nvals - before;
    if (r->cur.n == 0) {
        if (d > (unsigned)-1)
            return fail_at(r, "too many coordinates", NULL, 0);
        r->cur.d = (unsigned)d;
    } else if (d != r->cur.d) {
        char msg[80];
        snprintf(msg, sizeof msg, "%zu coordinates, expected %u", d, r->cur.d);
        return fail_at(r, msg, NULL, 0);
    }
    r->cur.n++;
    return 0;
}

/* The current set, trimmed, onto the list. */
static int end_set(struct text_reader *r, struct ps_list *list)
{
    if (r->cur.n == 0)
        return 0;
    double *x = realloc(r->cur.x, r->nvals * sizeof *x);
    r->cur.x = x ? x : r->cur.x;
    int rc = ps_push_set(list, r->cur);
    r->cur = (struct ps_set){0};
    r->cap = r->nvals = 0;
    if (rc)
        ps_seterr(r->err, r->errlen, "%s: out of memory", r->name);
    return rc;
}

int ps_read_text(FILE *fp, const char *name, const struct ps_read_opts *opts,
                 struct ps_list *list, char *err, size_t errlen)
{
    struct text_reader r = {.name = name, .opts = opts, .err = err, .errlen = errlen};
    size_t had = list->count, cap = 0;
    char *line = NULL;
    int rc = 0;
    while (rc == 0 && getline(&line, &cap, fp) >= 0) {
        r.line++;
        char *p = line;
        while (is_blank(*p))
            p++;
        if (*p == '#')
            rc = end_set(&r, list);
        else if (*p)
            rc = parse_point(&r, p);
    }
    free(line);
    if (rc == 0 && ferror(fp)) {
        ps_seterr(err, errlen, "%s: read error", name);
        rc = -1;
    }
    if (rc == 0)
        rc = end_set(&r, list);
    free(r.cur.x);
    if (rc == 0 && list->count == had) {
        ps_seterr(err, errlen, "%s: no points", name);
        rc = -1;
    }
    return rc;
}
