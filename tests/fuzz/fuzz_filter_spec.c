/* Fuzzes the filter specifications of recon -f and spectrum --filter
 * ("NAME[:k=v,...]"): a spec that parses must give a filter that evaluates
 * to finite values everywhere, inside, on and outside its support, and
 * whose integral and frequency response are finite (for a radius up to 64:
 * see evaluate()). */
#include <math.h>

#include "fuzz_common.h"
#include "common/filter_spec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_finite(double v)
{
    if (!isfinite(v))
        abort();
}

static void evaluate(const smp_filter *f)
{
    double r = smp_filter_radius(f);
    const double at[] = {0.0, -0.0, 0x1p-1074, 0.25 * r, 0.5 * r, nextafter(r, 0), r,
                         nextafter(r, INFINITY), 2 * r, 1e300, -0.5 * r, -r};
    if (!(r > 0) || !isfinite(r))
        abort();
    for (size_t k = 0; k < sizeof at / sizeof at[0]; k++) {
        check_finite(smp_filter_eval(f, at[k]));
        check_finite(smp_filter_eval2(f, at[k], 0.5 * at[k]));
    }
    /* The response and (for some families) the integral are quadratures
     * whose cost grows with the radius, to the library's cap of 10^6 panels:
     * seconds under the sanitizers for a radius near 10^6.  They are checked
     * up to radius 64, so that an input stays far below the time-out. */
    if (r > 64)
        return;
    double out[2];
    smp_filter_response(f, 0.5, out);
    check_finite(out[0]);
    check_finite(out[1]);
    check_finite(smp_filter_integral(f));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1024)
        return 0;
    char text[1025];
    memcpy(text, data, size);
    text[size] = '\0';
    smp_filter *f;
    char err[256];
    if (filter_from_spec(text, &f, err, sizeof err) == 0) {
        evaluate(f);
        smp_filter_free(f);
    } else if (!memchr(err, '\0', sizeof err) || (strchr(err, '\n') && !strchr(text, '\n')))
        abort(); /* an error is one line (but for a newline the spec holds) */
    return 0;
}
