/* The Sobol' sampler and the (0,2)-sequence sampler built on it.  Matrices
 * are built at creation for the dimensions asked only; every randomization is
 * a base-2 digital one applied to the 64-bit fraction, so the value is its top
 * 53 bits (exact) and scrambled 2^m-point nets stay nets. */
#include <stdbool.h>
#include <stdlib.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
/* An AVX2 conversion, chosen at run time (GCC and Clang on x86-64; build
 * with -DSMP_NO_AVX2 to leave it out and exercise the SSE2 one). */
#if defined(__GNUC__) && defined(__x86_64__) && !defined(SMP_NO_AVX2)
#include <immintrin.h>
#define SOBOL_AVX2_PATH 1
#endif

#include "core/bits.h"
#include "core/hash.h"
#include "sequence/chunked_fill.h"
#include "sequence/owen.h"
#include "core/sampler_impl.h"

struct sobol_dim {
    uint64_t col[SMP_SOBOL_COLUMNS];
    uint64_t step[SMP_SOBOL_COLUMNS]; /* col[0] ^ .. ^ col[k]: from i to i+1 */
    uint64_t rstep[SMP_SOBOL_COLUMNS];/* the same bit-reversed, for fastowen */
    uint64_t low[16], rlow[16];       /* the values of indices 0 .. 15, and mirrored */
    uint64_t key;                     /* shift, xor mask, or scramble seed */
    uint64_t mul;                     /* fastowen's odd multiplier */
    uint64_t *owen_top;               /* scrambled values of the top L bits, by slot */
};

struct sobol_state {
    unsigned dims, owen_levels;
    enum smp_scramble scramble;
    struct sobol_dim d[];
};

/* Owen-scrambled values of every value whose set bits lie in its top L bits are
 * cached per dimension: 2^L words (a cache of smp_owen_scramble64: the same
 * bits).  L <= 17 within 2 MiB in all; when p.n asks for more than 2^21
 * points, up to L = 20 while the cache stays within 16 MiB in all and
 * 1/16 of the n * dims doubles asked for (each level more saves half a
 * hash a point at or beyond 2^L). */
static unsigned owen_levels_for(unsigned dims, uint64_t n)
{
    /* p.n, when given, says how many points to expect: 2^L >= n suffices
     * (a smaller table stays in a nearer cache) */
    unsigned levels = 17;
    while (n && levels > 1 && (UINT64_C(1) << (levels - 1)) >= n)
        levels--;
    while (levels > 0 && (uint64_t)dims << (levels + 3) > (UINT64_C(2) << 20))
        levels--;
    while (n > (UINT64_C(1) << 21) && levels < 20 && (UINT64_C(1) << (levels + 1)) <= n / 16 &&
           (uint64_t)dims << (levels + 4) <= (UINT64_C(16) << 20))
        levels++;
    return levels;
}

/*
 * The cache is indexed by the top L bits of a value mirrored (the low L bits
 * of the reversed value): consecutive Sobol' indices vary the top bits of
 * the value first, so an aligned run of 2^k points reads 2^k adjacent
 * entries instead of one per cache line (the batch keeps the reversed
 * value as well, so the slot costs one XOR a point).
 */
static inline size_t owen_slot(uint64_t x, unsigned levels)
{
    return (size_t)(smpi_reverse64(x) & ((UINT64_C(1) << levels) - 1));
}

/* Whether the AVX2 paths may run: the CPU's answer, unless a caller
 * (smpi_sobol_fill_isa, for the tests) asks for the SSE2 / scalar ones. */
static bool use_avx2(int isa)
{
#if defined(SOBOL_AVX2_PATH)
    return isa == SMPI_SOBOL_ISA_BEST && __builtin_cpu_supports("avx2");
#else
    (void)isa;
    return false;
#endif
}

/* Entry s is the scrambled value v ^ flips(v) of v = the slot mirrored, so
 * that a point below 2^L is one look-up.  Slot s > 0 is the slot of its
 * highest set bit hb cleared, that is, v without its last set bit b = 63 - hb,
 * with one more run after b: one hash an entry (smpi_owen_flips64 takes
 * popcount + 1).  The parent's flips down to b, with bit b itself set in v
 * now, and the new run's hash below b; v's other bits cancel:
 *   top[s] = (top[s - 2^hb] & ~below) ^ 2^b | (hash(q) & below).
 * The entries of one hb depend on the levels before only: with AVX2 they
 * are made four at a time (build_level_avx2). */
#if defined(SOBOL_AVX2_PATH)
static void build_level_avx2(uint64_t *top, uint64_t key, unsigned hb);
#endif

static void build_level(uint64_t *top, uint64_t key, unsigned hb)
{
    unsigned b = 63 - hb, len = hb + 1;
    uint64_t below = (UINT64_C(1) << b) - 1, bit = UINT64_C(1) << b;
    for (size_t s = (size_t)1 << hb; s < (size_t)2 << hb; s++) {
        uint64_t q = (smpi_reverse64(s) >> (64 - len)) | (UINT64_C(1) << len);
        top[s] = (((top[s - ((size_t)1 << hb)] & ~below) ^ bit) | (smpi_mix64(q ^ key) & below));
    }
}

