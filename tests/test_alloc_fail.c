/* Allocation failure along every public creation path.
 *
 * The binary is linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,
 * --wrap=aligned_alloc,--wrap=posix_memalign,--wrap=free (Makefile,
 * TEST_LDFLAGS_alloc_fail), so every call the library's objects make goes
 * through the wrappers below.  A path (a creation, or an entry point that
 * allocates) is run once to count its allocations A; then again for every
 * k = 1 .. A with the k-th allocation failing (the others succeed).  Each run
 * must return SMP_ENOMEM (the library-wide rule, sampling.h: an allocation
 * that fails is SMP_ENOMEM, never SMP_ERANGE, whatever the size asked),
 * leave the documented *out NULL, and give back every byte: the wrappers
 * count the blocks alive, which must be the same after the run as before it
 * (LeakSanitizer checks the same under make test SANITIZE=1, and
 * AddressSanitizer that no failure path writes out of bounds or frees
 * twice).
 *
 * Truth here is the contract itself (the status, *out, the blocks alive),
 * never a value the code computed. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sampling.h"

/* ---- The wrappers -------------------------------------------------------- */
void *__real_malloc(size_t n);
void *__real_calloc(size_t c, size_t n);
void *__real_realloc(void *p, size_t n);
void *__real_aligned_alloc(size_t a, size_t n);
int __real_posix_memalign(void **p, size_t a, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t c, size_t n);
void *__wrap_realloc(void *p, size_t n);
void *__wrap_aligned_alloc(size_t a, size_t n);
int __wrap_posix_memalign(void **p, size_t a, size_t n);
void __wrap_free(void *p);

static long alloc_seen;    /* allocations asked for since the path began */
static long fail_at;       /* the one to fail, 1-based; 0: none */
static long alive;         /* blocks handed out through the wrappers, not yet freed */

static int fail_now(void)
{
    return ++alloc_seen == fail_at;
}

void *__wrap_malloc(size_t n)
{
    if (fail_now())
        return NULL;
    void *p = __real_malloc(n);
    alive += p != NULL;
    return p;
}

void *__wrap_calloc(size_t c, size_t n)
{
    if (fail_now())
        return NULL;
    void *p = __real_calloc(c, n);
    alive += p != NULL;
    return p;
}

void *__wrap_realloc(void *p, size_t n)
{
    if (fail_now())
        return NULL;   /* p stays the caller's, as a failing realloc leaves it */
    void *q = __real_realloc(p, n);
    if (!p && q)
        alive++;
    else if (p && !q && n == 0)
        alive--;       /* glibc's realloc(p, 0) frees p */
    return q;
}

void *__wrap_aligned_alloc(size_t a, size_t n)
{
    if (fail_now())
        return NULL;
    void *p = __real_aligned_alloc(a, n);
    alive += p != NULL;
    return p;
}

int __wrap_posix_memalign(void **p, size_t a, size_t n)
{
    if (fail_now())
        return 12;     /* ENOMEM */
    int rc = __real_posix_memalign(p, a, n);
    alive += rc == 0;
    return rc;
}

void __wrap_free(void *p)
{
    alive -= p != NULL;
    __real_free(p);
}

/* ---- Paths --------------------------------------------------------------- */
/* A path runs one public entry point (and what its result is used for) on
 * fixed data, frees what it made, and returns the first status not SMP_OK;
 * *out_null is set to 0 when a documented "*out NULL on failure" was broken. */
struct path {
    char label[96];
    int (*run)(const struct path *p, int *out_null);
    /* sampler paths */
    const char *name;
    const struct smp_family *family;
    struct smp_params params;
    /* other paths: a small selector */
    int a, b, c;
    double x;
};

static double pts[256 * 4];   /* fixed points for the measures and spectra */

static int run_sampler(const struct path *p, int *out_null)
{
    smp_sampler *s = (smp_sampler *)&s;   /* not NULL: the call must set it */
    int rc = p->family ? smp_sampler_create_family(p->family, &p->params, &s)
                       : smp_sampler_create(p->name, &p->params, &s);
    if (rc != SMP_OK) {
        *out_null = s == NULL;
        return rc;
    }
    uint64_t n = smp_sampler_count(s) < 16 ? smp_sampler_count(s) : 16;
    double buf[16 * 16];
    if (p->params.dims <= 16)
        rc = smp_sampler_fill(s, 0, n, buf);
    smp_sampler_free(s);
    return rc;
}

