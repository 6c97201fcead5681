/* sampgen: make point sets with any sampler of libsampling. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "sampling.h"
#include "common/cli.h"
#include "common/progress.h"
#include "pointio/pointio.h"

static const char usage_text[] =
"usage: sampgen [-s SAMPLER] [-n N] [-d D] [-m SETS] [--seed S]\n"
"               [--scramble none|shift|xor|owen|fastowen] [--start I] [-o FILE]\n"
"               [--jitter A] [-r RADIUS] [--torus] [--max-attempts K] [-k K]\n"
"               [--alpha A1,A2,...] [--warp disk|triangle|sphere|hemisphere|cosine]\n"
"               [--optimize random-cd[:ITER]|lloyd[:ITER]]\n"
"               [-j|--jobs N] [-q|--quiet] [--list] [-h|--help] [--version]\n"
"       sampgen --pixel X,Y [--image WxH] [-s PIXELSAMPLER] [-n SPP] [-d D]\n"
"               [--seed S] [--start I] [-o FILE]     (sampgen --list-pixel)\n"
"Writes N points of D dimensions, SETS times, as text on stdout or to FILE\n"
"(.txt/.dat text, .f64 raw doubles, .bin UTK binary, .exr OpenEXR).\n"
"Defaults: -s sobol -n 1024 -d 2 -m 1 --seed 1 --scramble none.  See sampgen(1).\n"
"--pixel: samples I .. I+SPP-1 of pixel (X,Y) of a WxH image (default\n"
"(X+1)x(Y+1)) from a pixel sampler (smp_pixel(3)), in [0,1) of the pixel.\n";

static void list_pixel_samplers(void)
{
    printf("%-14s %-11s %-10s %s\n", "name", "progressive", "blue-noise", "description");
    for (size_t k = 0; k < smp_pixel_list_count(); k++) {
        const struct smp_pixel_info *in = smp_pixel_list_at(k);
        printf("%-14s %-11s %-10s %s\n", in->name, in->progressive ? "yes" : "no",
               in->blue_noise ? "yes" : "no", in->summary);
    }
}

/* "X,Y" or "WxH": two numbers of 32 bits and their separator. */
static void parse_pair(const char *opt, const char *arg, char sep, uint32_t v[2])
{
    char *end;
    errno = 0;
    unsigned long long a = strtoull(arg, &end, 10), b = 0;
    int ok = end != arg && *end == sep && arg[0] != '-';
    if (ok) {
        const char *q = end + 1;
        b = strtoull(q, &end, 10);
        ok = end != q && !*end && *q != '-' && !errno && a <= 0xffffffffu && b <= 0xffffffffu;
    }
    if (!ok)
        cli_usage_error("%s: expected two numbers as %s, not '%s'", opt,
                        sep == ',' ? "X,Y" : "WxH", arg);
    v[0] = (uint32_t)a, v[1] = (uint32_t)b;
}