static int build_owen_top(struct sobol_dim *sd, unsigned levels, bool avx2)
{
    size_t n = (size_t)1 << levels;
    uint64_t *top = sd->owen_top;
    if (!top && !(top = sd->owen_top = malloc(n * sizeof *sd->owen_top)))
        return SMP_ENOMEM;
    top[0] = smpi_owen_flips64(0, sd->key, 0);
    for (unsigned hb = 0; hb < levels; hb++) {
#if defined(SOBOL_AVX2_PATH)
        if (avx2 && hb >= 2) {
            build_level_avx2(top, sd->key, hb);
            continue;
        }
#else
        (void)avx2;
#endif
        build_level(top, sd->key, hb);
    }
    return SMP_OK;
}

static int build_dim(struct sobol_state *st, unsigned j, unsigned sobol_dim, uint64_t seed)
{
    struct sobol_dim *sd = &st->d[j];
    smp_sobol_matrix(sobol_dim, sd->col);
    uint64_t acc = 0;
    for (unsigned k = 0; k < SMP_SOBOL_COLUMNS; k++) {
        sd->step[k] = acc ^= sd->col[k];
        sd->rstep[k] = smp_reverse_bits64(acc);
    }
    for (unsigned k = 0; k < 16; k++) {
        sd->low[k] = smp_sobol_bits(sd->col, k);
        sd->rlow[k] = smpi_reverse64(sd->low[k]);
    }
    sd->key = smpi_hash3(seed, j, 0x736f626f6cu);
    sd->mul = smpi_mix64(sd->key) | 1u;
    if (st->scramble != SMP_SCRAMBLE_OWEN)
        return SMP_OK;
    sd->key = smpi_owen_key64(sd->key);   /* as smp_owen_scramble64(x, key) */
    return st->owen_levels > 0 ? build_owen_top(sd, st->owen_levels, use_avx2(SMPI_SOBOL_ISA_BEST))
                               : SMP_OK;
}

static void sobol_free_state(struct sobol_state *st)
{
    if (!st)
        return;
    for (unsigned j = 0; j < st->dims; j++)
        free(st->d[j].owen_top);
    free(st);
}

/* dim_of(j): the Sobol' dimension behind output dimension j. */
static int sobol_state_new(smp_sampler *s, unsigned count, unsigned (*dim_of)(unsigned))
{
    struct sobol_state *st = calloc(1, sizeof *st + (size_t)count * sizeof st->d[0]);
    if (!st)
        return SMP_ENOMEM;
    st->dims = count;
    st->scramble = s->params.scramble;
    st->owen_levels = owen_levels_for(count, s->params.n);
    s->state = st;
    for (unsigned j = 0; j < count; j++) {
        int rc = build_dim(st, j, dim_of(j), s->params.seed);
        if (rc != SMP_OK)
            return rc;
    }
    return SMP_OK;
}

/* The cached flips; below the top L bits, the cached run ends at the first
 * set bit and the runs after it are hashed. */
static inline uint64_t owen_cached(const struct sobol_dim *sd, unsigned levels, uint64_t x)
{
    if (levels == 0)
        return smpi_owen64(x, sd->key);
    uint64_t flips = sd->owen_top[owen_slot(x, levels)] ^ (x & ~(~UINT64_C(0) >> levels));
    uint64_t rest = x & (~UINT64_C(0) >> levels);
    if (rest) {
        unsigned b = smpi_top_bit64(rest);
        flips = (flips & ~((UINT64_C(1) << b) - 1)) | smpi_owen_flips64(x, sd->key, 64 - b);
    }
    return x ^ flips;
}

static inline uint64_t scramble_bits(const struct sobol_state *st, const struct sobol_dim *sd,
                                     uint64_t x)
{
    switch (st->scramble) {
    case SMP_SCRAMBLE_SHIFT: return x + sd->key;   /* Cranley-Patterson mod 1 */
    case SMP_SCRAMBLE_XOR: return x ^ sd->key;     /* random digital shift */
    case SMP_SCRAMBLE_OWEN: return owen_cached(sd, st->owen_levels, x);
    case SMP_SCRAMBLE_FASTOWEN:
        return smpi_fastowen64(x, sd->key, sd->mul);
    default: return x;
    }
}

static unsigned identity_dim(unsigned j)
{
    return j;
}

static int sobol_init(smp_sampler *s)
{
    return sobol_state_new(s, s->params.dims, identity_dim);
}

static double sobol_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct sobol_state *st = s->state;
    if (dim >= st->dims)
        return 0.0;
    const struct sobol_dim *sd = &st->d[dim];
    return smpi_unit_from_bits(scramble_bits(st, sd, smp_sobol_bits(sd->col, i)));
}

/* Consecutive indices: i -> i+1 flips bits 0 .. ctz(i+1), one XOR a point;
 * one loop per scramble so the branch leaves the loop. */
static inline void fill_dim(const struct sobol_state *st, const struct sobol_dim *sd,
                            enum smp_scramble sc, uint64_t i, uint64_t count, double *o)
{
    uint64_t x = smp_sobol_bits(sd->col, i);
    for (uint64_t n = 0; n < count; n++, o += st->dims) {
        uint64_t y = sc == SMP_SCRAMBLE_SHIFT ? x + sd->key
                   : sc == SMP_SCRAMBLE_XOR ? x ^ sd->key
                   : sc == SMP_SCRAMBLE_OWEN ? owen_cached(sd, st->owen_levels, x) : x;
        *o = smpi_unit_from_bits(y);
        if (++i)
            x ^= sd->step[smpi_low_bit64(i)];
    }
}

/* Points in chunks, every dimension of a chunk while it is in cache. */
enum { FILL_CHUNK = 512 };

