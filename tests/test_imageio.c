/* Image I/O: EXR and PNG round trips, the sRGB curve against its closed form,
 * files written here independently (tiled, half, other compressions, 16-bit
 * and palette PNG), and damaged files refused with one line. */
#include "check.h"
#include "imageio/imageio.h"

#include <math.h>
#include <openexr.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void *memmem(const void *, size_t, const void *, size_t);   /* GNU, not POSIX */

static char path[600];
static char err[512];

static const char *tmp(const char *name)
{
    snprintf(path, sizeof path, "%s/%s", make_tmpdir(), name);
    return path;
}

/* Independent sRGB (IEC 61966-2-1), written here again on purpose. */
static double ref_encode(double v)
{
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

static double ref_decode(double e)
{
    return e <= 0.04045 ? e / 12.92 : pow((e + 0.055) / 1.055, 2.4);
}

/* err is one line naming the file. */
static void assert_err_names(const char *file)
{
    assert_non_null(strstr(err, file));
    assert_null(strchr(err, '\n'));
}

static void fill(struct image *im, int w, int h, int c, unsigned seed, double lo, double hi)
{
    assert_int_equal(image_alloc(im, w, h, c), 0);
    srand(seed);
    for (size_t i = 0; i < (size_t)w * h * c; i++)
        im->px[i] = (float)(lo + (hi - lo) * rand() / (double)RAND_MAX);
}

static void write_to(const char *file, const struct image *im)
{
    FILE *fp = fopen(file, "wb");
    assert_non_null(fp);
    if (image_write(fp, file, im, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(fclose(fp), 0);
}

static void exr_round_trip_is_exact(void **state)
{
    (void)state;
    static const int cs[] = {1, 3, 4};
    for (int k = 0; k < 3; k++) {
        struct image im, back;
        fill(&im, 37, 21, cs[k], 7u + k, -1e3, 1e3);
        im.px[0] = 1e-40f;   /* a float subnormal survives too */
        write_to(tmp("rt.exr"), &im);
        if (image_read(path, &back, err, sizeof err))
            fail_msg("%s", err);
        assert_int_equal(back.w, 37);
        assert_int_equal(back.h, 21);
        assert_int_equal(back.c, cs[k]);
        assert_memory_equal(back.px, im.px, sizeof(float) * 37 * 21 * cs[k]);
        image_free(&im);
        image_free(&back);
    }
}

/* Through a pipe (not seekable): the writer assembles the file in memory. */
static void exr_to_a_pipe(void **state)
{
    (void)state;
    struct image im, back;
    fill(&im, 64, 40, 3, 3u, 0, 1);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "cat > '%s'", tmp("pipe.exr"));
    FILE *fp = popen(cmd, "w");
    assert_non_null(fp);
    if (image_write(fp, path, &im, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(pclose(fp), 0);
    if (image_read(path, &back, err, sizeof err))
        fail_msg("%s", err);
    assert_memory_equal(back.px, im.px, sizeof(float) * 64 * 40 * 3);
    image_free(&im);
    image_free(&back);
}

static void png_round_trip_follows_srgb(void **state)
{
    (void)state;
    static const int cs[] = {1, 3, 4};
    for (int k = 0; k < 3; k++) {
        struct image im, back;
        fill(&im, 29, 17, cs[k], 11u + k, -0.2, 1.2);   /* some values clamp */
        write_to(tmp("rt.png"), &im);
        if (image_read(path, &back, err, sizeof err))
            fail_msg("%s", err);
        assert_int_equal(back.c, cs[k]);
        for (size_t i = 0; i < (size_t)29 * 17 * cs[k]; i++) {
            double v = fmin(fmax(im.px[i], 0), 1);
            int alpha = cs[k] == 4 && i % 4 == 3;
            double code = round((alpha ? v : ref_encode(v)) * 255);
            double want = alpha ? code / 255 : ref_decode(code / 255);
            assert_close(back.px[i], want, 1e-6);
            /* and within half a code of the value in the encoded space */
            double e = alpha ? back.px[i] : ref_encode(back.px[i]);
            assert_close(e, alpha ? v : ref_encode(v), 0.5 / 255 + 1e-6);
        }
        image_free(&im);
        image_free(&back);
    }
}

/* A PNG written here with libpng: 16-bit gray, or 8-bit palette. */
static void write_png_raw(const char *file, int w, int h, int depth, int type,
                          const unsigned char *bytes, int rowbytes)
{
    FILE *fp = fopen(file, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    assert_true(fp && png && info);
    if (setjmp(png_jmpbuf(png)))
        fail_msg("libpng failed writing the test file");
    png_init_io(png, fp);
    png_set_IHDR(png, info, w, h, depth, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (type == PNG_COLOR_TYPE_PALETTE) {
        png_color pal[4] = {{0, 0, 0}, {255, 0, 0}, {0, 128, 0}, {10, 20, 30}};
        png_set_PLTE(png, info, pal, 4);
    }
    png_write_info(png, info);
    for (int y = 0; y < h; y++)
        png_write_row(png, bytes + (size_t)y * rowbytes);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(fp);
}

static void png_16bit_gray_decodes(void **state)
{
    (void)state;
    unsigned char b[2 * 8 * 2];
    unsigned codes[16];
    for (int i = 0; i < 16; i++) {
        codes[i] = (unsigned)(i * 4369u);  /* 0 .. 65535 */
        b[2 * i] = (unsigned char)(codes[i] >> 8);
        b[2 * i + 1] = (unsigned char)codes[i];
    }
    write_png_raw(tmp("g16.png"), 8, 2, 16, PNG_COLOR_TYPE_GRAY, b, 16);
    struct image im;
    if (image_read(path, &im, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(im.c, 1);
    for (int i = 0; i < 16; i++)
        assert_close(im.px[i], ref_decode(codes[i] / 65535.0), 1e-6);
    image_free(&im);
}

static void png_palette_expands_to_rgb(void **state)
{
    (void)state;
    unsigned char idx[4] = {0, 1, 2, 3};
    write_png_raw(tmp("pal.png"), 4, 1, 8, PNG_COLOR_TYPE_PALETTE, idx, 4);
    struct image im;
    if (image_read(path, &im, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(im.c, 3);
    assert_close(im.px[3], 1.0, 1e-6);             /* red */
    assert_close(im.px[4], 0.0, 1e-6);
    assert_close(im.px[7], ref_decode(128 / 255.0), 1e-6);
    assert_close(im.px[11], ref_decode(30 / 255.0), 1e-6);
    image_free(&im);
}

/* Standard CRC-32 (ISO 3309), bitwise, for patching a PNG chunk. */
static unsigned long crc32_ref(const unsigned char *p, size_t n)
{
    unsigned long c = 0xffffffffUL;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xedb88320UL & (0UL - (c & 1)));
    }
    return c ^ 0xffffffffUL;
}

static void put_be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);  p[3] = (unsigned char)v;
}

static void png_that_lies_about_its_size_is_refused(void **state)
{
    (void)state;
    struct image im;
    fill(&im, 4, 4, 3, 5u, 0, 1);
    write_to(tmp("lie.png"), &im);
    image_free(&im);
    size_t len;
    unsigned char *png = (unsigned char *)slurp(path, &len);
    assert_non_null(png);
    /* IHDR data at 16..28, its CRC at 29..32: claim 60000 x 60000 */
    put_be32(png + 16, 60000);
    put_be32(png + 20, 60000);
    put_be32(png + 29, crc32_ref(png + 12, 17));
    FILE *fp = fopen(path, "wb");
    fwrite(png, 1, len, fp);
    fclose(fp);
    free(png);
    assert_int_equal(image_read(path, &im, err, sizeof err), -1);
    assert_err_names("lie.png");
    assert_null(im.px);
}

static void truncate_file(const char *file, double frac)
{
    size_t len;
    char *d = slurp(file, &len);
    assert_non_null(d);
    FILE *fp = fopen(file, "wb");
    fwrite(d, 1, (size_t)(len * frac), fp);
    fclose(fp);
    free(d);
}

static void truncated_and_garbage_files_are_refused(void **state)
{
    (void)state;
    static const char *names[] = {"t.png", "t.exr"};
    static const double fracs[] = {0.1, 0.5, 0.9, 0.99};
    for (int n = 0; n < 2; n++)
        for (int f = 0; f < 4; f++) {
            struct image im;
            fill(&im, 50, 40, 3, 9u, 0, 1);
            write_to(tmp(names[n]), &im);
            image_free(&im);
            truncate_file(path, fracs[f]);
            if (image_read(path, &im, err, sizeof err) != -1)
                fail_msg("%s cut to %g was read", names[n], fracs[f]);
            assert_err_names(names[n]);
        }
    static const char *junk[] = {"j.png", "j.exr"};
    for (int n = 0; n < 2; n++) {
        FILE *fp = fopen(tmp(junk[n]), "wb");
        fputs("this is not an image at all\n", fp);
        fclose(fp);
        struct image im;
        assert_int_equal(image_read(path, &im, err, sizeof err), -1);
        assert_err_names(junk[n]);
        fp = fopen(path, "wb");   /* and an empty file */
        fclose(fp);
        assert_int_equal(image_read(path, &im, err, sizeof err), -1);
        assert_err_names(junk[n]);
    }
    struct image im;
    assert_int_equal(image_read(tmp("missing.exr"), &im, err, sizeof err), -1);
    assert_err_names("missing.exr");
}

/* An EXR written here with OpenEXRCore: one channel Y of the given pixel
 * type, tiled or scanline, in the given compression, values v(i) = i / 8. */
static void write_test_exr(const char *file, exr_storage_t storage, exr_compression_t comp,
                           exr_pixel_type_t type, int w, int h)
{
    exr_context_t ctx;
    int part;
    float *px = malloc(sizeof *px * w * h);
    for (int i = 0; i < w * h; i++)
        px[i] = (float)(i % 64) / 8;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    assert_int_equal(exr_start_write(&ctx, file, EXR_WRITE_FILE_DIRECTLY, &init), 0);
    assert_int_equal(exr_add_part(ctx, "p", storage, &part), 0);
    assert_int_equal(exr_initialize_required_attr_simple(ctx, part, w, h, comp), 0);
    if (storage == EXR_STORAGE_TILED)
        assert_int_equal(exr_set_tile_descriptor(ctx, part, 16, 16, EXR_TILE_ONE_LEVEL,
                                                 EXR_TILE_ROUND_DOWN), 0);
    assert_int_equal(exr_add_channel(ctx, part, "Y", type, EXR_PERCEPTUALLY_LINEAR, 1, 1), 0);
    assert_int_equal(exr_write_header(ctx), 0);
    int32_t lines = 16;
    if (storage == EXR_STORAGE_SCANLINE)
        exr_get_scanlines_per_chunk(ctx, part, &lines);
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    for (int y = 0, first = 1; y < h; y += lines)
        for (int tx = 0; tx < (storage == EXR_STORAGE_TILED ? (w + 15) / 16 : 1); tx++) {
            exr_chunk_info_t ci;
            if (storage == EXR_STORAGE_TILED)
                assert_int_equal(exr_write_tile_chunk_info(ctx, part, tx, y / 16, 0, 0, &ci), 0);
            else
                assert_int_equal(exr_write_scanline_chunk_info(ctx, part, y, &ci), 0);
            assert_int_equal(first ? exr_encoding_initialize(ctx, part, &ci, &enc)
                                   : exr_encoding_update(ctx, part, &ci, &enc), 0);
            enc.channels[0].encode_from_ptr = (const uint8_t *)(px + (size_t)y * w + tx * 16);
            enc.channels[0].user_pixel_stride = 4;
            enc.channels[0].user_line_stride = 4 * w;
            enc.channels[0].user_data_type = EXR_PIXEL_FLOAT;
            enc.channels[0].user_bytes_per_element = 4;
            if (first)
                assert_int_equal(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
            first = 0;
            assert_int_equal(exr_encoding_run(ctx, part, &enc), 0);
        }
    exr_encoding_destroy(ctx, &enc);
    assert_int_equal(exr_finish(&ctx), 0);
    free(px);
}

/* OpenEXRCore's messages quote the file (a channel named "\n" with x
 * subsampling 3, found by fuzzing): the error must still be one line. */
static void exr_message_quoting_the_file_stays_one_line(void **state)
{
    (void)state;
    struct image im;
    fill(&im, 40, 30, 1, 1u, 0, 1);
    write_to(tmp("nl.exr"), &im);
    image_free(&im);
    size_t len;
    unsigned char *d = (unsigned char *)slurp(path, &len);
    unsigned char *at = memmem(d, len, "chlist", 7);
    assert_non_null(at);
    unsigned char *name = at + 7 + 4;   /* after the type and the size */
    assert_int_equal(name[0], 'Y');
    name[0] = '\n';
    name[2 + 4 + 4] = 3;                 /* x sampling, little-endian int32 */
    FILE *fp = fopen(path, "wb");
    fwrite(d, 1, len, fp);
    fclose(fp);
    free(d);
    assert_int_equal(image_read(path, &im, err, sizeof err), -1);
    assert_err_names("nl.exr");
}

static void tiled_exr_is_refused(void **state)
{
    (void)state;
    write_test_exr(tmp("tiled.exr"), EXR_STORAGE_TILED, EXR_COMPRESSION_NONE, EXR_PIXEL_FLOAT, 32, 32);
    struct image im;
    assert_int_equal(image_read(path, &im, err, sizeof err), -1);
    assert_err_names("tiled.exr");
    assert_non_null(strstr(err, "tiled"));
}

/* Two scanline parts of 8 x 8 Y pixels, written here with OpenEXRCore. */
static void write_two_part_exr(const char *file)
{
    exr_context_t ctx;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    float px[64] = {0};
    assert_int_equal(exr_start_write(&ctx, file, EXR_WRITE_FILE_DIRECTLY, &init), 0);
    for (int k = 0; k < 2; k++) {
        int part;
        assert_int_equal(exr_add_part(ctx, k ? "b" : "a", EXR_STORAGE_SCANLINE, &part), 0);
        assert_int_equal(exr_initialize_required_attr_simple(ctx, part, 8, 8, EXR_COMPRESSION_NONE), 0);
        assert_int_equal(exr_add_channel(ctx, part, "Y", EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LINEAR, 1, 1), 0);
    }
    assert_int_equal(exr_write_header(ctx), 0);
    for (int part = 0; part < 2; part++) {
        exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
        for (int y = 0; y < 8; y++) {
            exr_chunk_info_t ci;
            assert_int_equal(exr_write_scanline_chunk_info(ctx, part, y, &ci), 0);
            assert_int_equal(y ? exr_encoding_update(ctx, part, &ci, &enc)
                               : exr_encoding_initialize(ctx, part, &ci, &enc), 0);
            enc.channels[0].encode_from_ptr = (const uint8_t *)(px + 8 * y);
            enc.channels[0].user_pixel_stride = 4;
            enc.channels[0].user_line_stride = 32;
            enc.channels[0].user_data_type = EXR_PIXEL_FLOAT;
            enc.channels[0].user_bytes_per_element = 4;
            if (y == 0)
                assert_int_equal(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
            assert_int_equal(exr_encoding_run(ctx, part, &enc), 0);
        }
        exr_encoding_destroy(ctx, &enc);
    }
    assert_int_equal(exr_finish(&ctx), 0);
}

static void multipart_exr_is_refused(void **state)
{
    (void)state;
    write_two_part_exr(tmp("multi.exr"));
    struct image im;
    assert_int_equal(image_read(path, &im, err, sizeof err), -1);
    assert_err_names("multi.exr");
    assert_non_null(strstr(err, "multi-part"));
}

/* Half and float channels, every lossless compression: values k / 8 (exact
 * in half) come back exactly. */
static void scanline_exr_any_compression_reads(void **state)
{
    (void)state;
    static const exr_compression_t comps[] = {EXR_COMPRESSION_NONE, EXR_COMPRESSION_RLE,
        EXR_COMPRESSION_ZIPS, EXR_COMPRESSION_ZIP, EXR_COMPRESSION_PIZ};
    static const exr_pixel_type_t types[] = {EXR_PIXEL_HALF, EXR_PIXEL_FLOAT};
    for (int c = 0; c < 5; c++)
        for (int t = 0; t < 2; t++) {
            write_test_exr(tmp("any.exr"), EXR_STORAGE_SCANLINE, comps[c], types[t], 45, 37);
            struct image im;
            if (image_read(path, &im, err, sizeof err))
                fail_msg("compression %d type %d: %s", comps[c], types[t], err);
            assert_int_equal(im.c, 1);
            assert_int_equal(im.w, 45);
            assert_int_equal(im.h, 37);
            for (int i = 0; i < 45 * 37; i++)
                assert_double_eq(im.px[i], (i % 64) / 8.0);
            image_free(&im);
        }
}

static void absurd_sizes_are_refused(void **state)
{
    (void)state;
    struct image im;
    assert_int_equal(image_alloc(&im, 0, 5, 1), -1);
    assert_int_equal(image_alloc(&im, 5, -1, 1), -1);
    assert_int_equal(image_alloc(&im, 5, 5, 5), -1);
    assert_int_equal(image_alloc(&im, 1 << 20, 1 << 20, 4), -1);   /* 2^42 floats */
    assert_int_equal(image_alloc(&im, 0x7fffffff, 0x7fffffff, 3), -1);
    assert_int_equal(image_alloc(&im, 3, 2, 4), 0);
    for (int i = 0; i < 24; i++)
        assert_true(im.px[i] == 0.0f);
    image_free(&im);
    assert_null(im.px);
    FILE *fp = fopen(tmp("c2.exr"), "wb");
    struct image two = {2, 2, 2, (float[8]){0}};
    assert_int_equal(image_write(fp, path, &two, err, sizeof err), -1);
    fclose(fp);
    assert_int_equal(image_write(stdout, "x.tiff", &two, err, sizeof err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exr_round_trip_is_exact),
        cmocka_unit_test(exr_to_a_pipe),
        cmocka_unit_test(png_round_trip_follows_srgb),
        cmocka_unit_test(png_16bit_gray_decodes),
        cmocka_unit_test(png_palette_expands_to_rgb),
        cmocka_unit_test(png_that_lies_about_its_size_is_refused),
        cmocka_unit_test(truncated_and_garbage_files_are_refused),
        cmocka_unit_test(exr_message_quoting_the_file_stays_one_line),
        cmocka_unit_test(tiled_exr_is_refused),
        cmocka_unit_test(multipart_exr_is_refused),
        cmocka_unit_test(scanline_exr_any_compression_reads),
        cmocka_unit_test(absurd_sizes_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
