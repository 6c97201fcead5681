/* The radical-inverse samplers: van der Corput, Halton, Hammersley and their
 * Zaremba-folded forms (PBRT 7.4).  Dimension j of Halton is Phi in the j-th
 * prime; Hammersley's first coordinate is (i + 1/2) / N and its others are
 * Halton's.  Random access sums the digits of i found by division; the batch
 * path keeps the digits in an odometer and updates only the digits that
 * change, with the same integer sums, so it gives the same bits. */
#include <stdlib.h>

#include "hash.h"
#include "radix.h"
#include "sampler_impl.h"

enum digit_map { MAP_PLAIN, MAP_PERM, MAP_FOLD, MAP_OWEN };

struct halton_dim {
    struct smp_radix r;
    uint16_t *perm;          /* MAP_PERM: digits * base entries */
    uint64_t owen_seed;
    double shift;            /* Cranley-Patterson offset, 0 when unshifted */
    /* The batch path's lowest digits taken together: i mod low_count, with
     * low_count = b^low_digits <= 256, and their head sums (b <= 256 only). */
    unsigned low_digits, low_count;
    uint64_t *low_head;
};

struct halton_state {
    int hammersley;          /* dimension 0 is (i + 1/2) / N */
    enum digit_map map;
    unsigned dims;
    double two_n;            /* 2N, for Hammersley */
    struct halton_dim d[];
};

/* A family variant: first coordinate and digit map. */
struct halton_kind {
    int hammersley;
    int folded;
};

static inline uint64_t mapped_digit(const struct halton_dim *hd, enum digit_map map,
                                    unsigned k, unsigned d);

/* The head sums of every combination of the lowest digits (small bases):
 * the batch path's inner loop then runs over b^L indices with one look-up. */
static int build_low_digits(struct halton_dim *hd, enum digit_map map)
{
    unsigned b = hd->r.base;
    hd->low_digits = 1;
    hd->low_count = b;
    if (b > 256)
        return SMP_OK;
    while (hd->low_count * b <= 256) {
        hd->low_count *= b;
        hd->low_digits++;
    }
    hd->low_head = malloc(hd->low_count * sizeof *hd->low_head);
    if (!hd->low_head)
        return SMP_ENOMEM;
    for (unsigned v = 0; v < hd->low_count; v++) {
        uint64_t head = 0, tail = 0;
        for (unsigned k = 1, u = v; k <= hd->low_digits; k++, u /= b)
            smp_radix_add(&hd->r, k, mapped_digit(hd, map, k, u % b), &head, &tail);
        hd->low_head[v] = head;
    }
    return SMP_OK;
}

static int halton_dim_init(struct halton_dim *hd, unsigned base, enum digit_map map,
                           uint64_t seed, unsigned j, int shifted)
{
    smp_radix_init(&hd->r, base);
    if (shifted)
        hd->shift = smp_unit_from_bits(smp_hash3(seed, j, 0x7368696674u));
    hd->owen_seed = smp_hash3(seed, j, 0x6f77656eu);
    if (map == MAP_PERM) {
        hd->perm = malloc((size_t)hd->r.digits * base * sizeof *hd->perm);
        if (!hd->perm)
            return SMP_ENOMEM;
        /* an independent random permutation per (dimension, digit position) */
        for (unsigned k = 0; k < hd->r.digits; k++)
            smp_digit_permutation(base, smp_hash3(seed, j, 0x7065726du), k,
                                  hd->perm + (size_t)k * base);
    }
    return map == MAP_OWEN ? SMP_OK : build_low_digits(hd, map);
}

static int halton_init_kind(smp_sampler *s, struct halton_kind kind)
{
    const struct smp_params *p = &s->params;
    struct halton_state *st = calloc(1, sizeof *st + (size_t)p->dims * sizeof st->d[0]);
    if (!st)
        return SMP_ENOMEM;
    s->state = st;
    st->hammersley = kind.hammersley;
    st->dims = p->dims;
    st->two_n = 2.0 * (double)p->n;
    st->map = kind.folded ? MAP_FOLD : p->scramble == SMP_SCRAMBLE_XOR ? MAP_PERM
            : p->scramble == SMP_SCRAMBLE_OWEN ? MAP_OWEN : MAP_PLAIN;
    int shifted = p->scramble == SMP_SCRAMBLE_SHIFT;
    for (unsigned j = 0; j < p->dims; j++) {
        unsigned prime = smp_prime(kind.hammersley ? (j ? j - 1 : 0) : j);
        int rc = halton_dim_init(&st->d[j], prime, st->map, p->seed, j, shifted);
        if (rc != SMP_OK)
            return rc;
    }
    if (kind.hammersley && shifted)
        st->d[0].shift = smp_unit_from_bits(smp_hash3(p->seed, 0, 0x7368696674u));
    return SMP_OK;
}