#if defined(__SSE2__)
/* Two 64-bit lanes mirrored: word order by shuffles, then bytes, nibbles,
 * pairs and bits by masked shifts (SSE2 has no byte shuffle). */
static inline __m128i mirror2(__m128i v)
{
    const __m128i m4 = _mm_set1_epi8(0x0f), m2 = _mm_set1_epi8(0x33), m1 = _mm_set1_epi8(0x55);
    v = _mm_shufflehi_epi16(_mm_shufflelo_epi16(v, _MM_SHUFFLE(0, 1, 2, 3)), _MM_SHUFFLE(0, 1, 2, 3));
    v = _mm_or_si128(_mm_slli_epi16(v, 8), _mm_srli_epi16(v, 8));
    v = _mm_or_si128(_mm_and_si128(_mm_srli_epi16(v, 4), m4), _mm_slli_epi16(_mm_and_si128(v, m4), 4));
    v = _mm_or_si128(_mm_and_si128(_mm_srli_epi16(v, 2), m2), _mm_slli_epi16(_mm_and_si128(v, m2), 2));
    return _mm_or_si128(_mm_and_si128(_mm_srli_epi16(v, 1), m1), _mm_slli_epi16(_mm_and_si128(v, m1), 1));
}

/* smpi_unit_from_bits on two lanes, exact: the top 53 bits split into
 * 21 + 32, each made a double by the 2^52 exponent trick, then summed (the
 * sum has 53 bits: one exact result, the same as the scalar conversion). */
static inline __m128d units2(__m128i v)
{
    const __m128i exp52 = _mm_set1_epi64x(0x4330000000000000);
    const __m128d two52 = _mm_set1_pd(0x1p52);
    __m128i q = _mm_srli_epi64(v, 11);
    __m128i hi = _mm_or_si128(_mm_srli_epi64(q, 32), exp52);
    __m128i lo = _mm_or_si128(_mm_srli_epi64(_mm_slli_epi64(q, 32), 32), exp52);
    __m128d dhi = _mm_sub_pd(_mm_castsi128_pd(hi), two52);
    __m128d dlo = _mm_sub_pd(_mm_castsi128_pd(lo), two52);
    return _mm_add_pd(_mm_mul_pd(dhi, _mm_set1_pd(0x1p-21)), _mm_mul_pd(dlo, _mm_set1_pd(0x1p-53)));
}
#endif

#if defined(SOBOL_AVX2_PATH)

/* Four 64-bit lanes mirrored: bits within each byte by two nibble
 * look-ups, bytes by one shuffle. */
__attribute__((target("avx2")))
static inline __m256i mirror4(__m256i v)
{
    const __m256i nib = _mm256_set1_epi8(0x0f);
    const __m256i rev_lo = _mm256_setr_epi8(0x0, 0x8, 0x4, 0xc, 0x2, 0xa, 0x6, 0xe,
                                            0x1, 0x9, 0x5, 0xd, 0x3, 0xb, 0x7, 0xf,
                                            0x0, 0x8, 0x4, 0xc, 0x2, 0xa, 0x6, 0xe,
                                            0x1, 0x9, 0x5, 0xd, 0x3, 0xb, 0x7, 0xf);
    const __m256i rev_hi = _mm256_slli_epi16(rev_lo, 4);
    const __m256i bytes = _mm256_setr_epi8(7, 6, 5, 4, 3, 2, 1, 0, 15, 14, 13, 12, 11, 10, 9, 8,
                                           7, 6, 5, 4, 3, 2, 1, 0, 15, 14, 13, 12, 11, 10, 9, 8);
    __m256i lo = _mm256_shuffle_epi8(rev_hi, _mm256_and_si256(v, nib));
    __m256i hi = _mm256_shuffle_epi8(rev_lo, _mm256_and_si256(_mm256_srli_epi16(v, 4), nib));
    return _mm256_shuffle_epi8(_mm256_or_si256(lo, hi), bytes);
}

/* The low 64 bits of a * c in four lanes: AVX2 multiplies 32 x 32 -> 64
 * bits, so a * c = lo(a) lo(c) + 2^32 (hi(a) lo(c) + lo(a) hi(c)) mod 2^64. */
__attribute__((target("avx2")))
static inline __m256i mul64_by(__m256i a, uint64_t c)
{
    const __m256i clo = _mm256_set1_epi64x((long long)(c & 0xffffffffu));
    const __m256i chi = _mm256_set1_epi64x((long long)(c >> 32));
    __m256i cross = _mm256_add_epi64(_mm256_mul_epu32(_mm256_srli_epi64(a, 32), clo),
                                     _mm256_mul_epu32(a, chi));
    return _mm256_add_epi64(_mm256_mul_epu32(a, clo), _mm256_slli_epi64(cross, 32));
}

/* smpi_mix64 in four lanes: the same bits. */
__attribute__((target("avx2")))
static inline __m256i mix64x4(__m256i x)
{
    x = _mm256_xor_si256(x, _mm256_srli_epi64(x, 30));
    x = mul64_by(x, 0xbf58476d1ce4e5b9u);
    x = _mm256_xor_si256(x, _mm256_srli_epi64(x, 27));
    x = mul64_by(x, 0x94d049bb133111ebu);
    return _mm256_xor_si256(x, _mm256_srli_epi64(x, 31));
}

