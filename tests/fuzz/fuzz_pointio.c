/* Fuzzes the point-set readers: text, .f64, UTK .bin and EXR, chosen by the
 * low two bits of the first byte, with and without the range check. */
#include "fuzz_common.h"
#include "pointio/pointio.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    static const char *const ext[] = {".txt", ".f64", ".bin", ".exr"};
    const char *path = fuzz_file(data + 1, size - 1, ext[data[0] & 3]);
    struct ps_read_opts opts = {.dims = 1u + (data[0] >> 4), .lo = 0, .hi = 1,
                                .hi_open = data[0] & 4, .check_range = data[0] & 8};
    struct ps_list list = {0};
    char err[256];
    if (ps_read(path, &opts, &list, err, sizeof err) == 0) {
        /* Whatever was read must be self-consistent. */
        for (size_t k = 0; k < list.count; k++)
            if (list.sets[k].n == 0 || list.sets[k].d == 0)
                abort();
    } else if (!memchr(err, '\0', sizeof err) || strchr(err, '\n')) {
        abort(); /* an error is one line */
    }
    ps_list_free(&list);
    unlink(path);
    return 0;
}
