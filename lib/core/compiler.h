/* Internal: the few compiler extensions the library uses, behind macros, so
 * that the sources build with GCC, clang, MSVC and any plain C11 compiler.
 * Every macro has a plain-C11 meaning (it may only cost speed). */
#ifndef SMP_COMPILER_H
#define SMP_COMPILER_H

/* An inline function the compiler must inline (the lane kernels, whose
 * speed depends on it); "static SMPI_ALWAYS_INLINE void f(void)". */
#if defined(__GNUC__) || defined(__clang__)
#define SMPI_ALWAYS_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define SMPI_ALWAYS_INLINE __forceinline
#else
#define SMPI_ALWAYS_INLINE inline
#endif

/* x86-64 with GCC or clang: functions compiled for AVX2 beside the
 * portable ones (target attribute), chosen at run time with
 * __builtin_cpu_supports -- no ifunc, so musl and MinGW too.  Elsewhere
 * (MSVC, other architectures, -DSMP_NO_AVX2) the portable code only. */
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(SMP_NO_AVX2)
#define SMPI_X86_DISPATCH 1
#define SMPI_TARGET_AVX2 __attribute__((target("avx2")))
#endif

#endif
