/* discrep: how good are the samples -- discrepancies and geometric measures
 * of point sets, one line "MEASURE VALUE" per set and measure. */
#include <getopt.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>
#include <unistd.h>

#include "sampling.h"
#include "common/cli.h"
#include "common/progress.h"
#include "common/format_double.h"
#include "common/star_cost.h"
#include "pointio/pointio.h"

static const char usage_text[] =
"usage: discrep [-m MEASURE[,MEASURE...]|all] [--squared] [--torus]\n"
"               [--time-limit SEC] [-j|--jobs N] [-q|--quiet] [-h|--help] [--version]\n"
"               [FILE...]\n"
"Prints 'MEASURE VALUE' for every point set of the FILEs (standard input when\n"
"none) and every MEASURE, in input order.  Measures: star extreme l2star cd wd\n"
"md sd gl2 ul2 diaphony mindist nmindist meandist, and capstar for sets on\n"
"the unit sphere ('capstar-bounds LOWER UPPER'; not in 'all') (default:\n"
"star,l2star).\n"
"When the exact star discrepancy would take too long, prints\n"
"'star-bounds LOWER UPPER' instead.  See discrep(1).\n";

enum measure_kind { M_STAR, M_EXTREME, M_L2, M_MINDIST, M_NMINDIST, M_MEANDIST, M_CAPSTAR };
struct measure { const char *name; enum measure_kind kind; int l2; };

static const struct measure measures[] = {
    {"star", M_STAR, 0}, {"extreme", M_EXTREME, 0},
    {"l2star", M_L2, SMP_L2_STAR}, {"cd", M_L2, SMP_L2_CENTERED}, {"wd", M_L2, SMP_L2_WRAP},
    {"md", M_L2, SMP_L2_MIXTURE}, {"sd", M_L2, SMP_L2_SYMMETRIC},
    {"gl2", M_L2, SMP_L2_GENERALIZED}, {"ul2", M_L2, SMP_L2_UNANCHORED},
    {"diaphony", M_L2, SMP_L2_DIAPHONY},
    {"mindist", M_MINDIST, 0}, {"nmindist", M_NMINDIST, 0}, {"meandist", M_MEANDIST, 0},
    {"capstar", M_CAPSTAR, 0},
};
enum { MEASURE_COUNT = sizeof measures / sizeof measures[0] };

struct options {
    int chosen[MEASURE_COUNT + 1];   /* indices into measures, -1 ends */
    int squared, torus, quiet;
    double time_limit;               /* seconds, 0 = the default budget */
    unsigned jobs;
};

/* ---- Threads: the library's "parallel for" on pthreads ------------------ */
struct pool_run {
    size_t count;
    void (*task)(void *, size_t);
    void *arg;
    atomic_size_t next, done;
};

static void *pool_worker(void *p)
{
    struct pool_run *r = p;
    for (;;) {
        size_t k = atomic_fetch_add(&r->next, 1);
        if (k >= r->count)
            return NULL;
        r->task(r->arg, k);
        atomic_fetch_add(&r->done, 1);
    }
}

struct pool { unsigned jobs; int progress; const char *what; };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Runs the tasks on jobs threads (this one included); shows progress on a
 * terminal once the work has taken a second. */
static void pool_run(void *ctx, size_t count, void (*task)(void *, size_t), void *arg)
{
    struct pool *pl = ctx;
    struct pool_run r = {.count = count, .task = task, .arg = arg};
    atomic_init(&r.next, 0);
    atomic_init(&r.done, 0);
    unsigned extra = pl->jobs > 1 ? pl->jobs - 1 : 0;
    pthread_t *th = calloc(extra ? extra : 1, sizeof *th);
    unsigned started = 0;
    for (unsigned t = 0; th && t < extra; t++)
        if (pthread_create(&th[t], NULL, pool_worker, &r) == 0)
            started++;
        else
            break;
    struct cli_progress pr;
    cli_progress_start(&pr, !pl->progress, pl->what);
    for (;;) {
        size_t k = atomic_fetch_add(&r.next, 1);
        if (k >= count)
            break;
        task(arg, k);
        atomic_fetch_add(&r.done, 1);
        cli_progress_update(&pr, (double)atomic_load(&r.done) / (double)count);
    }
    for (unsigned t = 0; t < started; t++)
        pthread_join(th[t], NULL);
    cli_progress_done(&pr);
    free(th);
}

