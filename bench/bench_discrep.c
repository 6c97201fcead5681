/* bench_discrep FILE.f64 D MEASURE JOBS [ref]: times one measure of the
 * point set in FILE (raw doubles, D per point) with libsampling on JOBS
 * threads and prints "VALUE WALL CPU" (seconds; the L2 measures as their
 * squares; CPU is the process's CPU time, every thread summed), then
 * with "ref" a quad-precision reference of the same value: the textbook
 * O(N^2) formulas, or for l2star in 2-D an O(N log N) sweep in __float128
 * written here independently of the library's. */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sampling.h"

typedef __float128 Q;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

struct run { size_t count; void (*task)(void *, size_t); void *arg; atomic_size_t next; };

static void *worker(void *p)
{
    struct run *r = p;
    for (size_t k; (k = atomic_fetch_add(&r->next, 1)) < r->count;)
        r->task(r->arg, k);
    return NULL;
}

static void pool(void *ctx, size_t count, void (*task)(void *, size_t), void *arg)
{
    unsigned jobs = *(unsigned *)ctx;
    struct run r = {count, task, arg, 0};
    pthread_t th[64];
    unsigned t = 0;
    for (; t + 1 < jobs && t < 64; t++)
        pthread_create(&th[t], NULL, worker, &r);
    worker(&r);
    while (t--)
        pthread_join(th[t], NULL);
}

static Q qabs(Q v) { return v < 0 ? -v : v; }

static Q qk1(int kind, Q a, Q b)
{
    const Q pi = 3.14159265358979323846264338327950288Q;
    Q t = qabs(a - b), mx = a > b ? a : b, mn = a > b ? b : a;
    Q ua = qabs(a - 0.5Q), ub = qabs(b - 0.5Q);
    switch (kind) {
    case SMP_L2_STAR: return 1 - mx;
    case SMP_L2_CENTERED: return 1 + ua / 2 + ub / 2 - t / 2;
    case SMP_L2_WRAP: return 1.5Q - t * (1 - t);
    case SMP_L2_MIXTURE: return 15.0Q / 8 - ua / 4 - ub / 4 - 3 * t / 4 + t * t / 2;
    case SMP_L2_SYMMETRIC: return 2 * (1 - t);
    case SMP_L2_GENERALIZED: return 2 - mx;
    case SMP_L2_UNANCHORED: return mn * (1 - mx);
    default: return 1 + 2 * pi * pi * (t * t - t + 1.0Q / 6);
    }
}

static Q qg1(int kind, Q x)
{
    Q u = qabs(x - 0.5Q);
    switch (kind) {
    case SMP_L2_STAR: return (1 - x * x) / 2;
    case SMP_L2_CENTERED: return 1 + u / 2 - u * u / 2;
    case SMP_L2_WRAP: return 4.0Q / 3;
    case SMP_L2_MIXTURE: return 5.0Q / 3 - u / 4 - u * u / 4;
    case SMP_L2_SYMMETRIC: return 1 + 2 * x - 2 * x * x;
    case SMP_L2_GENERALIZED: return (3 - x * x) / 2;
    case SMP_L2_UNANCHORED: return x * (1 - x) / 2;
    default: return 1;
    }
}

static Q qconst(int kind, unsigned d)
{
    static const int r[][2] = {{1, 3}, {13, 12}, {4, 3}, {19, 12}, {4, 3}, {4, 3}, {1, 12}, {1, 1}};
    Q c = 1;
    for (unsigned k = 0; k < d; k++)
        c *= (Q)r[kind][0] / r[kind][1];
    return c;
}

static Q qfinish(int kind, unsigned d, size_t n, Q g, Q s)
{
    const Q pi = 3.14159265358979323846264338327950288Q;
    Q v = qconst(kind, d) - 2 * g / n + s / ((Q)n * n);
    if (kind == SMP_L2_DIAPHONY) {
        Q b = 1;
        for (unsigned k = 0; k < d; k++)
            b *= 1 + pi * pi / 3;
        v /= b - 1;
    }
    return v;
}

static double ref_pairs(int kind, const double *x, size_t n, unsigned d)
{
    Q s = 0, g = 0;
    for (size_t i = 0; i < n; i++) {
        Q p = 1, row = 0;
        for (unsigned k = 0; k < d; k++)
            p *= qg1(kind, x[i * d + k]);
        g += p;
        for (size_t j = 0; j < n; j++) {
            Q r = 1;
            for (unsigned k = 0; k < d; k++)
                r *= qk1(kind, x[i * d + k], x[j * d + k]);
            row += r;
        }
        s += row;
    }
    return (double)qfinish(kind, d, n, g, s);
}