static double shifted(double v, double shift)
{
    if (shift == 0.0)
        return v;
    double w = v + shift;
    if (w >= 1.0)
        w -= 1.0;   /* exact (Sterbenz) */
    return w < SMP_ONE_MINUS_EPSILON ? w : SMP_ONE_MINUS_EPSILON;
}

/* Hammersley's first coordinate: one correctly rounded division (N <= 2^52). */
static double hammersley_first(const struct halton_state *st, uint64_t i)
{
    return (2.0 * (double)i + 1.0) / st->two_n;
}

static double radix_value(const struct halton_state *st, const struct halton_dim *hd, uint64_t i)
{
    unsigned b = hd->r.base;
    switch (st->map) {
    case MAP_PERM: return smp_scrambled_radical_inverse(b, i, hd->perm);
    case MAP_FOLD: return smp_folded_radical_inverse(b, i);
    case MAP_OWEN: return smp_owen_radical_inverse(b, i, hd->owen_seed);
    default: return smp_radical_inverse(b, i);
    }
}

static double halton_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct halton_state *st = s->state;
    if (dim >= st->dims)
        return 0.0;
    const struct halton_dim *hd = &st->d[dim];
    double v = st->hammersley && dim == 0 ? hammersley_first(st, i) : radix_value(st, hd, i);
    return shifted(v, hd->shift);
}

/* The mapped value of digit d at position k (1-based). */
static inline uint64_t mapped_digit(const struct halton_dim *hd, enum digit_map map,
                                    unsigned k, unsigned d)
{
    unsigned b = hd->r.base;
    if (map == MAP_PERM)
        return hd->perm[(size_t)(k - 1) * b + d];
    if (map == MAP_FOLD) {
        unsigned f = d + (k - 1) % b;   /* (k - 1) % b: k <= 64, rarely taken */
        return f >= b ? f - b : f;
    }
    return d;
}

/* Digit odometer over consecutive indices for one dimension (strided out). */
struct odometer {
    unsigned digit[SMP_RADIX_MAX_DIGITS];
    uint64_t head, tail;
};

static void odometer_start(struct odometer *od, const struct halton_dim *hd, enum digit_map map,
                           uint64_t i)
{
    od->head = od->tail = 0;
    for (unsigned k = 1; k <= hd->r.digits; k++) {
        od->digit[k - 1] = (unsigned)(i % hd->r.base);
        i /= hd->r.base;
        smp_radix_add(&hd->r, k, mapped_digit(hd, map, k, od->digit[k - 1]), &od->head, &od->tail);
    }
}

/* i -> i+1: digit 1 turns, carries move on. */
static void odometer_step(struct odometer *od, const struct halton_dim *hd, enum digit_map map)
{
    const struct smp_radix *r = &hd->r;
    for (unsigned k = 1; k <= r->digits; k++) {
        unsigned d = od->digit[k - 1], nd = d + 1 == r->base ? 0 : d + 1;
        od->digit[k - 1] = nd;
        uint64_t *sum = k <= r->head ? &od->head : &od->tail;
        *sum += (mapped_digit(hd, map, k, nd) - mapped_digit(hd, map, k, d)) * r->weight[k - 1];
        if (nd != 0)
            return;
    }
}

/* The low digits' head sum for their combined value v (0 .. low_count-1). */
static inline uint64_t low_sum(const struct halton_dim *hd, const uint16_t *perm1, uint64_t w1,
                               unsigned v)
{
    if (hd->low_head)
        return hd->low_head[v];
    return (perm1 ? perm1[v] : v) * w1;
}

/* The batch path: the lowest digits run through their values with one
 * look-up a point; the odometer carries at the end of each run. */