/* ---- Star: exact within the time budget, else bounds --------------------- */
struct star_watch { double start, limit; struct cli_progress pr; };

static void watch_start(struct star_watch *w, double limit, int progress)
{
    w->start = now();
    w->limit = limit;
    cli_progress_start(&w->pr, !progress, "star");
}

static int star_report(void *ctx, double fraction)
{
    struct star_watch *w = ctx;
    cli_progress_update(&w->pr, fraction);
    return now() - w->start > w->limit;
}

static void print_value(const char *name, double v)
{
    char buf[32];
    ps_format_double(v, buf);
    printf("%s %s\n", name, buf);
}

/* Without --time-limit, the exact value is tried when predicted to take at
 * most this long, and stopped there. */
#define STAR_DEFAULT_LIMIT 60.0

static void clear_progress(struct star_watch *w)
{
    cli_progress_done(&w->pr);
}

/* Rigorous bounds within about `budget` seconds: threshold accepting for a
 * quarter (about 15 N d ns a step of both searches, measured on a loaded
 * machine), then Thiemard's cover with delta halved from 1/2 until the
 * budget is spent; every cover answers to the budget, one stopped part way
 * still gives an upper bound (smp_star_upper(3)), 1 at worst.  known: a
 * lower bound already found. */
static void star_bounds(const struct ps_set *s, double budget, double known, int progress)
{
    double per_step = 1.5e-8 * (double)s->n * s->d;
    uint64_t iters = (uint64_t)fmax(1000.0, fmin(1e6, 0.25 * budget / per_step));
    double lo = 0, hi = 1.0, t0 = now();
    int big = s->d > 255;   /* beyond both searches: the trivial bracket */
    int rc = big ? SMP_OK : smp_star_lower(s->x, s->n, s->d, iters, 1, &lo);
    if (rc != SMP_OK)
        cli_data_error("star-bounds: %s", smp_strerror(rc));
    lo = fmax(lo, known);
    struct star_watch w;
    watch_start(&w, budget, progress);
    w.start = t0;
    struct smp_progress pr = {star_report, &w};
    for (double delta = 0.5; delta > 1e-6 && !big; delta /= 2) {
        double up;
        rc = smp_star_upper(s->x, s->n, s->d, delta, lo, &pr, &up);
        if (rc != SMP_OK && rc != SMP_ERANGE)
            cli_data_error("star-bounds: %s", smp_strerror(rc));
        hi = fmin(hi, up);   /* stopped: still an upper bound, a looser one */
        if (rc == SMP_ERANGE)
            break;
        if (hi <= lo)
            break;
    }
    clear_progress(&w);
    char a[32], b[32];
    ps_format_double(lo, a);
    ps_format_double(fmax(hi, lo), b);
    printf("star-bounds %s %s\n", a, b);
}

/* Exact when star_cost_seconds() predicts it fits the limit and it finishes
 * within it; else bounds (a quarter of the limit more when the exact
 * search was stopped, the whole limit when skipped). */
static void star_measure(const struct ps_set *s, const struct options *o, int progress)
{
    double limit = o->time_limit > 0 ? o->time_limit : STAR_DEFAULT_LIMIT, v = 0;
    if (star_cost_seconds(s->n, s->d) <= limit) {
        struct star_watch w;
        watch_start(&w, limit, progress);
        struct smp_progress pr = {star_report, &w};
        int rc = smp_star_discrepancy(s->x, s->n, s->d, &pr, &v);
        clear_progress(&w);
        if (rc == SMP_OK) {
            print_value("star", v);
            return;
        }
        if (rc == SMP_ENOTSUP) {   /* beyond the exact search's dimensions */
            star_bounds(s, limit, 0.0, progress);
            return;
        }
        if (rc != SMP_ERANGE)
            cli_data_error("star: %s", smp_strerror(rc));
        star_bounds(s, limit / 4, v, progress);   /* v: the best box seen */
        return;
    }
    star_bounds(s, limit, 0.0, progress);
}

