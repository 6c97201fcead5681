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

static uint64_t halton_bits(const smp_pixel_sampler *s, uint32_t px, uint32_t py, uint64_t index,
                            unsigned dim, uint64_t key)
{
    uint64_t a = mirror(px % s->h_s2, 2, s->h_j), b = mirror(py % s->h_s3, 3, s->h_k);
    uint64_t off = (a * s->h_off2 + b * s->h_off3) % s->h_stride;
    uint64_t idx = off + (index % s->max_index) * s->h_stride;
    double v;
    /* inside the pixel, a scramble keyed by the pixel too (see sobol) */
    if (dim == 0)
        v = smp_owen_radical_inverse(2, idx >> s->h_j, smpi_pixel_key(key, px, py));
    else if (dim == 1)
        v = smp_owen_radical_inverse(3, idx / s->h_s3, smpi_mix64(smpi_pixel_key(key, px, py)));
    else
        v = smp_owen_radical_inverse(smp_prime(dim), idx, smpi_mix64(key + dim));
    return (uint64_t)(v * 0x1p64);
}

const struct smpi_pixel_backend smpi_pixel_halton_be = {
    { "halton", "one Halton sequence over the image (pbrt-v4's HaltonSampler), Owen-scrambled", 1, 0 },
    halton_init, halton_bits,
};