/* build_level four entries at a time (hb >= 2: whole vectors). */
__attribute__((target("avx2")))
static void build_level_avx2(uint64_t *top, uint64_t key, unsigned hb)
{
    unsigned b = 63 - hb, len = hb + 1;
    const __m256i below = _mm256_set1_epi64x((long long)((UINT64_C(1) << b) - 1));
    const __m256i bit = _mm256_set1_epi64x((long long)(UINT64_C(1) << b));
    const __m256i mark = _mm256_set1_epi64x((long long)((UINT64_C(1) << len) ^ key));
    const __m128i down = _mm_cvtsi32_si128((int)(64 - len));
    const __m256i four = _mm256_set1_epi64x(4);
    size_t half = (size_t)1 << hb;
    __m256i s = _mm256_setr_epi64x((long long)half, (long long)half + 1, (long long)half + 2,
                                   (long long)half + 3);
    for (size_t k = half; k < 2 * half; k += 4, s = _mm256_add_epi64(s, four)) {
        /* q ^ key: the mirrored slot's len bits, marked, and the key */
        __m256i qk = _mm256_xor_si256(_mm256_srl_epi64(mirror4(s), down), mark);
        __m256i parent = _mm256_loadu_si256((const __m256i *)(const void *)(top + k - half));
        __m256i e = _mm256_or_si256(_mm256_xor_si256(_mm256_andnot_si256(below, parent), bit),
                                    _mm256_and_si256(mix64x4(qk), below));
        _mm256_storeu_si256((__m256i *)(void *)(top + k), e);
    }
}

/* smpi_unit_from_bits on four lanes, stored at o, o + stride, ...: the
 * value v & ~(2^11 - 1) (53 bits from bit 11 up, exact in a double) as
 * hi 2^32 + lo, hi = v >> 32 under the exponent of 2^84 and lo = the low
 * word's bits 11 .. 31 under that of 2^52 (the uint64 conversion trick:
 * both subtractions and the sum exact), then times 2^-64, exact: the same
 * double as (v >> 11) 2^-53. */
__attribute__((target("avx2")))
static inline void units4_store(__m256i v, double *o, unsigned stride)
{
    const __m256i exp84 = _mm256_set1_epi64x(0x4530000000000000);
    const __m256i exp52 = _mm256_set1_epi64x(0x4330000000000000);
    const __m256i low21 = _mm256_set1_epi64x(0xfffff800);
    const __m256d two84_52 = _mm256_set1_pd(0x1p84 + 0x1p52);
    __m256d hi = _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(v, 32), exp84));
    __m256d lo = _mm256_castsi256_pd(_mm256_or_si256(_mm256_and_si256(v, low21), exp52));
    __m256d d = _mm256_mul_pd(_mm256_add_pd(_mm256_sub_pd(hi, two84_52), lo), _mm256_set1_pd(0x1p-64));
    __m128d d01 = _mm256_castpd256_pd128(d), d23 = _mm256_extractf128_pd(d, 1);
    _mm_storel_pd(o, d01);
    _mm_storeh_pd(o + stride, d01);
    _mm_storel_pd(o + 2 * (size_t)stride, d23);
    _mm_storeh_pd(o + 3 * (size_t)stride, d23);
}

/* Four lanes with AVX2, chosen at run time: mirror4, then units4_store. */
__attribute__((target("avx2")))
static void units_from_bits_avx2(const uint64_t *y, uint64_t count, bool mirror, double *o,
                                 unsigned stride)
{
    uint64_t n = 0;
    for (; n + 4 <= count; n += 4, o += 4 * (size_t)stride) {
        __m256i v = _mm256_loadu_si256((const __m256i *)(const void *)(y + n));
        if (mirror)
            v = mirror4(v);
        units4_store(v, o, stride);
    }
    for (; n < count; n++, o += stride)
        *o = smpi_unit_from_bits(mirror ? smpi_reverse64(y[n]) : y[n]);
}
#endif

/* y[0 .. count-1] (mirrored first if asked) to units at o, o + stride, ... */
static void units_from_bits(const uint64_t *y, uint64_t count, bool mirror, double *o,
                            unsigned stride, bool avx2)
{
#if defined(SOBOL_AVX2_PATH)
    if (avx2) {
        units_from_bits_avx2(y, count, mirror, o, stride);
        return;
    }
#else
    (void)avx2;
#endif
    uint64_t n = 0;
#if defined(__SSE2__)
    for (; n + 2 <= count; n += 2, o += 2 * (size_t)stride) {
        __m128i v = _mm_loadu_si128((const __m128i *)(const void *)(y + n));
        __m128d d = units2(mirror ? mirror2(v) : v);
        _mm_storel_pd(o, d);
        _mm_storeh_pd(o + stride, d);
    }
#endif
    for (; n < count; n++, o += stride)
        *o = smpi_unit_from_bits(mirror ? smpi_reverse64(y[n]) : y[n]);
}

/* fastowen hashes the bit-reversed value: keep the reversed value instead;
 * the hashes go to a buffer, mirrored back and converted two at a time. */
static void fill_dim_fastowen(const struct sobol_state *st, const struct sobol_dim *sd,
                              uint64_t i, uint64_t count, double *o, bool avx2)
{
    uint64_t y[FILL_CHUNK];
    uint64_t xr = smp_reverse_bits64(smp_sobol_bits(sd->col, i));
    for (uint64_t n = 0; n < count; n++) {
        y[n] = smpi_fastowen_reversed64(xr, sd->key, sd->mul);
        if (++i)
            xr ^= sd->rstep[smpi_low_bit64(i)];
    }
    units_from_bits(y, count, true, o, st->dims, avx2);
}

