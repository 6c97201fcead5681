/* Single-part scanline OpenEXR through OpenEXRCore (the C API of OpenEXR 3):
 * custom streams so that writing goes to the caller's FILE* (a temporary file
 * from cli_output_open, or a pipe) and reading comes from memory, with every
 * library message caught into the caller's one-line error. */
#include "exr/exrio.h"
#include "common/slurp.h"

#include <openexr.h>
#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

/* A stream on either side: the bytes (read; write to a pipe), the FILE*
 * (write to a regular file), and the library's last message. */
struct stream {
    unsigned char *data;
    size_t len, cap;
    FILE *fp;
    int direct, failed, errnum;   /* errnum: the errno of a failed write */
    char msg[256];
};

/* OpenEXRCore reports through this rather than printing on stderr.  Its
 * messages quote the file's own bytes (channel names): control characters
 * become '?', so that the error stays one line. */
static void on_error(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    void *ud = NULL;
    if (exr_get_user_data(ctxt, &ud) == EXR_ERR_SUCCESS && ud) {
        struct stream *s = ud;
        snprintf(s->msg, sizeof s->msg, "%s", msg ? msg : exr_get_default_error_message(code));
        for (char *p = s->msg; *p; p++)
            if ((unsigned char)*p < 0x20 || *p == 0x7f)
                *p = '?';
    }
}

static void set_err(char *err, size_t errlen, const char *name, const struct stream *s,
                    exr_result_t rc, const char *what)
{
    const char *why = s && s->msg[0] ? s->msg : exr_get_default_error_message(rc);
    snprintf(err, errlen, "%s: %s: %s", name, what, why);
}

/* ---- writing ---- */

static int64_t write_stream(exr_const_context_t ctxt, void *ud, const void *buf,
                            uint64_t sz, uint64_t off, exr_stream_error_func_ptr_t ecb)
{
    (void)ctxt; (void)ecb;
    struct stream *s = ud;
    if (s->direct) {
        if (fseeko(s->fp, (off_t)off, SEEK_SET) != 0 || fwrite(buf, 1, sz, s->fp) != sz) {
            s->failed = 1;
            s->errnum = errno;
            return -1;
        }
        return (int64_t)sz;
    }
    if (off + sz > s->cap) {
        size_t nc = s->cap ? s->cap : 65536;
        while (nc < off + sz)
            nc *= 2;
        unsigned char *nd = realloc(s->data, nc);
        if (!nd) {
            s->failed = 1;
            return -1;
        }
        memset(nd + s->cap, 0, nc - s->cap);
        s->data = nd;
        s->cap = nc;
    }
    memcpy(s->data + off, buf, sz);
    if (off + sz > s->len)
        s->len = off + sz;
    return (int64_t)sz;
}

/* A regular file at offset 0 is written in place; anything else is buffered. */
static int is_direct(FILE *fp)
{
    struct stat st;
    return fstat(fileno(fp), &st) == 0 && S_ISREG(st.st_mode) && ftello(fp) == 0;
}

static exr_result_t define_part(exr_context_t ctx, int w, int h, int nch,
                                const char *const names[], int zip)
{
    int part;
    exr_result_t rc = exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
    if (!rc)
        rc = exr_initialize_required_attr_simple(ctx, part, w, h,
                                                 zip ? EXR_COMPRESSION_ZIP : EXR_COMPRESSION_NONE);
    for (int i = 0; i < nch && !rc; i++)
        rc = exr_add_channel(ctx, part, names[i], EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LINEAR, 1, 1);
    if (!rc)
        rc = exr_write_header(ctx);
    return rc;
}

/* The index in names[] of the channel the library calls name. */
static int channel_index(int nch, const char *const names[], const char *name)
{
    for (int i = 0; i < nch; i++)
        if (strcmp(names[i], name) == 0)
            return i;
    return -1;
}

/* Encodes every chunk (one or sixteen scanlines) from the interleaved pixels. */
static exr_result_t write_chunks(exr_context_t ctx, int w, int h, int nch,
                                 const char *const names[], const float *px)
{
    int32_t lines;
    exr_result_t rc = exr_get_scanlines_per_chunk(ctx, 0, &lines);
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    int started = 0;
    for (int y = 0; y < h && !rc; y += lines) {
        exr_chunk_info_t ci;
        rc = exr_write_scanline_chunk_info(ctx, 0, y, &ci);
        if (!rc)
            rc = started ? exr_encoding_update(ctx, 0, &ci, &enc)
                         : exr_encoding_initialize(ctx, 0, &ci, &enc);
        for (int c = 0; c < enc.channel_count && !rc; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            int k = channel_index(nch, names, ch->channel_name);
            ch->encode_from_ptr = (const uint8_t *)(px + ((size_t)y * w * nch + k));
            ch->user_pixel_stride = nch * (int32_t)sizeof(float);
            ch->user_line_stride = w * nch * (int32_t)sizeof(float);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = sizeof(float);
        }
        if (!rc && !started)
            rc = exr_encoding_choose_default_routines(ctx, 0, &enc);
        started = 1;
        if (!rc)
            rc = exr_encoding_run(ctx, 0, &enc);
    }
    if (started)
        exr_encoding_destroy(ctx, &enc);
    return rc;
}