static void fill_radix_dim(const struct halton_state *st, const struct halton_dim *hd,
                           uint64_t start, uint64_t count, double *out)
{
    const struct smp_radix *r = &hd->r;
    const uint16_t *perm1 = st->map == MAP_PERM ? hd->perm : NULL; /* else identity */
    unsigned stride = st->dims, L = hd->low_digits, B = hd->low_count;
    uint64_t w1 = r->weight[0];
    double hs = r->head_scale, ts = r->tail_scale, hs_hi = r->hs_hi, hs_lo = r->hs_lo;
    double shift = hd->shift;
    struct odometer od;
    odometer_start(&od, hd, st->map, start);
    for (uint64_t n = 0; n < count;) {
        unsigned v = 0;
        for (unsigned k = L; k >= 1; k--)
            v = v * r->base + od.digit[k - 1];
        uint64_t others = od.head - low_sum(hd, perm1, w1, v);
        uint64_t run = B - v < count - n ? B - v : count - n;
        double *o = out + n * stride;
        for (uint64_t k = 0; k < run; k++, o += stride) {
            uint64_t head = others + low_sum(hd, perm1, w1, v + (unsigned)k);
            *o = shifted(smp_radix_value_of(head, od.tail, hs, ts, hs_hi, hs_lo), shift);
        }
        n += run;
        if (n < count) {
            /* the low digits at b-1, then one step carries them all */
            for (unsigned k = 1; k <= L; k++)
                od.digit[k - 1] = r->base - 1;
            od.head = others + low_sum(hd, perm1, w1, B - 1);
            odometer_step(&od, hd, st->map);
        }
    }
}

static void halton_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct halton_state *st = s->state;
    for (unsigned j = 0; j < st->dims; j++) {
        const struct halton_dim *hd = &st->d[j];
        if ((st->hammersley && j == 0) || st->map == MAP_OWEN) {
            for (uint64_t n = 0; n < count; n++)
                out[n * st->dims + j] = halton_value(s, start + n, j);
        } else {
            fill_radix_dim(st, hd, start, count, out + j);
        }
    }
}

static void halton_fini(smp_sampler *s)
{
    struct halton_state *st = s->state;
    if (!st)
        return;
    for (unsigned j = 0; j < st->dims; j++) {
        free(st->d[j].perm);
        free(st->d[j].low_head);
    }
    free(st);
}

static int init_halton(smp_sampler *s) { return halton_init_kind(s, (struct halton_kind){0, 0}); }
static int init_hammersley(smp_sampler *s) { return halton_init_kind(s, (struct halton_kind){1, 0}); }
static int init_halton_zaremba(smp_sampler *s) { return halton_init_kind(s, (struct halton_kind){0, 1}); }
static int init_hammersley_zaremba(smp_sampler *s) { return halton_init_kind(s, (struct halton_kind){1, 1}); }

#define RI_SCRAMBLES (SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_SHIFT) | \
    SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_XOR) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_OWEN))
#define FOLDED_SCRAMBLES (SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_SHIFT))
#define SMP_PRIME_COUNT_DIMS 1024u
#define HAMMERSLEY_MAX_N (UINT64_C(1) << 52)

const struct smp_family smp_family_vdc = {
    .info = { "vdc", "vandercorput", "van der Corput sequence, radical inverse in base 2",
              SMP_KIND_SEQUENCE, 1, 0, 1, RI_SCRAMBLES, UINT64_MAX },
    .init = init_halton, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_halton = {
    .info = { "halton", NULL, "Halton sequence, radical inverses in the first 1024 primes",
              SMP_KIND_SEQUENCE, SMP_PRIME_COUNT_DIMS, 0, 1, RI_SCRAMBLES, UINT64_MAX },
    .init = init_halton, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_hammersley = {
    .info = { "hammersley", NULL, "Hammersley set: (i + 1/2) / N, then Halton's radical inverses",
              SMP_KIND_SEQUENCE, SMP_PRIME_COUNT_DIMS + 1, 1, 0, RI_SCRAMBLES, HAMMERSLEY_MAX_N },
    .init = init_hammersley, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_halton_zaremba = {
    .info = { "halton-zaremba", NULL, "Halton sequence with Zaremba's folded radical inverse",
              SMP_KIND_SEQUENCE, SMP_PRIME_COUNT_DIMS, 0, 1, FOLDED_SCRAMBLES, UINT64_MAX },
    .init = init_halton_zaremba, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_hammersley_zaremba = {
    .info = { "hammersley-zaremba", NULL, "Hammersley set with Zaremba's folded radical inverse",
              SMP_KIND_SEQUENCE, SMP_PRIME_COUNT_DIMS + 1, 1, 0, FOLDED_SCRAMBLES, HAMMERSLEY_MAX_N },
    .init = init_hammersley_zaremba, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};
