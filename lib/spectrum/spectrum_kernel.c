/* The arithmetic core of the exact periodograms: accurate phasors of one
 * point, and the register-blocked product of phasor panels.
 *
 * The direct sum S(u,v) = sum_k e^{-2 pi i u x_k} e^{-2 pi i v y_k} is
 * separable: with per-point tables of cos/sin(2 pi u x_k) and
 * cos/sin(2 pi v y_k) it is a real matrix product (points as the inner
 * dimension), which runs at the machine's multiply-add rate. */
#include <math.h>
#include <string.h>

#include "core/elementary.h"
#include "core/compiler.h"
#include "spectrum/spectrum_impl.h"

enum { SEED_PERIOD = 16 };

int smpi_window_ok(const struct smp_spectrum_window *w)
{
    return w && w->res >= 1 && w->res <= SMP_SPECTRUM_MAX_RES && isfinite(w->step) &&
           w->step > 0;
}

void smpi_sincos_turns(double f, double x, double *c, double *s)
{
    double p = f * x;
    double e = fma(f, x, -p);        /* f x = p + e exactly */
    double t = (p - floor(p)) + e;   /* p - floor(p) is exact */
    if (t > 0.5)
        t -= 1.0;                    /* exact; |t| <= 1/2 keeps 2 pi t small */
    smpi_sincospi(2 * t, s, c);   /* not libm's: the same bits everywhere */
}

void smpi_phasor_run(double x, double step, unsigned u0, unsigned u1, double *c, double *s,
                    size_t stride)
{
    double cd, sd, cu = 1, su = 0;
    smpi_sincos_turns(step, x, &cd, &sd);
    for (unsigned u = u0 - u0 % SEED_PERIOD; u < u1; u++) {
        /* exact at every seed, one rotation by 2 pi step x in between */
        if (u % SEED_PERIOD == 0) {
            smpi_sincos_turns((double)u * step, x, &cu, &su);
        } else {
            double cn = cu * cd - su * sd;
            su = su * cd + cu * sd;
            cu = cn;
        }
        if (u >= u0) {
            c[(size_t)(u - u0) * stride] = cu;
            s[(size_t)(u - u0) * stride] = su;
        }
    }
}

#if defined(__GNUC__) || defined(__clang__)
/* Four doubles; element-wise arithmetic, no lane ever mixes with another, so
 * results equal the scalar loop's.  No FMA contraction (ISO C mode). */
typedef double v4d __attribute__((vector_size(32), aligned(8)));

/* Twelve named accumulators, so that the compiler keeps all of them in
 * registers (an array of them ends up on the stack).  Inlined into the
 * portable and the AVX2 copy below: the same operations in the same order,
 * hence the same bits, whichever the CPU runs. */
static SMPI_ALWAYS_INLINE void panel_v4d(size_t kc, const double *xp, const double *yp,
                                         double *g, size_t ld)
{
    v4d a0 = {0, 0, 0, 0}, b0 = a0, a1 = a0, b1 = a0, a2 = a0, b2 = a0;
    v4d a3 = a0, b3 = a0, a4 = a0, b4 = a0, a5 = a0, b5 = a0;
    for (size_t k = 0; k < kc; k++) {
        /* one point: the outer product of its 6 row and 8 column phasors */
        const double *x = xp + k * SPX_MR;
        v4d y0, y1;
        memcpy(&y0, yp + k * SPX_NR, sizeof y0);
        memcpy(&y1, yp + k * SPX_NR + 4, sizeof y1);
        v4d t0 = {x[0], x[0], x[0], x[0]}, t1 = {x[1], x[1], x[1], x[1]};
        v4d t2 = {x[2], x[2], x[2], x[2]}, t3 = {x[3], x[3], x[3], x[3]};
        v4d t4 = {x[4], x[4], x[4], x[4]}, t5 = {x[5], x[5], x[5], x[5]};
        a0 += t0 * y0; b0 += t0 * y1;
        a1 += t1 * y0; b1 += t1 * y1;
        a2 += t2 * y0; b2 += t2 * y1;
        a3 += t3 * y0; b3 += t3 * y1;
        a4 += t4 * y0; b4 += t4 * y1;
        a5 += t5 * y0; b5 += t5 * y1;
    }
    const v4d *acc[SPX_MR][2] = {{&a0, &b0}, {&a1, &b1}, {&a2, &b2},
                                 {&a3, &b3}, {&a4, &b4}, {&a5, &b5}};
    for (int r = 0; r < SPX_MR; r++)
        for (int j = 0; j < 4; j++) {
            g[r * ld + j] += (*acc[r][0])[j];
            g[r * ld + 4 + j] += (*acc[r][1])[j];
        }
}

void smpi_panel_product_portable(size_t kc, const double *xp, const double *yp, double *g,
                                 size_t ld)
{
    panel_v4d(kc, xp, yp, g, ld);
}

#ifdef SMPI_X86_DISPATCH
SMPI_TARGET_AVX2
void smpi_panel_product_avx2(size_t kc, const double *xp, const double *yp, double *g,
                             size_t ld)
{
    panel_v4d(kc, xp, yp, g, ld);
}
#endif
#else
void smpi_panel_product_portable(size_t kc, const double *xp, const double *yp, double *g,
                                 size_t ld)
{
    double acc[SPX_MR][SPX_NR] = {{0}};
    for (size_t k = 0; k < kc; k++)
        for (int r = 0; r < SPX_MR; r++)
            for (int j = 0; j < SPX_NR; j++)
                acc[r][j] += xp[k * SPX_MR + r] * yp[k * SPX_NR + j];
    for (int r = 0; r < SPX_MR; r++)
        for (int j = 0; j < SPX_NR; j++)
            g[r * ld + j] += acc[r][j];
}
#endif

/* The AVX2 copy where the CPU has it (a run-time test, not GCC target clones:
 * that needs ifunc, which musl and MinGW lack). */
void smpi_panel_product(size_t kc, const double *xp, const double *yp, double *g, size_t ld)
{
#ifdef SMPI_X86_DISPATCH
    if (__builtin_cpu_supports("avx2")) {
        smpi_panel_product_avx2(kc, xp, yp, g, ld);
        return;
    }
#endif
    smpi_panel_product_portable(kc, xp, yp, g, ld);
}
