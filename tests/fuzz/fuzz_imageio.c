/* Fuzzes the image readers: .exr and .png, chosen by the first byte. */
#include "fuzz_common.h"
#include "imageio/imageio.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    const char *path = fuzz_file(data + 1, size - 1, data[0] & 1 ? ".png" : ".exr");
    struct image im = {0};
    char err[256];
    if (image_read(path, &im, err, sizeof err) == 0) {
        if (im.w <= 0 || im.h <= 0 || im.c < 1 || im.c > 4 || !im.px)
            abort();
        /* touch every pixel: a wrong size shows up under ASan */
        volatile float sum = 0;
        for (size_t k = 0; k < (size_t)im.w * im.h * im.c; k++)
            sum += im.px[k];
        (void)sum;
        image_free(&im);
    } else if (strchr(err, '\n')) {
        abort();
    }
    unlink(path);
    return 0;
}