static int run_filter(const struct path *p, int *out_null)
{
    struct smp_filter_params fp;
    if (smp_filter_params_default(&fp, smp_filter_name((enum smp_filter_kind)p->a)) != SMP_OK)
        return SMP_EINVAL;
    fp.shape = (enum smp_filter_shape)p->b;
    smp_filter *f = NULL;
    int rc = smp_filter_create(&fp, &f);
    if (rc != SMP_OK) {
        *out_null = f == NULL;   /* untouched: it was NULL */
        return rc;
    }
    if (p->c == 1) {
        smp_filter_sampler *fs = NULL;
        rc = smp_filter_sampler_create(f, 8, &fs);
        if (rc == SMP_OK)
            smp_filter_sampler_free(fs);
        else
            *out_null = fs == NULL;
    } else if (p->c == 2) {
        smp_filter_table *t = NULL;
        rc = smp_filter_table_create(f, 1e-4, &t);
        if (rc == SMP_OK)
            smp_filter_table_free(t);
        else
            *out_null = t == NULL;
    }
    smp_filter_free(f);
    return rc;
}

static int run_l2(const struct path *p, int *out_null)
{
    (void)out_null;
    double sq;
    unsigned flags;
    return smp_l2_discrepancy((enum smp_l2_kind)p->a, pts, 200, (unsigned)p->c,
                              (enum smp_l2_algorithm)p->b, NULL, &sq, &flags);
}

static int run_measure(const struct path *p, int *out_null)
{
    (void)out_null;
    double v, w;
    size_t n = 60;
    unsigned d = (unsigned)p->c;
    switch (p->a) {
    case 0: return smp_star_discrepancy(pts, n, d, NULL, &v);
    case 1: return smp_star_lower(pts, n, d, 2000, 1, &v);
    case 2: return smp_star_upper(pts, n, d, 0.05, 0, NULL, &v);
    case 3: return smp_star_bounds(pts, n, d, 0.05, 2000, 1, NULL, &v, &w);
    case 4: return smp_extreme_discrepancy(pts, 30, d, &v);
    case 5: return smp_min_distance(pts, 200, d, p->b, &v);
    case 6: return smp_mean_nn_distance(pts, 200, d, p->b, &v);
    case 7: return smp_nn_stats(pts, 200, d, p->b, &v, &w);
    case 8: return smp_nn_stats_parallel(pts, 200, d, p->b, NULL, &v, &w);
    default: return SMP_EINVAL;
    }
}

static int run_spectrum(const struct path *p, int *out_null)
{
    static double power[32 * 32 * 32], img[24 * 20 * 2];
    struct smp_spectrum_window w = { (unsigned)p->b, 1.0 };
    unsigned dims3[3] = { 0, 1, 2 };
    switch (p->a) {
    case 0: return smp_periodogram2(pts, 100, 3, 0, 1, &w, 0, 1, power);
    case 1: return smp_periodogram2_nufft(pts, 100, 3, 0, 1, &w, 1e-9, power);
    case 2: return smp_periodogram1(pts, 100, 3, 2, &w, power);
    case 3: return smp_periodogram3(pts, 100, 3, dims3, &w, 0, 1, power);
    case 4: {
        double mean[9], anis[9];
        size_t count[9];
        for (size_t k = 0; k < 16 * 16; k++)
            power[k] = 1.0 + (double)(k % 7);
        return smp_spectrum_radial(power, 16, 2, 9, mean, anis, count);
    }
    case 5: {
        smp_fft *f = (smp_fft *)&f;
        int rc = smp_fft_create((size_t)p->b, &f);
        if (rc != SMP_OK) {
            /* smp_fft_create documents no *out on failure: NULL or untouched */
            *out_null = f == NULL || f == (smp_fft *)&f;
            return rc;
        }
        smp_fft_free(f);
        return rc;
    }
    case 6:
        for (size_t k = 0; k < 24 * 20; k++)
            img[k] = pts[k % (sizeof pts / sizeof pts[0])];
        return smp_image_spectrum(img, (size_t)p->b, 20, 1, power);
    default: return SMP_EINVAL;
    }
}

static struct path paths[4096];
static size_t npaths;

