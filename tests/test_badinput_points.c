/* The bad-input matrix for point-set inputs, end to end: every reader of
 * discrep, recon and spectrum (text, .f64, UTK .bin, .exr) against empty,
 * ragged, non-finite, out-of-range, overflowing, hex, 10^6-character, binary
 * garbage, truncated, tiled, wrong-channel and lying files.  Each refusal is
 * one line naming the file (and, for text, the line), exit 1, no output
 * left (tests/support/badinput.c).  sampgen reads no file: its numeric
 * options get the same values. */
#include "check.h"
#include "badinput.h"

#include <openexr.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exr/exrio.h"

enum { DISCREP, RECON, SPECTRUM, TOOLS };

/* The command of each tool on the point file F, with its outputs named out.*. */
static const char *command(int tool, const char *file)
{
    static char cmd[4096];
    const char *d = bi_dir();
    if (tool == DISCREP)
        snprintf(cmd, sizeof cmd, "discrep '%s'", file);
    else if (tool == RECON)
        snprintf(cmd, sizeof cmd, "recon -r 8x8 --stats -o '%s/out.png' '%s'", d, file);
    else
        snprintf(cmd, sizeof cmd, "spectrum -r 8 -o '%s/out.png' --radial '%s/out.txt' '%s'", d, d, file);
    return cmd;
}

/* Every tool refuses the file with status 1 and a line holding the file's
 * name and where (NULL: the name alone). */
static void all_refuse(const char *file, const char *where)
{
    for (int t = 0; t < TOOLS; t++)
        bi_fails(1, command(t, file), file, where ? where : "", (char *)NULL);
}

static void all_accept(const char *file)
{
    for (int t = 0; t < TOOLS; t++)
        bi_succeeds(command(t, file));
}

static void text_empty_and_ragged(void **state)
{
    (void)state;
    all_refuse(bi_write("empty.txt", "", 0), "no points");
    all_refuse(bi_write("blank.txt", "\n  \n\t\n", 0), "no points");
    all_refuse(bi_write("comments.txt", "# a comment\n#\n# another\n", 0), "no points");
    all_refuse(bi_write("ragged.txt", "0.1 0.2\n0.3 0.4\n0.5\n", 0), "ragged.txt:3:");
    all_refuse(bi_write("ragged2.txt", "0.1 0.2\n0.3 0.4 0.5\n", 0), "ragged2.txt:2:");
    all_refuse(bi_write("ragged3.txt", "# set 1\n0.1 0.2\n#\n0.3\n0.4 0.5\n", 0), "ragged3.txt:5:");
}

static void text_numbers(void **state)
{
    (void)state;
    all_refuse(bi_write("nan.txt", "0.1 0.2\n0.3 nan\n", 0), "nan.txt:2:");
    all_refuse(bi_write("nan2.txt", "0.1 0.2\n-NaN 0.3\n", 0), "nan2.txt:2:");
    all_refuse(bi_write("inf.txt", "0.1 0.2\n0.5 0.5\ninf 0.3\n", 0), "inf.txt:3:");
    all_refuse(bi_write("ninf.txt", "-Infinity 0.3\n", 0), "ninf.txt:1:");
    all_refuse(bi_write("huge.txt", "0.1 0.2\n0.3 1e400\n", 0), "huge.txt:2:");
    all_refuse(bi_write("nhuge.txt", "0.1 -1e400\n", 0), "nhuge.txt:1:");
    all_refuse(bi_write("hex.txt", "0.1 0.2\n0x1p-2 0.3\n", 0), "hex.txt:2:");
    all_refuse(bi_write("word.txt", "0.1 0.2\n0.3 zero\n", 0), "word.txt:2:");
    all_refuse(bi_write("comma.txt", "0.1,0.2\n", 0), "comma.txt:1:");
    /* 1e-400 is below the smallest double: its correct rounding is 0, in range */
    all_accept(bi_write("tiny.txt", "0.1 1e-400\n0.5 0.25\n-1e-400 0.75\n", 0));
}

