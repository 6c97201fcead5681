/* Low-discrepancy sequences as pure functions: radical inverses, Halton,
 * Hammersley, Zaremba folding, Sobol', Owen scrambling.  Included by
 * <sampling.h>; documented in smp_sequence(3).  No state, no allocation:
 * usable from embedded C without the sampler object. */
#ifndef SAMPLING_SEQUENCE_H
#define SAMPLING_SEQUENCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__GNUC__)
#pragma GCC visibility push(default)  /* the public API; see sampling.h */
#endif

/* ---- Primes: the bases of Halton and Hammersley ------------------------- */
/* How many primes smp_prime() knows (1024), and the k-th prime from k = 0
 * (smp_prime(0) == 2); 0 when k >= smp_prime_count(). */
unsigned smp_prime_count(void);
unsigned smp_prime(unsigned k);

/* ---- Radical inverses in base b (PBRT 7.4.1) ----------------------------
 * A 64-bit index has at most smp_radical_inverse_digits(b) digits in base b
 * (the least D with b^D >= 2^64); every variant below sums exactly D digit
 * positions, so scrambled zeros beyond the index's own digits count up to
 * weight b^-D <= 2^-64, and the rest of the infinite sum (< 2^-64) is dropped.
 * Bases 2 .. 65535.  Results are in [0,1), never 1.0; see smp_sequence(3)
 * for the rounding. */
unsigned smp_radical_inverse_digits(unsigned base);

/* Phi_b(i): the digits of i mirrored about the radix point. */
double smp_radical_inverse(unsigned base, uint64_t i);

/* Phi_b with digit k (k = 1 is the most significant after the point, the
 * least significant of i) replaced by perm[(k - 1) * base + digit]; perm holds
 * smp_radical_inverse_digits(base) permutations of 0 .. base-1 (random digit
 * scrambling, one permutation per digit position: Matousek 1998). */
double smp_scrambled_radical_inverse(unsigned base, uint64_t i, const uint16_t *perm);

/* The folded radical inverse (Zaremba; Halton-Zaremba):
 * Phi_b(i) = sum_{k=1}^{D} ((a_k + k - 1) mod b) b^-k, a_k the digits of i. */
double smp_folded_radical_inverse(unsigned base, uint64_t i);

/* Nested uniform (Owen) scrambling of Phi_b(i): digit k goes through a
 * permutation chosen by a hash of (seed, k, digits 1 .. k-1): a hashed
 * Fisher-Yates shuffle for b <= 64, a Feistel bijection above. */
double smp_owen_radical_inverse(unsigned base, uint64_t i, uint64_t seed);

/* A uniform random permutation of 0 .. base-1 (Fisher-Yates driven by PCG32
 * seeded with (seed, stream)) into perm[0 .. base-1]. */
void smp_digit_permutation(unsigned base, uint64_t seed, uint64_t stream, uint16_t *perm);

/* ---- Base-2 scrambles of fixed-point fractions --------------------------
 * v is a binary fraction, its most significant bit weighing 1/2.  Each
 * returns a scrambled fraction of the same width. */
uint32_t smp_reverse_bits32(uint32_t v);
uint64_t smp_reverse_bits64(uint64_t v);
/* Exact nested uniform scrambling: every bit flipped by a fair hashed coin
 * chosen by (seed, all more significant bits); popcount(v) + 1 hashes. */
uint32_t smp_owen_scramble32(uint32_t v, uint32_t seed);
uint64_t smp_owen_scramble64(uint64_t v, uint64_t seed);
/* Hash-based nested scrambling (Laine-Karras 2011, Burley 2020): a hash of
 * the bit-reversed value in which every bit depends only on less significant
 * reversed bits, i.e. on more significant bits of v. */
uint32_t smp_fastowen_scramble32(uint32_t v, uint32_t seed);
uint64_t smp_fastowen_scramble64(uint64_t v, uint64_t seed);

/* ---- Sobol' (Joe-Kuo 2008 direction numbers, new-joe-kuo-6.21201) ------- */
#define SMP_SOBOL_MAX_DIMS 21201u
#define SMP_SOBOL_COLUMNS 64

/* The generator matrix of dimension dim (0-based, < SMP_SOBOL_MAX_DIMS) as 64
 * columns: col[k] is the 64-bit fraction index bit k contributes.  O(64 s).
 * Returns 0 (SMP_OK), or SMP_EINVAL for dim out of range. */
int smp_sobol_matrix(unsigned dim, uint64_t col[SMP_SOBOL_COLUMNS]);

/* The 64-bit fraction of point i: XOR of the columns of i's set bits. */
uint64_t smp_sobol_bits(const uint64_t col[SMP_SOBOL_COLUMNS], uint64_t i);

/* A 64-bit fraction as a double in [0,1): its top 53 bits, exact. */
double smp_bits_to_unit(uint64_t bits);

/* The Sobol' value of point i: smp_bits_to_unit(smp_sobol_bits(col, i)). */
double smp_sobol_sample(const uint64_t col[SMP_SOBOL_COLUMNS], uint64_t i);

/* phi_d, the unique positive root of x^(d+1) = x + 1 (phi_1 the golden
 * ratio, phi_2 the plastic number), rounded to double: the kronecker
 * sampler's default generators are alpha_j = phi_d^-(j+1) (Roberts' R_d).
 * 0.0 for d = 0. */
double smp_kronecker_phi(unsigned d);

/* Rank-1 lattices (the "lattice" sampler; smp_sequence(3), LATTICE).
 * Generating vectors by the fast component-by-component construction of
 * Nuyens and Cools (2006) for n = 2^m points, minimising the weighted P_2
 * (the squared worst-case error in the weighted Korobov space, alpha = 2)
 * with product weights gamma[0 .. d-1] (each > 0): z[0 .. d-1] odd, < n.
 * n a power of two up to 2^26; SMP_EINVAL otherwise, SMP_ENOMEM. */
int smp_lattice_cbc(uint64_t n, unsigned d, const double *gamma, uint32_t *z);
/* The same for an embedded (extensible) lattice: z < 2^m_hi whose residues
 * mod 2^m are good rules for every m_lo <= m <= m_hi <= 26 (Cools, Kuo and
 * Nuyens 2006: each component minimises the worst ratio of its error to the
 * best error of that size). */
int smp_lattice_cbc_embedded(unsigned m_lo, unsigned m_hi, unsigned d, const double *gamma,
                             uint32_t *z);
/* *e2 = the weighted P_2 of the rule {i z / n}, i < n (n <= 2^32), by the
 * direct O(n d) sum of its closed form. */
int smp_lattice_p2(uint64_t n, unsigned d, const uint32_t *z, const double *gamma, double *e2);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#endif