/* --pixel: one pixel's samples, point-major, through the same writers. */
static int pixel_main(const char *name, const uint32_t at[2], const uint32_t size[2],
                      const struct smp_params *q, uint64_t start, const char *out)
{
    if (!smp_pixel_find(name))
        cli_usage_error("-s: unknown pixel sampler '%s' (see sampgen --list-pixel)", name);
    if (q->n == 0 || q->n > 0xffffffffu) cli_usage_error("-n: SPP must be in 1..4294967295");
    if (q->dims == 0) cli_usage_error("-d: D must be at least 1");
    if (at[0] >= size[0] || at[1] >= size[1])
        cli_usage_error("--pixel %u,%u: outside the %ux%u image", at[0], at[1], size[0], size[1]);
    struct smp_pixel_params pp;
    smp_pixel_params_default(&pp);
    pp.width = size[0], pp.height = size[1], pp.spp = (uint32_t)q->n, pp.dims = q->dims;
    pp.seed = q->seed;
    static smp_pixel_sampler *s;
    int rc = smp_pixel_sampler_create(name, &pp, &s);
    if (rc == SMP_ENOMEM)
        cli_data_error("%s: %s", name, smp_strerror(rc));
    if (rc != SMP_OK)
        cli_usage_error("%s: %s", name, smp_strerror(rc));
    if (start > UINT64_MAX - q->n)
        cli_usage_error("--start: I + SPP beyond 2^64");
    int fmt = ps_format_of(out);
    if (fmt < 0)
        cli_usage_error("-o: '%s': unknown extension (.txt, .dat, .f64, .bin, .exr)", out);
    const char *oname = out && strcmp(out, "-") ? out : "standard output";
    FILE *fp = cli_output_open(out);
    char err[256];
    static struct ps_writer *w;
    static double *row;
    w = ps_writer_open(fp, (enum ps_format)fmt, q->dims, q->n, 1, err, sizeof err);
    row = malloc(q->dims * sizeof *row);
    if (!w || !row)
        cli_data_error("%s: %s", oname, w ? "out of memory" : err);
    for (uint64_t i = 0; i < q->n; i++) {
        for (unsigned d = 0; d < q->dims; d++)
            row[d] = smp_pixel_sample(s, at[0], at[1], start + i, d);
        if (ps_writer_points(w, row, 1))
            cli_data_error("%s: write error: %s", oname, strerror(errno));
    }
    free(row);
    smp_pixel_sampler_free(s);
    if (ps_writer_close(w, err, sizeof err))
        cli_data_error("%s: %s", oname, err);
    cli_output_commit(fp);
    if (fmt == PS_F64 && out && strcmp(out, "-") != 0 &&
        ps_f64_write_sidecar(out, q->dims, q->n, 1, err, sizeof err)) {
        char target[4096];   /* the data, not a link to it */
        if (cli_output_target(out, target, sizeof target) == 1)
            remove(target);
        cli_data_error("%s", err);
    }
    return 0;
}

static void list_samplers(void)
{
    printf("%-20s %-6s %-8s %-6s %-11s %-28s %s\n", "name", "kind", "max-d", "N-first",
           "progressive", "randomizations", "description");
    for (size_t k = 0; k < smp_sampler_list_count(); k++) {
        const struct smp_sampler_info *in = smp_sampler_list_at(k);
        char scr[64] = "";
        for (int s = 0; s < SMP_SCRAMBLE_COUNT; s++)
            if (in->scrambles & SMP_SCRAMBLE_BIT(s)) {
                if (*scr) strcat(scr, ",");
                strcat(scr, smp_scramble_name((enum smp_scramble)s));
            }
        char name[32];
        snprintf(name, sizeof name, "%s%s%s", in->name, in->alias ? "|" : "",
                 in->alias ? in->alias : "");
        printf("%-20s %-6s %-8u %-6s %-11s %-28s %s\n", name,
               in->kind == SMP_KIND_SEQUENCE ? "seq" : "set", in->max_dims,
               in->needs_n ? "yes" : "no", in->progressive ? "yes" : "no", scr, in->summary);
    }
}

/* One thread's share of a block of points: the library's sampler is const
 * and thread-safe, so blocks of consecutive points fill side by side and are
 * written in order -- the same bytes whatever the thread count. */
struct fill_job {
    const smp_sampler *s;
    uint64_t start;
    size_t count;
    double *out;
    int rc;
};

static void *fill_job_run(void *arg)
{
    struct fill_job *j = arg;
    j->rc = j->count ? smp_sampler_fill(j->s, j->start, j->count, j->out) : SMP_OK;
    return NULL;
}

/* Fills count points from start with up to nthreads threads, jobs[k] taking
 * per points each into buf + k * per * dims; SMP_OK or the first error. */