static void l2_measure(const struct measure *m, const struct ps_set *s, const struct options *o,
                       int progress)
{
    struct pool pl = {o->jobs, progress, m->name};
    struct smp_parallel par = {pool_run, &pl};
    double sq;
    unsigned flags = 0;
    int rc = smp_l2_discrepancy((enum smp_l2_kind)m->l2, s->x, s->n, s->d, SMP_L2_AUTO, &par,
                                &sq, &flags);
    if (rc != SMP_OK)
        cli_data_error("%s: %s", m->name, smp_strerror(rc));
    if ((flags & SMP_L2_CLAMPED) && !o->quiet)
        cli_note("%s: the square came out below zero by rounding: clamped to 0", m->name);
    print_value(m->name, o->squared ? sq : sqrt(sq));
}

struct nn_cache { int done; double min, mean; };

static void geometric_measure(const struct measure *m, const struct ps_set *s,
                              const struct options *o, struct nn_cache *c)
{
    if (s->n < 2)
        cli_data_error("%s: needs at least 2 points", m->name);
    if (!c->done) {
        struct pool pl = {o->jobs, 0, m->name};
        struct smp_parallel par = {pool_run, &pl};
        int rc = smp_nn_stats_parallel(s->x, s->n, s->d, o->torus, &par, &c->min, &c->mean);
        if (rc != SMP_OK)
            cli_data_error("%s: %s", m->name, smp_strerror(rc));
        c->done = 1;
    }
    if (m->kind == M_MINDIST) print_value(m->name, c->min);
    else if (m->kind == M_MEANDIST) print_value(m->name, c->mean);
    else if (s->d == 2) print_value(m->name, c->min / smp_hex_spacing(s->n));
    else cli_data_error("nmindist: defined for 2-D sets only (this one has %u)", s->d);
}

/* Every chosen measure against the set, before any is computed: a
 * measure that cannot apply is refused at once, not after the star
 * discrepancy has spent its time limit. */
static void check_measures(const struct ps_set *s, const struct options *o)
{
    for (int c = 0; o->chosen[c] >= 0; c++) {
        const struct measure *m = &measures[o->chosen[c]];
        if (m->kind == M_EXTREME && s->d > 2)
            cli_data_error("extreme: exact for d = 1 and 2 only (this set has %u)", s->d);
        if (m->kind == M_NMINDIST && s->d != 2)
            cli_data_error("nmindist: defined for 2-D sets only (this one has %u)", s->d);
        if ((m->kind == M_MINDIST || m->kind == M_NMINDIST || m->kind == M_MEANDIST) && s->n < 2)
            cli_data_error("%s: needs at least 2 points", m->name);
    }
}

static void measure_set(const struct ps_set *s, const struct options *o)
{
    int progress = !o->quiet && isatty(2);
    struct nn_cache nn = {0};
    for (int c = 0; o->chosen[c] >= 0; c++) {
        const struct measure *m = &measures[o->chosen[c]];
        switch (m->kind) {
        case M_STAR: star_measure(s, o, progress); break;
        case M_EXTREME: {
            double v;
            int rc = smp_extreme_discrepancy(s->x, s->n, s->d, &v);
            if (rc == SMP_ENOTSUP)
                cli_data_error("extreme: exact for d = 1 and 2 only (this set has %u)", s->d);
            if (rc != SMP_OK)
                cli_data_error("extreme: %s", smp_strerror(rc));
            print_value("extreme", v);
            break;
        }
        case M_L2: l2_measure(m, s, o, progress); break;
        case M_CAPSTAR: {   /* spherical cap discrepancy, bracketed (smp_discrepancy(3)) */
            double lo, up;
            if (s->d != 3)
                cli_data_error("capstar: needs points on the sphere, 3-D (this set has %u)", s->d);
            int rc = smp_cap_discrepancy(s->x, s->n, 0, &lo, &up);
            if (rc == SMP_EINVAL)
                cli_data_error("capstar: a point is off the unit sphere");
            if (rc != SMP_OK)
                cli_data_error("capstar: %s", smp_strerror(rc));
            char a[32], b[32];
            ps_format_double(lo, a);
            ps_format_double(up, b);
            printf("capstar-bounds %s %s\n", a, b);
            break;
        }
        default: geometric_measure(m, s, o, &nn); break;
        }
    }
    cli_output_commit(stdout);   /* each set's lines as it is done; a write error ends it */
}

