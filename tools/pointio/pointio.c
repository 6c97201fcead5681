/* Point-set readers: format by extension, the binary formats (.f64, UTK's
 * .bin, .exr).  The text reader is in pointio_text.c, the writer in
 * pointio_write.c.
 *
 * .f64: raw little-endian doubles, point-major, no header.  The dimension
 *   comes from the name ("pts.d3.f64": 3), else from a sidecar file
 *   "pts.f64.dims" holding "D" or "D N" (N points per set: the file is then
 *   cut into sets of N points), else opts->dims, else an error.  A size that is not
 *   a whole number of points (or sets) is an error.
 * .bin: UTK's binary sets: uint32 magic 0x214B5455 ("UTK!"), one byte type
 *   (0 int32, 1 int64, 2 uint32, 3 uint64, 4 float32, 5 float64), three zero
 *   bytes, uint32 sets, uint32 points per set, uint32 dimensions, then the
 *   values, set after set, point-major, little-endian.  Integers are
 *   converted to double.  The header is checked against the file's size
 *   before anything is allocated.
 * .exr: one scanline part, FLOAT channels x0 .. x(D-1); one pixel per point,
 *   one row per set (width = points per set, height = sets).
 * The list, range checks and messages every reader shares are in
 * pointio_set.c (below this file and pointio_text.c, which this calls). */
#include "pointio/pointio_impl.h"
#include "common/format_double.h"
#include "common/cli.h"
#include "exr/exrio.h"
#include "common/slurp.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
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

/* Every coordinate of the sets from index first on, for the binary formats
 * (no lines to name: the point's index instead). */
static int check_values(const struct ps_list *list, size_t first, const char *name,
                        const struct ps_read_opts *opts, char *err, size_t errlen)
{
    for (size_t k = first; k < list->count; k++) {
        const struct ps_set *s = &list->sets[k];
        for (size_t i = 0; i < s->n * s->d; i++) {
            double v = s->x[i];
            if (isfinite(v) && ps_in_range(opts, i % s->d, v))
                continue;
            char num[32], range[80];
            ps_format_double(v, num);
            if (isfinite(v))
                ps_seterr(err, errlen, "%s: set %zu, point %zu, coordinate %zu: %s is outside %s",
                          name, k - first, i / s->d, i % s->d, num,
                          ps_range_text(opts, i % s->d, range, sizeof range));
            else
                ps_seterr(err, errlen, "%s: set %zu, point %zu, coordinate %zu: %s is not finite",
                          name, k - first, i / s->d, i % s->d, num);
            return -1;
        }
    }
    return 0;
}

/* Cuts n points of d doubles (taking x) into sets of per points each. */
static int push_sets(struct ps_list *list, double *x, size_t n, unsigned d, size_t per,
                     const char *name, char *err, size_t errlen)
{
    if (per == n) {
        if (ps_push_set(list, (struct ps_set){n, d, x}) == 0)
            return 0;
        ps_seterr(err, errlen, "%s: out of memory", name);
        return -1;
    }
    for (size_t at = 0; at < n; at += per) {
        double *y = malloc(per * d * sizeof *y);
        if (!y || ps_push_set(list, (struct ps_set){per, d, y})) {
            free(x);
            ps_seterr(err, errlen, "%s: out of memory", name);
            return -1;
        }
        memcpy(y, x + at * d, per * d * sizeof *y);
    }
    free(x);
    return 0;
}

static int host_is_little_endian(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

static uint64_t load_le(const unsigned char *p, int bytes)
{
    uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; i--)
        v = v << 8 | p[i];
    return v;
}

/* ---- .f64 ---- */

unsigned ps_f64_dims_from_name(const char *path)
{
    size_t len = strlen(path);
    if (len < 4)
        return 0;
    const char *end = path + len - 4, *p = end;   /* at ".f64" */
    while (p > path && isdigit((unsigned char)p[-1]))
        p--;
    if (p == end || p - path < 2 || p[-1] != 'd' || p[-2] != '.')
        return 0;
    unsigned long d = strtoul(p, NULL, 10);
    return d > 0 && d <= 1u << 20 ? (unsigned)d : 0;
}

/* "D" or "D N" from path.dims (or, when path is a symbolic link, from the
 * target's: sampgen writes it beside the file finally written); 0 when
 * there is none, -1 when it is bad or exists and cannot be read -- a
 * sidecar ignored would read 4-D points as twice as many 2-D ones. */
