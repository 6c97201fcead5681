/* The text point-set reader, UTK-compatible: one point a line, coordinates
 * separated by spaces or tabs; CRLF accepted; blank lines ignored; '#' lines
 * before a set are comments, a '#' line after points ends the set.  Numbers
 * are C decimal floats (strtod's syntax without hex floats, nan and inf,
 * which are refused); every line of a set has the same count; lines of any
 * length.  Errors name the file and line ("pts.txt:12: 3 coordinates,
 * expected 2"). */
#include "pointio/pointio_impl.h"
#include "common/pow10_table.h"   /* pow10_u64 */

#include <errno.h>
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

/* The number of bits of v (0 for 0; a binary search, no __builtin_clzll). */
static int bit_length(uint64_t v)
{
    int n = v != 0;
    for (int step = 32; step > 0; step /= 2)
        if (v >> step) {
            v >>= step;
            n += step;
        }
    return n;
}

/* m / 10^k, correctly rounded (to nearest, ties to even), for 1 <= m < 2^64
 * and 1 <= k <= 21, in exact 64-bit integer arithmetic (no 128-bit type):
 * m / 10^k = (m / 5^k) 2^-k with 5^k <= 5^21 < 2^49.  Q = floor(m 2^s / 5^k)
 * is made 55 to 62 bits long by long division, m first, then the s zero
 * bits at most 15 at a time (the remainder stays below 2^49, so shifting it
 * by 15 fits); its extra low bits with the remainder decide the rounding. */
static double divide_pow10(uint64_t m, int k)
{
    uint64_t p = 1;
    for (int i = 0; i < k; i++)
        p *= 5;
    int s = 56 + bit_length(p) - bit_length(m);
    if (s < 0)
        s = 0;   /* m alone is long enough: Q = m / 5^k has 55..62 bits */
    uint64_t q = m / p, rem = m % p;
    for (int left = s; left > 0;) {
        int c = left < 15 ? left : 15;
        rem <<= c;
        q = (q << c) + rem / p;
        rem %= p;
        left -= c;
    }
    int sticky = rem != 0, r = bit_length(q) - 53;
    uint64_t mant = q >> r, dropped = q & ((UINT64_C(1) << r) - 1);
    uint64_t half = UINT64_C(1) << (r - 1);
    if (dropped > half || (dropped == half && (sticky || (mant & 1))))
        mant++;
    return ldexp((double)mant, r - s - k);
}

/* The decimal exponent after 'e' (a sign, 1 to 4 digits); 0 when malformed. */
static int parse_exponent(const char *t, size_t n, size_t *i, int *e)
{
    int neg = 0, digits = 0, v = 0;
    if (*i < n && (t[*i] == '+' || t[*i] == '-'))
        neg = t[(*i)++] == '-';
    while (*i < n && t[*i] >= '0' && t[*i] <= '9' && digits < 5) {
        v = v * 10 + (t[(*i)++] - '0');
        digits++;
    }
    *e = neg ? -v : v;
    return digits > 0 && digits < 5;
}

/* The exact fast path for the common token, "[-]ddd.ddd[e[-]dd]" with at
 * most 19 significant digits and a value m 10^-k with k <= 21 (or an exact
 * integer below 2^53).  0 when it does not apply: strtod decides then. */
static int parse_fast(const char *t, size_t n, double *out)
{
    size_t i = 0;
    int neg = 0, digits = 0, frac = 0, dot = 0, any = 0, e = 0;
    uint64_t m = 0;
    if (t[0] == '+' || t[0] == '-')
        neg = t[i++] == '-';
    for (; i < n; i++) {
        char c = t[i];
        if (c == '.' && !dot) {
            dot = 1;
            continue;
        }
        if (c < '0' || c > '9')
            break;
        any = 1;
        frac += dot;
        if (m == 0 && c == '0')
            continue;
        if (++digits > 19)
            return 0;
        m = m * 10 + (uint64_t)(c - '0');
    }
    if (!any || (i < n && (t[i] != 'e' && t[i] != 'E')))
        return 0;
    if (i < n && (++i, !parse_exponent(t, n, &i, &e)))
        return 0;
    if (i != n)
        return 0;
    int k = frac - e;
    double v;
    if (m == 0)
        v = 0;
    else if (k <= 0 && k >= -19 && m <= (UINT64_C(1) << 53) / pow10_u64[-k])
        v = (double)(m * pow10_u64[-k]);
    else if (k >= 1 && k <= 21)
        v = divide_pow10(m, k);
    else
        return 0;
    *out = neg ? -v : v;
    return 1;
}

static int fail_at(struct text_reader *r, const char *what, const char *tok, size_t n)
{
    if (tok) {
        char shown[25];
        size_t k = n < 24 ? n : 24;
        for (size_t i = 0; i < k; i++)   /* control bytes quoted as '?' */
            shown[i] = (unsigned char)tok[i] < 0x20 || tok[i] == 0x7f ? '?' : tok[i];
        shown[k] = '\0';
        ps_seterr(r->err, r->errlen, "%s:%zu: '%s' %s", r->name, r->line, shown, what);
    } else {
        ps_seterr(r->err, r->errlen, "%s:%zu: %s", r->name, r->line, what);
    }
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

/* One number, coordinate col of its point: the token t[0..n-1],
 * NUL-terminated in place for strtod. */
static int parse_token(struct text_reader *r, char *t, size_t n, size_t col)
{
    const char *why = token_problem(t, n);
    if (why)
        return fail_at(r, why, t, n);
    double v;
    if (!parse_fast(t, n, &v)) {
        char save = t[n], *end;
        t[n] = '\0';
        v = strtod(t, &end);
        t[n] = save;
        if (end != t + n)
            return fail_at(r, "is not a number", t, n);
    }
    if (isinf(v))
        return fail_at(r, "is out of the range of doubles", t, n);
    if (!ps_in_range(r->opts, col, v)) {
        char range[80], msg[120];
        snprintf(msg, sizeof msg, "is outside %s", ps_range_text(r->opts, col, range, sizeof range));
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
        if (parse_token(r, p, n, r->nvals - before))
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
    ssize_t got;
    while (rc == 0 && (got = getline(&line, &cap, fp)) >= 0) {
        r.line++;
        char *p = line;
        if (strlen(line) != (size_t)got) {
            rc = fail_at(&r, "a NUL byte in the line", NULL, 0);
            break;
        }
        while (is_blank(*p))
            p++;
        if (*p == '#')
            rc = end_set(&r, list);
        else if (*p)
            rc = parse_point(&r, p);
    }
    free(line);
    if (rc == 0 && ferror(fp)) {
        ps_seterr(err, errlen, "%s: read error: %s", name, strerror(errno));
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
