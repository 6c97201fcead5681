/* Internal to the spectral analysis files: per-point phasor tables and the
 * panel matrix product they feed. */
#ifndef SPECTRUM_IMPL_H
#define SPECTRUM_IMPL_H

#include <stddef.h>

#include "core/compiler.h"
#include "sampling.h"

/* Points per chunk of the matrix product, rows (MR) and columns (NR) of its
 * register block. */
#define SPX_TWO_PI 6.283185307179586476925286766559

enum { SPX_KC = 128, SPX_MR = 6, SPX_NR = 8 };

/* c[(u-u0)*stride] = cos(2 pi u step x), s[...] = sin(...) for u in [u0, u1).
 * A rotation recurrence re-seeded with exact cos/sin at every multiple of 16,
 * so the values depend on u alone, never on u0: bits do not change with the
 * band a thread computes; error at most about 16 * 2^-52. */
void smpi_phasor_run(double x, double step, unsigned u0, unsigned u1, double *c, double *s,
                    size_t stride);

/* cos and sin of 2 pi f x with f x reduced mod 1 exactly (an FMA recovers the
 * product's rounding error), so large frequencies lose no phase accuracy. */
void smpi_sincos_turns(double f, double x, double *c, double *s);

/* g[r*ld + col] += sum_k xp[k*MR + r] * yp[k*NR + col] over k < kc for the
 * MR x NR block; per element the sum runs in k order from zero and is then
 * added to g, whatever the vector width. */
void smpi_panel_product(size_t kc, const double *xp, const double *yp, double *g, size_t ld);
/* Its two copies, the same bits (the tests compare them): the portable one
 * and, on x86-64 (SMPI_X86_DISPATCH), the AVX2 one, which only a CPU with
 * AVX2 may run. */
void smpi_panel_product_portable(size_t kc, const double *xp, const double *yp, double *g,
                                 size_t ld);
#ifdef SMPI_X86_DISPATCH
void smpi_panel_product_avx2(size_t kc, const double *xp, const double *yp, double *g,
                             size_t ld);
#endif

int smpi_window_ok(const struct smp_spectrum_window *w);

#endif