/* Outside [0,1]: discrep, recon and spectrum refuse it (spectrum --wrap
 * takes it modulo 1: the COMMON OPTIONS of the man pages). */
static void text_out_of_range(void **state)
{
    (void)state;
    const char *f = bi_write("oor.txt", "0.1 0.2\n0.3 1.5\n", 0);
    bi_fails(1, command(DISCREP, f), "oor.txt:2:", (char *)NULL);
    bi_fails(1, command(RECON, f), "oor.txt:2:", (char *)NULL);
    bi_fails(1, command(SPECTRUM, f), "oor.txt:2:", "[0, 1)", (char *)NULL);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "spectrum -r 8 --wrap '%s'", f);
    bi_succeeds(cmd);
    const char *g = bi_write("neg.txt", "0.1 0.2\n-0.3 0.5\n", 0);
    bi_fails(1, command(DISCREP, g), "neg.txt:2:", (char *)NULL);
    bi_fails(1, command(RECON, g), "neg.txt:2:", (char *)NULL);
    bi_fails(1, command(SPECTRUM, g), "neg.txt:2:", (char *)NULL);
    /* 1 itself: in discrep's closed [0,1], outside recon's image plane [0,1) */
    const char *h = bi_write("one.txt", "0.1 0.2\n1 0.5\n", 0);
    bi_succeeds(command(DISCREP, h));
    bi_fails(1, command(RECON, h), "one.txt:2:", (char *)NULL);
    bi_fails(1, command(SPECTRUM, h), "one.txt:2:", (char *)NULL);
}

/* recon --values: positions x y in [0,1), checked at their line; the
 * values after them are free. */
static void recon_values(void **state)
{
    (void)state;
    char cmd[4096];
    const char *f = bi_write("vals.txt", "0.1 0.2 5\n0.5 0.5 -3.25\n", 0);
    snprintf(cmd, sizeof cmd, "recon -r 8x8 --values -o '%s' '%s'", bi_path("out.exr"), f);
    bi_succeeds(cmd);
    f = bi_write("vals2.txt", "0.1 0.2 5\n0.5 1.5 0.25\n", 0);
    snprintf(cmd, sizeof cmd, "recon -r 8x8 --values -o '%s' '%s'", bi_path("out.exr"), f);
    bi_fails(1, cmd, "vals2.txt:2:", "outside", (char *)NULL);
    f = bi_write("vals3.txt", "0.1 0.2 5\n0.5 0.5 nan\n", 0);
    snprintf(cmd, sizeof cmd, "recon -r 8x8 --values -o '%s' '%s'", bi_path("out.exr"), f);
    bi_fails(1, cmd, "vals3.txt:2:", (char *)NULL);
    f = bi_write("vals4.txt", "0.1 0.2 5\n0.5 0.5\n", 0);
    snprintf(cmd, sizeof cmd, "recon -r 8x8 --values -o '%s' '%s'", bi_path("out.exr"), f);
    bi_fails(1, cmd, "vals4.txt:2:", (char *)NULL);
}

/* A line of 10^6 characters: a number of a million digits is read; a
 * million-character word or a million-character row of coordinates is one
 * short line naming the line. */
static void text_long_lines(void **state)
{
    (void)state;
    size_t n = 1000000;
    char *buf = malloc(n + 64);
    assert_non_null(buf);
    strcpy(buf, "0.5 0.5\n0.");
    memset(buf + 10, '3', n);
    strcpy(buf + 10 + n, " 0.25\n");
    all_accept(bi_write("longnum.txt", buf, 0));
    strcpy(buf, "0.5 0.5\n");
    memset(buf + 8, 'a', n);
    strcpy(buf + 8 + n, "\n");
    all_refuse(bi_write("longword.txt", buf, 0), "longword.txt:2:");
    size_t len;
    char *e = slurp(bi_err(), &len);
    assert_true(len < 300);   /* the token is quoted in part, not whole */
    free(e);
    strcpy(buf, "0.5 0.5\n");
    for (size_t i = 8; i + 4 < n; i += 4)
        memcpy(buf + i, "0.5 ", 4);
    strcpy(buf + n - 4, "0.5\n");
    all_refuse(bi_write("longrow.txt", buf, 0), "longrow.txt:2:");
    free(buf);
}