/*
 * Owen's flips over an aligned block of 2^L consecutive indices.  Sobol'
 * matrices are upper triangular (index bit k moves output bits 0 .. k from
 * the top), so within such a block the bits below the top L are one
 * constant, rest: its set bits, hence the runs that smpi_owen_flips64
 * hashes, are the same for every point, and only the top L bits differ.
 * The cached entry covers the runs down to the first set bit of rest; each
 * later run is the node (top L bits, rest's bits above it), hashed for all
 * points of the block by the same branch-free loop.  The same bits as
 * owen_cached.
 */
struct owen_block_runs {
    unsigned levels, runs, shift[64];  /* at most 64 - L runs below the cache */
    uint64_t keep, tail[64], mask[64];
};

static void owen_block_runs_of(const struct sobol_dim *sd, unsigned levels, uint64_t rest /* != 0 */,
                               struct owen_block_runs *br)
{
    unsigned b = smpi_top_bit64(rest);
    br->levels = levels;
    br->runs = 0;
    br->keep = ~((UINT64_C(1) << b) - 1);
    for (unsigned len = 64 - b; len < 64; br->runs++) {
        /* the node's prefix: the top L bits, then rest's bits above the run, marked */
        uint64_t q;
        br->shift[br->runs] = len - levels;
        len = smpi_owen_run(rest, len, &q, &br->mask[br->runs]);
        br->tail[br->runs] = q ^ sd->key;
    }
}

/* x[k] are the values, slot[k] their cache slots; x[k] becomes scrambled. */
static void owen_block(const struct sobol_dim *sd, const struct owen_block_runs *br, uint64_t *x,
                       const uint32_t *slot, size_t m)
{
    unsigned levels = br->levels;
    for (size_t k = 0; k < m; k++) {
        uint64_t t = x[k] >> (64 - levels);
        uint64_t flips = (sd->owen_top[slot[k]] ^ (t << (64 - levels))) & br->keep;
        for (unsigned r = 0; r < br->runs; r++)
            flips |= smpi_mix64((t << br->shift[r]) ^ br->tail[r]) & br->mask[r];
        x[k] ^= flips;
    }
}

#if defined(SOBOL_AVX2_PATH)
/*
 * m points of one block from index i (both multiples of 16), walked, hashed
 * and converted sixteen at a time.  Sobol' bits are linear in the index, so
 * for i a multiple of 16 the values of i .. i+15 are x(i) ^ x(0 .. 15) (low,
 * and mirrored rlow for the slots): no carry walk within the sixteen; the
 * next sixteen start at x(i+16) = x(i+15) ^ step[ctz(i+16)].  The hashes
 * run four lanes at a time, four vectors in flight (independent multiply
 * chains; eight in two vectors were 5% slower, twelve in three with four
 * more on the scalar multiplier beside them 15% slower).  v, vr: the value
 * of i and its mirror.  The same bits as owen_block.
 */
__attribute__((target("avx2")))
static void owen_walk_avx2(const struct sobol_dim *sd, const struct owen_block_runs *br,
                           uint64_t i, uint64_t v, uint64_t vr, uint64_t m, double *o,
                           unsigned stride)
{
    const uint64_t *top = sd->owen_top, *rl = sd->rlow;
    const uint64_t smask = (UINT64_C(1) << br->levels) - 1;
    const __m128i down = _mm_cvtsi32_si128((int)(64 - br->levels));
    const __m256i keep = _mm256_set1_epi64x((long long)br->keep);
    const __m256i low0 = _mm256_loadu_si256((const __m256i *)(const void *)sd->low);
    const __m256i low1 = _mm256_loadu_si256((const __m256i *)(const void *)(sd->low + 4));
    const __m256i low2 = _mm256_loadu_si256((const __m256i *)(const void *)(sd->low + 8));
    const __m256i low3 = _mm256_loadu_si256((const __m256i *)(const void *)(sd->low + 12));
#define OWEN_TOP4(k) _mm256_set_epi64x((long long)top[(vr ^ rl[(k) + 3]) & smask], \
                                       (long long)top[(vr ^ rl[(k) + 2]) & smask], \
                                       (long long)top[(vr ^ rl[(k) + 1]) & smask], \
                                       (long long)top[(vr ^ rl[k]) & smask])
    for (uint64_t k = 0; k < m; k += 16, o += 16 * (size_t)stride) {
        __m256i base = _mm256_set1_epi64x((long long)v);
        __m256i v0 = _mm256_xor_si256(base, low0), v1 = _mm256_xor_si256(base, low1);
        __m256i v2 = _mm256_xor_si256(base, low2);
        __m256i t0 = _mm256_srl_epi64(v0, down), t1 = _mm256_srl_epi64(v1, down);
        __m256i v3 = _mm256_xor_si256(base, low3);
        __m256i t2 = _mm256_srl_epi64(v2, down), t3 = _mm256_srl_epi64(v3, down);
        /* the cached flips: the entry is the scrambled value, v's top bits xored in */
        __m256i f0 = _mm256_and_si256(_mm256_xor_si256(OWEN_TOP4(0), _mm256_sll_epi64(t0, down)), keep);
        __m256i f1 = _mm256_and_si256(_mm256_xor_si256(OWEN_TOP4(4), _mm256_sll_epi64(t1, down)), keep);
        __m256i f2 = _mm256_and_si256(_mm256_xor_si256(OWEN_TOP4(8), _mm256_sll_epi64(t2, down)), keep);
        __m256i f3 = _mm256_and_si256(_mm256_xor_si256(OWEN_TOP4(12), _mm256_sll_epi64(t3, down)), keep);
        for (unsigned r = 0; r < br->runs; r++) {
            const __m128i sh = _mm_cvtsi32_si128((int)br->shift[r]);
            const __m256i tail = _mm256_set1_epi64x((long long)br->tail[r]);
            const __m256i mask = _mm256_set1_epi64x((long long)br->mask[r]);
            __m256i h0 = mix64x4(_mm256_xor_si256(_mm256_sll_epi64(t0, sh), tail));
            __m256i h1 = mix64x4(_mm256_xor_si256(_mm256_sll_epi64(t1, sh), tail));
            __m256i h2 = mix64x4(_mm256_xor_si256(_mm256_sll_epi64(t2, sh), tail));
            __m256i h3 = mix64x4(_mm256_xor_si256(_mm256_sll_epi64(t3, sh), tail));
            f0 = _mm256_or_si256(f0, _mm256_and_si256(h0, mask));
            f1 = _mm256_or_si256(f1, _mm256_and_si256(h1, mask));
            f2 = _mm256_or_si256(f2, _mm256_and_si256(h2, mask));
            f3 = _mm256_or_si256(f3, _mm256_and_si256(h3, mask));
        }
        units4_store(_mm256_xor_si256(v0, f0), o, stride);
        units4_store(_mm256_xor_si256(v1, f1), o + 4 * (size_t)stride, stride);
        units4_store(_mm256_xor_si256(v2, f2), o + 8 * (size_t)stride, stride);
        units4_store(_mm256_xor_si256(v3, f3), o + 12 * (size_t)stride, stride);
        if ((i += 16) != 0) {
            unsigned c = smpi_low_bit64(i);
            v ^= sd->low[15] ^ sd->step[c];
            vr ^= sd->rlow[15] ^ sd->rstep[c];
        }
    }