static void parse_measures(const char *arg, struct options *o)
{
    size_t k = 0;
    if (strcmp(arg, "all") == 0) {
        for (int m = 0; m < MEASURE_COUNT; m++)
            if (measures[m].kind != M_CAPSTAR)   /* for sphere sets only: by name */
                o->chosen[k++] = m;
        o->chosen[k] = -1;
        return;
    }
    char *copy = strdup(arg), *save = NULL;
    if (!copy)
        cli_data_error("out of memory");
    for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        int found = -1;
        for (int m = 0; m < MEASURE_COUNT; m++)
            if (strcmp(tok, measures[m].name) == 0)
                found = m;
        if (found < 0 || k >= MEASURE_COUNT) {
            /* the copy is freed first: nothing is lost even where exit returns
             * (tests/fuzz/opts_harness.h) */
            char name[64];
            snprintf(name, sizeof name, "%s", tok);
            free(copy);
            if (found < 0)
                cli_usage_error("-m: unknown measure '%s' (see discrep --help)", name);
            cli_usage_error("-m: too many measures");
        }
        o->chosen[k++] = found;
    }
    free(copy);
    if (k == 0)
        cli_usage_error("-m: no measure given");
    o->chosen[k] = -1;
}

enum { OPT_SQUARED = 256, OPT_TORUS, OPT_TIME, OPT_VERSION };

static void parse_options(int argc, char **argv, struct options *o)
{
    static const struct option longopts[] = {
        {"measure", required_argument, 0, 'm'}, {"squared", no_argument, 0, OPT_SQUARED},
        {"torus", no_argument, 0, OPT_TORUS}, {"time-limit", required_argument, 0, OPT_TIME},
        CLI_COMMON_LONGOPTS, {"version", no_argument, 0, OPT_VERSION}, {0, 0, 0, 0}};
    parse_measures("star,l2star", o);
    o->jobs = cli_default_jobs();
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, ":m:j:qh", longopts, NULL)) != -1) {
        switch (c) {
        case 'm': parse_measures(optarg, o); break;
        case 'j': o->jobs = cli_opt_jobs("-j", optarg); break;
        case 'q': o->quiet = 1; break;
        case OPT_SQUARED: o->squared = 1; break;
        case OPT_TORUS: o->torus = 1; break;
        case OPT_TIME:
            o->time_limit = cli_opt_double("--time-limit", optarg);
            if (!(o->time_limit > 0) || !isfinite(o->time_limit))
                cli_usage_error("--time-limit: SEC must be a positive number");
            break;
        case 'h': fputs(usage_text, stdout); exit(0);
        case OPT_VERSION: printf("discrep (libsampling) %s\n", SMP_VERSION); exit(0);
        default: cli_bad_option(c, argv, optind);
        }
    }
}

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    struct options o = {0};
    parse_options(argc, argv, &o);
    static char stdin_name[] = "-";
    char *stdin_only[] = {stdin_name};
    char **files = optind < argc ? argv + optind : stdin_only;
    int nfiles = optind < argc ? argc - optind : 1;
    struct ps_read_opts ro = {.lo = 0.0, .hi = 1.0, .hi_open = 0, .check_range = 1};
    int sphere_only = 1;   /* capstar alone: sphere points, coordinates in [-1,1] */
    for (int c = 0; o.chosen[c] >= 0; c++)
        sphere_only &= measures[o.chosen[c]].kind == M_CAPSTAR;
    if (sphere_only)
        ro.lo = -1.0;
    for (int f = 0; f < nfiles; f++) {
        if (ps_format_of(files[f]) < 0)
            cli_usage_error("%s: unknown extension (.txt, .dat, .pts, .f64, .bin, .exr)", files[f]);
        cli_stdin_notice(files[f], "points");
        struct ps_list list = {0};
        char err[512];
        if (ps_read(files[f], &ro, &list, err, sizeof err) != 0)
            cli_data_error("%s", err);
        if (list.count == 0)
            cli_data_error("%s: no points (an empty point set)", cli_input_name(files[f]));
        for (size_t k = 0; k < list.count; k++) {
            if (list.sets[k].n == 0 || list.sets[k].d == 0)
                cli_data_error("%s: set %zu is empty", cli_input_name(files[f]), k + 1);
            check_measures(&list.sets[k], &o);
        }
        for (size_t k = 0; k < list.count; k++)
            measure_set(&list.sets[k], &o);
        ps_list_free(&list);
    }
    return 0;
}
