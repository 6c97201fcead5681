/* The bad-input matrix for image inputs, end to end: recon's image: scene
 * and --ref, spectrum --image, against missing, empty, garbage, truncated,
 * tiled, wrong-channel and lying EXR and PNG files (a PNG header claiming
 * 100000 x 100000 pixels, one whose data is short).  One line naming the
 * file, exit 1, no output left, and nothing allocated for what the file
 * only claims (checked under ulimit -v). */
#include "check.h"
#include "badinput.h"

#include <openexr.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exr/exrio.h"

enum { SCENE, REF, SPECTRUM, USES };

static const char *command(int use, const char *file)
{
    static char cmd[4096];
    const char *d = bi_dir();
    if (use == SCENE)
        snprintf(cmd, sizeof cmd, "recon -r 8x8 --sampler sobol --spp 1 --scene 'image:%s' -o '%s/out.png'",
                 file, d);
    else if (use == REF)
        snprintf(cmd, sizeof cmd, "recon -r 16x16 --sampler sobol --spp 1 --ref '%s' -o '%s/out.exr'", file, d);
    else
        snprintf(cmd, sizeof cmd, "spectrum --image '%s' -o '%s/out.png' --radial '%s/out.txt'", file, d, d);
    return cmd;
}

static void all_refuse(const char *file, const char *why)
{
    for (int u = 0; u < USES; u++)
        bi_fails(1, command(u, file), file, why ? why : "", (char *)NULL);
}

static char png[1024], exr[1024];

/* A 16x16 PNG and EXR that every use accepts, made by recon. */
static int setup(void **state)
{
    (void)state;
    snprintf(png, sizeof png, "%s", bi_path("src.png"));
    snprintf(exr, sizeof exr, "%s", bi_path("src.exr"));
    if (run_tool(NULL, NULL, "recon -r 16x16 --sampler sobol --spp 1 -o '%s' && "
                 "recon -r 16x16 --sampler sobol --spp 1 -o '%s'", png, exr) != 0)
        return -1;
    return 0;
}

static void sources_are_accepted(void **state)
{
    (void)state;
    for (int u = 0; u < USES; u++) {
        bi_succeeds(command(u, png));
        bi_succeeds(command(u, exr));
    }
}

static void missing_empty_garbage(void **state)
{
    (void)state;
    all_refuse("", "an empty file name");
    all_refuse(bi_path("none.png"), "No such file");
    all_refuse(bi_path("none.exr"), "No such file");
    all_refuse(bi_write("empty.png", "", 0), "not a PNG");
    all_refuse(bi_write("empty.exr", "", 0), "empty.exr");
    unsigned char junk[4096];
    uint64_t s = 88172645463325252ULL;
    for (size_t i = 0; i < sizeof junk; i++) {
        s ^= s << 13; s ^= s >> 7; s ^= s << 17;
        junk[i] = (unsigned char)(s >> 40);
    }
    all_refuse(bi_write("junk.png", junk, sizeof junk), "not a PNG");
    all_refuse(bi_write("junk.exr", junk, sizeof junk), "not a readable EXR");
    assert_int_equal(run_tool(NULL, NULL, "mkdir -p '%s' '%s'", bi_path("d.png"), bi_path("d.exr")), 0);
    all_refuse(bi_path("d.png"), "Is a directory");
    all_refuse(bi_path("d.exr"), "Is a directory");
}

static char *read_all(const char *path, size_t *len)
{
    char *d = slurp(path, len);
    assert_non_null(d);
    return d;
}

static const char *cut_copy(const char *src, const char *name, size_t keep)
{
    size_t len;
    char *d = read_all(src, &len);
    assert_true(keep < len);
    const char *p = bi_write(name, d, keep);
    free(d);
    return p;
}

static void be32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (24 - 8 * i));
}

/* The PNG with its IHDR claiming w x h, the chunk's CRC made right
 * (fix_crc) or left as it was. */
static const char *png_claiming(const char *name, uint32_t w, uint32_t h, int fix_crc)
{
    size_t len;
    unsigned char *d = (unsigned char *)read_all(png, &len);
    assert_memory_equal(d + 12, "IHDR", 4);
    be32(d + 16, w);
    be32(d + 20, h);
    if (fix_crc)
        be32(d + 29, (uint32_t)bi_crc32(d + 12, 17));
    const char *p = bi_write(name, d, len);
    free(d);
    return p;
}

static void png_lies_and_truncations(void **state)
{
    (void)state;
    size_t len;
    free(read_all(png, &len));
    all_refuse(cut_copy(png, "sig.png", 8), "sig.png");
    all_refuse(cut_copy(png, "half.png", len / 2), "truncated");
    all_refuse(cut_copy(png, "tail.png", len - 13), "tail.png");
    all_refuse(png_claiming("huge.png", 100000, 100000, 1), "100000 x 100000");
    all_refuse(png_claiming("wide.png", 2000000000u, 1, 1), "wide.png");
    all_refuse(png_claiming("zero.png", 0, 16, 1), "zero.png");
    all_refuse(png_claiming("crc.png", 20, 20, 0), "crc.png");
    /* within what the file could hold, but the data is short */
    all_refuse(png_claiming("short.png", 16, 2000, 1), "short.png");
    /* refused before anything is allocated for the claim */
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "ulimit -v 300000; %s", command(SPECTRUM, bi_path("huge.png")));
    if (!getenv("SAMPLING_SANITIZE"))   /* ASan reserves terabytes of address space */
        bi_fails(1, cmd, "huge.png", "100000 x 100000", (char *)NULL);
}