#undef OWEN_TOP4
}

/* The points of a block below 2^L (rest zero), sixteen at a time from a
 * multiple of 16 as in owen_walk_avx2: each is its cached value. */
__attribute__((target("avx2")))
static void top_walk_avx2(const struct sobol_dim *sd, unsigned levels, uint64_t i, uint64_t vr,
                          uint64_t m, double *o, unsigned stride)
{
    const uint64_t *top = sd->owen_top, *rl = sd->rlow;
    const uint64_t smask = (UINT64_C(1) << levels) - 1;
    for (uint64_t k = 0; k < m; k += 16, o += 16 * (size_t)stride) {
        for (unsigned q = 0; q < 16; q += 4)
            units4_store(_mm256_set_epi64x((long long)top[(vr ^ rl[q + 3]) & smask],
                                           (long long)top[(vr ^ rl[q + 2]) & smask],
                                           (long long)top[(vr ^ rl[q + 1]) & smask],
                                           (long long)top[(vr ^ rl[q]) & smask]),
                         o + q * (size_t)stride, stride);
        if ((i += 16) != 0)
            vr ^= sd->rlow[15] ^ sd->rstep[smpi_low_bit64(i)];
    }
}
#endif

/*
 * Past 2^L points the cache stops fitting the nearer caches and, but for
 * dimension 0, its slots are read out of order: the next chunk's entries
 * are fetched ahead.  Index bit k moves the slot's bits 0 .. k only (the
 * matrices are upper triangular), so the FILL_CHUNK = 2^9 indices of an
 * aligned chunk read one aligned run of 2^9 slots: 4 KiB, 64 lines.
 */
static void prefetch_slots(const struct sobol_dim *sd, unsigned levels, uint64_t next)
{
#if defined(__GNUC__)
    if (levels < 9 || (next & (FILL_CHUNK - 1)) || next >> levels == 0)
        return;   /* below 2^L: the look-ups are the whole work, left to the hardware */
    uint64_t smask = (UINT64_C(1) << levels) - 1;
    const uint64_t *run = sd->owen_top + (smpi_reverse64(smp_sobol_bits(sd->col, next)) & smask &
                                          ~(uint64_t)(FILL_CHUNK - 1));
    for (unsigned k = 0; k < FILL_CHUNK; k += 8)
        __builtin_prefetch(run + k, 0, 3);
#else
    (void)sd, (void)levels, (void)next;
#endif
}

/* count points of one block from index i, value v, mirror vr: the carry
 * walk, then owen_block, then the conversion. */
static void owen_points(const struct sobol_dim *sd, const struct owen_block_runs *br, uint64_t i,
                        uint64_t v, uint64_t vr, uint64_t count, double *o, unsigned stride, bool avx2)
{
    uint64_t x[FILL_CHUNK];
    uint32_t slot[FILL_CHUNK];
    uint64_t smask = (UINT64_C(1) << br->levels) - 1;
    for (uint64_t k = 0; k < count; k++) {
        x[k] = v;
        slot[k] = (uint32_t)(vr & smask);
        if (++i) {
            unsigned c = smpi_low_bit64(i);
            v ^= sd->step[c];
            vr ^= sd->rstep[c];
        }
    }
    owen_block(sd, br, x, slot, (size_t)count);
    units_from_bits(x, count, false, o, stride, avx2);
}

/* Owen with the cache, block by block (a chunk of at most FILL_CHUNK
 * points spans few blocks).  Where rest is zero (every block below 2^L) a
 * point is its cached scrambled value: the walk keeps only the mirror vr,
 * whose low L bits are the slot.  Elsewhere the runs below the cache are
 * hashed: with AVX2, sixteen points at a time from a multiple of 16 (the few
 * before and after by owen_points). */