/* Bytes from a fixed xorshift: the same garbage every run. */
static void garbage(unsigned char *p, size_t n, uint64_t seed, int no_nul)
{
    for (size_t i = 0; i < n; i++) {
        seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17;
        p[i] = (unsigned char)(seed >> 32);
        if (no_nul && p[i] == 0)
            p[i] = 0xff;
    }
}

static void binary_garbage(void **state)
{
    (void)state;
    unsigned char buf[8192];
    garbage(buf, sizeof buf, 0x9e3779b97f4a7c15ULL, 0);
    static const char *const names[] = {"garbage.txt", "garbage.bin", "garbage.exr"};
    for (int k = 0; k < 3; k++)
        all_refuse(bi_write(names[k], buf, sizeof buf), NULL);
    /* as .f64 (2-D, its sidecar says), the bytes are 1024 finite doubles:
     * out of range for all three */
    const char *f = bi_write("garbage.f64", buf, sizeof buf);
    bi_write("garbage.f64.dims", "2\n", 0);
    bi_fails(1, command(DISCREP, f), "garbage.f64", "outside", (char *)NULL);
    bi_fails(1, command(RECON, f), "garbage.f64", "outside", (char *)NULL);
    bi_fails(1, command(SPECTRUM, f), "garbage.f64", "outside", (char *)NULL);
    garbage(buf, sizeof buf, 12345, 1);   /* no NUL byte: the tokens themselves are refused */
    all_refuse(bi_write("garbage2.txt", buf, sizeof buf), "garbage2.txt:1:");
    memcpy(buf, "0.5 0.5\n0.25 0.75\n", 18);
    buf[18] = 0;
    all_refuse(bi_write("nul.txt", buf, 40), "nul.txt:3:");
}

static void nonexistent_and_unreadable(void **state)
{
    (void)state;
    all_refuse(bi_path("none.txt"), "No such file");
    all_refuse(bi_path("none.exr"), "No such file");
    all_refuse(bi_path("none.bin"), "No such file");
    all_refuse(bi_path("none.f64"), "No such file");
    assert_int_equal(run_tool(NULL, NULL, "mkdir -p '%s' '%s'", bi_path("dir.txt"), bi_path("dir.exr")), 0);
    all_refuse(bi_path("dir.txt"), "Is a directory");
    all_refuse(bi_path("dir.exr"), "Is a directory");
    for (int t = 0; t < TOOLS; t++)
        bi_fails(1, command(t, ""), "an empty file name", (char *)NULL);
    /* stdin: an empty stream, then garbage */
    for (int t = 0; t < TOOLS; t++) {
        char cmd[4200];
        snprintf(cmd, sizeof cmd, "%s </dev/null", command(t, "-"));
        bi_fails(1, cmd, "<stdin>", "no points", (char *)NULL);
        snprintf(cmd, sizeof cmd, "printf '0.5 0.5\\n0.5\\n' | %s", command(t, "-"));
        bi_fails(1, cmd, "<stdin>:2:", (char *)NULL);
    }
}

static void le32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> 8 * i);
}

/* UTK .bin: a short header, an unknown type, a header claiming 2^32 - 1
 * points (the absurd N) in a small file, and non-finite values. */
