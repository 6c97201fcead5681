/* halton: one Halton sequence over the image, as pbrt-v4's HaltonSampler.
 * Dimensions 0 and 1 (bases 2 and 3), scaled by 2^j >= min(width, 128) and
 * 3^k >= min(height, 128), index the pixel: point idx lies in pixel
 * (a, b) of that 2^j x 3^k tile when its j lowest base-2 digits, mirrored,
 * are a and its k lowest base-3 digits, mirrored, are b -- two congruences
 * on idx, solved by the Chinese remainder theorem: a pixel's samples are
 * idx = offset + i 2^j 3^k.  Inside the pixel the position is Phi_2(idx >> j),
 * Phi_3(idx / 3^k) (Phi_b(idx) b^k minus its integer part).  Dimension d >= 2
 * is Phi of the d-th prime.  Every value is Owen-scrambled (nested uniform
 * digit permutations, smp_owen_radical_inverse): dimensions 0 and 1 by a
 * hash of (key, pixel), the others by a hash of (key, dim). */
#include <stdlib.h>

#include "pixel/pixel_impl.h"

/* x^-1 mod m for coprime x, m (extended Euclid). */
static uint64_t inverse_mod(uint64_t x, uint64_t m)
{
    int64_t r0 = (int64_t)m, r1 = (int64_t)(x % m), t0 = 0, t1 = 1;
    while (r1) {
        int64_t q = r0 / r1, t;
        t = r0 - q * r1; r0 = r1; r1 = t;
        t = t0 - q * t1; t0 = t1; t1 = t;
    }
    return (uint64_t)(t0 < 0 ? t0 + (int64_t)m : t0);
}

static int halton_init(smp_pixel_sampler *s)
{
    if (s->p.dims > smp_prime_count())
        return SMP_EINVAL;
    uint32_t w = s->p.width < 128 ? s->p.width : 128, h = s->p.height < 128 ? s->p.height : 128;
    s->h_j = 0, s->h_k = 0, s->h_s2 = 1, s->h_s3 = 1;
    while (s->h_s2 < w)
        s->h_s2 *= 2, s->h_j++;
    while (s->h_s3 < h)
        s->h_s3 *= 3, s->h_k++;
    s->h_stride = s->h_s2 * s->h_s3;
    /* offset = a' s3 (s3^-1 mod s2) + b' s2 (s2^-1 mod s3)  (mod stride) */
    s->h_off2 = s->h_s3 * (s->h_s2 > 1 ? inverse_mod(s->h_s3, s->h_s2) : 0);
    s->h_off3 = s->h_s2 * (s->h_s3 > 1 ? inverse_mod(s->h_s2, s->h_s3) : 0);
    s->max_index = (UINT64_MAX - s->h_stride) / s->h_stride;
    /* each dimension's radix (digit weights, reciprocals) once here, not at
     * every value as smp_owen_radical_inverse does: the same values */
    s->rad = malloc(s->p.dims * sizeof *s->rad);
    if (!s->rad)
        return SMP_ENOMEM;
    for (unsigned d = 0; d < s->p.dims; d++)
        smpi_radix_init(&s->rad[d], d == 0 ? 2 : d == 1 ? 3 : smp_prime(d));
    return SMP_OK;
}

/* The k lowest base-b digits mirrored: the residue whose radical inverse
 * starts with the digits of v (most significant first). */
static uint64_t mirror(uint64_t v, unsigned b, unsigned k)
{
    uint64_t r = 0;
    for (unsigned l = 0; l < k; l++, v /= b)
        r = r * b + v % b;
    return r;
}

/* smpi_radix_owen's value (lib/sequence/radical_inverse.c: the same node
 * keys, permutations and head and tail sums, so the same bits) in one pass
 * with no digit array: the digits of i by reciprocal multiplication below
 * 2^31, each permuted as it comes.  A base up to 64 is permuted inline: the
 * first d + 1 steps of the keyed forward Fisher-Yates shuffle, all that
 * position d needs; in base 2 that is one step, a swap when the key's top
 * bit is set (smpi_bounded(key, 2) is that bit), i.e. d XOR the bit. */
static inline unsigned permute_digit(unsigned d, unsigned base, uint64_t key)
{
    if (base == 2)
        return d ^ (unsigned)(key >> 63);
    if (base > 64)
        return smpi_hashed_digit_permute(d, base, key);
    return smpi_shuffled_small_permute(d, base, key);
}

static double owen_ri(const struct smpi_radix *r, uint64_t i, uint64_t seed)
{
    unsigned b = r->base;
    uint64_t head = 0, tail = 0, low = 0, pw = 1;
    uint64_t prefix_key = smpi_mix64(seed ^ smpi_mix64(0));
    for (unsigned k = 1; k <= r->digits; k++) {
        uint64_t q = i < (UINT64_C(1) << 31) ? (i * r->recip) >> r->recip_shift : i / b;
        unsigned dk = (unsigned)(i - q * b);
        i = q;
        uint64_t key = smpi_mix64(prefix_key + k * 0x9e3779b97f4a7c15u);
        uint64_t pd = permute_digit(dk, b, key);
        if (dk) {
            low += dk * pw;
            prefix_key = smpi_mix64(seed ^ smpi_mix64(low));
        }
        pw *= b;
        if (k <= r->head)
            head += pd * r->weight[k - 1];
        else
            tail += pd * r->weight[k - 1];
    }
    return smpi_radix_value(r, head, tail);
}

/* The index in the image's sequence of sample `index` of pixel (px, py). */
static inline uint64_t halton_index(const smp_pixel_sampler *s, uint32_t px, uint32_t py,
                                    uint64_t index)
{
    uint64_t a = mirror(px % s->h_s2, 2, s->h_j), b = mirror(py % s->h_s3, 3, s->h_k);
    uint64_t off = (a * s->h_off2 + b * s->h_off3) % s->h_stride;
    return off + (index < s->max_index ? index : index % s->max_index) * s->h_stride;
}

/* key: the pixel's key for dimensions 0 and 1, the domain's for the others */
static inline uint64_t halton_value(const smp_pixel_sampler *s, uint64_t idx, unsigned dim,
                                    uint64_t key)
{
    double v;
    /* inside the pixel, a scramble keyed by the pixel too (see sobol) */
    if (dim == 0)
        v = owen_ri(&s->rad[0], idx >> s->h_j, key);
    else if (dim == 1)
        v = owen_ri(&s->rad[1], idx / s->h_s3, smpi_mix64(key));
    else
        v = owen_ri(&s->rad[dim], idx, smpi_mix64(key + dim));
    return (uint64_t)(v * 0x1p64);
}

static uint64_t halton_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                            unsigned dim, uint64_t key)
{
    return halton_value(s, halton_index(s, px, py, index), dim, key);
}

static void halton_pair(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                        unsigned j, uint64_t key, uint64_t out[2])
{
    uint64_t idx = halton_index(s, px, py, index);
    out[0] = halton_value(s, idx, 2 * j, key);
    out[1] = halton_value(s, idx, 2 * j + 1, key);
}

const struct smpi_pixel_backend smpi_pixel_halton_be = {
    { "halton", "one Halton sequence over the image (pbrt-v4's HaltonSampler), Owen-scrambled", 1, 0 },
    halton_init, halton_bits, SMPI_PK_LOW2, halton_pair,
};