static void fill_dim_owen(const struct sobol_state *st, const struct sobol_dim *sd,
                          uint64_t i, uint64_t count, double *o, bool avx2)
{
    unsigned levels = st->owen_levels, stride = st->dims;
    uint64_t low = ~UINT64_C(0) >> levels, smask = (UINT64_C(1) << levels) - 1;
    prefetch_slots(sd, levels, i + count);
    for (uint64_t n = 0; n < count;) {
        uint64_t left = (UINT64_C(1) << levels) - (i & smask);
        uint64_t m = count - n < left ? count - n : left;
        uint64_t v = smp_sobol_bits(sd->col, i), vr = smpi_reverse64(v), rest = v & low;
        double *out = o + n * stride;
        n += m;
        if (!rest) {
            uint64_t body = 0;
            for (uint64_t k = 0; k < m; k++, out += stride) {
#if defined(SOBOL_AVX2_PATH)
                if (avx2 && levels >= 4 && !(i & 15) && (body = (m - k) & ~UINT64_C(15))) {
                    top_walk_avx2(sd, levels, i, vr, body, out, stride);
                    i += body;
                    out += body * stride;
                    k += body;
                    vr = smpi_reverse64(smp_sobol_bits(sd->col, i));
                    if (k == m)
                        break;
                }
#endif
                *out = smpi_unit_from_bits(sd->owen_top[vr & smask]);
                if (++i)
                    vr ^= sd->rstep[smpi_low_bit64(i)];
            }
            (void)body;
            continue;
        }
        struct owen_block_runs br;
        owen_block_runs_of(sd, levels, rest, &br);
#if defined(SOBOL_AVX2_PATH)
        if (avx2 && levels >= 4) {
            /* a block of 2^L >= 16 points: its multiples of 16 stay within it */
            uint64_t head = (16 - (i & 15)) & 15;
            head = head < m ? head : m;
            uint64_t body = (m - head) & ~UINT64_C(15);
            if (head) {
                owen_points(sd, &br, i, v, vr, head, out, stride, avx2);
                i += head;
                out += head * stride;
                m -= head;
                v = smp_sobol_bits(sd->col, i);
                vr = smpi_reverse64(v);
            }
            if (body) {
                owen_walk_avx2(sd, &br, i, v, vr, body, out, stride);
                i += body;
                out += body * stride;
                m -= body;
                v = smp_sobol_bits(sd->col, i);
                vr = smpi_reverse64(v);
            }
        }
#endif
        if (m) {
            owen_points(sd, &br, i, v, vr, m, out, stride, avx2);
            i += m;
        }
    }
}

struct fill_ctx {
    const struct sobol_state *st;
    bool avx2;
};

static void fill_chunk(const void *ctx, uint64_t start, uint64_t count, double *out)
{
    const struct fill_ctx *fc = ctx;
    const struct sobol_state *st = fc->st;
    for (unsigned j = 0; j < st->dims; j++) {
        const struct sobol_dim *sd = &st->d[j];
        switch (st->scramble) {
        case SMP_SCRAMBLE_SHIFT: fill_dim(st, sd, SMP_SCRAMBLE_SHIFT, start, count, out + j); break;
        case SMP_SCRAMBLE_XOR: fill_dim(st, sd, SMP_SCRAMBLE_XOR, start, count, out + j); break;
        case SMP_SCRAMBLE_OWEN:
            if (st->owen_levels > 0)
                fill_dim_owen(st, sd, start, count, out + j, fc->avx2);
            else
                fill_dim(st, sd, SMP_SCRAMBLE_OWEN, start, count, out + j);
            break;
        case SMP_SCRAMBLE_FASTOWEN: fill_dim_fastowen(st, sd, start, count, out + j, fc->avx2); break;
        default: fill_dim(st, sd, SMP_SCRAMBLE_NONE, start, count, out + j); break;
        }
    }
}

int smpi_sobol_owen_cache_isa(smp_sampler *s, int isa)
{
    struct sobol_state *st = s->state;
    if (st->scramble != SMP_SCRAMBLE_OWEN || st->owen_levels == 0)
        return SMP_OK;
    for (unsigned j = 0; j < st->dims; j++) {
        int rc = build_owen_top(&st->d[j], st->owen_levels, use_avx2(isa));
        if (rc != SMP_OK)
            return rc;
    }
    return SMP_OK;
}

void smpi_sobol_fill_isa(const smp_sampler *s, uint64_t start, uint64_t count, double *out, int isa)
{
    const struct sobol_state *st = s->state;
    struct fill_ctx fc = { st, use_avx2(isa) };
    smpi_fill_in_chunks(&fc, st->dims, FILL_CHUNK, start, count, out, fill_chunk);
}

static void sobol_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    smpi_sobol_fill_isa(s, start, count, out, SMPI_SOBOL_ISA_BEST);
}

static void sobol_fini(smp_sampler *s)
{
    sobol_free_state(s->state);
}

#define SOBOL_SCRAMBLES (SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_SHIFT) | \
    SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_XOR) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_OWEN) | \
    SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_FASTOWEN))

/* The dimensions of the build's table (make SMP_SOBOL_DIMS=D), as text */
#include "sequence/sobol_table.h"
#define SOBOL_DIMS_STR(d) #d
#define SOBOL_DIMS_XSTR(d) SOBOL_DIMS_STR(d)
#define SOBOL_DIMS_TEXT SOBOL_DIMS_XSTR(SMP_SOBOL_DIMS)

