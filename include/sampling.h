/*
 * libsampling: sample generators, discrepancy, reconstruction filters and
 * power spectra for rendering and quasi-Monte Carlo work.
 *
 * One prefix, smp_, on every public name.  The library does no I/O, keeps no
 * mutable global state and reports errors by return value (enum smp_status).
 * Every sample value lies in [0,1) -- never 1.0 -- for every index accepted.
 */
#ifndef SAMPLING_H
#define SAMPLING_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The public API: visible from the shared library, whose other symbols are
 * hidden (-fvisibility=hidden). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

/* The version of these headers, as numbers and as a string (the same), and
 * the one of the library linked, at run time: the shared library's soname
 * is libsampling.so.SMP_VERSION_MAJOR. */
#define SMP_VERSION_MAJOR 0
#define SMP_VERSION_MINOR 1
#define SMP_VERSION_PATCH 0
#define SMP_VERSION "0.1.0"
const char *smp_version(void);

/* The largest double below 1, 1 - 2^-53, exactly (a decimal literal, for
 * C++11 and C89 have no hexadecimal floats): every value the library
 * returns is <= this. */
#define SMP_ONE_MINUS_EPSILON 0.99999999999999988897769753748434595763683319091796875

enum smp_status {
    SMP_OK = 0,
    SMP_EINVAL,     /* an argument is out of its documented range */
    SMP_ENOMEM,     /* an allocation failed: always this code, whatever the
                     * size asked (a creation that needs more memory than
                     * there is is SMP_ENOMEM, never SMP_ERANGE) */
    SMP_ENOTSUP,    /* the sampler does not take this option (e.g. a scramble) */
    SMP_ERANGE,     /* a size or index beyond the sampler's documented limits
                     * (max_n, max_dims, a grid too fine for its index type):
                     * decided from the arguments alone, the same on every
                     * machine, never because memory ran out */
    SMP_EFULL       /* a whole-set sampler could not place all N points (an
                     * error: no sampler is returned, see smp_sampler_create) */
};

/* A short English description of a status code (static storage). */
const char *smp_strerror(int status);

/* ---- Randomizations, separate from the constructions -------------------- */
enum smp_scramble {
    SMP_SCRAMBLE_NONE = 0,
    SMP_SCRAMBLE_SHIFT,     /* Cranley-Patterson rotation, per dimension */
    SMP_SCRAMBLE_XOR,       /* random digital shift (base 2) / digit permutations (base b) */
    SMP_SCRAMBLE_OWEN,      /* exact nested uniform scrambling, any base */
    SMP_SCRAMBLE_FASTOWEN,  /* hash-based nested scrambling, base 2 (Laine-Karras/Burley) */
    SMP_SCRAMBLE_BAKER,     /* a shift, then the baker's (tent) transform (lattices; Hickernell 2002) */
    SMP_SCRAMBLE_COUNT
};
#define SMP_SCRAMBLE_BIT(s) (1u << (s))

/* Name <-> value, for command lines; NULL / -1 when unknown. */
const char *smp_scramble_name(enum smp_scramble s);
int smp_scramble_from_name(const char *name);

/* ---- The sampler registry ------------------------------------------------ */
enum smp_kind {
    SMP_KIND_SEQUENCE = 0,  /* value of (i, dim) is a pure function: random access */
    SMP_KIND_WHOLE_SET      /* needs N up front; generated at once on creation */
};

struct smp_sampler_info {
    const char *name;
    const char *alias;         /* another accepted name, or NULL */
    const char *summary;       /* one line, what it is */
    enum smp_kind kind;
    unsigned max_dims;
    int needs_n;               /* N must be known up front (Hammersley, N-rooks, ...) */
    int progressive;           /* every prefix is well distributed */
    unsigned scrambles;        /* SMP_SCRAMBLE_BIT() of every accepted randomization */
    uint64_t max_n;            /* largest N (or index + 1) accepted */
};

/* Every sampler, in a fixed order: how many, and entry k (NULL past the end). */
size_t smp_sampler_list_count(void);
const struct smp_sampler_info *smp_sampler_list_at(size_t k);
/* The entry for a name or an alias, or NULL. */
const struct smp_sampler_info *smp_sampler_find(const char *name);

/* Parameters of a sampler.  Zero-initialise, then set what you need;
 * smp_params_default() gives the documented defaults. */
