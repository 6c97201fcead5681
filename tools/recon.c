/* recon: reconstruct an image of a scene from samples, with its error. */
#include <getopt.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sampling.h"
#include "common/cli.h"
#include "common/progress.h"
#include "render/film.h"
#include "common/filter_spec.h"
#include "imageio/imageio.h"
#include "pointio/pointio.h"
#include "render/render.h"
#include "scene/scene.h"

/* recon's default filter table: linear interpolation within 1e-6 of the
 * kernel (smp_filter_table_create(3) measures it), below the 16 spp noise. */
#define DEFAULT_TABLE_TOL 1e-6

static const char usage_text[] =
"usage: recon [--scene NAME[:k=v,...]] [-r WxH] [-f FILTER[:k=v,...]]\n"
"             [--sampler S --spp K [--seed S] [--adaptive TOL]] [--values]\n"
"             [--fis] [--table TOL | --exact] [-o OUT.exr|OUT.png|-] [--ref FILE | --ref-spp K]\n"
"             [--stats] [-j|--jobs N] [-q|--quiet] [-h|--help] [--version] [FILE]\n"
"Reconstructs a WxH image from sample points (FILE, '-' or stdin: the first\n"
"two coordinates in [0,1) on the image plane) or from samples made with\n"
"--sampler, of a scene, or of the values the points carry (--values:\n"
"x y v1 ... vk).  Defaults: --scene zoneplate -r 512x512 -f mitchell.\n"
"Filters: box tent gaussian mitchell catmull-rom bspline lanczos sinc\n"
"blackman-harris cosc; keys radius sigma b c tau window alpha shape.\n"
"Scenes: zoneplate checker edge disk constant image:FILE defocus motion.\n"
"See recon(1).\n";

struct options {
    const char *scene, *filter, *sampler, *out, *ref, *input;
    int w, h, values, fis, stats, quiet;
    unsigned spp, ref_spp, jobs;
    uint64_t seed;
    double adaptive, table;
    int table_set, ref_spp_set;   /* given: 0 is then out of range, not "the default" */
    int exact;            /* --exact: the kernels evaluated directly, no table */
};

enum { OPT_SCENE = 256, OPT_SAMPLER, OPT_SPP, OPT_SEED, OPT_ADAPTIVE, OPT_VALUES, OPT_REF,
       OPT_REFSPP, OPT_STATS, OPT_FIS, OPT_TABLE, OPT_EXACT, OPT_VERSION };

static void parse_resolution(const char *s, struct options *o)
{
    char *x = strchr(s, 'x'), buf[64];
    unsigned w, h;
    if (!x || (size_t)(x - s) >= sizeof buf)
        cli_usage_error("-r %s: expected WxH", s);
    memcpy(buf, s, (size_t)(x - s));
    buf[x - s] = '\0';
    if (cli_parse_unsigned(buf, &w) || cli_parse_unsigned(x + 1, &h) || w == 0 || h == 0 ||
        w > 65536 || h > 65536 || (double)w * h > 1e9)
        cli_usage_error("-r %s: expected WxH, each 1..65536", s);
    o->w = (int)w;
    o->h = (int)h;
}