static int fill_parallel(const smp_sampler *s, uint64_t start, size_t count, unsigned dims,
                         unsigned nthreads, size_t per, struct fill_job *jobs, double *buf)
{
    pthread_t tid[CLI_MAX_JOBS];
    int started[CLI_MAX_JOBS] = {0};
    unsigned used = 0;
    pthread_attr_t attr;   /* a small stack: a fill needs little, and many threads stay cheap */
    int have_attr = pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, 1 << 18) == 0;
    for (unsigned k = 0; k < nthreads && (size_t)k * per < count; k++, used++) {
        size_t left = count - (size_t)k * per;
        jobs[k] = (struct fill_job){s, start + (uint64_t)k * per, left < per ? left : per,
                                    buf + (size_t)k * per * dims, SMP_OK};
        if (k > 0)
            started[k] = pthread_create(&tid[k], have_attr ? &attr : NULL, fill_job_run, &jobs[k]) == 0;
    }
    for (unsigned k = 0; k < used; k++)
        if (k == 0 || !started[k])   /* the main thread's share, and any no thread took */
            fill_job_run(&jobs[k]);
    int rc = SMP_OK;
    for (unsigned k = 0; k < used; k++) {
        if (started[k])
            pthread_join(tid[k], NULL);
        if (rc == SMP_OK)
            rc = jobs[k].rc;
    }
    pthread_attr_destroy(&attr);
    return rc;
}

enum { OPT_SEED = 256, OPT_SCRAMBLE, OPT_START, OPT_LIST, OPT_VERSION, OPT_JITTER,
       OPT_TORUS, OPT_MAXATT, OPT_ALPHA, OPT_WARP,
       OPT_PIXEL, OPT_IMAGE, OPT_LIST_PIXEL, OPT_OPTIMIZE };

/* --alpha: kronecker's generators, one a dimension, each in (0,1). */
static double alpha_buf[1024];
static unsigned alpha_count;
static void parse_alpha(const char *arg)
{
    char tok[64];
    for (const char *q = arg;; q++) {
        size_t len = strcspn(q, ",");
        if (alpha_count == 1024 || len == 0 || len >= sizeof tok)
            cli_usage_error("--alpha: '%s' is not a list of up to 1024 numbers in (0,1)", arg);
        memcpy(tok, q, len);
        tok[len] = 0;
        double v = cli_opt_double("--alpha", tok);
        if (!(v > 0 && v < 1))
            cli_usage_error("--alpha: %s does not lie in (0,1)", tok);
        alpha_buf[alpha_count++] = v;
        q += len;
        if (!*q)
            break;
    }
}

/* --optimize random-cd[:ITER] | lloyd[:ITER]: each set filled whole,
 * optimised in place (smp_optimize(3)), the measure before and after on
 * stderr, then written; with --warp (warp >= 0), optimised on the square and
 * then warped, point by point, as the unoptimised path does. */
static void write_optimized(const smp_sampler *s, const struct smp_params *p, uint64_t start,
                            int lloyd, uint64_t iters, int warp, struct ps_writer *w,
                            const char *oname, int quiet)
{
    static double *x;    /* a static: reachable, not leaked, on an error exit */
    uint64_t n = p->n - start;     /* p: the sampler's parameters, n from 0 */
    free(x);
    x = (double)n * p->dims < 1e15 ? malloc((size_t)n * p->dims * sizeof *x) : NULL;
    if (!x)
        cli_data_error("%s: out of memory", lloyd ? "lloyd" : "random-cd");
    struct smp_optimize_report rep;
    int rc = smp_sampler_fill(s, start, n, x);
    double md[2] = { 0, 0 };     /* lloyd: the toroidal minimum distance before, after */
    if (rc == SMP_OK && lloyd && !quiet)
        rc = smp_min_distance(x, (size_t)n, p->dims, 1, &md[0]);
    if (rc == SMP_OK && lloyd)
        rc = smp_optimize_lloyd(x, (size_t)n, p->dims, (unsigned)iters, p->seed, &rep);
    else if (rc == SMP_OK)
        rc = smp_optimize_random_cd(x, (size_t)n, p->dims, iters, p->seed, &rep);
    if (rc == SMP_OK && lloyd && !quiet)
        rc = smp_min_distance(x, (size_t)n, p->dims, 1, &md[1]);
    if (rc != SMP_OK)
        cli_data_error("%s: %s", lloyd ? "lloyd" : "random-cd", smp_strerror(rc));
    if (!quiet && lloyd)
        fprintf(stderr, "sampgen: lloyd %llu iterations: min distance %.3g -> %.3g, energy %.4g -> %.4g\n",
                (unsigned long long)rep.kept, md[0], md[1], rep.before, rep.after);
    else if (!quiet)
        fprintf(stderr, "sampgen: random-cd: CD2 %.3g -> %.3g (%llu of %llu swaps kept)\n",
                sqrt(rep.before), sqrt(rep.after), (unsigned long long)rep.kept,
                (unsigned long long)rep.tried);
    for (uint64_t k = 0; k < n; k++) {
        double y[3];
        const double *pt = x + (size_t)k * p->dims;
        if (warp >= 0)
            smp_warp((enum smp_warp)warp, pt, y), pt = y;
        if (ps_writer_points(w, pt, 1))
            cli_data_error("%s: write error: %s", oname, strerror(errno));
    }
}