static void utk_bin(void **state)
{
    (void)state;
    unsigned char b[20 + 4 * 16];
    memset(b, 0, sizeof b);
    le32(b, 0x214B5455u);
    b[4] = 5;   /* float64 */
    le32(b + 8, 1);
    le32(b + 12, 4);
    le32(b + 16, 2);
    double v[8] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
    memcpy(b + 20, v, sizeof v);   /* this machine is little-endian, as the format */
    all_accept(bi_write("good.bin", b, 20 + sizeof v));
    all_refuse(bi_write("short.bin", b, 10), "short.bin");
    all_refuse(bi_write("cut.bin", b, 20 + sizeof v - 3), "header claims");
    le32(b + 12, 0xffffffffu);
    all_refuse(bi_write("claims.bin", b, 20 + sizeof v), "header claims 1 sets of 4294967295 points");
    le32(b + 8, 0xffffffffu);
    le32(b + 16, 0xffffffffu);
    all_refuse(bi_write("claims2.bin", b, 20 + sizeof v), "header claims");
    le32(b + 8, 1);
    le32(b + 12, 4);
    le32(b + 16, 2);
    b[4] = 9;
    all_refuse(bi_write("type.bin", b, 20 + sizeof v), "unknown data type");
    b[4] = 5;
    v[5] = 0.0 / 0.0;
    memcpy(b + 20, v, sizeof v);
    all_refuse(bi_write("nan.bin", b, 20 + sizeof v), "not finite");
    v[5] = 1e300 * 1e300;
    memcpy(b + 20, v, sizeof v);
    all_refuse(bi_write("inf.bin", b, 20 + sizeof v), "not finite");
}

static void raw_f64(void **state)
{
    (void)state;
    double v[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    /* 2-D by the name (no sidecar and no .dD: an error, test_badinput_links) */
    all_accept(bi_write("good.d2.f64", v, sizeof v));
    all_refuse(bi_write("empty.d2.f64", "", 0), "no points");
    all_refuse(bi_write("odd.d2.f64", v, 40), "not a whole number of points");
    all_refuse(bi_write("nodim.f64", v, sizeof v), "no dimension");
    v[3] = -1.0 / 0.0;
    all_refuse(bi_write("inf.d2.f64", v, sizeof v), "not finite");
    v[3] = 0.4;
    bi_write("sc.f64", v, sizeof v);
    bi_write("sc.f64.dims", "two\n", 0);
    all_refuse(bi_path("sc.f64"), "sc.f64.dims");
    bi_write("sc.f64.dims", "4\n", 0);
    all_refuse(bi_path("sc.f64"), "not a whole number of points");
}

/* ---- EXR files made here with OpenEXRCore ---- */

/* An 8x2 tiled file (one 8x8 tile) with point channels x0 x1 and Y: a
 * valid OpenEXR file that the tools' scanline-only reader must refuse. */
static void write_tiled_exr(const char *path)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx;
    int part;
    assert_int_equal(exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init), 0);
    assert_int_equal(exr_add_part(ctx, "tiled", EXR_STORAGE_TILED, &part), 0);
    assert_int_equal(exr_initialize_required_attr_simple(ctx, part, 8, 2, EXR_COMPRESSION_NONE), 0);
    assert_int_equal(exr_set_tile_descriptor(ctx, part, 8, 8, EXR_TILE_ONE_LEVEL, EXR_TILE_ROUND_DOWN), 0);
    static const char *const names[] = {"Y", "x0", "x1"};
    for (int c = 0; c < 3; c++)
        assert_int_equal(exr_add_channel(ctx, part, names[c], EXR_PIXEL_FLOAT,
                                         EXR_PERCEPTUALLY_LINEAR, 1, 1), 0);
    assert_int_equal(exr_write_header(ctx), 0);
    float px[16];
    for (int i = 0; i < 16; i++)
        px[i] = (float)i / 16;
    exr_chunk_info_t ci;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    assert_int_equal(exr_write_tile_chunk_info(ctx, part, 0, 0, 0, 0, &ci), 0);
    assert_int_equal(exr_encoding_initialize(ctx, part, &ci, &enc), 0);
    for (int c = 0; c < enc.channel_count; c++) {
        enc.channels[c].encode_from_ptr = (const uint8_t *)px;
        enc.channels[c].user_pixel_stride = sizeof(float);
        enc.channels[c].user_line_stride = 8 * sizeof(float);
        enc.channels[c].user_data_type = EXR_PIXEL_FLOAT;
        enc.channels[c].user_bytes_per_element = sizeof(float);
    }
    assert_int_equal(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
    assert_int_equal(exr_encoding_run(ctx, part, &enc), 0);
    exr_encoding_destroy(ctx, &enc);
    assert_int_equal(exr_finish(&ctx), 0);
}

