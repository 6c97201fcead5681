/* Internal: elementary functions with the same bits on every platform.
 * libm's sin, cos, exp, log and pow are not correctly rounded and differ in
 * the last bit between C libraries and architectures (glibc x86-64 against
 * aarch64, musl, MSVC), so a sample generator or a discrepancy search
 * calling them gives different sets on different machines.  These use
 * only IEEE-754 +, -, *, / and the exact operations (sqrt, floor,
 * nearbyint, frexp, ldexp), in a fixed order: with -ffp-contract=off and
 * SSE2 or any other strict double arithmetic (not x87's extended
 * registers), the same bits everywhere.  Accuracy: within about one ulp
 * (tests/test_det_math.c), not correctly rounded. */
#ifndef SMP_DET_MATH_H
#define SMP_DET_MATH_H

/* sin and cos of 2 pi t, t in turns, the angle reduced exactly. */
void smpi_det_sincos_turn(double t, double *s, double *c);

/* log x for finite x > 0 (subnormals too); -inf at 0. */
double smpi_det_log(double x);

/* exp x; 0 below -745.2, +inf above 709.8. */
double smpi_det_exp(double x);

/* x^n for an integer n >= 0, by repeated squaring (x^0 = 1). */
double smpi_det_pown(double x, unsigned n);

/* The n-th root of x >= 0, n >= 1: x for n = 1, sqrt for n = 2, else
 * exp(log(x) / n) and a Newton step; 0 at 0. */
double smpi_det_rootn(double x, unsigned n);

#endif