static const char *write_exr_channels(const char *name, int nch, const char *const names[])
{
    const char *path = bi_path(name);
    float px[4 * 16 * 16];
    for (int i = 0; i < 4 * 256; i++)
        px[i] = (float)(i % 5) / 5;
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    char err[256];
    assert_int_equal(exrio_write(fp, path, 16, 16, nch, names, px, 0, err, sizeof err), 0);
    assert_int_equal(fclose(fp), 0);
    return path;
}

/* A valid 16x16 tiled EXR (one tile) of one Y channel. */
static const char *write_tiled(const char *name)
{
    const char *path = bi_path(name);
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctx;
    int part;
    assert_int_equal(exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init), 0);
    assert_int_equal(exr_add_part(ctx, "tiled", EXR_STORAGE_TILED, &part), 0);
    assert_int_equal(exr_initialize_required_attr_simple(ctx, part, 16, 16, EXR_COMPRESSION_ZIP), 0);
    assert_int_equal(exr_set_tile_descriptor(ctx, part, 16, 16, EXR_TILE_ONE_LEVEL, EXR_TILE_ROUND_DOWN), 0);
    assert_int_equal(exr_add_channel(ctx, part, "Y", EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LINEAR, 1, 1), 0);
    assert_int_equal(exr_write_header(ctx), 0);
    float px[256];
    for (int i = 0; i < 256; i++)
        px[i] = (float)i / 256;
    exr_chunk_info_t ci;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    assert_int_equal(exr_write_tile_chunk_info(ctx, part, 0, 0, 0, 0, &ci), 0);
    assert_int_equal(exr_encoding_initialize(ctx, part, &ci, &enc), 0);
    enc.channels[0].encode_from_ptr = (const uint8_t *)px;
    enc.channels[0].user_pixel_stride = sizeof(float);
    enc.channels[0].user_line_stride = 16 * sizeof(float);
    enc.channels[0].user_data_type = EXR_PIXEL_FLOAT;
    enc.channels[0].user_bytes_per_element = sizeof(float);
    assert_int_equal(exr_encoding_choose_default_routines(ctx, part, &enc), 0);
    assert_int_equal(exr_encoding_run(ctx, part, &enc), 0);
    exr_encoding_destroy(ctx, &enc);
    assert_int_equal(exr_finish(&ctx), 0);
    return path;
}

/* The EXR with its data window's max corner moved: a header claiming
 * (wx+1) x (hy+1) pixels in a 16x16 file. */
static const char *exr_claiming(const char *name, int32_t wx, int32_t hy)
{
    size_t len;
    char *d = read_all(exr, &len);
    static const char key[] = "dataWindow\0box2i";
    char *at = NULL;
    for (size_t i = 0; i + sizeof key <= len && !at; i++)
        if (memcmp(d + i, key, sizeof key) == 0)
            at = d + i + sizeof key + 4;
    assert_non_null(at);
    memcpy(at + 8, &wx, 4);
    memcpy(at + 12, &hy, 4);
    const char *p = bi_write(name, d, len);
    free(d);
    return p;
}

static void exr_tiled_channels_lies(void **state)
{
    (void)state;
    size_t len;
    free(read_all(exr, &len));
    all_refuse(cut_copy(exr, "head.exr", 100), "head.exr");
    all_refuse(cut_copy(exr, "tail.exr", len - 20), "tail.exr");
    all_refuse(write_tiled("tiled.exr"), "tiled");
    static const char *const xy[] = {"x0", "x1"}, *const rg[] = {"R", "G"}, *const z[] = {"Z"};
    all_refuse(write_exr_channels("points.exr", 2, xy), "no Y or R, G, B");
    all_refuse(write_exr_channels("rg.exr", 2, rg), "no Y or R, G, B");
    all_refuse(write_exr_channels("z.exr", 1, z), "no Y or R, G, B");
    all_refuse(exr_claiming("lies.exr", 29999, 29999), "lies.exr");
    all_refuse(exr_claiming("lies2.exr", 15, 100000000), "lies2.exr");
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "ulimit -v 300000; %s", command(SPECTRUM, bi_path("lies.exr")));
    if (!getenv("SAMPLING_SANITIZE"))
        bi_fails(1, cmd, "lies.exr", "claims more pixels than the file can hold", (char *)NULL);
}

/* Not an image name at all. */
static void other_names(void **state)
{
    (void)state;
    const char *jpg = bi_write("pic.jpg", "\xff\xd8\xff", 3);
    all_refuse(jpg, "pic.jpg");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sources_are_accepted),
        cmocka_unit_test(missing_empty_garbage),
        cmocka_unit_test(png_lies_and_truncations),
        cmocka_unit_test(exr_tiled_channels_lies),
        cmocka_unit_test(other_names),
    };
    return cmocka_run_group_tests(tests, setup, teardown_tmpdir);
}
