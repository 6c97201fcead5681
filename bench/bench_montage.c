/* bench_montage OUT.png IN... : the images side by side (same height), with a
 * 4-pixel white gutter, for the benchmark's picture of reconstructions. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/cli.h"
#include "imageio/imageio.h"

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    if (argc < 3)
        cli_usage_error("usage: bench_montage OUT.png IN...");
    int n = argc - 2, w = 0, h = 0;
    struct image *in = calloc((size_t)n, sizeof *in);
    char err[256];
    for (int k = 0; k < n; k++) {
        if (image_read(argv[k + 2], &in[k], err, sizeof err))
            cli_data_error("%s", err);
        if (k && in[k].h != h)
            cli_data_error("%s: height %d, expected %d", argv[k + 2], in[k].h, h);
        h = in[k].h;
        w += in[k].w + (k ? 4 : 0);
    }
    struct image out;
    if (image_alloc(&out, w, h, 3))
        cli_data_error("montage too large");
    for (size_t i = 0; i < (size_t)w * h * 3; i++)
        out.px[i] = 1.0f;
    for (int k = 0, x0 = 0; k < n; x0 += in[k].w + 4, k++)
        for (int y = 0; y < h; y++)
            for (int x = 0; x < in[k].w; x++)
                for (int c = 0; c < 3; c++)
                    out.px[((size_t)y * w + x0 + x) * 3 + c] =
                        in[k].px[((size_t)y * in[k].w + x) * in[k].c + (in[k].c >= 3 ? c : 0)];
    FILE *fp = cli_output_open(argv[1]);
    if (image_write(fp, argv[1], &out, err, sizeof err))
        cli_data_error("%s", err);
    cli_output_commit(fp);
    return 0;
}