int exrio_write(FILE *fp, const char *path, int w, int h, int nch,
                const char *const names[], const float *px, int zip,
                char *err, size_t errlen)
{
    struct stream s = {.fp = fp, .direct = is_direct(fp)};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = &s;
    init.write_fn = write_stream;
    init.error_handler_fn = on_error;
    exr_context_t ctx = NULL;
    exr_result_t rc = exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (!rc)
        rc = define_part(ctx, w, h, nch, names, zip);
    if (!rc)
        rc = write_chunks(ctx, w, h, nch, names, px);
    exr_result_t fin = ctx ? exr_finish(&ctx) : EXR_ERR_SUCCESS;
    if (!rc)
        rc = fin;
    if (!rc && !s.failed && !s.direct && fwrite(s.data, 1, s.len, fp) != s.len) {
        s.failed = 1;
        s.errnum = errno;
    }
    if (!rc && s.direct && fseeko(fp, 0, SEEK_END) != 0)
        s.failed = 1;
    free(s.data);
    if (s.failed && s.errnum)   /* the system's reason, not the library's "Error writing to stream" */
        snprintf(err, errlen, "%s: write error: %s", path, strerror(s.errnum));
    else if (rc || s.failed)
        set_err(err, errlen, path, &s, rc, s.failed ? "write error" : "cannot write EXR");
    if (rc || s.failed)
        return -1;
    return 0;
}

/* ---- reading ---- */

static int64_t read_stream(exr_const_context_t ctxt, void *ud, void *buf, uint64_t sz,
                           uint64_t off, exr_stream_error_func_ptr_t ecb)
{
    (void)ctxt; (void)ecb;
    struct stream *s = ud;
    if (off >= s->len)
        return 0;
    if (sz > s->len - off)
        sz = s->len - off;
    memcpy(buf, s->data + off, sz);
    return (int64_t)sz;
}

static int64_t size_stream(exr_const_context_t ctxt, void *ud)
{
    (void)ctxt;
    return (int64_t)((struct stream *)ud)->len;
}

/* One part, scanline, full-resolution channels, a non-empty data window. */
/* The pixels a header claims must fit what the file's bytes can hold: no
 * EXR compression packs image data past about 1000:1 (deflate's limit is
 * 1032:1), so a claim beyond 65536 times the file's size is refused before
 * any memory is taken for it.  (Found by tests/fuzz/fuzz_pointio.c: 329
 * bytes that asked for 17 GB.) */
static int size_plausible(const struct exrio_file *f, const exr_attr_chlist_t *chl,
                          int64_t w, int64_t h)
{
    const struct stream *s = f->stream;
    double bytes = 0;
    for (int i = 0; i < chl->num_channels; i++)
        bytes += chl->entries[i].pixel_type == EXR_PIXEL_HALF ? 2 : 4;
    return (double)w * (double)h * bytes <= 65536.0 * (double)s->len;
}

static int check_layout(struct exrio_file *f, char *err, size_t errlen)
{
    exr_context_t ctx = f->ctx;
    int parts = 0;
    exr_storage_t st = EXR_STORAGE_LAST_TYPE;
    exr_attr_box2i_t dw;
    const exr_attr_chlist_t *chl = NULL;
    exr_get_count(ctx, &parts);
    exr_get_storage(ctx, 0, &st);
    const char *why = parts != 1 ? "multi-part files are not supported"
                    : st == EXR_STORAGE_TILED ? "tiled files are not supported (scanline only)"
                    : st != EXR_STORAGE_SCANLINE ? "deep files are not supported"
                    : exr_get_data_window(ctx, 0, &dw) ? "no data window"
                    : exr_get_channels(ctx, 0, &chl) || !chl || chl->num_channels < 1 ? "no channels"
                    : NULL;
    for (int i = 0; !why && i < chl->num_channels; i++)
        if (chl->entries[i].x_sampling != 1 || chl->entries[i].y_sampling != 1)
            why = "subsampled channels are not supported";
    if (!why) {
        int64_t w = (int64_t)dw.max.x - dw.min.x + 1, h = (int64_t)dw.max.y - dw.min.y + 1;
        if (w < 1 || h < 1 || w > INT32_MAX || h > INT32_MAX)
            why = "empty or inverted data window";
        else if (!size_plausible(f, chl, w, h))
            why = "the data window claims more pixels than the file can hold";
        f->w = (int)w;
        f->h = (int)h;
    }
    if (why) {
        snprintf(err, errlen, "%s: %s", f->name, why);
        return -1;
    }
    return 0;
}