static int read_sidecar(const char *path, unsigned *d, size_t *per, char *err, size_t errlen)
{
    char side[4200], text[64] = "", real[4096];
    snprintf(side, sizeof side, "%s.dims", path);
    FILE *fp = fopen(side, "r");
    if (!fp && errno == ENOENT && cli_output_target(path, real, sizeof real) == 1 &&
        strcmp(real, path)) {
        snprintf(side, sizeof side, "%s.dims", real);
        fp = fopen(side, "r");
    }
    if (!fp && errno == ENOENT)
        return 0;
    if (!fp) {
        ps_seterr(err, errlen, "%s: cannot read: %s", side, strerror(errno));
        return -1;
    }
    size_t got = fread(text, 1, sizeof text - 1, fp);
    int bad = ferror(fp);
    fclose(fp);
    if (bad) {
        ps_seterr(err, errlen, "%s: read error", side);
        return -1;
    }
    text[got] = '\0';
    unsigned long long dd = 0, nn = 0;
    char extra = 0;
    int k = sscanf(text, "%llu %llu %c", &dd, &nn, &extra);
    if (k < 1 || k > 2 || dd == 0 || dd > 1u << 20 || (k == 2 && nn == 0)) {
        ps_seterr(err, errlen, "%s: expected \"DIMENSIONS [POINTS_PER_SET]\"", side);
        return -1;
    }
    *d = (unsigned)dd;
    *per = k == 2 ? (size_t)nn : 0;
    return 1;
}

static int f64_layout(const char *path, const struct ps_read_opts *opts, unsigned *d,
                      size_t *per, char *err, size_t errlen)
{
    unsigned named = ps_f64_dims_from_name(path);
    *per = 0;
    *d = 0;
    int side = read_sidecar(path, d, per, err, errlen);
    if (side < 0)
        return -1;
    if (named && side && named != *d) {
        ps_seterr(err, errlen, "%s: the name says %u dimensions, its .dims file says %u", path, named, *d);
        return -1;
    }
    if (!*d)
        *d = named ? named : opts && opts->dims ? opts->dims : 0;
    if (!*d) {
        /* no guess: 2 would read 1024 4-D points as 2048 2-D ones */
        ps_seterr(err, errlen, "%s: no dimension known: name it NAME.dD.f64 or give "
                  "NAME.f64.dims holding D", path);
        return -1;
    }
    return 0;
}

static int read_f64(const char *path, const struct ps_read_opts *opts, struct ps_list *list,
                    char *err, size_t errlen)
{
    unsigned d;
    size_t per, len;
    unsigned char *data;
    /* the file first: a missing one is "No such file", not "no dimension" */
    if (io_slurp_path(path, &data, &len, err, errlen))
        return -1;
    if (f64_layout(path, opts, &d, &per, err, errlen)) {
        free(data);
        return -1;
    }
    size_t n = len / 8 / d;
    const char *why = len == 0 ? "no points"
                    : len % (8 * (size_t)d) ? "not a whole number of points"
                    : per && n % per ? "not a whole number of sets" : NULL;
    if (why) {
        ps_seterr(err, errlen, "%s: %zu bytes, %u dimensions: %s", path, len, d, why);
        free(data);
        return -1;
    }
    if (!host_is_little_endian())
        for (size_t i = 0; i < len / 8; i++) {
            uint64_t u = load_le(data + 8 * i, 8);
            memcpy(data + 8 * i, &u, 8);
        }
    return push_sets(list, (double *)(void *)data, n, d, per ? per : n, path, err, errlen);
}

/* ---- .bin ---- */

struct bin_header {
    unsigned type, sets, points, dims;
};

static int bin_header(const unsigned char *p, size_t len, struct bin_header *h, const char *name,
                      char *err, size_t errlen)
{
    static const int sizes[6] = {4, 8, 4, 8, 4, 8};
    const char *why = NULL;
    if (len < PS_BIN_HEADER || load_le(p, 4) != PS_BIN_MAGIC)
        why = "not a UTK binary point set (no \"UTK!\" header)";
    else if (p[4] > PS_BIN_F64 || p[5] || p[6] || p[7])
        why = "unknown data type in the header";
    if (!why) {
        *h = (struct bin_header){p[4], (unsigned)load_le(p + 8, 4), (unsigned)load_le(p + 12, 4),
                                 (unsigned)load_le(p + 16, 4)};
        /* at most 2^96 bytes claimed: compare in double, then exactly */
        double claim = (double)h->sets * h->points * h->dims * sizes[h->type];
        if (h->sets == 0 || h->points == 0)
            why = "no points";
        else if (h->dims == 0)
            why = "zero dimensions";
        else if (claim != (double)(len - PS_BIN_HEADER) ||
                 (uint64_t)h->sets * h->points * h->dims * (uint64_t)sizes[h->type] != len - PS_BIN_HEADER) {
            ps_seterr(err, errlen, "%s: header claims %u sets of %u points of %u dimensions, "
                      "the file holds %zu bytes of values", name, h->sets, h->points, h->dims,
                      len - PS_BIN_HEADER);
            return -1;
        }
    }
    if (why)
        ps_seterr(err, errlen, "%s: %s", name, why);
    return why ? -1 : 0;
}

static double bin_value(const unsigned char *p, unsigned type)
{
    uint64_t u = load_le(p, type == PS_BIN_I32 || type == PS_BIN_U32 || type == PS_BIN_F32 ? 4 : 8);
    float f;
    double d;
    uint32_t u32 = (uint32_t)u;
    switch (type) {
    case PS_BIN_I32: return (double)(int32_t)u32;
    case PS_BIN_I64: return (double)(int64_t)u;
    case PS_BIN_U32: return (double)u32;
    case PS_BIN_U64: return (double)u;
    case PS_BIN_F32: memcpy(&f, &u32, 4); return f;
    default: memcpy(&d, &u, 8); return d;
    }
}

