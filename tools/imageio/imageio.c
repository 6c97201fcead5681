/* Images in files: OpenEXR (32-bit float, through exrio.c and OpenEXRCore)
 * and PNG (8-bit sRGB out; 8/16-bit in; through libpng). */
#include "imageio/imageio.h"
#include "common/cli.h"
#include "exr/exrio.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int image_alloc(struct image *im, int w, int h, int c)
{
    im->px = NULL;
    if (w < 1 || h < 1 || c < 1 || c > 4 || w > IMAGE_MAX_SIDE || h > IMAGE_MAX_SIDE ||
        (uint64_t)w * (uint64_t)h * (uint64_t)c > IMAGE_MAX_VALUES)
        return -1;
    im->px = calloc((size_t)w * h * c, sizeof *im->px);
    if (!im->px)
        return -1;
    im->w = w;
    im->h = h;
    im->c = c;
    return 0;
}

void image_free(struct image *im)
{
    free(im->px);
    im->px = NULL;
}

/* The sRGB transfer functions, IEC 61966-2-1 (the piecewise closed form). */
static double srgb_encode(double v)
{
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

static double srgb_decode(double e)
{
    return e <= 0.04045 ? e / 12.92 : pow((e + 0.055) / 1.055, 2.4);
}

static int is_png(const char *path)
{
    char ext[8];
    return strcmp(cli_extension(path, ext, sizeof ext), "png") == 0;
}

static int is_exr(const char *path)
{
    char ext[8];
    return strcmp(cli_extension(path, ext, sizeof ext), "exr") == 0;
}

/* ---- EXR ---- */

static const char *const exr_names[5][4] = {
    {0}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"},
};

/* Y replicated into R G B (a grey file with alpha read as RGBA). */
static void grey_alpha_to_rgba(struct image *im, const float *ya)
{
    for (size_t i = 0; i < (size_t)im->w * im->h; i++) {
        float *p = im->px + 4 * i;
        p[0] = p[1] = p[2] = ya[2 * i];
        p[3] = ya[2 * i + 1];
    }
}

/* Which channels to take: R G B [A], else Y [A], else a lone channel. */
static int exr_pick(const struct exrio_file *f, const char *names[4])
{
    int a = exrio_has(f, "A");
    if (exrio_has(f, "R") && exrio_has(f, "G") && exrio_has(f, "B")) {
        memcpy(names, exr_names[3 + a], sizeof *names * (3 + a));
        return 3 + a;
    }
    if (exrio_has(f, "Y")) {
        memcpy(names, exr_names[1 + a], sizeof *names * (1 + a));
        return 1 + a;
    }
    return 0;
}

static int read_exr(const char *path, struct image *im, char *err, size_t errlen)
{
    struct exrio_file f;
    if (exrio_open(&f, path, err, errlen))
        return -1;
    const char *names[4];
    int n = exr_pick(&f, names), c = n == 2 ? 4 : n;
    struct image tmp = {0};
    int rc = -1;
    if (n == 0)
        snprintf(err, errlen, "%s: no Y or R, G, B channels", f.name);
    else if (image_alloc(im, f.w, f.h, c) || (n == 2 && image_alloc(&tmp, f.w, f.h, 2)))
        snprintf(err, errlen, "%s: %d x %d pixels: too large", f.name, f.w, f.h);
    else if (exrio_read(&f, n, names, n == 2 ? tmp.px : im->px, err, errlen) == 0) {
        if (n == 2)
            grey_alpha_to_rgba(im, tmp.px);
        rc = 0;
    }
    image_free(&tmp);
    if (rc)
        image_free(im);
    exrio_close(&f);
    return rc;
}

static int write_exr(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen)
{
    return exrio_write(fp, path, im->w, im->h, im->c, exr_names[im->c], im->px, 1, err, errlen);
}

/* ---- PNG ---- */

/* What libpng's error handler needs, on the heap so that it survives the
 * longjmp with defined contents (C11 7.13.2.1). */
struct png_job {
    const char *name;
    FILE *fp;
    png_structp png;
    png_infop info;
    unsigned char *bytes;
    png_bytep *rows;
    char msg[200];
};

static void png_fail(png_structp png, png_const_charp msg)
{
    struct png_job *job = png_get_error_ptr(png);
    snprintf(job->msg, sizeof job->msg, "%s", msg);
    for (char *p = job->msg; *p; p++)   /* one line, whatever the file held */
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = '?';
    png_longjmp(png, 1);
}

static void png_quiet(png_structp png, png_const_charp msg)
{
    (void)png; (void)msg;
}

static void png_job_free(struct png_job *job, int reading)
{
    if (job->png && reading)
        png_destroy_read_struct(&job->png, &job->info, NULL);
    else if (job->png)
        png_destroy_write_struct(&job->png, &job->info);
    free(job->bytes);
    free(job->rows);
    if (job->fp && reading && job->fp != stdin)
        fclose(job->fp);
    free(job);
}

/* A deflate stream expands at most 1032:1, so a header claiming more raw
 * bytes than the file could hold is a lie (or a truncation): refuse it
 * before allocating. */
static int png_size_plausible(struct png_job *job, png_uint_32 w, png_uint_32 h)
{
    struct stat st;
    if (fstat(fileno(job->fp), &st) || !S_ISREG(st.st_mode))
        return 1;
    double raw = (double)h * ((double)w * 8 + 1);
    return raw <= 1100.0 * (double)st.st_size + 65536;
}

/* Expansions to 8 or 16 bits of gray, GA, RGB or RGBA; GA becomes RGBA. */
static void png_set_expansions(png_structp png, png_infop info)
{
    int type = png_get_color_type(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (type == PNG_COLOR_TYPE_GRAY_ALPHA ||
        (type == PNG_COLOR_TYPE_GRAY && png_get_valid(png, info, PNG_INFO_tRNS)))
        png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

/* Decoded samples to linear floats: colour through the sRGB curve (a table
 * per code value), alpha linear. */
static int png_to_linear(struct png_job *job, struct image *im, int depth)
{
    unsigned maxv = depth == 16 ? 65535 : 255;
    float *lut = malloc((maxv + 1) * sizeof *lut);
    if (!lut)
        return -1;
    for (unsigned v = 0; v <= maxv; v++)
        lut[v] = (float)srgb_decode((double)v / maxv);
    for (int y = 0; y < im->h; y++) {
        const unsigned char *r = job->rows[y];
        float *out = im->px + (size_t)y * im->w * im->c;
        for (int i = 0; i < im->w * im->c; i++) {
            unsigned v = depth == 16 ? (unsigned)r[2 * i] << 8 | r[2 * i + 1] : r[i];
            out[i] = (im->c == 4 && i % 4 == 3) ? (float)v / maxv : lut[v];
        }
    }
    free(lut);
    return 0;
}

/* Header, transforms, the whole (possibly interlaced) image into job->bytes. */
static int png_decode(struct png_job *job, struct image *im)
{
    png_structp png = job->png;
    png_infop info = job->info;
    png_init_io(png, job->fp);
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, IMAGE_MAX_SIDE, IMAGE_MAX_SIDE);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (!png_size_plausible(job, w, h)) {
        snprintf(job->msg, sizeof job->msg, "header claims %lu x %lu pixels, more than the file holds",
                 (unsigned long)w, (unsigned long)h);
        return -1;
    }
    png_set_expansions(png, info);
    int c = png_get_channels(png, info), depth = png_get_bit_depth(png, info);
    size_t rowbytes = png_get_rowbytes(png, info);
    if (image_alloc(im, (int)w, (int)h, c)) {
        snprintf(job->msg, sizeof job->msg, "%lu x %lu pixels: too large", (unsigned long)w, (unsigned long)h);
        return -1;
    }
    job->bytes = malloc(rowbytes * h);
    job->rows = malloc(h * sizeof *job->rows);
    if (!job->bytes || !job->rows) {
        snprintf(job->msg, sizeof job->msg, "out of memory");
        return -1;
    }
    for (png_uint_32 y = 0; y < h; y++)
        job->rows[y] = job->bytes + y * rowbytes;
    png_read_image(png, job->rows);
    png_read_end(png, NULL);
    return png_to_linear(job, im, depth);
}

static int read_png(const char *path, struct image *im, char *err, size_t errlen)
{
    struct png_job *job = calloc(1, sizeof *job);
    unsigned char sig[8];
    if (!job) {
        snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    job->name = strcmp(path, "-") == 0 ? "<stdin>" : path;
    job->fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    im->px = NULL;
    if (!job->fp) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        job->fp = NULL;
        png_job_free(job, 1);
        return -1;
    }
    volatile int rc = -1;
    if (fread(sig, 1, 8, job->fp) != 8 && ferror(job->fp))
        snprintf(job->msg, sizeof job->msg, "read error: %s", strerror(errno));
    else if (feof(job->fp) || png_sig_cmp(sig, 0, 8))
        snprintf(job->msg, sizeof job->msg, "not a PNG file");
    else if (!(job->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, job, png_fail, png_quiet)) ||
             !(job->info = png_create_info_struct(job->png)))
        snprintf(job->msg, sizeof job->msg, "out of memory");
    else if (setjmp(png_jmpbuf(job->png)) == 0)
        rc = png_decode(job, im);
    if (rc) {
        if (job->png && feof(job->fp))   /* libpng says only "Read Error" */
            snprintf(err, errlen, "%s: truncated PNG (the file ends early)", job->name);
        else
            snprintf(err, errlen, "%s: %s", job->name, job->msg[0] ? job->msg : "cannot read PNG");
        image_free(im);
    }
    png_job_free(job, 1);
    return rc;
}

/* Linear floats to 8-bit: colour clamped and sRGB-encoded, alpha clamped. */
static void png_encode_rows(const struct image *im, unsigned char *bytes)
{
    size_t n = (size_t)im->w * im->h * im->c;
    for (size_t i = 0; i < n; i++) {
        double v = im->px[i];
        v = v > 0 ? (v < 1 ? v : 1) : 0;   /* NaN goes to 0 too */
        if (!(im->c == 4 && i % 4 == 3))
            v = srgb_encode(v);
        bytes[i] = (unsigned char)lrint(v * 255);
    }
}

static int png_encode(struct png_job *job, const struct image *im)
{
    static const int types[5] = {0, PNG_COLOR_TYPE_GRAY, 0, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGBA};
    size_t rowbytes = (size_t)im->w * im->c;
    job->bytes = malloc(rowbytes * im->h);
    job->rows = malloc((size_t)im->h * sizeof *job->rows);
    if (!job->bytes || !job->rows) {
        snprintf(job->msg, sizeof job->msg, "out of memory");
        return -1;
    }
    png_encode_rows(im, job->bytes);
    for (int y = 0; y < im->h; y++)
        job->rows[y] = job->bytes + y * rowbytes;
    png_init_io(job->png, job->fp);
    png_set_IHDR(job->png, job->info, im->w, im->h, 8, types[im->c], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(job->png, job->info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(job->png, job->info);
    png_write_image(job->png, job->rows);
    png_write_end(job->png, NULL);
    return 0;
}

static int write_png(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen)
{
    struct png_job *job = calloc(1, sizeof *job);
    volatile int rc = -1;
    if (!job) {
        snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    job->fp = fp;
    if (!(job->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job, png_fail, png_quiet)) ||
        !(job->info = png_create_info_struct(job->png)))
        snprintf(job->msg, sizeof job->msg, "out of memory");
    else if (setjmp(png_jmpbuf(job->png)) == 0)
        rc = png_encode(job, im);
    if (ferror(fp)) {   /* the system's reason: libpng says only "Write Error" */
        snprintf(job->msg, sizeof job->msg, "write error: %s", strerror(errno));
        rc = -1;
    }
    if (rc)
        snprintf(err, errlen, "%s: %s", path, job->msg[0] ? job->msg : "cannot write PNG");
    png_job_free(job, 0);
    return rc;
}

/* ---- dispatch ---- */

int image_read(const char *path, struct image *im, char *err, size_t errlen)
{
    if (!*path) {
        snprintf(err, errlen, "an empty file name");
        return -1;
    }
    if (strcmp(path, "-") == 0) {
        /* Standard input has no name to tell the format: its first byte
         * does (PNG's signature starts 0x89, EXR's magic 20000630 is
         * 76 2f 31 01 little-endian); one byte of push-back is all C
         * guarantees, and all this needs. */
        int b = getc(stdin);
        if (b == EOF) {
            snprintf(err, errlen, "<stdin>: %s", ferror(stdin) ? strerror(errno) : "no image (empty input)");
            return -1;
        }
        ungetc(b, stdin);
        if (b == 0x76)
            return read_exr(path, im, err, errlen);
        if (b == 0x89)
            return read_png(path, im, err, errlen);
        snprintf(err, errlen, "<stdin>: not an EXR or PNG image");
        return -1;
    }
    if (is_exr(path))
        return read_exr(path, im, err, errlen);
    if (is_png(path))
        return read_png(path, im, err, errlen);
    snprintf(err, errlen, "'%s': not an image name (.exr or .png)", path);
    return -1;
}

int image_write(FILE *fp, const char *path, const struct image *im, char *err, size_t errlen)
{
    if (!im->px || im->w < 1 || im->h < 1 || (im->c != 1 && im->c != 3 && im->c != 4)) {
        snprintf(err, errlen, "%s: cannot write an image of %d channels", path, im->c);
        return -1;
    }
    int to_stdout = strcmp(path, "-") == 0;   /* EXR, the binary interchange */
    if (to_stdout || is_exr(path)) {
        /* FLOAT channels: a value beyond the float range would be inf */
        for (size_t i = 0; i < (size_t)im->w * im->h * im->c; i++)
            if (!isfinite(im->px[i])) {
                snprintf(err, errlen, "%s: pixel %zu is not finite (a value beyond the float range)",
                         to_stdout ? "<stdout>" : path, i / (size_t)im->c);
                return -1;
            }
        return write_exr(fp, to_stdout ? "<stdout>" : path, im, err, errlen);
    }
    if (is_png(path))
        return write_png(fp, path, im, err, errlen);
    snprintf(err, errlen, "%s: not an image name (.exr or .png)", path);
    return -1;
}
