/* sampgen: make point sets with any sampler of libsampling. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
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
"               [--optimize random-cd[:ITER]|lloyd[:ITER]] [-j THREADS] [-q] [--list]\n"
"               [-h|--help] [--version]\n"
"Writes N points of D dimensions, SETS times, as text on stdout or to FILE\n"
"(.txt/.dat text, .f64 raw doubles, .bin UTK binary, .exr OpenEXR).\n"
"Defaults: -s sobol -n 1024 -d 2 -m 1 --seed 1 --scramble none.  See sampgen(1).\n";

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
       OPT_TORUS, OPT_MAXATT, OPT_OPTIMIZE };

/* --optimize random-cd[:ITER] | lloyd[:ITER]: each set filled whole,
 * optimised in place (smp_optimize(3)), the measure before and after on
 * stderr, then written. */
static void write_optimized(const smp_sampler *s, const struct smp_params *p, uint64_t start,
                            int lloyd, uint64_t iters, struct ps_writer *w, const char *oname,
                            int quiet)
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
    if (rc == SMP_OK && lloyd && !quiet)
        rc = smp_min_distance(x, (size_t)n, p->dims, 1, &md[1]);
    else if (rc == SMP_OK)
        rc = smp_optimize_random_cd(x, (size_t)n, p->dims, iters, p->seed, &rep);
    if (rc != SMP_OK)
        cli_data_error("%s: %s", lloyd ? "lloyd" : "random-cd", smp_strerror(rc));
    if (!quiet && lloyd)
        fprintf(stderr, "sampgen: lloyd %llu iterations: min distance %.3g -> %.3g, energy %.4g -> %.4g\n",
                (unsigned long long)rep.kept, md[0], md[1], rep.before, rep.after);
    else if (!quiet)
        fprintf(stderr, "sampgen: random-cd: CD2 %.3g -> %.3g (%llu of %llu swaps kept)\n",
                sqrt(rep.before), sqrt(rep.after), (unsigned long long)rep.kept,
                (unsigned long long)rep.tried);
    if (ps_writer_points(w, x, n))
        cli_data_error("%s: write error: %s", oname, strerror(errno));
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
        {"quiet", no_argument, 0, 'q'}, {"optimize", required_argument, 0, OPT_OPTIMIZE},
        {0, 0, 0, 0}};
    opterr = 0;
    int c;
    unsigned nthreads = cli_default_jobs();
    nthreads = nthreads > 64 ? 64 : nthreads;
    int quiet = 0, optimize = 0;
    uint64_t opt_iters = 0;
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
        case 'h': fputs(usage_text, stdout); return 0;
        case OPT_VERSION: printf("sampgen (libsampling) %s\n", SMP_VERSION); return 0;
        case ':': cli_usage_error("option '%s' needs a value (see sampgen --help)", argv[optind - 1]);
        default: cli_usage_error("unknown option '%s' (see sampgen --help)", argv[optind - 1]);
        }
    }
    if (optind < argc)
        cli_usage_error("unexpected argument '%s' (see sampgen --help)", argv[optind]);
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
    if (optimize && p.n < 2)
        cli_usage_error("--optimize: needs at least 2 points");
    if (optimize == 2 && p.dims != 2 && p.dims != 3)
        cli_usage_error("--optimize lloyd: D must be 2 or 3");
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
        if (optimize)
            write_optimized(s, &sp, start, optimize == 2, opt_iters, w, oname, quiet);
        for (uint64_t i = 0; i < p.n && !optimize; i += chunk) {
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