struct pt { double x, y; size_t ry; };

static int by_x(const void *a, const void *b)
{
    double u = ((const struct pt *)a)->x, v = ((const struct pt *)b)->x;
    return (u > v) - (u < v);
}

static int by_dbl(const void *a, const void *b)
{
    double u = *(const double *)a, v = *(const double *)b;
    return (u > v) - (u < v);
}

/* sum_ij (1 - max x)(1 - max y) = sum_i (1 - x_i) [diag + 2 sum over earlier j]:
 * earlier in x, split by y_j <= y_i (factor 1 - y_i) or above (1 - y_j). */
static double ref_l2star_2d(const double *x, size_t n)
{
    struct pt *p = malloc(n * sizeof *p);
    double *ys = malloc(n * sizeof *ys);
    Q *cnt = calloc(n + 1, sizeof *cnt), *sum = calloc(n + 1, sizeof *sum);
    for (size_t i = 0; i < n; i++) {
        p[i] = (struct pt){x[2 * i], x[2 * i + 1], 0};
        ys[i] = x[2 * i + 1];
    }
    qsort(ys, n, sizeof *ys, by_dbl);
    qsort(p, n, sizeof *p, by_x);
    Q s = 0, g = 0, above_total = 0;
    for (size_t i = 0; i < n; i++) {
        size_t lo = 0, hi = n;   /* rank: number of y values <= y_i */
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (ys[mid] <= p[i].y) lo = mid + 1; else hi = mid;
        }
        Q c = 0, below_sum = 0;
        for (size_t r = lo; r > 0; r &= r - 1) {
            c += cnt[r];
            below_sum += sum[r];
        }
        Q xi = p[i].x, yi = p[i].y;
        Q earlier = c * (1 - yi) + (above_total - below_sum);
        s += (1 - xi) * ((1 - yi) + 2 * earlier);
        g += (1 - xi * xi) * (1 - yi * yi) / 4;
        for (size_t r = lo; r <= n; r += r & (~r + 1)) {
            cnt[r] += 1;
            sum[r] += 1 - yi;
        }
        above_total += 1 - yi;
    }
    free(p);
    free(ys);
    free(cnt);
    free(sum);
    return (double)qfinish(SMP_L2_STAR, 2, n, g, s);
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: bench_discrep FILE.f64 D MEASURE JOBS [ref]\n");
        return 2;
    }
    unsigned d = (unsigned)atoi(argv[2]), jobs = (unsigned)atoi(argv[4]);
    FILE *fp = fopen(argv[1], "rb");
    if (!fp) { perror(argv[1]); return 1; }
    fseek(fp, 0, SEEK_END);
    size_t n = (size_t)ftell(fp) / 8 / d;
    rewind(fp);
    double *x = malloc(n * d * sizeof *x);
    if (fread(x, sizeof *x, n * d, fp) != n * d) { fprintf(stderr, "short read\n"); return 1; }
    fclose(fp);
    const char *m = argv[3];
    int kind = smp_l2_from_name(m);
    double v = NAN, t0 = now(), c0 = cpu_now();
    if (kind >= 0) {
        struct smp_parallel par = {pool, &jobs};
        smp_l2_discrepancy((enum smp_l2_kind)kind, x, n, d, SMP_L2_AUTO, &par, &v, NULL);
    } else if (!strcmp(m, "star")) {
        smp_star_discrepancy(x, n, d, NULL, &v);
    } else if (!strcmp(m, "mindist") || !strcmp(m, "meandist")) {
        struct smp_parallel par = {pool, &jobs};
        double mn, mean;
        smp_nn_stats_parallel(x, n, d, 0, &par, &mn, &mean);
        v = !strcmp(m, "mindist") ? mn : mean;
    }
    double t = now() - t0, c = cpu_now() - c0;
    printf("%.17g %.6f %.6f", v, t, c);
    if (argc > 5 && kind >= 0)
        printf(" %.17g", kind == SMP_L2_STAR && d == 2 ? ref_l2star_2d(x, n) : ref_pairs(kind, x, n, d));
    printf("\n");
    free(x);
    return 0;
}