static void parse_options(int argc, char **argv, struct options *o)
{
    static const struct option longopts[] = {
        {"scene", required_argument, 0, OPT_SCENE}, {"sampler", required_argument, 0, OPT_SAMPLER},
        {"spp", required_argument, 0, OPT_SPP}, {"seed", required_argument, 0, OPT_SEED},
        {"adaptive", required_argument, 0, OPT_ADAPTIVE}, {"values", no_argument, 0, OPT_VALUES},
        {"ref", required_argument, 0, OPT_REF}, {"ref-spp", required_argument, 0, OPT_REFSPP},
        {"stats", no_argument, 0, OPT_STATS}, {"fis", no_argument, 0, OPT_FIS},
        {"table", required_argument, 0, OPT_TABLE}, {"exact", no_argument, 0, OPT_EXACT},
        {"filter", required_argument, 0, 'f'}, {"output", required_argument, 0, 'o'},
        CLI_COMMON_LONGOPTS, {"version", no_argument, 0, OPT_VERSION}, {0, 0, 0, 0}};
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, ":r:f:o:j:qh", longopts, NULL)) != -1) {
        switch (c) {
        case 'r': parse_resolution(optarg, o); break;
        case 'f': o->filter = optarg; break;
        case 'o': o->out = optarg; break;
        case 'q': o->quiet = 1; break;
        case 'j': o->jobs = cli_opt_jobs("-j", optarg); break;
        case 'h': fputs(usage_text, stdout); exit(0);
        case OPT_VERSION: printf("recon (libsampling) %s\n", SMP_VERSION); exit(0);
        case OPT_SCENE: o->scene = optarg; break;
        case OPT_SAMPLER: o->sampler = optarg; break;
        case OPT_SPP: o->spp = cli_opt_unsigned("--spp", optarg); break;
        case OPT_SEED: o->seed = cli_opt_u64("--seed", optarg); break;
        case OPT_ADAPTIVE:
            o->adaptive = cli_opt_double("--adaptive", optarg);
            if (!(o->adaptive > 0))   /* 0 would be a uniform run, silently */
                cli_usage_error("--adaptive %s: TOL must be a positive tolerance", optarg);
            break;
        case OPT_VALUES: o->values = 1; break;
        case OPT_REF: o->ref = optarg; break;
        case OPT_REFSPP: o->ref_spp = cli_opt_unsigned("--ref-spp", optarg); o->ref_spp_set = 1; break;
        case OPT_STATS: o->stats = 1; break;
        case OPT_FIS: o->fis = 1; break;
        case OPT_TABLE: o->table = cli_opt_double("--table", optarg); o->table_set = 1; break;
        case OPT_EXACT: o->exact = 1; break;
        default: cli_bad_option(c, argv, optind);
        }
    }
    if (optind < argc)
        o->input = argv[optind++];
    if (optind < argc)
        cli_usage_error("unexpected argument '%s' (see recon --help)", argv[optind]);
}