const struct smp_family smp_family_sobol = {
    .info = { "sobol", NULL, "Sobol' sequence, Joe-Kuo direction numbers (" SOBOL_DIMS_TEXT " dimensions)",
              SMP_KIND_SEQUENCE, SMP_SOBOL_DIMS, 0, 1, SOBOL_SCRAMBLES, UINT64_MAX },
    .init = sobol_init,
    .value = sobol_value,
    .fill = sobol_fill,
    .fini = sobol_fini,
};

/*
 * zerotwo: Kollig and Keller, "Efficient Multidimensional Sampling" (2002),
 * as in pbrt-v3's ZeroTwoSequenceSampler.  Dimensions go in pairs (2k, 2k+1);
 * every pair is Sobol' dimensions 0 and 1, a (0,2)-sequence, scrambled with
 * its own seed and with its points shuffled within each aligned block of 2^m
 * indices (2^m >= N), so the pairs are decorrelated while each block of each
 * pair stays a (0,m,2)-net.
 */
struct zerotwo_state {
    unsigned block_bits;
    struct sobol_state *sobol;
};

static unsigned zerotwo_dim(unsigned j)
{
    return j & 1u;
}

static int zerotwo_init(smp_sampler *s)
{
    struct zerotwo_state *zt = calloc(1, sizeof *zt);
    if (!zt)
        return SMP_ENOMEM;
    s->state = zt;
    while ((UINT64_C(1) << zt->block_bits) < s->params.n)
        zt->block_bits++;
    /* the Sobol' state is made in a copy of s whose state starts empty: a
     * copy still holding zt would hand zt back as the Sobol' state when
     * sobol_state_new fails before setting it (zerotwo_fini then freed zt
     * as a sobol_state, past its end, and again as itself) */
    smp_sampler tmp = *s;
    tmp.state = NULL;
    int rc = sobol_state_new(&tmp, s->params.dims, zerotwo_dim);
    zt->sobol = tmp.state;
    return rc;
}

/* A keyed bijection of m-bit integers: three rounds of xor, odd multiply
 * and xorshift, their keys drawn from the (pair, block) hash. */
struct shuffle_key { uint64_t round[3]; };

static struct shuffle_key shuffle_key_of(uint64_t seed, unsigned pair, uint64_t block)
{
    struct shuffle_key k;
    uint64_t h = smpi_hash3(seed, pair, block);
    for (int r = 0; r < 3; r++)
        k.round[r] = h = smpi_mix64(h);
    return k;
}

static inline uint64_t shuffle_index(uint64_t v, unsigned m, const struct shuffle_key *k)
{
    if (m == 0)
        return v;
    uint64_t mask = (UINT64_C(1) << m) - 1;
    for (int r = 0; r < 3; r++) {
        v = ((v ^ k->round[r]) * ((k->round[r] >> 17) | 1u)) & mask;
        v ^= v >> ((m + 1) / 2);
    }
    return v;
}

/* Pair member dim of point i: the Sobol' point of the shuffled index. */
static inline double zerotwo_at(const struct zerotwo_state *zt, unsigned dim, uint64_t i,
                                const struct shuffle_key *k)
{
    const struct sobol_state *st = zt->sobol;
    unsigned m = zt->block_bits;
    uint64_t j = (i >> m << m) | shuffle_index(i & ((UINT64_C(1) << m) - 1), m, k);
    const struct sobol_dim *sd = &st->d[dim];
    /* Sobol' dimension 0 is the identity matrix: its bits are j reversed */
    uint64_t x = dim & 1u ? smp_sobol_bits(sd->col, j) : smp_reverse_bits64(j);
    return smpi_unit_from_bits(scramble_bits(st, sd, x));
}

static double zerotwo_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct zerotwo_state *zt = s->state;
    if (dim >= zt->sobol->dims)
        return 0.0;
    struct shuffle_key k = shuffle_key_of(s->params.seed, dim >> 1, i >> zt->block_bits);
    return zerotwo_at(zt, dim, i, &k);
}

/* The keys change once a block: draw them once per (pair, block). */
static void zerotwo_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct zerotwo_state *zt = s->state;
    unsigned dims = zt->sobol->dims, m = zt->block_bits;
    for (unsigned dim = 0; dim < dims; dim++) {
        uint64_t block = start >> m;
        struct shuffle_key k = shuffle_key_of(s->params.seed, dim >> 1, block);
        for (uint64_t n = 0; n < count; n++) {
            uint64_t i = start + n;
            if (i >> m != block)
                k = shuffle_key_of(s->params.seed, dim >> 1, block = i >> m);
            out[n * dims + dim] = zerotwo_at(zt, dim, i, &k);
        }
    }
}

static void zerotwo_fini(smp_sampler *s)
{
    struct zerotwo_state *zt = s->state;
    if (zt)
        sobol_free_state(zt->sobol);
    free(zt);
}

#define ZEROTWO_SCRAMBLES (SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_XOR) | \
    SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_OWEN) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_FASTOWEN))

const struct smp_family smp_family_zerotwo = {
    .info = { "zerotwo", "02", "(0,2)-sequence in shuffled, scrambled pairs (Kollig-Keller 2002)",
              SMP_KIND_SEQUENCE, 65536, 1, 0, ZEROTWO_SCRAMBLES, UINT64_C(1) << 62 },
    .init = zerotwo_init,
    .value = zerotwo_value,
    .fill = zerotwo_fill,
    .fini = zerotwo_fini,
};