static struct path *add(int (*run)(const struct path *, int *), const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static struct path *add(int (*run)(const struct path *, int *), const char *fmt, ...)
{
    assert_true(npaths < sizeof paths / sizeof paths[0]);
    struct path *p = &paths[npaths++];
    memset(p, 0, sizeof *p);
    p->run = run;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->label, sizeof p->label, fmt, ap);
    va_end(ap);
    return p;
}

/* Every registry entry with every randomization it takes, at a few
 * dimension counts (tables per dimension, pairs, an odd last one) and,
 * for the disk sets, the torus and "as many as fit" forms. */
static void add_sampler_paths(void)
{
    for (size_t k = 0; k < smp_sampler_list_count(); k++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(k);
        unsigned dl[3], nd = 0;
        if (in->kind == SMP_KIND_WHOLE_SET) {
            dl[nd++] = 2;
        } else {
            dl[nd++] = 1;
            if (in->max_dims >= 2)
                dl[nd++] = in->max_dims < 3 ? in->max_dims : 3;
            if (in->max_dims >= 8)
                dl[nd++] = 8;
        }
        for (int sc = 0; sc < SMP_SCRAMBLE_COUNT; sc++) {
            if (!(in->scrambles & SMP_SCRAMBLE_BIT(sc)))
                continue;
            for (unsigned j = 0; j < nd; j++)
                for (int variant = 0; variant < 3; variant++) {
                    struct smp_params prm;
                    smp_params_default(&prm);
                    prm.dims = dl[j];
                    prm.n = in->kind == SMP_KIND_WHOLE_SET ? 48 : 100;
                    prm.scramble = (enum smp_scramble)sc;
                    prm.seed = 7;
                    if (variant == 1) {           /* the torus (whole sets), n = 1 */
                        if (in->kind == SMP_KIND_WHOLE_SET)
                            prm.torus = 1;
                        else
                            prm.n = 1;
                    } else if (variant == 2) {    /* as many as fit at a radius */
                        if (in->kind != SMP_KIND_WHOLE_SET || strcmp(in->name, "bestcandidate") == 0)
                            continue;
                        prm.n = 0;
                        prm.radius = 0.08;
                    }
                    struct path *p = add(run_sampler, "%s -d %u -n %llu --scramble %s%s%s",
                                         in->name, prm.dims, (unsigned long long)prm.n,
                                         smp_scramble_name((enum smp_scramble)sc),
                                         prm.torus ? " --torus" : "", prm.radius > 0 ? " -r 0.08" : "");
                    p->name = in->name;
                    p->params = prm;
                }
        }
    }
    /* The family handles: the same creation without the registry. */
    static const struct { const struct smp_family *f; unsigned dims; } fam[] = {
        { &smp_family_vdc, 1 }, { &smp_family_halton, 3 }, { &smp_family_halton_zaremba, 3 },
        { &smp_family_hammersley, 3 }, { &smp_family_hammersley_zaremba, 3 },
        { &smp_family_sobol, 3 }, { &smp_family_zerotwo, 3 }, { &smp_family_random, 3 },
        { &smp_family_grid, 3 }, { &smp_family_jitter, 3 }, { &smp_family_nrooks, 3 },
        { &smp_family_cmj, 3 }, { &smp_family_hexjitter, 2 }, { &smp_family_pmj02, 3 },
        { &smp_family_poisson, 2 }, { &smp_family_bridson, 2 }, { &smp_family_bestcandidate, 2 },
    };
    for (size_t k = 0; k < sizeof fam / sizeof fam[0]; k++) {
        const struct smp_sampler_info *in = smp_family_info(fam[k].f);
        struct path *p = add(run_sampler, "family %s -d %u", in->name, fam[k].dims);
        p->family = fam[k].f;
        smp_params_default(&p->params);
        p->params.dims = fam[k].dims;
        p->params.n = 40;
        /* the heaviest randomization each takes */
        for (int sc = SMP_SCRAMBLE_COUNT - 1; sc >= 0; sc--)
            if (in->scrambles & SMP_SCRAMBLE_BIT(sc)) {
                p->params.scramble = (enum smp_scramble)sc;
                break;
            }
    }
}