static int read_bin(const char *path, struct ps_list *list, char *err, size_t errlen)
{
    unsigned char *data;
    size_t len;
    struct bin_header h;
    if (io_slurp_path(path, &data, &len, err, errlen))
        return -1;
    if (bin_header(data, len, &h, path, err, errlen)) {
        free(data);
        return -1;
    }
    size_t size = h.type == PS_BIN_I32 || h.type == PS_BIN_U32 || h.type == PS_BIN_F32 ? 4 : 8;
    size_t per = (size_t)h.points * h.dims;
    const unsigned char *p = data + PS_BIN_HEADER;
    for (unsigned s = 0; s < h.sets; s++) {
        double *x = malloc(per * sizeof *x);
        if (!x || ps_push_set(list, (struct ps_set){h.points, h.dims, x})) {
            ps_seterr(err, errlen, "%s: out of memory", path);
            free(data);
            return -1;
        }
        for (size_t i = 0; i < per; i++, p += size)
            x[i] = bin_value(p, h.type);
    }
    free(data);
    return 0;
}

/* ---- .exr ---- */

/* D: the channels x0, x1, ... present without a gap. */
static unsigned exr_point_dims(const struct exrio_file *f)
{
    unsigned d = 0;
    char name[16];
    for (;; d++) {
        snprintf(name, sizeof name, "x%u", d);
        if (d >= 1u << 16 || !exrio_has(f, name))
            return d;
    }
}

/* Every row a set: the decoded floats, rows of w points, into the list. */
static int exr_rows_to_sets(const struct exrio_file *f, const float *px, unsigned d,
                            struct ps_list *list, char *err, size_t errlen)
{
    size_t per = (size_t)f->w * d;
    for (int s = 0; s < f->h; s++) {
        double *x = malloc(per * sizeof *x);
        if (!x || ps_push_set(list, (struct ps_set){(size_t)f->w, d, x})) {
            ps_seterr(err, errlen, "%s: out of memory", f->name);
            return -1;
        }
        for (size_t i = 0; i < per; i++)
            x[i] = px[(size_t)s * per + i];
    }
    return 0;
}

static int read_exr(const char *path, struct ps_list *list, char *err, size_t errlen)
{
    struct exrio_file f;
    if (exrio_open(&f, path, err, errlen))
        return -1;
    unsigned d = exr_point_dims(&f);
    double total = (double)f.w * f.h * (d ? d : 1);
    float *px = d && total < 0x1p32 ? malloc((size_t)total * sizeof *px) : NULL;
    char (*names)[16] = malloc(sizeof *names * (d ? d : 1));
    const char **np = malloc(sizeof *np * (d ? d : 1));
    int rc = -1;
    if (d == 0)
        ps_seterr(err, errlen, "%s: no channels x0, x1, ...: not a point set", f.name);
    else if (!px || !names || !np)
        ps_seterr(err, errlen, "%s: %d x %d points of %u dimensions: too large", f.name, f.w, f.h, d);
    else {
        for (unsigned j = 0; j < d; j++) {
            snprintf(names[j], sizeof names[j], "x%u", j);
            np[j] = names[j];
        }
        rc = exrio_read(&f, (int)d, np, px, err, errlen);
    }
    if (rc == 0)
        rc = exr_rows_to_sets(&f, px, d, list, err, errlen);
    free(px);
    free(names);
    free(np);
    exrio_close(&f);
    return rc;
}

/* ---- dispatch ---- */

static int read_text_path(const char *path, const struct ps_read_opts *opts, struct ps_list *list,
                          char *err, size_t errlen)
{
    int is_stdin = strcmp(path, "-") == 0;
    FILE *fp = is_stdin ? stdin : fopen(path, "r");
    if (!fp) {
        ps_seterr(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    int rc = ps_read_text(fp, is_stdin ? "<stdin>" : path, opts, list, err, errlen);
    if (!is_stdin)
        fclose(fp);
    return rc;
}

int ps_read(const char *path, const struct ps_read_opts *opts, struct ps_list *list,
            char *err, size_t errlen)
{
    if (!*path) {
        ps_seterr(err, errlen, "an empty file name");
        return -1;
    }
    size_t had = list->count;
    int fmt = ps_format_of(path), rc;
    switch (fmt) {
    case PS_TEXT: rc = read_text_path(path, opts, list, err, errlen); break;
    case PS_F64: rc = read_f64(path, opts, list, err, errlen); break;
    case PS_BIN: rc = read_bin(path, list, err, errlen); break;
    case PS_EXR: rc = read_exr(path, list, err, errlen); break;
    default:
        ps_seterr(err, errlen, "%s: not a point-set name (.txt, .dat, .pts, .f64, .bin, .exr)", path);
        rc = -1;
    }
    if (rc == 0 && fmt != PS_TEXT)
        rc = check_values(list, had, path, opts, err, errlen);
    while (rc && list->count > had)   /* the list keeps what it had */
        free(list->sets[--list->count].x);
    if (rc && had == 0)
        ps_list_free(list);
    return rc;
}