int exrio_open(struct exrio_file *f, const char *path, char *err, size_t errlen)
{
    memset(f, 0, sizeof *f);
    f->name = strcmp(path, "-") == 0 ? "<stdin>" : path;
    struct stream *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errlen, "%s: out of memory", f->name);
        return -1;
    }
    f->stream = s;
    if (io_slurp_path(path, &s->data, &s->len, err, errlen)) {
        exrio_close(f);
        return -1;
    }
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = s;
    init.read_fn = read_stream;
    init.size_fn = size_stream;
    init.error_handler_fn = on_error;
    init.flags = EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
    exr_context_t ctx = NULL;
    exr_result_t rc = exr_start_read(&ctx, f->name, &init);
    f->ctx = ctx;
    if (rc) {
        set_err(err, errlen, f->name, s, rc, "not a readable EXR file");
        exrio_close(f);
        return -1;
    }
    if (check_layout(f, err, errlen)) {
        exrio_close(f);
        return -1;
    }
    /* The first chunk's place makes the library read and check the chunk
     * table against the file's size: a header claiming more rows than the
     * file holds is refused here, before the caller allocates for them. */
    exr_attr_box2i_t dw;
    exr_chunk_info_t ci;
    rc = exr_get_data_window(ctx, 0, &dw);
    if (!rc)
        rc = exr_read_scanline_chunk_info(ctx, 0, dw.min.y, &ci);
    if (rc) {
        set_err(err, errlen, f->name, s, rc, "truncated or corrupt");
        exrio_close(f);
        return -1;
    }
    return 0;
}

int exrio_has(const struct exrio_file *f, const char *name)
{
    const exr_attr_chlist_t *chl = NULL;
    if (exr_get_channels(f->ctx, 0, &chl) || !chl)
        return 0;
    for (int i = 0; i < chl->num_channels; i++)
        if (strcmp(chl->entries[i].name.str, name) == 0)
            return 1;
    return 0;
}

/* Points the decoder's channels at their places in px (NULL: skipped). */
static void aim_channels(exr_decode_pipeline_t *dec, int w, int y0, int nch,
                         const char *const names[], float *px)
{
    for (int c = 0; c < dec->channel_count; c++) {
        exr_coding_channel_info_t *ch = &dec->channels[c];
        int k = channel_index(nch, names, ch->channel_name);
        ch->decode_to_ptr = k < 0 ? NULL : (uint8_t *)(px + ((size_t)y0 * w * nch + k));
        ch->user_pixel_stride = nch * (int32_t)sizeof(float);
        ch->user_line_stride = w * nch * (int32_t)sizeof(float);
        ch->user_data_type = EXR_PIXEL_FLOAT;
        ch->user_bytes_per_element = sizeof(float);
    }
}

int exrio_read(struct exrio_file *f, int nch, const char *const names[], float *px,
               char *err, size_t errlen)
{
    exr_context_t ctx = f->ctx;
    struct stream *s = f->stream;
    exr_attr_box2i_t dw;
    int32_t lines = 1;
    exr_result_t rc = exr_get_data_window(ctx, 0, &dw);
    if (!rc)
        rc = exr_get_scanlines_per_chunk(ctx, 0, &lines);
    for (int k = 0; k < nch; k++)
        if (!exrio_has(f, names[k])) {
            snprintf(err, errlen, "%s: no channel named %s", f->name, names[k]);
            return -1;
        }
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    int started = 0;
    for (int64_t y = dw.min.y; !rc && y <= dw.max.y; y += lines) {
        exr_chunk_info_t ci;
        rc = exr_read_scanline_chunk_info(ctx, 0, (int)y, &ci);
        if (!rc)
            rc = started ? exr_decoding_update(ctx, 0, &ci, &dec)
                         : exr_decoding_initialize(ctx, 0, &ci, &dec);
        if (rc)
            break;
        aim_channels(&dec, f->w, ci.start_y - dw.min.y, nch, names, px);
        if (!started)
            rc = exr_decoding_choose_default_routines(ctx, 0, &dec);
        started = 1;
        if (!rc)
            rc = exr_decoding_run(ctx, 0, &dec);
    }
    if (started)
        exr_decoding_destroy(ctx, &dec);
    if (rc) {
        set_err(err, errlen, f->name, s, rc, "cannot decode pixels");
        return -1;
    }
    return 0;
}

void exrio_close(struct exrio_file *f)
{
    if (f->ctx) {
        exr_context_t ctx = f->ctx;
        exr_finish(&ctx);
    }
    struct stream *s = f->stream;
    if (s)
        free(s->data);
    free(s);
    f->ctx = NULL;
    f->stream = NULL;
}
