/* ps_format_double against printf: ns per number for the shortest
 * round-trip formatter, printf("%.17g"), and the snprintf shortest loop
 * (%.15g, %.16g, %.17g until strtod reads it back); then the point-set text
 * writer's and reader's throughput, and the .f64 writer's.
 * Usage: bench_format [N] (numbers per kind, default 2000000). */
#include "pointio/pointio.h"
#include "common/format_double.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "timing.h"

#define RUNS 5
#define now bench_wall

static uint64_t rng = 42;
static uint64_t next64(void)
{
    uint64_t z = (rng += 0x9e3779b97f4a7c15u);   /* splitmix64 */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static volatile size_t sink;

static int snprintf_shortest(double v, char *buf)
{
    for (int p = 15; p <= 17; p++) {
        int len = snprintf(buf, 32, "%.*g", p, v);
        if (p == 17 || strtod(buf, NULL) == v)
            return len;
    }
    return 0;
}

static int printf17(double v, char *buf)
{
    return snprintf(buf, 32, "%.17g", v);
}

/* ns per call of f over x[0..n-1]: median and spread of RUNS runs. */
static struct bench_timing time_format(int (*f)(double, char *), const double *x, size_t n)
{
    double t[RUNS];
    char buf[40];
    for (int r = 0; r < RUNS; r++) {
        double t0 = now();
        size_t acc = 0;
        for (size_t i = 0; i < n; i++)
            acc += (size_t)f(x[i], buf);
        t[r] = (now() - t0) * 1e9 / n;
        sink = acc;
    }
    return bench_timing_of(t, RUNS);
}

static void fill(double *x, size_t n, int kind)
{
    for (size_t i = 0; i < n; i++) {
        uint64_t u = next64();
        if (kind == 0) {
            x[i] = (double)(u >> 11) * 0x1p-53;
        } else {
            memcpy(&x[i], &u, 8);
            if (!isfinite(x[i]))
                x[i] = 0.5;
        }
    }
}

/* The streaming writer: seconds to write n points of d coordinates. */
static double time_writer(const char *file, enum ps_format fmt, const double *x, size_t n, unsigned d)
{
    char err[256];
    double t = now();
    FILE *fp = fopen(file, "wb");
    struct ps_writer *w = fp ? ps_writer_open(fp, fmt, d, n, 1, err, sizeof err) : NULL;
    if (!w) {
        fprintf(stderr, "bench_format: cannot write %s\n", file);
        exit(1);
    }
    for (size_t i = 0; i < n; i += 4096)
        ps_writer_points(w, x + i * d, n - i < 4096 ? n - i : 4096);
    if (ps_writer_close(w, err, sizeof err) || fclose(fp)) {
        fprintf(stderr, "bench_format: %s: %s\n", file, err);
        exit(1);
    }
    return now() - t;
}

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? strtoull(argv[1], NULL, 10) : 2000000;
    const char *dir = argc > 2 ? argv[2] : "/tmp";
    double *x = malloc(n * sizeof *x);
    if (!x)
        return 1;
    static const char *kinds[2] = {"uniform [0,1)", "random bits"};
    printf("%-16s %12s %12s %14s %8s   %s\n", "values", "ours ns", "%.17g ns", "shortest-loop", "speedup",
           "spreads");
    for (int k = 0; k < 2; k++) {
        fill(x, n, k);
        struct bench_timing a = time_format(ps_format_double, x, n);
        struct bench_timing b = time_format(printf17, x, n);
        struct bench_timing c = time_format(snprintf_shortest, x, n);
        char sa[16], sb[16], sc[16];
        printf("%-16s %12.1f %12.1f %14.1f %7.1fx   %s %s %s\n", kinds[k], a.median, b.median, c.median,
               b.median / a.median, bench_spread_text(a, sa, sizeof sa), bench_spread_text(b, sb, sizeof sb),
               bench_spread_text(c, sc, sizeof sc));
    }
    /* writer and reader: 2^20 2-d points in [0,1) */
    size_t pts = n / 2;
    fill(x, pts * 2, 0);
    char txt[512], f64[512], errbuf[256];
    snprintf(txt, sizeof txt, "%s/bench_format.txt", dir);
    snprintf(f64, sizeof f64, "%s/bench_format.f64", dir);
    double tws[RUNS], fws[RUNS], trs[RUNS];
    int same = 1;
    for (int r = 0; r < RUNS; r++) {
        tws[r] = time_writer(txt, PS_TEXT, x, pts, 2);
        fws[r] = time_writer(f64, PS_F64, x, pts, 2);
        struct ps_list list = {0};
        double t = now();
        if (ps_read(txt, NULL, &list, errbuf, sizeof errbuf)) {
            fprintf(stderr, "bench_format: %s\n", errbuf);
            return 1;
        }
        trs[r] = now() - t;
        same &= list.count == 1 && !memcmp(list.sets[0].x, x, pts * 2 * sizeof *x);
        ps_list_free(&list);
    }
    FILE *fp = fopen(txt, "rb");
    fseek(fp, 0, SEEK_END);
    double mb = ftell(fp) / 1e6;
    fclose(fp);
    struct bench_timing tw = bench_timing_of(tws, RUNS), fw = bench_timing_of(fws, RUNS),
                        tr = bench_timing_of(trs, RUNS);
    char s1[16], s2[16], s3[16];
    printf("\n%zu points x 2 (uniform [0,1)), %.1f MB of text, median of %d runs (spread):\n", pts, mb, RUNS);
    printf("  text write  %8.1f ns/number  %7.1f MB/s  (%s)\n", tw.median * 1e9 / (2 * pts), mb / tw.median,
           bench_spread_text(tw, s1, sizeof s1));
    printf("  text read   %8.1f ns/number  %7.1f MB/s  (%s; read back bit-exact: %s)\n",
           tr.median * 1e9 / (2 * pts), mb / tr.median, bench_spread_text(tr, s2, sizeof s2), same ? "yes" : "NO");
    printf("  .f64 write  %8.1f ns/number  %7.1f MB/s  (%s)\n", fw.median * 1e9 / (2 * pts),
           pts * 16 / 1e6 / fw.median, bench_spread_text(fw, s3, sizeof s3));
    remove(txt);
    remove(f64);
    free(x);
    return same ? 0 : 1;
}