/* Fewer than N fit (SMP_EFULL, no sampler): how many do, for the message,
 * from the set filled to maximal at the same radius and seed (n = 0) -- the
 * same points the failed run placed before it ran out of room. */
static _Noreturn void full_error(const char *name, const struct smp_params *p)
{
    struct smp_params all = *p;
    all.n = 0;
    smp_sampler *s = NULL;
    if (p->radius > 0 && smp_sampler_create(name, &all, &s) == SMP_OK) {
        uint64_t got = smp_sampler_count(s);
        smp_sampler_free(s);
        cli_data_error("%s: placed only %llu of %llu points (radius too large or too few attempts)",
                       name, (unsigned long long)got, (unsigned long long)p->n);
    }
    cli_data_error("%s: could not place %llu points (radius too large or too few attempts)",
                   name, (unsigned long long)p->n);
}

/* The library ran out of memory making the set (SMP_ENOMEM: a data error,
 * exit 1, never a limit): what it was asked for, what the points alone take,
 * and what there was -- the address space left under ulimit -v, or the
 * memory the system reports available. */
static _Noreturn void memory_error(const struct smp_sampler_info *info, const struct smp_params *p)
{
    double points = 8.0 * (double)p->n * (double)p->dims, mib = 1024.0 * 1024.0;
    char have[96] = "";
    struct rlimit rl;
    long page = sysconf(_SC_PAGESIZE);
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
        snprintf(have, sizeof have, ", under ulimit -v %.1f MiB", (double)rl.rlim_cur / mib);
    } else {
        long avail = sysconf(_SC_AVPHYS_PAGES);
        if (avail > 0 && page > 0)
            snprintf(have, sizeof have, ", %.1f MiB free", (double)avail * (double)page / mib);
    }
    cli_data_error("%s -n %llu -d %u: out of memory: an allocation failed making the set "
                   "(its points alone take %.1f MiB%s)", info->name, (unsigned long long)p->n,
                   p->dims, points / mib, have);
}

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    const char *name = "sobol", *out = NULL;
    struct smp_params p;
    smp_params_default(&p);
    uint64_t sets = 1, start = 0;
    static const struct option longopts[] = {
        {"sampler", required_argument, 0, 's'}, {"seed", required_argument, 0, OPT_SEED},
        {"scramble", required_argument, 0, OPT_SCRAMBLE}, {"start", required_argument, 0, OPT_START},
        {"list", no_argument, 0, OPT_LIST},
        {"version", no_argument, 0, OPT_VERSION}, {"jitter", required_argument, 0, OPT_JITTER},
        {"radius", required_argument, 0, 'r'}, {"torus", no_argument, 0, OPT_TORUS},
        {"max-attempts", required_argument, 0, OPT_MAXATT}, {"output", required_argument, 0, 'o'},
        {"alpha", required_argument, 0, OPT_ALPHA},
        {"warp", required_argument, 0, OPT_WARP}, {"pixel", required_argument, 0, OPT_PIXEL},
        {"image", required_argument, 0, OPT_IMAGE}, {"list-pixel", no_argument, 0, OPT_LIST_PIXEL},
        {"optimize", required_argument, 0, OPT_OPTIMIZE},
        CLI_COMMON_LONGOPTS, {0, 0, 0, 0}};
    int warp = -1;
    uint32_t at[2] = { 0, 0 }, size[2] = { 0, 0 };
    int pixel = 0;
    opterr = 0;
    int c;
    unsigned nthreads = cli_default_jobs();
    int quiet = 0, kflag = 0, optimize = 0;
    uint64_t opt_iters = 0;
    while ((c = getopt_long(argc, argv, ":s:n:d:m:o:r:k:j:qh", longopts, NULL)) != -1) {
        switch (c) {
        case 's': name = optarg; break;
        case 'n': p.n = cli_opt_u64("-n", optarg); break;
        case 'd': p.dims = cli_opt_unsigned("-d", optarg); break;
        case 'm': sets = cli_opt_u64("-m", optarg); break;
        case 'o': out = optarg; break;
        case 'r': p.radius = cli_opt_double("-r", optarg); break;
        case 'k': p.candidates = cli_opt_unsigned("-k", optarg); kflag = 1; break;
        case 'j': nthreads = cli_opt_jobs("-j", optarg); break;
        case 'q': quiet = 1; break;
        case OPT_SEED: p.seed = cli_opt_u64("--seed", optarg); break;
        case OPT_START: start = cli_opt_u64("--start", optarg); break;
        case OPT_JITTER: p.jitter = cli_opt_double("--jitter", optarg); break;
        case OPT_TORUS: p.torus = 1; break;
        case OPT_MAXATT:
            p.max_attempts = cli_opt_unsigned("--max-attempts", optarg);
            if (p.max_attempts == 0)   /* 0 is the library's "default", not a count */
                cli_usage_error("--max-attempts: K must be at least 1");
            break;
        case OPT_ALPHA: parse_alpha(optarg); p.alpha = alpha_buf; break;
        case OPT_WARP:
            if ((warp = smp_warp_from_name(optarg)) < 0)
                cli_usage_error("--warp: unknown warp '%s' (disk, triangle, sphere, hemisphere, cosine)", optarg);
            break;
        case OPT_OPTIMIZE: {
            size_t l = strncmp(optarg, "lloyd", 5) ? 9 : 5;
            if ((l == 9 && strncmp(optarg, "random-cd", 9)) || (optarg[l] && optarg[l] != ':'))
                cli_usage_error("--optimize: unknown method '%s' (random-cd[:ITER], lloyd[:ITER])", optarg);
            opt_iters = optarg[l] ? cli_opt_u64("--optimize METHOD:ITER", optarg + l + 1) : l == 5 ? 20 : 0;
            optimize = l == 5 ? 2 : 1;
            if (optimize == 2 && (opt_iters < 1 || opt_iters > 100000))
                cli_usage_error("--optimize lloyd:ITER: ITER must be in 1..100000");
            break;
        }
        case OPT_SCRAMBLE: {
            int s = smp_scramble_from_name(optarg);
            if (s < 0)
                cli_usage_error("--scramble: unknown randomization '%s' (none, shift, xor, owen, fastowen)", optarg);
            p.scramble = (enum smp_scramble)s;
            break;
        }
        case OPT_LIST: list_samplers(); return 0;
        case OPT_LIST_PIXEL: list_pixel_samplers(); return 0;
        case OPT_PIXEL: parse_pair("--pixel", optarg, ',', at); pixel = 1; break;
        case OPT_IMAGE: parse_pair("--image", optarg, 'x', size); break;
        case 'h': fputs(usage_text, stdout); return 0;
        case OPT_VERSION: printf("sampgen (libsampling) %s\n", SMP_VERSION); return 0;
        default: cli_bad_option(c, argv, optind);
        }
    }
    if (optind < argc)
        cli_usage_error("unexpected argument '%s' (see sampgen --help)", argv[optind]);
    if (size[0] && !pixel)
        cli_usage_error("--image goes with --pixel");
    if (pixel) {
        if (size[0] == 0 && size[1] == 0)
            size[0] = at[0] + 1, size[1] = at[1] + 1;
        if (size[0] == 0 || size[1] == 0 || size[0] < at[0] + 1u || at[0] == UINT32_MAX ||
            at[1] == UINT32_MAX)
            cli_usage_error("--pixel %u,%u: outside the image", at[0], at[1]);
        if (sets != 1 || p.scramble != SMP_SCRAMBLE_NONE || p.radius != 0 || p.torus)
            cli_usage_error("--pixel takes -s, -n, -d, --seed, --start, --image and -o only");
        return pixel_main(name, at, size, &p, start, out);
    }
    const struct smp_sampler_info *info = smp_sampler_find(name);
    if (!info)
        cli_usage_error("-s: unknown sampler '%s' (see sampgen --list)", name);
    if (p.n == 0) cli_usage_error("-n: N must be at least 1");
    if (p.dims == 0) cli_usage_error("-d: D must be at least 1");
    if (sets == 0 || sets > 0xffffffffu) cli_usage_error("-m: SETS must be in 1..4294967295");
    if (p.dims > info->max_dims)
        cli_usage_error("-d: %s has at most %u dimensions", info->name, info->max_dims);
    if (!(info->scrambles & SMP_SCRAMBLE_BIT(p.scramble)))
        cli_usage_error("--scramble: %s does not take '%s'", info->name, smp_scramble_name(p.scramble));
    if (p.n > info->max_n || start > info->max_n - p.n)
        cli_usage_error("-n/--start: %s gives at most %llu points", info->name,
                        (unsigned long long)info->max_n);
    if (start && info->kind == SMP_KIND_WHOLE_SET)
        cli_usage_error("--start: %s is a whole set, not a sequence", info->name);
    /* A sampler that needs N makes another set for another N: points from
     * --start I would not join the ones of -n I (smp_sampler(3)). */
    if (start && info->needs_n)
        cli_usage_error("--start: %s builds its set for N, so ranges made apart do not join; "
                        "make the %llu points at once with -n", info->name,
                        (unsigned long long)(start + p.n));
    if (p.alpha && (strcmp(info->name, "kronecker") || alpha_count != p.dims))
        cli_usage_error("--alpha: kronecker only, one generator a dimension (%u)", p.dims);
    if (warp >= 0 && p.dims != 2)
        cli_usage_error("--warp: needs a 2-D sampler (-d 2)");
    unsigned odims = warp >= 0 ? smp_warp_dims((enum smp_warp)warp) : p.dims;
    if (optimize && p.n < 2)
        cli_usage_error("--optimize: needs at least 2 points");
    if (optimize == 2 && p.dims != 2 && p.dims != 3)
        cli_usage_error("--optimize lloyd: D must be 2 or 3");
    if (!(p.jitter >= 0 && p.jitter <= 1))
        cli_usage_error("--jitter: A must lie in [0,1]");
    if (p.radius < 0 || p.radius >= 0.5)
        cli_usage_error("-r: RADIUS must lie in [0, 0.5)");
    if (p.candidates == 0 && kflag)
        cli_usage_error("-k: K must be at least 1");
    int fmt = ps_format_of(out);
    if (fmt < 0)
        cli_usage_error("-o: '%s': unknown extension (.txt, .dat, .f64, .bin, .exr)", out);
    /* A name "pts.d3.f64" with -d 2 would be a file its readers refuse. */
    unsigned named = fmt == PS_F64 && out ? ps_f64_dims_from_name(out) : 0;
    if (named && named != odims)
        cli_usage_error("-o: '%s' names %u dimensions, %s %u", out, named,
                        warp >= 0 ? "the warped points have" : "-d says", odims);

    /* Needs-N samplers (Hammersley) see the whole range; sequences ignore n. */
    struct smp_params sp = p;
    sp.n = start + p.n;
    FILE *fp = cli_output_open(out);
    const char *oname = out && strcmp(out, "-") ? out : "standard output";   /* in messages */
    /* the smallest the file can be: 8 bytes a value (.f64, .bin), 4 (.exr),
     * and in text a digit and a separator */
    static const double value_bytes[] = {[PS_TEXT] = 2, [PS_F64] = 8, [PS_BIN] = 8, [PS_EXR] = 4};
    cli_check_space(fp, out, value_bytes[fmt] * (double)p.n * odims * (double)sets);
    char err[256];
    /* What lives until exit is held in file-scope statics: an error exit from
     * inside the loop then leaves it reachable, not leaked. */
    static struct ps_writer *w;
    static double *buf, *wbuf;
    static struct fill_job jobs[CLI_MAX_JOBS];
    static smp_sampler *s;
    w = ps_writer_open(fp, (enum ps_format)fmt, odims, p.n, (unsigned)sets, err, sizeof err);
    if (!w)
        cli_data_error("%s: %s", oname, err);
    /* Each thread fills a block of about 1 MiB of doubles, then the blocks are
     * written in order. */
    size_t per = p.dims < 131072 ? 131072 / p.dims : 1;
    size_t chunk = per * nthreads;
    buf = malloc(chunk * p.dims * sizeof *buf);
    wbuf = warp >= 0 ? malloc(chunk * odims * sizeof *wbuf) : buf;
    if (!buf || !wbuf)
        cli_data_error("out of memory");
    /* Progress: the points filled, and the seconds a whole set takes to
     * make (the library reports nothing meanwhile); not over points
     * written to the same terminal. */
    static struct cli_progress pr;
    cli_progress_start(&pr, quiet || ((!out || !strcmp(out, "-")) && isatty(1)), info->name);
    double total = (double)p.n * (double)sets;
    /* A whole set keeps its points: refused before the work when they alone
     * do not fit (the rest, the library's SMP_ENOMEM tells: memory_error) */
    if (info->kind == SMP_KIND_WHOLE_SET)
        cli_check_memory(8.0 * (double)sp.n * (double)sp.dims, "%s -n %llu", info->name,
                         (unsigned long long)sp.n);
    for (uint64_t m = 0; m < sets; m++) {
        sp.seed = p.seed + m;
        if (info->kind == SMP_KIND_WHOLE_SET)
            cli_progress_tick_start(&pr);
        int rc = smp_sampler_create(info->name, &sp, &s);
        cli_progress_tick_stop(&pr);
        if (rc == SMP_EFULL)
            full_error(info->name, &sp);
        if (rc == SMP_ENOMEM)
            memory_error(info, &sp);
        if (rc != SMP_OK)
            cli_usage_error("%s: %s", info->name, smp_strerror(rc));
        if (optimize)
            write_optimized(s, &sp, start, optimize == 2, opt_iters, warp, w, oname, quiet);
        for (uint64_t i = 0; i < p.n && !optimize; i += chunk) {
            size_t cnt = p.n - i < chunk ? (size_t)(p.n - i) : chunk;
            rc = fill_parallel(s, start + i, cnt, p.dims, nthreads, per, jobs, buf);
            if (rc != SMP_OK)
                cli_data_error("%s: %s", info->name, smp_strerror(rc));
            for (size_t k = 0; warp >= 0 && k < cnt; k++)   /* the 2-D points warped */
                smp_warp((enum smp_warp)warp, buf + 2 * k, wbuf + (size_t)odims * k);
            if (ps_writer_points(w, wbuf, cnt))
                cli_data_error("%s: write error: %s", oname, strerror(errno));
            cli_progress_update(&pr, ((double)m * (double)p.n + (double)(i + cnt)) / total);
        }
        smp_sampler_free(s);
        if (m + 1 < sets && ps_writer_end_set(w))
            cli_data_error("%s: write error: %s", oname, strerror(errno));
    }
    cli_progress_done(&pr);
    if (wbuf != buf)
        free(wbuf);
    free(buf);
    if (ps_writer_close(w, err, sizeof err))
        cli_data_error("%s: %s", oname, err);
    cli_output_commit(fp);
    /* A .f64 file has no header: its layout goes beside it, in NAME.f64.dims,
     * so that every reader knows the dimension and the set size. */
    if (fmt == PS_F64 && out && strcmp(out, "-") != 0 &&
        ps_f64_write_sidecar(out, odims, p.n, (unsigned)sets, err, sizeof err)) {
        char target[4096];   /* the data, not a link to it */
        if (cli_output_target(out, target, sizeof target) == 1)
            remove(target);
        cli_data_error("%s", err);
    }
    return 0;
}