static void check_options(const struct options *o)
{
    if (o->sampler && (o->input || o->values))
        cli_usage_error("--sampler makes the samples: no input file or --values with it");
    if (o->sampler && (o->spp == 0 || o->spp > 1u << 20))
        cli_usage_error("--sampler needs --spp K, 1..1048576");
    if (!o->sampler && (o->spp || o->adaptive != 0.0))
        cli_usage_error("--spp and --adaptive go with --sampler");
    if (o->sampler && !smp_pixel_find(o->sampler))
        cli_usage_error("--sampler %s: unknown pixel sampler (see sampgen --list-pixel)", o->sampler);
    if (o->sampler && o->adaptive > 0.0 && !smp_pixel_find(o->sampler)->progressive)
        cli_usage_error("--adaptive: %s is not progressive (its samples come as one pattern)",
                        o->sampler);
    if (o->adaptive < 0.0 || !isfinite(o->adaptive))
        cli_usage_error("--adaptive %g: expected a positive tolerance", o->adaptive);
    if (o->fis && !o->sampler)
        cli_usage_error("--fis needs --sampler (samples made per pixel)");
    if (o->ref && o->ref_spp)
        cli_usage_error("--ref and --ref-spp exclude each other");
    if (o->ref_spp_set && (o->ref_spp < 1 || o->ref_spp > 1u << 16))
        cli_usage_error("--ref-spp %u: K must be in 1..65536", o->ref_spp);
    if (o->table_set && !(o->table > 0.0))
        cli_usage_error("--table %g: TOL must be a positive tolerance", o->table);
    if (o->exact && o->table > 0.0)
        cli_usage_error("--table and --exact exclude each other");
    if (o->out && strcmp(o->out, "-")) {
        char ext[16];
        cli_extension(o->out, ext, sizeof ext);
        if (strcmp(ext, "exr") && strcmp(ext, "png"))
            cli_usage_error("-o '%s': the output is .exr or .png (or - for EXR on standard output)", o->out);
    }
    /* -o -: the image as EXR on standard output (the binary interchange
     * spectrum --image - reads), never onto a terminal */
    cli_binary_stdout("-o", o->out, "a binary EXR image");
    if (o->out && !strcmp(o->out, "-") && o->stats)
        cli_usage_error("-o - and --stats would share standard output");
    if (o->out && !strcmp(o->out, "-") && (o->ref || o->ref_spp))
        cli_usage_error("-o - and --ref/--ref-spp would share standard output (where rmse and psnr are printed)");
    if (!o->out && !o->ref && !o->ref_spp && !o->stats)
        cli_usage_error("nothing to do: give -o, --ref, --ref-spp or --stats");
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The points of FILE (or stdin), read once: positions range-checked by the
 * reader (file:line); the values --values points carry are free. */
static void read_points(const struct options *o, struct ps_list *list)
{
    char err[512];
    struct ps_read_opts ro = { .lo = 0.0, .hi = 1.0, .hi_open = 1, .check_range = 1,
                               .range_coords = o->values ? 2 : 0,
                               /* the image is floats (EXR FLOAT channels): a
                                * larger value would come out as inf, silently */
                               .rest_max = o->values ? FLT_MAX : 0 };
    cli_stdin_notice(o->input, "sample points");
    if (ps_read(o->input ? o->input : "-", &ro, list, err, sizeof err))
        cli_data_error("%s", err);
}

/* Every point of every set checked, before any thread starts. */
static uint64_t check_points(const struct options *o, const struct ps_list *list,
                             const struct scene *sc, int c)
{
    const char *path = cli_input_name(o->input);
    uint64_t n = 0;
    unsigned need = o->values ? 2 + (unsigned)c : sc->kind->dims;
    for (size_t s = 0; s < list->count; s++) {
        const struct ps_set *set = &list->sets[s];
        if (set->d < need)
            cli_data_error("%s: %u coordinates per point, %s needs %u", path, set->d,
                           o->values ? "--values" : sc->kind->name, need);
        for (size_t i = 0; i < set->n; i++, n++) {
            const double *x = set->x + i * set->d;
            if (!(x[0] >= 0.0 && x[0] < 1.0 && x[1] >= 0.0 && x[1] < 1.0))
                cli_data_error("%s: point %zu of set %zu: position outside [0,1)", path, i + 1, s + 1);
        }
    }
    return n;
}

struct points_job {
    const struct options *o;
    const struct ps_list *list;
    const struct scene *sc;
};

/* One band: every point, in file order, that reaches its rows, splatted;
 * values from the scene or carried.  (The points are anywhere: the band
 * reads them all and skips the rest, a comparison each.) */
static uint64_t points_band(void *ctx, struct film *fm, int s0, int s1, struct render_rows *rows)
{
    const struct points_job *j = ctx;
    (void)s0, (void)s1;
    for (size_t s = 0; s < j->list->count; s++) {
        const struct ps_set *set = &j->list->sets[s];
        for (size_t i = 0; i < set->n; i++) {
            const double *x = set->x + i * set->d;
            double y = x[1] * fm->h;
            if (!film_reaches(fm, y))
                continue;
            double v = j->o->values ? 0.0 : scene_eval(j->sc, x);
            film_splat(fm, x[0] * fm->w, y, j->o->values ? x + 2 : &v);
        }
    }
    for (int y = fm->ylo; y < fm->yhi; y++)
        render_row_done(rows);
    return 0;
}

static void progress_cb(void *ctx, double fraction)
{
    cli_progress_update(ctx, fraction);
}

/* Every point of every set, splatted. */
static uint64_t splat_points(const struct options *o, const struct ps_list *list,
                             const struct scene *sc, struct film *fm, struct cli_progress *pr)
{
    uint64_t n = check_points(o, list, sc, fm->c);
    struct points_job j = { o, list, sc };
    if (render_bands(fm, o->jobs, 0, points_band, &j, progress_cb, pr) == UINT64_MAX)
        cli_data_error("out of memory for the threads");
    return n;
}

/* The number of values --values points carry: from the first set. */
static int value_channels(const struct options *o, const struct ps_list *list)
{
    int c = list->count ? (int)list->sets[0].d - 2 : 1;
    if (c != 1 && c != 3 && c != 4)
        cli_data_error("%s: --values points carry 1, 3 or 4 values after x y, not %d",
                       cli_input_name(o->input), c);
    return c;
}

/* The squares summed with Neumaier's compensation (Neumaier 1974, the
 * improved Kahan-Babuska sum): an error of a few ulps whatever the count,
 * with no extended type (whose width is 64, 80 or 128 bits by platform). */
static double rmse(const struct image *a, const struct image *b)
{
    double s = 0, comp = 0;
    size_t n = (size_t)a->w * a->h * a->c;
    for (size_t i = 0; i < n; i++) {
        double d = (double)a->px[i] - b->px[i], q = d * d, t = s + q;
        comp += fabs(s) >= q ? (s - t) + q : (q - t) + s;
        s = t;
    }
    return n ? sqrt((s + comp) / (double)n) : 0.0;
}

static void print_error(const char *label, double e)
{
    printf("%srmse %.6g\n%spsnr %.3f\n", label, e, label, e > 0 ? 20.0 * log10(1.0 / e) : INFINITY);
}

struct run {
    struct options o;
    smp_filter *filter;
    smp_filter_table *table;     /* with --table, or NULL */
    struct scene scene;
    struct ps_list points;       /* without --sampler */
    int have_scene, channels;
};

static void make_film(const struct run *r, struct film *fm)
{
    if (film_init(fm, r->o.w, r->o.h, r->channels, r->filter, r->table))
        cli_data_error("out of memory for a %dx%d image", r->o.w, r->o.h);
}

static void resolve(const struct film *fm, struct image *im)
{
    if (image_alloc(im, fm->w, fm->h, fm->c))
        cli_data_error("out of memory for a %dx%d image", fm->w, fm->h);
    film_resolve(fm, im);
}

/* The samples the options ask for, into a resolved image. */
static uint64_t render_main(struct run *r, struct image *im, int adaptive, unsigned spp)
{
    struct film fm;
    make_film(r, &fm);
    struct cli_progress pr;
    cli_progress_start(&pr, r->o.quiet, "rows");
    uint64_t n;
    if (r->o.sampler) {
        /* the pixel sampler (smp_pixel(3)) for the image, the scene's
         * dimensions and the budget: spp, or adaptive's most */
        struct smp_pixel_params pp;
        smp_pixel_params_default(&pp);
        pp.width = (uint32_t)r->o.w, pp.height = (uint32_t)r->o.h, pp.spp = spp;
        pp.dims = r->scene.kind->dims, pp.seed = r->o.seed;
        smp_pixel_sampler *ps = NULL;
        int rc = smp_pixel_sampler_create(r->o.sampler, &pp, &ps);
        if (rc == SMP_ENOMEM)
            cli_data_error("--sampler %s: %s", r->o.sampler, smp_strerror(rc));
        if (rc != SMP_OK)
            cli_usage_error("--sampler %s: %s", r->o.sampler, smp_strerror(rc));
        smp_filter_sampler *fis = NULL;
        if (r->o.fis && smp_filter_sampler_create(r->filter, 0, &fis) != SMP_OK)
            cli_data_error("out of memory for the filter sampler");
        /* With K >= 4 samples of its own in every pixel, stratified, the
         * sum of weights stays near the filter's integral and the |w| guard
         * never acts (the same image, bit for bit, at 4 and 16 spp for
         * mitchell, catmull-rom and lanczos): it is kept for fewer, for
         * points input and for --fis (signed weights, one pixel each). */
        fm.robust = r->o.fis || spp < 4;
        struct render rd = { .scene = &r->scene, .ps = ps, .dims = pp.dims, .fis = fis, .spp = spp,
                             .tol = r->o.adaptive, .jobs = r->o.jobs, .progress = progress_cb,
                             .progress_ctx = &pr };
        if (adaptive)
            render_adaptive(&rd, &fm);
        else
            render_uniform(&rd, &fm);
        n = rd.samples;
        if (n == UINT64_MAX)
            cli_data_error("out of memory for the threads");
        smp_filter_sampler_free(fis);
        smp_pixel_sampler_free(ps);
    } else {
        n = splat_points(&r->o, &r->points, &r->scene, &fm, &pr);
    }
    cli_progress_done(&pr);
    resolve(&fm, im);
    film_free(&fm);
    return n;
}

static void load_reference(struct run *r, struct image *ref)
{
    char err[512];
    if (r->o.ref) {
        if (image_read(r->o.ref, ref, err, sizeof err))
            cli_data_error("%s", err);
        if (ref->w != r->o.w || ref->h != r->o.h || ref->c != r->channels)
            cli_data_error("%s: %dx%d with %d channel(s), the image is %dx%d with %d", r->o.ref,
                           ref->w, ref->h, ref->c, r->o.w, r->o.h, r->channels);
        return;
    }
    struct film fm;
    make_film(r, &fm);
    struct cli_progress pr;
    cli_progress_start(&pr, r->o.quiet, "reference rows");
    struct render rd = { .scene = &r->scene, .spp = r->o.ref_spp, .seed = r->o.seed ^ 0xa5a5a5a5u,
                         .jobs = r->o.jobs, .progress = progress_cb, .progress_ctx = &pr };
    render_reference(&rd, &fm);
    cli_progress_done(&pr);
    if (rd.samples == UINT64_MAX)
        cli_data_error("out of memory for the threads");
    resolve(&fm, ref);
    film_free(&fm);
}

static void write_output(const struct run *r, const struct image *im)
{
    char err[512];
    FILE *fp = cli_output_open(r->o.out);
    if (!fp)
        cli_data_error("%s: cannot create", r->o.out);
    if (image_write(fp, r->o.out, im, err, sizeof err))
        cli_data_error("%s", err);
    cli_output_commit(fp);
}

static void setup(struct run *r)
{
    char err[512];
    if (filter_from_spec(r->o.filter, &r->filter, err, sizeof err))
        cli_usage_error("%s", err);
    /* The image is sum w v / sum w: a kernel whose integral is 0 (cosc,
     * the derivative-like one) makes the denominator a difference of
     * nearly equal sums, pixels of 10^4 for a scene in [0,1].  Any family
     * and parameters: the 2-D integral against the kernel's own scale
     * (its support's area). */
    double area = 4 * smp_filter_radius(r->filter) * smp_filter_radius(r->filter);
    if (!(fabs(smp_filter_integral2(r->filter)) > 1e-9 * area))
        cli_usage_error("-f '%s': the filter integrates to 0, so it cannot normalise a "
                        "reconstruction (spectrum --filter shows it)", r->o.filter);
    /* The default is the table of DEFAULT_TABLE_TOL (recon(1)), cosc's an
     * odd one; should a table fail, the kernel evaluated as with --exact. */
    if (r->o.table == 0.0 && !r->o.exact) {
        if (smp_filter_table_create(r->filter, DEFAULT_TABLE_TOL, &r->table) != SMP_OK)
            r->table = NULL;
    } else if (r->o.table > 0) {
        int rc = smp_filter_table_create(r->filter, r->o.table, &r->table);
        if (rc == SMP_ERANGE)   /* smp_filter(3): more than 2^24 entries */
            cli_usage_error("--table %g: too small a tolerance (the table would pass 2^24 entries)",
                            r->o.table);
        if (rc == SMP_ENOMEM)
            cli_data_error("--table %g: out of memory", r->o.table);
        if (rc != SMP_OK)
            cli_usage_error("--table %g: %s", r->o.table, smp_strerror(rc));
    }
    if (!r->o.sampler)
        read_points(&r->o, &r->points);
    r->channels = r->o.values ? value_channels(&r->o, &r->points) : 1;
    r->have_scene = !r->o.values || r->o.ref_spp;
    if (r->have_scene) {
        const char *s = r->o.scene ? r->o.scene : "zoneplate";
        if (scene_create(s, r->o.w, r->o.h, &r->scene, err, sizeof err)) {
            if (!strncmp(s, "image:", 6))
                cli_data_error("%s", err);
            cli_usage_error("%s", err);
        }
    }
    if (r->o.ref_spp && r->channels != 1)
        cli_usage_error("--ref-spp renders one channel; the points carry %d", r->channels);
}

/* The command line, defaults applied and checked: all of it before any work
 * (tests/fuzz/fuzz_opts_recon.c calls it alone). */
static void read_options(int argc, char **argv, struct options *o)
{
    *o = (struct options){ .filter = "mitchell", .w = 512, .h = 512, .seed = 1,
                           .jobs = cli_default_jobs() };
    parse_options(argc, argv, o);
    check_options(o);
}

/* The film (4 doubles a pixel for one channel; sums, weights and, for
 * filters with negative lobes, their absolute values for more) and the
 * images (the result, the reference, the uniform one --stats adds), all
 * at once at the peak. */
static void check_memory(const struct run *r)
{
    double px = (double)r->o.w * r->o.h, c = r->channels;
    double film = c == 1 ? 32 : 16 * (c + 1);
    int ref = r->o.ref || r->o.ref_spp, uniform = ref && r->o.stats && r->o.adaptive > 0;
    double images = 4 * c * (1 + ref + uniform);
    cli_check_memory(px * (film + images), "-r %dx%d", r->o.w, r->o.h);
}

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    struct run r;
    memset(&r, 0, sizeof r);
    read_options(argc, argv, &r.o);
    setup(&r);
    check_memory(&r);

    struct image im = {0}, ref = {0};
    int adaptive = r.o.adaptive > 0.0;
    if (r.o.ref)   /* before any output: a bad reference leaves no file */
        load_reference(&r, &ref);
    double t0 = now();
    uint64_t n = render_main(&r, &im, adaptive, r.o.spp);
    double t1 = now();
    if (r.o.out)
        write_output(&r, &im);
    if (r.o.ref_spp)
        load_reference(&r, &ref);
    if (ref.px)
        print_error("", rmse(&im, &ref));
    if (r.o.stats) {
        printf("samples %llu\ntime %.3f s\nsamples/s %.4g\n", (unsigned long long)n, t1 - t0,
               t1 > t0 ? n / (t1 - t0) : 0.0);
        if (adaptive && ref.px) {
            /* The same budget spent uniformly, for comparison. */
            unsigned u = (unsigned)llround((double)n / ((double)r.o.w * r.o.h));
            struct image uni = {0};
            render_main(&r, &uni, 0, u < 1 ? 1 : u);
            printf("uniform spp %u\n", u < 1 ? 1 : u);
            print_error("uniform ", rmse(&uni, &ref));
            image_free(&uni);
        }
    }
    cli_output_commit(stdout);   /* a full disk or a closed pipe is an error too */
    image_free(&im);
    image_free(&ref);
    if (r.have_scene)
        scene_free(&r.scene);
    smp_filter_table_free(r.table);
    smp_filter_free(r.filter);
    ps_list_free(&r.points);
    return 0;
}
