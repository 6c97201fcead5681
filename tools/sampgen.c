/* sampgen: make point sets with any sampler of libsampling. */
#include <errno.h>
#include <getopt.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sampling.h"
#include "common/cli.h"
#include "common/progress.h"
#include "pointio/pointio.h"

static const char usage_text[] =
"usage: sampgen [-s SAMPLER] [-n N] [-d D] [-m SETS] [--seed S]\n"
"               [--scramble none|shift|xor|owen|fastowen] [--start I] [-o FILE]\n"
"               [--jitter A] [-r RADIUS] [--torus] [--max-attempts K] [-k K]\n"
"               [-j THREADS] [-q] [--list] [-h|--help] [--version]\n"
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
        remove(out);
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
    pthread_t tid[64];
    int started[64] = {0};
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
       OPT_TORUS, OPT_MAXATT, OPT_PIXEL, OPT_IMAGE, OPT_LIST_PIXEL };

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
        {"list", no_argument, 0, OPT_LIST}, {"help", no_argument, 0, 'h'},
        {"version", no_argument, 0, OPT_VERSION}, {"jitter", required_argument, 0, OPT_JITTER},
        {"radius", required_argument, 0, 'r'}, {"torus", no_argument, 0, OPT_TORUS},
        {"max-attempts", required_argument, 0, OPT_MAXATT}, {"jobs", required_argument, 0, 'j'},
        {"quiet", no_argument, 0, 'q'}, {"pixel", required_argument, 0, OPT_PIXEL},
        {"image", required_argument, 0, OPT_IMAGE}, {"list-pixel", no_argument, 0, OPT_LIST_PIXEL},
        {0, 0, 0, 0}};
    uint32_t at[2] = { 0, 0 }, size[2] = { 0, 0 };
    int pixel = 0;
    opterr = 0;
    int c;
    unsigned nthreads = cli_default_jobs();
    nthreads = nthreads > 64 ? 64 : nthreads;
    int quiet = 0;
    while ((c = getopt_long(argc, argv, ":s:n:d:m:o:r:k:j:qh", longopts, NULL)) != -1) {
        switch (c) {
        case 's': name = optarg; break;
        case 'n': p.n = cli_opt_u64("-n", optarg); break;
        case 'd': p.dims = cli_opt_unsigned("-d", optarg); break;
        case 'm': sets = cli_opt_u64("-m", optarg); break;
        case 'o': out = optarg; break;
        case 'r': p.radius = cli_opt_double("-r", optarg); break;
        case 'k': p.candidates = cli_opt_unsigned("-k", optarg); break;
        case 'j':
            nthreads = cli_opt_unsigned("-j", optarg);
            if (nthreads < 1 || nthreads > 64)
                cli_usage_error("-j: THREADS must be in 1..64");
            break;
        case 'q': quiet = 1; break;
        case OPT_SEED: p.seed = cli_opt_u64("--seed", optarg); break;
        case OPT_START: start = cli_opt_u64("--start", optarg); break;
        case OPT_JITTER: p.jitter = cli_opt_double("--jitter", optarg); break;
        case OPT_TORUS: p.torus = 1; break;
        case OPT_MAXATT: p.max_attempts = cli_opt_unsigned("--max-attempts", optarg); break;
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
        case ':': cli_usage_error("option '%s' needs a value (see sampgen --help)", argv[optind - 1]);
        default: cli_usage_error("unknown option '%s' (see sampgen --help)", argv[optind - 1]);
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
    if (!(p.jitter >= 0 && p.jitter <= 1))
        cli_usage_error("--jitter: A must lie in [0,1]");
    if (p.radius < 0 || p.radius >= 0.5)
        cli_usage_error("-r: RADIUS must lie in [0, 0.5)");
    int fmt = ps_format_of(out);
    if (fmt < 0)
        cli_usage_error("-o: '%s': unknown extension (.txt, .dat, .f64, .bin, .exr)", out);

    /* Needs-N samplers (Hammersley) see the whole range; sequences ignore n. */
    struct smp_params sp = p;
    sp.n = start + p.n;
    FILE *fp = cli_output_open(out);
    const char *oname = out && strcmp(out, "-") ? out : "standard output";   /* in messages */
    /* the smallest the file can be: 8 bytes a value (.f64, .bin), 4 (.exr),
     * and in text a digit and a separator */
    static const double value_bytes[] = {[PS_TEXT] = 2, [PS_F64] = 8, [PS_BIN] = 8, [PS_EXR] = 4};
    cli_check_space(fp, out, value_bytes[fmt] * (double)p.n * p.dims * (double)sets);
    char err[256];
    /* What lives until exit is held in file-scope statics: an error exit from
     * inside the loop then leaves it reachable, not leaked. */
    static struct ps_writer *w;
    static double *buf;
    static struct fill_job jobs[64];
    static smp_sampler *s;
    w = ps_writer_open(fp, (enum ps_format)fmt, p.dims, p.n, (unsigned)sets, err, sizeof err);
    if (!w)
        cli_data_error("%s: %s", oname, err);
    /* Each thread fills a block of about 1 MiB of doubles, then the blocks are
     * written in order. */
    size_t per = p.dims < 131072 ? 131072 / p.dims : 1;
    size_t chunk = per * nthreads;
    buf = malloc(chunk * p.dims * sizeof *buf);
    if (!buf)
        cli_data_error("out of memory");
    /* Progress: the points filled, and the seconds a whole set takes to
     * make (the library reports nothing meanwhile); not over points
     * written to the same terminal. */
    static struct cli_progress pr;
    cli_progress_start(&pr, quiet || ((!out || !strcmp(out, "-")) && isatty(1)), info->name);
    double total = (double)p.n * (double)sets;
    for (uint64_t m = 0; m < sets; m++) {
        sp.seed = p.seed + m;
        if (info->kind == SMP_KIND_WHOLE_SET)
            cli_progress_tick_start(&pr);
        int rc = smp_sampler_create(info->name, &sp, &s);
        cli_progress_tick_stop(&pr);
        if (rc == SMP_EFULL)
            full_error(info->name, &sp);
        if (rc == SMP_ENOMEM)
            cli_data_error("%s: %s", info->name, smp_strerror(rc));
        if (rc != SMP_OK)
            cli_usage_error("%s: %s", info->name, smp_strerror(rc));
        for (uint64_t i = 0; i < p.n; i += chunk) {
            size_t cnt = p.n - i < chunk ? (size_t)(p.n - i) : chunk;
            rc = fill_parallel(s, start + i, cnt, p.dims, nthreads, per, jobs, buf);
            if (rc != SMP_OK)
                cli_data_error("%s: %s", info->name, smp_strerror(rc));
            if (ps_writer_points(w, buf, cnt))
                cli_data_error("%s: write error: %s", oname, strerror(errno));
            cli_progress_update(&pr, ((double)m * (double)p.n + (double)(i + cnt)) / total);
        }
        smp_sampler_free(s);
        if (m + 1 < sets && ps_writer_end_set(w))
            cli_data_error("%s: write error: %s", oname, strerror(errno));
    }
    cli_progress_done(&pr);
    free(buf);
    if (ps_writer_close(w, err, sizeof err))
        cli_data_error("%s: %s", oname, err);
    cli_output_commit(fp);
    /* A .f64 file has no header: its layout goes beside it, in NAME.f64.dims,
     * so that every reader knows the dimension and the set size. */
    if (fmt == PS_F64 && out && strcmp(out, "-") != 0 &&
        ps_f64_write_sidecar(out, p.dims, p.n, (unsigned)sets, err, sizeof err)) {
        remove(out);
        cli_data_error("%s", err);
    }
    return 0;
}
