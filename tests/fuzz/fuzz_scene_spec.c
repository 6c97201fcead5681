/* Fuzzes the scene specifications of recon --scene ("NAME[:k=v,...]"): the
 * first two bytes choose the image size (1..256 square), the rest is the
 * spec.  A scene that is created must evaluate to a finite value at every
 * sample, the image's corners and centre and the extremes of [0,1), and its
 * exact pixel average, where it has one, must be finite too.  image:FILE
 * reads a texture: the image readers have their own harness. */
#include <math.h>

#include "fuzz_common.h"
#include "scene/scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void evaluate(const struct scene *s)
{
    const double at[] = {0.0, 0x1p-1074, 0.25, 0.3, 0.5, 0.75, nextafter(1.0, 0.0)};
    enum { N = sizeof at / sizeof at[0] };
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j < N; j++) {
            double u[8] = {at[i], at[j], at[(i + j) % N], at[(i * j) % N],
                           at[i], at[j], at[N - 1 - i], at[N - 1 - j]};
            if (!isfinite(scene_eval(s, u)))
                abort();
        }
    if (s->kind->box)
        for (int py = 0; py < s->h; py += s->h > 1 ? s->h - 1 : 1)
            for (int px = 0; px < s->w; px += s->w > 1 ? s->w - 1 : 1)
                if (!isfinite(s->kind->box(s, px, py)))
                    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 || size > 1026)
        return 0;
    int w = 1 + data[0], h = 1 + data[1];
    char text[1025];
    memcpy(text, data + 2, size - 2);
    text[size - 2] = '\0';
    if (!strncmp(text, "image:", 6))
        return 0;
    struct scene s;
    char err[256];
    if (scene_create(text, w, h, &s, err, sizeof err) == 0) {
        if (s.kind->dims > 8)
            abort();
        evaluate(&s);
        scene_free(&s);
    } else if (!memchr(err, '\0', sizeof err) || (strchr(err, '\n') && !strchr(text, '\n'))) {
        abort(); /* an error is one line (but for a newline the spec holds) */
    }
    return 0;
}
