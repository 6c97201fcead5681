/* The radical-inverse samplers: van der Corput, Halton, Hammersley and their
 * Zaremba-folded forms (PBRT 7.4).  Dimension j of Halton is Phi in the j-th
 * prime; Hammersley's first coordinate is (i + 1/2) / N and its others are
 * Halton's.  Random access sums the digits of i (radix.h); the batch path
 * keeps the digits in an odometer and updates only the digits that change,
 * with the same integer sums, so it gives the same bits. */
#include <stdlib.h>

#include "core/hash.h"
#include "sequence/chunked_fill.h"
#include "sequence/radix.h"
#include "core/sampler_impl.h"

enum digit_map { MAP_PLAIN, MAP_PERM, MAP_FOLD, MAP_OWEN };

struct halton_dim {
    struct smpi_radix r;
    uint16_t *perm;          /* MAP_PERM: digits * base entries */
    uint64_t owen_seed;
    double shift;            /* Cranley-Patterson offset, 0 when unshifted */
    /* Digits in groups of low_digits, a group's value below low_count =
     * b^low_digits <= 256 (b <= 256 only): group[(g * low_count + v) * 2]
     * and [.. + 1] are the head and tail sums of group g holding v, and
     * zeros[2g], zeros[2g + 1] those of groups g.. all zero.  The batch
     * path runs through group 0; random access adds one entry a group. */
    unsigned low_digits, low_count, groups;
    uint64_t *group, *zeros;
    /* groups by reciprocal multiplication within chunks below 2^31 */
    unsigned chunk_groups, recip_shift;
    uint64_t chunk, recip;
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

/* The head and tail sums of every value of every group of digits (small
 * bases), and of the all-zero tails. */
static int build_groups(struct halton_dim *hd, enum digit_map map)
{
    const struct smpi_radix *r = &hd->r;
    unsigned b = r->base, L = 1, B = b;
    hd->low_digits = 1;
    hd->low_count = b;
    if (b > 256)
        return SMP_OK;
    for (; B * b <= 256; B *= b)
        L++;
    hd->low_digits = L;
    hd->low_count = B;
    hd->groups = (r->digits + L - 1) / L;
    hd->group = malloc((size_t)hd->groups * B * 2 * sizeof *hd->group);
    hd->zeros = malloc(((size_t)hd->groups + 1) * 2 * sizeof *hd->zeros);
    if (!hd->group || !hd->zeros)
        return SMP_ENOMEM;
    for (unsigned g = 0; g < hd->groups; g++)
        for (unsigned v = 0; v < B; v++) {
            uint64_t head = 0, tail = 0;
            for (unsigned k = g * L + 1, u = v; k <= g * L + L && k <= r->digits; k++, u /= b)
                smpi_radix_add(r, k, mapped_digit(hd, map, k, u % b), &head, &tail);
            hd->group[((size_t)g * B + v) * 2] = head;
            hd->group[((size_t)g * B + v) * 2 + 1] = tail;
        }
    hd->zeros[2 * hd->groups] = hd->zeros[2 * hd->groups + 1] = 0;
    for (unsigned g = hd->groups; g-- > 0;) {
        hd->zeros[2 * g] = hd->zeros[2 * g + 2] + hd->group[(size_t)g * B * 2];
        hd->zeros[2 * g + 1] = hd->zeros[2 * g + 3] + hd->group[(size_t)g * B * 2 + 1];
    }
    /* a < 2^31: q = (a * M) >> k, k = 31 + ceil(log2 B), M = 2^k / B + 1 */
    hd->chunk_groups = 0;
    for (hd->chunk = 1; hd->chunk * B < (UINT64_C(1) << 31); hd->chunk *= B)
        hd->chunk_groups++;
    unsigned w = 0;
    while ((1u << w) < B)
        w++;
    hd->recip_shift = 31 + w;
    hd->recip = (UINT64_C(1) << hd->recip_shift) / B + 1;
    return SMP_OK;
}

/* Random access by groups: one table entry a group of digits. */
static double grouped_value(const struct halton_dim *hd, uint64_t i)
{
    uint64_t head = 0, tail = 0, B = hd->low_count;
    unsigned g = 0;
    while (g < hd->groups && i) {
        uint64_t a = i < hd->chunk ? i : i % hd->chunk;
        i = i < hd->chunk ? 0 : i / hd->chunk;
        for (unsigned c = 0; c < hd->chunk_groups && g < hd->groups; c++, g++) {
            uint64_t q = (a * hd->recip) >> hd->recip_shift;
            const uint64_t *e = hd->group + ((size_t)g * B + (a - q * B)) * 2;
            head += e[0];
            tail += e[1];
            a = q;
        }
    }
    head += hd->zeros[2 * g];
    tail += hd->zeros[2 * g + 1];
    return smpi_radix_value(&hd->r, head, tail);
}

static int halton_dim_init(struct halton_dim *hd, unsigned base, enum digit_map map,
                           uint64_t seed, unsigned j, int shifted)
{
    smpi_radix_init(&hd->r, base);
    if (shifted)
        hd->shift = smpi_unit_from_bits(smpi_hash3(seed, j, 0x7368696674u));
    hd->owen_seed = smpi_hash3(seed, j, 0x6f77656eu);
    if (map == MAP_PERM) {
        hd->perm = malloc((size_t)hd->r.digits * base * sizeof *hd->perm);
        if (!hd->perm)
            return SMP_ENOMEM;
        /* an independent random permutation per (dimension, digit position) */
        for (unsigned k = 0; k < hd->r.digits; k++)
            smp_digit_permutation(base, smpi_hash3(seed, j, 0x7065726du), k,
                                  hd->perm + (size_t)k * base);
    }
    return map == MAP_OWEN ? SMP_OK : build_groups(hd, map);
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

/* Hammersley's first coordinate: one correctly rounded division (N <= 2^52;
 * 2i + 1 is exact below 2^53).  Indices past the set, which only random
 * access can ask for, are held below 1. */
static double hammersley_first(const struct halton_state *st, uint64_t i)
{
    double v = (2.0 * (double)i + 1.0) / st->two_n;
    return v < SMP_ONE_MINUS_EPSILON ? v : SMP_ONE_MINUS_EPSILON;
}

static double radix_value(const struct halton_state *st, const struct halton_dim *hd, uint64_t i)
{
    if (hd->group)
        return grouped_value(hd, i);
    switch (st->map) {
    case MAP_PERM: return smpi_radix_permuted(&hd->r, i, hd->perm);
    case MAP_FOLD: return smpi_radix_folded(&hd->r, i);
    case MAP_OWEN: return smpi_radix_owen(&hd->r, i, hd->owen_seed);
    default: return smpi_radix_plain(&hd->r, i);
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
    smpi_radix_digits(&hd->r, i, od->digit);
    for (unsigned k = 1; k <= hd->r.digits; k++) {
        smpi_radix_add(&hd->r, k, mapped_digit(hd, map, k, od->digit[k - 1]), &od->head, &od->tail);
    }
}

/* i -> i+1: digit 1 turns, carries move on. */
static void odometer_step(struct odometer *od, const struct halton_dim *hd, enum digit_map map)
{
    const struct smpi_radix *r = &hd->r;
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
    if (hd->group)
        return hd->group[(size_t)v * 2];   /* group 0 lies in the head */
    return (perm1 ? perm1[v] : v) * w1;
}

/* The batch path: the lowest digits run through their values with one
 * look-up a point; the odometer carries at the end of each run. */
static void fill_radix_dim(const struct halton_state *st, const struct halton_dim *hd,
                           uint64_t start, uint64_t count, double *out)
{
    const struct smpi_radix *r = &hd->r;
    const uint16_t *perm1 = st->map == MAP_PERM ? hd->perm : NULL; /* else identity */
    unsigned stride = st->dims, L = hd->low_digits, B = hd->low_count;
    uint64_t w1 = r->weight[0];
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
            *o = shifted(smpi_radix_value_of(r, head, od.tail), shift);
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

/* Points in chunks, every dimension of a chunk while it is in cache. */
enum { FILL_CHUNK = 1024 };

static void fill_chunk(const void *ctx, uint64_t start, uint64_t count, double *out)
{
    const smp_sampler *s = ctx;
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

static void halton_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct halton_state *st = s->state;
    smpi_fill_in_chunks(s, st->dims, FILL_CHUNK, start, count, out, fill_chunk);
}

static void halton_fini(smp_sampler *s)
{
    struct halton_state *st = s->state;
    if (!st)
        return;
    for (unsigned j = 0; j < st->dims; j++) {
        free(st->d[j].perm);
        free(st->d[j].group);
        free(st->d[j].zeros);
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
#define HALTON_MAX_DIMS 1024u
#define HAMMERSLEY_MAX_N (UINT64_C(1) << 52)

const struct smp_family smp_family_vdc = {
    .info = { "vdc", "vandercorput", "van der Corput sequence, radical inverse in base 2",
              SMP_KIND_SEQUENCE, 1, 0, 1, RI_SCRAMBLES, UINT64_MAX },
    .init = init_halton, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_halton = {
    .info = { "halton", NULL, "Halton sequence, radical inverses in the first 1024 primes",
              SMP_KIND_SEQUENCE, HALTON_MAX_DIMS, 0, 1, RI_SCRAMBLES, UINT64_MAX },
    .init = init_halton, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_hammersley = {
    .info = { "hammersley", NULL, "Hammersley set: (i + 1/2) / N, then Halton's radical inverses",
              SMP_KIND_SEQUENCE, HALTON_MAX_DIMS + 1, 1, 0, RI_SCRAMBLES, HAMMERSLEY_MAX_N },
    .init = init_hammersley, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_halton_zaremba = {
    .info = { "halton-zaremba", NULL, "Halton sequence with Zaremba's folded radical inverse",
              SMP_KIND_SEQUENCE, HALTON_MAX_DIMS, 0, 1, FOLDED_SCRAMBLES, UINT64_MAX },
    .init = init_halton_zaremba, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};

const struct smp_family smp_family_hammersley_zaremba = {
    .info = { "hammersley-zaremba", NULL, "Hammersley set with Zaremba's folded radical inverse",
              SMP_KIND_SEQUENCE, HALTON_MAX_DIMS + 1, 1, 0, FOLDED_SCRAMBLES, HAMMERSLEY_MAX_N },
    .init = init_hammersley_zaremba, .value = halton_value, .fill = halton_fill, .fini = halton_fini,
};