/* A scanline file of w x h pixels with the named float channels. */
static const char *write_scanline_exr(const char *name, int w, int h, int nch,
                                      const char *const names[])
{
    const char *path = bi_path(name);
    float *px = calloc((size_t)w * h * nch, sizeof *px);
    assert_non_null(px);
    for (int i = 0; i < w * h * nch; i++)
        px[i] = (float)(i % 7) / 8;
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    char err[256];
    assert_int_equal(exrio_write(fp, path, w, h, nch, names, px, 1, err, sizeof err), 0);
    assert_int_equal(fclose(fp), 0);
    free(px);
    return path;
}

/* The first len bytes of a file, as another file. */
static const char *truncated_copy(const char *src, const char *name, long cut)
{
    size_t len;
    char *data = slurp(src, &len);
    assert_non_null(data);
    size_t keep = cut < 0 ? len - (size_t)-cut : (size_t)cut;
    const char *p = bi_write(name, data, keep ? keep : 1);
    free(data);
    return p;
}

/* The data window's max corner set to (wx, hy): a header that claims
 * more pixels than the file holds. */
static const char *lying_exr(const char *src, const char *name, int32_t wx, int32_t hy)
{
    size_t len;
    char *data = slurp(src, &len);
    assert_non_null(data);
    static const char key[] = "dataWindow\0box2i";
    char *at = NULL;
    for (size_t i = 0; i + sizeof key <= len && !at; i++)
        if (memcmp(data + i, key, sizeof key) == 0)
            at = data + i + sizeof key + 4;   /* past the attribute's size */
    assert_non_null(at);
    memcpy(at + 8, &wx, 4);
    memcpy(at + 12, &hy, 4);
    const char *p = bi_write(name, data, len);
    free(data);
    return p;
}

static void exr_point_sets(void **state)
{
    (void)state;
    static const char *const xy[] = {"x0", "x1"}, *const rg[] = {"R", "G"}, *const x1[] = {"x1", "x2"};
    char good[1024];
    snprintf(good, sizeof good, "%s", write_scanline_exr("good.exr", 16, 2, 2, xy));
    all_accept(good);
    write_tiled_exr(bi_path("tiled.exr"));
    all_refuse(bi_path("tiled.exr"), "tiled");
    all_refuse(write_scanline_exr("rg.exr", 4, 4, 2, rg), "no channels x0");
    all_refuse(write_scanline_exr("x1x2.exr", 4, 4, 2, x1), "no channels x0");
    all_refuse(truncated_copy(good, "head.exr", 40), "head.exr");
    all_refuse(truncated_copy(good, "tail.exr", -10), "tail.exr");
    all_refuse(lying_exr(good, "lies.exr", 99999, 99999), "lies.exr");
    all_refuse(lying_exr(good, "lies2.exr", 15, 0x7ffffff0), "lies2.exr");
}

/* Sets of other dimensions: discrep measures each set as it is; spectrum
 * averages them and names the file and the set that differs. */