struct smp_params {
    unsigned dims;             /* dimensions asked for (>= 1) */
    uint64_t n;                /* points in the set (needed by needs_n samplers) */
    uint64_t seed;             /* seeds every randomization and random sampler */
    enum smp_scramble scramble;
    double jitter;             /* jitter amplitude in [0,1] (stratified samplers) */
    double radius;             /* disk radius for Poisson-disk samplers; 0 = from N */
    int torus;                 /* toroidal distance for Poisson-disk samplers */
    unsigned max_attempts;     /* dart-throwing attempts (0 = the sampler's default) */
    unsigned candidates;       /* best-candidate factor k (0 = default 10) */
    const double *alpha;       /* kronecker: dims generators in (0,1), read at
                                * creation only; NULL = Roberts' R_d */
};
void smp_params_default(struct smp_params *p);

typedef struct smp_sampler smp_sampler;

/* Creates a sampler by registry name.  Sequences build their tables here, for
 * the dimensions asked only.  Whole-set samplers generate their N points here.
 * On success *out is the sampler, to free with smp_sampler_free(); on any
 * error *out is NULL and there is nothing to free.  SMP_EFULL (poisson,
 * bridson) means fewer than N points fit at the radius asked: an error too.
 * For "as many as fit", poisson and bridson take n = 0 with radius > 0: the
 * maximal set, smp_sampler_count() telling how many (SMP_ERANGE past max_n).
 * The name look-up links every family built into the library; to link only
 * the one used, see smp_sampler_create_family() below. */
int smp_sampler_create(const char *name, const struct smp_params *p, smp_sampler **out);
void smp_sampler_free(smp_sampler *s);

/* ---- Creating a sampler without the registry (small static links) -------
 * One handle per family, the same families as the registry's; a program that
 * creates its samplers from handles links only those families' code and
 * tables (a Halton-only program does not link the 1.6 MB of Sobol' direction
 * numbers).  The parameters, results and errors are smp_sampler_create()'s;
 * smp_sampler_create("halton", &p, &s) and
 * smp_sampler_create_family(&smp_family_halton, &p, &s) give the same sampler.
 * A library built without a module (make LIB_MODULES=...) defines none of
 * its handles; one built with make SMP_SOBOL_DIMS=D has sobol's max_dims D
 * (smp_family_info(&smp_family_sobol)->max_dims); see libsampling(3), SIZE. */
struct smp_family;
extern const struct smp_family smp_family_vdc, smp_family_halton, smp_family_halton_zaremba,
    smp_family_hammersley, smp_family_hammersley_zaremba, smp_family_sobol, smp_family_zerotwo,
    smp_family_kronecker, smp_family_lattice;
extern const struct smp_family smp_family_random, smp_family_grid, smp_family_jitter,
    smp_family_nrooks, smp_family_cmj, smp_family_hexjitter, smp_family_pmj02,
    smp_family_poisson, smp_family_bridson, smp_family_bestcandidate, smp_family_bcc;
int smp_sampler_create_family(const struct smp_family *f, const struct smp_params *p,
                              smp_sampler **out);
/* The family's registry entry (its name, max_dims, scrambles, ...). */
const struct smp_sampler_info *smp_family_info(const struct smp_family *f);

const struct smp_sampler_info *smp_sampler_get_info(const smp_sampler *s);
/* Points available: the N generated for whole sets, max_n for sequences. */
uint64_t smp_sampler_count(const smp_sampler *s);

/* Random access: coordinate dim of point i.  Thread-safe on a const sampler.
 * A total function into [0,1): every i and every dim give a value.
 *  - dim >= the dimensions asked (p.dims) is padding, as pbrt-v4's samplers
 *    pad: an independent uniform value, the "random" sampler's value (i, dim)
 *    for the sampler's seed (the same for every family).  A renderer that asks
 *    for more dimensions than it made the sampler with gets independent
 *    values, never a read past the sampler's tables nor a constant.
 *  - i >= smp_sampler_count(s) is past the set: still a value in [0,1), but
 *    no point of it (needs-N samplers wrap modulo N, whole sets give 0,
 *    Hammersley's first coordinate stays below 1); smp_sampler_fill() refuses
 *    such ranges with SMP_ERANGE.  See smp_sampler(3). */
double smp_sampler_value(const smp_sampler *s, uint64_t i, unsigned dim);

/* The fast path: points start .. start+count-1, all dimensions, point-major,
 * into the caller's buffer of count * dims doubles.  SMP_ERANGE (nothing
 * written) unless the range lies inside [0, smp_sampler_count(s)). */
int smp_sampler_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif

#include "sampling/sequence.h"
#include "sampling/stratified.h"
#include "sampling/filter.h"
#include "sampling/spectrum.h"
#include "sampling/discrepancy.h"
#include "sampling/warp.h"
#include "sampling/pixel.h"
#include "sampling/optimize.h"

#endif