static void add_other_paths(void)
{
    for (int k = 0; smp_filter_name((enum smp_filter_kind)k); k++)
        for (int shape = 0; shape < 2; shape++)
            for (int what = 0; what < 3; what++) {
                struct path *p = add(run_filter, "filter %s %s%s",
                                     smp_filter_name((enum smp_filter_kind)k),
                                     shape ? "radial" : "separable",
                                     what == 1 ? " + sampler" : what == 2 ? " + table" : "");
                p->a = k;
                p->b = shape;
                p->c = what;
            }
    for (int kind = 0; kind < SMP_L2_KIND_COUNT; kind++)
        for (int algo = SMP_L2_PAIRS; algo <= SMP_L2_SWEEP; algo++)
            for (int d = 1; d <= 3; d++) {
                if (algo == SMP_L2_SWEEP && !smp_l2_sweep_applies((enum smp_l2_kind)kind, (unsigned)d))
                    continue;
                struct path *p = add(run_l2, "l2 %s %s d=%d", smp_l2_name((enum smp_l2_kind)kind),
                                     algo == SMP_L2_PAIRS ? "pairs" : "sweep", d);
                p->a = kind;
                p->b = algo;
                p->c = d;
            }
    static const char *const measure[] = { "star", "star_lower", "star_upper", "star_bounds",
                                           "extreme", "min_distance", "mean_nn", "nn_stats",
                                           "nn_stats_parallel" };
    for (int m = 0; m < 9; m++)
        for (int d = 1; d <= 3; d++)
            for (int torus = 0; torus < (m >= 5 ? 2 : 1); torus++) {
                if (m == 4 && d > 2)   /* the extreme discrepancy: d <= 2 */
                    continue;
                struct path *p = add(run_measure, "%s d=%d%s", measure[m], d, torus ? " torus" : "");
                p->a = m;
                p->b = torus;
                p->c = d;
            }
    static const char *const spec[] = { "periodogram2", "periodogram2_nufft", "periodogram1",
                                        "periodogram3", "spectrum_radial", "fft_create",
                                        "image_spectrum" };
    for (int k = 0; k < 7; k++) {
        int sizes[] = { 16, 17, 0 };
        if (k == 5) {           /* radix 2, mixed, a large prime (Bluestein) */
            sizes[0] = 64; sizes[1] = 60; sizes[2] = 1009;
        } else if (k == 6) {
            sizes[0] = 24; sizes[1] = 23; sizes[2] = 0;
        } else if (k == 3 || k == 4) {
            sizes[1] = 0;
        }
        for (int j = 0; j < 3 && sizes[j]; j++) {
            struct path *p = add(run_spectrum, "%s %d", spec[k], sizes[j]);
            p->a = k;
            p->b = sizes[j];
        }
    }
}

/* Runs every path at every k; counts what it checked. */
static void every_path_every_k(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++)   /* a fixed, irregular set */
        pts[k] = smp_bits_to_unit(UINT64_C(0x9e3779b97f4a7c15) * (k + 1));
    add_sampler_paths();
    add_other_paths();
    long runs = 0, failures = 0;
    for (size_t q = 0; q < npaths; q++) {
        const struct path *p = &paths[q];
        int out_null = 1;
        long before = alive;
        alloc_seen = 0;
        fail_at = 0;
        int rc = p->run(p, &out_null);
        long total = alloc_seen;
        if (rc != SMP_OK || alive != before) {
            print_error("%s: the clean run gives %s, %ld blocks not freed\n", p->label,
                        smp_strerror(rc), alive - before);
            failures++;
            continue;
        }
        for (long k = 1; k <= total; k++) {
            out_null = 1;
            before = alive;
            alloc_seen = 0;
            fail_at = k;
            rc = p->run(p, &out_null);
            fail_at = 0;
            runs++;
            if (rc != SMP_ENOMEM || !out_null || alive != before) {
                print_error("%s: allocation %ld of %ld failing: %s (want SMP_ENOMEM)%s, "
                            "%ld blocks not freed\n", p->label, k, total, smp_strerror(rc),
                            out_null ? "" : ", *out not NULL", alive - before);
                failures++;
            }
        }
    }
    print_message("alloc-fail: %zu paths, %ld failing runs checked, %ld wrong\n", npaths, runs,
                  failures);
    assert_true(npaths > 200);
    assert_int_equal(failures, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_path_every_k),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