static void sets_of_other_dimensions(void **state)
{
    (void)state;
    const char *a = bi_write("two.txt", "0.1 0.2\n0.3 0.4\n", 0);
    const char *b = bi_write("mixed.txt", "0.1 0.2\n0.3 0.4\n#\n0.1 0.2 0.3\n", 0);
    char cmd[4096];
    bi_succeeds(command(DISCREP, b));
    bi_fails(1, command(SPECTRUM, b), "mixed.txt: set 2 has 3 coordinates", (char *)NULL);
    snprintf(cmd, sizeof cmd, "spectrum '%s' '%s' '%s'", a, a, b);
    bi_fails(1, cmd, "mixed.txt: set 2 has 3", (char *)NULL);
    snprintf(cmd, sizeof cmd, "printf '0.5\n#\n0.5 0.5\n' | spectrum");
    bi_fails(1, cmd, "<stdin>: set 2 has 2", (char *)NULL);
}

/* sampgen reads no file: the same values as its options are usage errors,
 * and 1e-400 (a correct 0) is taken. */
static void sampgen_numeric_options(void **state)
{
    (void)state;
    char cmd[256];
    static const char *const bad[] = {"nan", "-nan", "inf", "-inf", "1e400", "0x1p-2", "0.5x", "", "1,5"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        snprintf(cmd, sizeof cmd, "sampgen -s jitter -n 4 --jitter '%s' -o '%s'", bad[k], bi_path("out.txt"));
        bi_fails(2, cmd, "--jitter", (char *)NULL);
        snprintf(cmd, sizeof cmd, "sampgen -s poisson -n 4 -r '%s'", bad[k]);
        bi_fails(2, cmd, "-r", (char *)NULL);
    }
    bi_fails(2, "sampgen -n 1e3", "-n", (char *)NULL);
    bi_fails(2, "sampgen -n 0x10", "-n", (char *)NULL);
    bi_fails(2, "sampgen -n 99999999999999999999999", "-n", (char *)NULL);
    bi_fails(2, "sampgen -n -1", "-n", (char *)NULL);
    bi_succeeds("sampgen -s jitter -n 4 --jitter 1e-400");
    bi_fails(2, "spectrum --fmax nan", "--fmax", (char *)NULL);
    bi_fails(2, "spectrum --fmax 1e400", "--fmax", (char *)NULL);
    bi_fails(2, "recon --sampler sobol --spp 1 --stats --adaptive inf", "--adaptive", (char *)NULL);
    bi_fails(2, "recon --sampler sobol --spp 1 --stats -f gaussian:sigma=nan", "sigma", (char *)NULL);
    bi_fails(2, "recon --sampler sobol --spp 1 --stats -r 0x10x8", "-r", (char *)NULL);
    /* a million-character option value and a control byte: still one line */
    /* (Linux takes at most 128 KiB in one argument: 10^5 characters) */
    bi_fails(2, "sampgen -s \"$(head -c 100000 /dev/zero | tr '\\0' q)\" -n 4", "-s", (char *)NULL);
    bi_fails(2, "sampgen -n \"$(head -c 100000 /dev/zero | tr '\\0' 7)\"", "-n", (char *)NULL);
    bi_fails(2, "sampgen -s \"$(printf 'so\\nbol')\"", "unknown sampler", (char *)NULL);
    bi_fails(1, "discrep \"$(printf 'a\\nb.txt')\"", "No such file", (char *)NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(text_empty_and_ragged),
        cmocka_unit_test(text_numbers),
        cmocka_unit_test(text_out_of_range),
        cmocka_unit_test(recon_values),
        cmocka_unit_test(text_long_lines),
        cmocka_unit_test(binary_garbage),
        cmocka_unit_test(nonexistent_and_unreadable),
        cmocka_unit_test(utk_bin),
        cmocka_unit_test(raw_f64),
        cmocka_unit_test(exr_point_sets),
        cmocka_unit_test(sets_of_other_dimensions),
        cmocka_unit_test(sampgen_numeric_options),
    };
    return cmocka_run_group_tests(tests, NULL, teardown_tmpdir);
}
