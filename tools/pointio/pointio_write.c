/* The streaming point-set writer.  Text: shortest round-trip decimals
 * (ps_format_double) formatted straight into a 1 MiB buffer, one point a line,
 * a "#" line between sets.  .f64: the doubles as they are (little-endian).
 * .bin: UTK's header (float64 values), then the values.  .exr: FLOAT
 * channels x0..x(d-1), width = points per set, height = sets, assembled in
 * memory (4 bytes a coordinate) and written, uncompressed, at close; each
 * value is rounded DOWN to a float (toward -inf), so a coordinate in [0, 1)
 * stays in [0, 1) and one >= lo stays >= lo when lo is a float.  Messages
 * leave the file's name to the caller. */
#include "pointio/pointio_impl.h"
#include "common/format_double.h"
#include "exr/exrio.h"
#include "common/cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { TEXT_BUF = 1 << 20, EXR_MAX_BYTES_LOG2 = 34 };

struct ps_writer {
    FILE *fp;
    enum ps_format fmt;
    unsigned dims;
    uint64_t per, sets;        /* declared (.bin, .exr) */
    uint64_t total;            /* points written */
    char *buf;                 /* text */
    size_t len;
    float *px;                 /* .exr */
    int failed;
};

static int host_little_endian(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

/* n doubles, little-endian whatever the host. */
static int put_doubles(FILE *fp, const double *x, size_t n)
{
    if (host_little_endian())
        return fwrite(x, sizeof *x, n, fp) == n ? 0 : -1;
    for (size_t i = 0; i < n; i++) {
        unsigned char b[8];
        uint64_t u;
        memcpy(&u, &x[i], 8);
        for (int k = 0; k < 8; k++)
            b[k] = (unsigned char)(u >> (8 * k));
        if (fwrite(b, 1, 8, fp) != 8)
            return -1;
    }
    return 0;
}

static int put_bin_header(struct ps_writer *w)
{
    unsigned char h[PS_BIN_HEADER] = {0};
    uint32_t v[4] = {PS_BIN_MAGIC, 0, (uint32_t)w->sets, (uint32_t)w->per};
    for (int k = 0; k < 4; k++)
        if (k != 1)
            for (int b = 0; b < 4; b++)
                h[4 * k + b] = (unsigned char)(v[k] >> (8 * b));
    h[4] = PS_BIN_F64;
    for (int b = 0; b < 4; b++)
        h[16 + b] = (unsigned char)(w->dims >> (8 * b));
    return fwrite(h, 1, sizeof h, w->fp) == sizeof h ? 0 : -1;
}

/* What the format needs at open: counts up front for .bin and .exr. */
static const char *open_format(struct ps_writer *w)
{
    if (w->fmt == PS_TEXT)
        return (w->buf = malloc(TEXT_BUF)) ? NULL : "out of memory";
    if (w->fmt == PS_F64)
        return NULL;
    if (w->per == 0 || w->sets == 0)
        return "needs the number of points and sets up front";
    if (w->fmt == PS_BIN) {
        if (w->per > UINT32_MAX || w->sets > UINT32_MAX)
            return "too many points for a UTK .bin header";
        return put_bin_header(w) ? "write error" : NULL;
    }
    if (w->per > INT32_MAX || w->sets > INT32_MAX ||
        (double)w->per * w->sets * w->dims * 4 > (double)(1ull << EXR_MAX_BYTES_LOG2))
        return "too many points for an EXR point set (16 GiB at most)";
    w->px = malloc((size_t)(w->per * w->sets * w->dims) * sizeof *w->px);
    return w->px ? NULL : "out of memory";
}

struct ps_writer *ps_writer_open(FILE *fp, enum ps_format fmt, unsigned dims,
                                 uint64_t points_per_set, unsigned sets,
                                 char *err, size_t errlen)
{
    struct ps_writer *w = calloc(1, sizeof *w);
    if (!w) {
        ps_seterr(err, errlen, "out of memory");
        return NULL;
    }
    *w = (struct ps_writer){.fp = fp, .fmt = fmt, .dims = dims, .per = points_per_set, .sets = sets};
    const char *why = dims == 0 ? "zero dimensions"
                    : fmt > PS_EXR ? "unknown format" : open_format(w);
    if (why) {
        ps_seterr(err, errlen, "%s", why);
        free(w->buf);
        free(w->px);
        free(w);
        return NULL;
    }
    return w;
}

static int flush_text(struct ps_writer *w)
{
    if (w->len && fwrite(w->buf, 1, w->len, w->fp) != w->len)
        w->failed = 1;
    w->len = 0;
    return w->failed ? -1 : 0;
}

static int put_text(struct ps_writer *w, const double *x, size_t n)
{
    unsigned d = w->dims;
    for (size_t i = 0; i < n; i++, x += d)
        for (unsigned j = 0; j < d; j++) {
            if (TEXT_BUF - w->len < 40 && flush_text(w))
                return -1;
            w->len += (size_t)ps_format_double(x[j], w->buf + w->len);
            w->buf[w->len++] = j + 1 < d ? ' ' : '\n';
        }
    return 0;
}

/* The float at or below v (v rounded toward -inf). */
static float float_down(double v)
{
    float f = (float)v;
    return (double)f > v ? nextafterf(f, -INFINITY) : f;
}

static int put_exr(struct ps_writer *w, const double *x, size_t n)
{
    float *out = w->px + (size_t)w->total * w->dims;
    for (size_t i = 0; i < n * w->dims; i++)
        out[i] = float_down(x[i]);
    return 0;
}

int ps_writer_points(struct ps_writer *w, const double *x, size_t n)
{
    if (w->failed)
        return -1;
    if ((w->fmt == PS_BIN || w->fmt == PS_EXR) &&
        n > w->per * w->sets - w->total) {
        w->failed = 2;   /* more points than the header declared */
        return -1;
    }
    int rc = w->fmt == PS_TEXT ? put_text(w, x, n)
           : w->fmt == PS_EXR ? put_exr(w, x, n)
           : put_doubles(w->fp, x, n * w->dims);
    w->total += n;
    if (rc)
        w->failed = 1;
    return rc;
}

int ps_writer_end_set(struct ps_writer *w)
{
    if (w->failed)
        return -1;
    if (w->fmt == PS_TEXT) {
        if (TEXT_BUF - w->len < 2 && flush_text(w))
            return -1;
        memcpy(w->buf + w->len, "#\n", 2);
        w->len += 2;
    } else if ((w->fmt == PS_BIN || w->fmt == PS_EXR) && (w->total == 0 || w->total % w->per)) {
        w->failed = 2;   /* a set shorter than declared */
        return -1;
    }
    return 0;
}

/* .bin and .exr: every declared point written (the last set need not be ended). */
static int counts_complete(const struct ps_writer *w)
{
    return w->total == w->per * w->sets;
}

static int close_exr(struct ps_writer *w, char *err, size_t errlen)
{
    char (*names)[16] = malloc(sizeof *names * w->dims);
    const char **np = malloc(sizeof *np * w->dims);
    int rc = -1;
    if (!names || !np)
        ps_seterr(err, errlen, "out of memory");
    else {
        for (unsigned j = 0; j < w->dims; j++) {
            snprintf(names[j], sizeof names[j], "x%u", j);
            np[j] = names[j];
        }
        rc = exrio_write(w->fp, "EXR", (int)w->per, (int)w->sets, (int)w->dims,
                         (const char *const *)np, w->px, 0, err, errlen);
    }
    free(names);
    free(np);
    return rc;
}

int ps_writer_close(struct ps_writer *w, char *err, size_t errlen)
{
    int rc = 0;
    if (w->fmt == PS_TEXT)
        flush_text(w);
    if (w->failed == 2 || (!w->failed && (w->fmt == PS_BIN || w->fmt == PS_EXR) && !counts_complete(w))) {
        ps_seterr(err, errlen, "%llu sets of %llu points declared, a different number written",
                  (unsigned long long)w->sets, (unsigned long long)w->per);
        rc = -1;
    } else if (w->failed || ferror(w->fp)) {
        ps_seterr(err, errlen, "write error");
        rc = -1;
    } else if (w->fmt == PS_EXR) {
        rc = close_exr(w, err, errlen);
    }
    free(w->buf);
    free(w->px);
    free(w);
    return rc;
}

int ps_f64_write_sidecar(const char *path, unsigned dims, uint64_t points_per_set,
                         unsigned sets, char *err, size_t errlen)
{
    /* Beside the file finally written (a link's target: ps_read looks
     * there too), and none for a device or a descriptor (/dev/null,
     * /dev/stdout): "/dev/null.dims" is no place for it. */
    char target[4096], side[4200], tmpname[4300];
    int kind = cli_output_target(path, target, sizeof target);
    if (kind < 0) {
        ps_seterr(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    if (kind == 0)
        return 0;
    snprintf(side, sizeof side, "%s.dims", target);
    snprintf(tmpname, sizeof tmpname, "%s.XXXXXX", side);
    /* The data file's mode (it follows the umask); mkstemp's 0600 would
     * leave a sidecar other users cannot read beside a file they can. */
    struct stat st;
    mode_t mode = 0;
    if (stat(target, &st) == 0)
        mode = st.st_mode & 0777;
    else {
        mode_t mask = umask(0);
        umask(mask);
        mode = 0666 & ~mask;
    }
    int fd = mkstemp(tmpname);
    if (fd >= 0)
        fchmod(fd, mode);
    FILE *fp = fd < 0 ? NULL : fdopen(fd, "w");
    if (!fp) {
        ps_seterr(err, errlen, "%s: %s", side, strerror(errno));
        if (fd >= 0)
            close(fd), remove(tmpname);
        return -1;
    }
    if (sets > 1)
        fprintf(fp, "%u %llu\n", dims, (unsigned long long)points_per_set);
    else
        fprintf(fp, "%u\n", dims);
    int bad = ferror(fp) | fclose(fp);
    if (bad || rename(tmpname, side)) {
        ps_seterr(err, errlen, "%s: %s", side, bad ? "write error" : strerror(errno));
        remove(tmpname);
        return -1;
    }
    return 0;
}
