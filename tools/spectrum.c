/* spectrum: power spectra of point sets and images -- the 2-D periodogram as
 * an EXR or PNG picture, the radially averaged power and the anisotropy as
 * text columns for plotting. */
#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sampling.h"
#include "common/cli.h"
#include "common/progress.h"
#include "common/format_double.h"
#include "common/filter_spec.h"
#include "imageio/imageio.h"
#include "pointio/pointio.h"

static const char usage_text[] =
"usage: spectrum [-r RES] [--fmax F] [--dims I[,J[,K]]] [--nodc] [-o OUT.exr|OUT.png|-]\n"
"                [--radial FILE|-] [--anisotropy] [--normalize] [--tol T] [--wrap]\n"
"                [-j|--jobs N] [-q|--quiet] [-h|--help] [--version]\n"
"                [--image IMG|-] [--filter NAME[:k=v,...]] [FILE...]\n"
"The power spectrum (periodogram) of the point sets in FILE... (all sets of all\n"
"files averaged; standard input when none), of the image IMG, or the frequency\n"
"response of a reconstruction filter (as recon -f takes it): -o writes the\n"
"2-D spectrum with DC in the centre (.exr raw power, .png tone mapped, - EXR\n"
"on standard output), coordinates in [0,1) (--wrap: any, taken modulo 1),\n"
"--radial the columns 'frequency power [anisotropy_dB]'.  Default -r: about\n"
"10 N^(1/dims) frequencies across; default output: --radial -.  See spectrum(1).\n";

/* Everything the command line says. */
struct opts {
    unsigned res;           /* 0: from N */
    double fmax;            /* 0: res/2 at step 1 */
    unsigned dims[3], ndims;/* ndims 0: from the data */
    int nodc, anisotropy, normalize, quiet, wrap;
    int res_set, fmax_set, tol_set;   /* given: 0 is then out of range, not "the default" */
    double tol;             /* > 0: NUFFT */
    unsigned threads;
    const char *out, *radial, *image, *filter;
};

/* The averaged spectrum: res^dim values, frequency step, sets, N. */
struct spectrum {
    unsigned dim, res, w, h;
    double step;
    double *power;
    size_t sets, n;
};

static void parse_dims(const char *arg, struct opts *o)
{
    char buf[64];
    if (strlen(arg) >= sizeof buf)
        cli_usage_error("--dims: '%s' is not I, I,J or I,J,K", arg);
    strcpy(buf, arg);
    o->ndims = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (o->ndims == 3 || cli_parse_unsigned(tok, &o->dims[o->ndims]))
            cli_usage_error("--dims: '%s' is not I, I,J or I,J,K (coordinates from 0)", arg);
        o->ndims++;
    }
    if (o->ndims == 0 || arg[strlen(arg) - 1] == ',')
        cli_usage_error("--dims: '%s' is not I, I,J or I,J,K (coordinates from 0)", arg);
}

static int image_ext(const char *path)
{
    char ext[16];
    cli_extension(path, ext, sizeof ext);
    return !strcmp(ext, "exr") || !strcmp(ext, "png");
}

enum { OPT_FMAX = 256, OPT_DIMS, OPT_NODC, OPT_RADIAL, OPT_ANISO, OPT_IMAGE, OPT_FILTER,
       OPT_VERSION, OPT_NORMALIZE, OPT_TOL, OPT_WRAP };

static void parse_args(int argc, char **argv, struct opts *o)
{
    static const struct option longopts[] = {
        {"res", required_argument, 0, 'r'}, {"fmax", required_argument, 0, OPT_FMAX},
        {"dims", required_argument, 0, OPT_DIMS}, {"nodc", no_argument, 0, OPT_NODC},
        {"output", required_argument, 0, 'o'}, {"radial", required_argument, 0, OPT_RADIAL},
        {"anisotropy", no_argument, 0, OPT_ANISO}, {"image", required_argument, 0, OPT_IMAGE},
        {"filter", required_argument, 0, OPT_FILTER}, {"normalize", no_argument, 0, OPT_NORMALIZE},
        {"tol", required_argument, 0, OPT_TOL}, {"threads", required_argument, 0, 'j'},
        {"wrap", no_argument, 0, OPT_WRAP},
        CLI_COMMON_LONGOPTS, {"version", no_argument, 0, OPT_VERSION}, {0, 0, 0, 0}};
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, ":r:o:j:qh", longopts, NULL)) != -1) {
        switch (c) {
        case 'r': o->res = cli_opt_unsigned("-r", optarg); o->res_set = 1; break;
        case 'o': o->out = optarg; break;
        case 'j': o->threads = cli_opt_jobs("-j", optarg); break;
        case 'q': o->quiet = 1; break;
        case OPT_FMAX: o->fmax = cli_opt_double("--fmax", optarg); o->fmax_set = 1; break;
        case OPT_WRAP: o->wrap = 1; break;
        case OPT_DIMS: parse_dims(optarg, o); break;
        case OPT_NODC: o->nodc = 1; break;
        case OPT_RADIAL: o->radial = optarg; break;
        case OPT_ANISO: o->anisotropy = 1; break;
        case OPT_IMAGE: o->image = optarg; break;
        case OPT_NORMALIZE: o->normalize = 1; break;
        case OPT_TOL: o->tol = cli_opt_double("--tol", optarg); o->tol_set = 1; break;
        case OPT_FILTER: o->filter = optarg; break;
        case 'h': fputs(usage_text, stdout); exit(0);
        case OPT_VERSION: printf("spectrum (libsampling) %s\n", SMP_VERSION); exit(0);
        default: cli_bad_option(c, argv, optind);
        }
    }
}

static void check_args(const struct opts *o, int nfiles)
{
    if (o->res_set && (o->res < 2 || o->res > 16384))
        cli_usage_error("-r: RES must lie in 2..16384");
    if (o->fmax_set && !(o->fmax > 0 && o->fmax <= 8192))
        cli_usage_error("--fmax: F must lie in (0, 8192]");
    if (o->tol_set && !(o->tol >= 1e-13 && o->tol <= 1e-2))
        cli_usage_error("--tol: T must lie in [1e-13, 1e-2]");
    if (o->out && strcmp(o->out, "-") && !image_ext(o->out))
        cli_usage_error("-o: '%s': the spectrum is written as .exr or .png (or - for EXR on standard output)", o->out);
    /* -o -: EXR on standard output, never onto a terminal */
    cli_binary_stdout("-o", o->out, "a binary EXR image");
    if (o->out && o->radial && !strcmp(o->out, "-") && !strcmp(o->radial, "-"))
        cli_usage_error("-o - and --radial - would share standard output");
    if (o->wrap && (o->image || o->filter))
        cli_usage_error("--wrap applies to point sets, not to --image or --filter");
    if (o->image && nfiles)
        cli_usage_error("--image takes no point-set files");
    if (o->filter && (o->image || nfiles))
        cli_usage_error("--filter takes no point-set files and no --image");
    if (o->filter && (o->ndims || o->tol || o->normalize || o->nodc))
        cli_usage_error("--dims, --tol, --normalize and --nodc apply to point sets, not to --filter");
    if (o->image && (o->ndims || o->res || o->fmax || o->tol || o->normalize))
        cli_usage_error("--dims, -r, --fmax, --tol and --normalize apply to point sets, not to --image");
    if (o->out && o->ndims && o->ndims != 2)
        cli_usage_error("-o: a picture needs a 2-D spectrum (--dims I,J)");
    if (o->anisotropy && !o->radial && o->out)
        cli_usage_error("--anisotropy is a column of --radial");
    if (o->out && o->radial && !strcmp(o->out, o->radial))
        cli_usage_error("-o and --radial name the same file");
}

/* ---- Point sets ---------------------------------------------------------- */

/* The sets a file added (from index from on) have the first set's
 * dimension: the first that does not is named by its file and its place. */
static void check_dims(const struct ps_list *list, size_t from, const char *name)
{
    for (size_t s = from; s < list->count; s++)
        if (list->sets[s].d != list->sets[0].d)
            cli_data_error("%s: set %zu has %u coordinates, the first set %u", name, s - from + 1,
                           list->sets[s].d, list->sets[0].d);
}

/* --wrap: every coordinate onto the torus [0,1), x - floor(x); a tiny
 * negative x (-1e-20) rounds to 1, which is 0 there. */
static void wrap_sets(struct ps_list *list, size_t from)
{
    for (size_t s = from; s < list->count; s++)
        for (size_t i = 0; i < list->sets[s].n * list->sets[s].d; i++) {
            double *v = &list->sets[s].x[i];
            *v -= floor(*v);
            if (*v >= 1.0)
                *v = 0.0;
        }
}

static void read_sets(const struct opts *o, int nfiles, char **files, struct ps_list *list)
{
    char err[512];
    /* [0,1), as recon takes them: the spectrum is that of the set on the
     * torus, where a point at 1 is one at 0; --wrap takes any coordinate
     * modulo 1 instead of refusing it (discrep(1) and recon(1) refuse) */
    struct ps_read_opts ro = {.lo = 0.0, .hi = 1.0, .hi_open = 1, .check_range = !o->wrap};
    if (nfiles == 0)
        cli_stdin_notice("-", "points");
    if (nfiles == 0 && ps_read("-", &ro, list, err, sizeof err))
        cli_data_error("%s", err);
    if (o->wrap)
        wrap_sets(list, 0);
    if (nfiles == 0)
        check_dims(list, 0, "<stdin>");
    for (int k = 0; k < nfiles; k++) {
        if (ps_format_of(files[k]) < 0)
            cli_usage_error("%s: unknown point-set extension (.txt, .dat, .f64, .bin, .exr)", files[k]);
        size_t had = list->count;
        if (strcmp(files[k], "-") == 0)
            cli_stdin_notice("-", "points");
        if (ps_read(files[k], &ro, list, err, sizeof err))
            cli_data_error("%s", err);
        if (o->wrap)
            wrap_sets(list, had);
        check_dims(list, had, cli_input_name(files[k]));
    }
    if (list->count == 0)
        cli_data_error("%s: no points", nfiles ? files[nfiles - 1] : "<stdin>");
}

/* Which coordinates, how many frequencies, what step. */
static void choose_window(struct opts *o, const struct ps_list *list, struct spectrum *sp)
{
    unsigned d = list->sets[0].d;
    if (!o->ndims) {
        o->ndims = d == 1 ? 1 : d == 3 ? 3 : 2;
        for (unsigned j = 0; j < o->ndims; j++)
            o->dims[j] = j;
    }
    for (unsigned j = 0; j < o->ndims; j++)
        if (o->dims[j] >= d)
            cli_data_error("--dims: coordinate %u asked, the sets have %u (counted from 0)",
                           o->dims[j], d);
    if (o->out && o->ndims != 2)
        cli_usage_error("-o: a picture needs a 2-D spectrum (the sets have %u coordinates; use --dims I,J)", d);
    sp->dim = o->ndims;
    sp->n = list->sets[0].n;
    unsigned res = o->res;
    if (!res && o->fmax)
        res = 2 * (unsigned)floor(o->fmax) + 1;
    if (!res) /* PSA and UTK: about 10 N^(1/dims) frequencies across */
        res = 2 * (unsigned)lround(5 * pow((double)sp->n, 1.0 / sp->dim));
    if (!o->res && !o->fmax && sp->dim == 1 && res > 16384)
        res = 16384;   /* 1-D: N * res work, no faster path */
    if (res < 2)
        res = 2;
    double cells = pow((double)res, sp->dim);
    if (cells > 4.0e8)
        cli_usage_error("-r: %u^%u frequencies is too many (at most 4e8)", res, sp->dim);
    sp->res = sp->w = sp->h = res;
    sp->step = o->fmax ? o->fmax / (double)(res / 2) : 1.0;
}

/* The picture -o writes: floats, and PNG bytes or an EXR buffered for a pipe. */
static double picture_bytes(const struct opts *o, double cells)
{
    return o->out ? 9 * cells : 0;
}

/* The work cut into blocks of frequencies (the library's bands: every
 * value the same whatever the partition), taken by the threads in turn;
 * a block runs every set in set order, so each frequency sums the sets in
 * the same order whatever the thread count: the same bytes. */
struct blocks {
    const struct ps_list *list;
    const struct opts *o;
    const struct spectrum *sp;
    unsigned nblocks;
    atomic_uint next;
    atomic_ulong done;            /* (block, set) pairs finished */
    atomic_int rc;
    struct cli_progress *pr;
};

static void *run_blocks(void *arg)
{
    struct blocks *b = arg;
    struct smp_spectrum_window w = {b->sp->res, b->sp->step};
    double total = (double)b->nblocks * (double)b->list->count;
    for (;;) {
        unsigned k = atomic_fetch_add(&b->next, 1);
        if (k >= b->nblocks)
            return NULL;
        for (size_t s = 0; s < b->list->count && atomic_load(&b->rc) == SMP_OK; s++) {
            const struct ps_set *set = &b->list->sets[s];
            int rc;
            if (b->sp->dim == 2)
                rc = smp_periodogram2(set->x, set->n, set->d, b->o->dims[0], b->o->dims[1], &w,
                                      k, b->nblocks, b->sp->power);
            else
                rc = smp_periodogram3(set->x, set->n, set->d, b->o->dims, &w, k, b->nblocks,
                                      b->sp->power);
            if (rc != SMP_OK)
                atomic_store(&b->rc, rc);
            cli_progress_update(b->pr, (double)(atomic_fetch_add(&b->done, 1) + 1) / total);
        }
    }
}

static int run_threads(const struct ps_list *list, const struct opts *o, struct spectrum *sp)
{
    unsigned nt = o->threads ? o->threads : cli_default_jobs();
    struct cli_progress pr;
    cli_progress_start(&pr, o->quiet, "frequencies");
    /* Blocks: four a thread and at least 16 (for the progress line), each
     * costing the per-point set-up of one band (a column of phasors per
     * point) again, small beside its share of the products. */
    unsigned nb = 4 * nt > 16 ? 4 * nt : 16;
    struct blocks b = { .list = list, .o = o, .sp = sp, .nblocks = nb, .pr = &pr };
    atomic_init(&b.next, 0);
    atomic_init(&b.done, 0);
    atomic_init(&b.rc, SMP_OK);
    pthread_t tid[256];
    unsigned started = 0;
    while (started + 1 < nt && pthread_create(&tid[started], NULL, run_blocks, &b) == 0)
        started++;
    run_blocks(&b);
    for (unsigned t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
    cli_progress_done(&pr);
    return atomic_load(&b.rc);
}

static void point_spectrum(struct opts *o, int nfiles, char **files, struct spectrum *sp)
{
    struct ps_list list = {0};
    read_sets(o, nfiles, files, &list);
    choose_window(o, &list, sp);
    size_t cells = 1;
    for (unsigned j = 0; j < sp->dim; j++)
        cells *= sp->res;
    double work = (double)sp->n * (double)cells;
    int nufft = sp->dim == 2 && (o->tol > 0 || work > 2e11);
    /* the NUFFT keeps 2 res x (res/2) complex row transforms */
    double nufft_bytes = nufft ? 32.0 * sp->res * (sp->res / 2 + 1) : 0;
    if (nufft_bytes > 8e9)
        cli_usage_error("-r: %u is too large for the NUFFT (about %.0f GB)", sp->res, nufft_bytes / 1e9);
    cli_check_memory(8.0 * (double)cells + picture_bytes(o, (double)cells) + nufft_bytes,
                     "-r %u: %zu frequencies", sp->res, cells);
    sp->power = calloc(cells, sizeof *sp->power);
    if (!sp->power)
        cli_data_error("out of memory for %zu frequencies", cells);
    sp->sets = list.count;
    struct smp_spectrum_window w = {sp->res, sp->step};
    int rc = SMP_OK;
    if (nufft || sp->dim == 1) {
        /* One call a set, on this thread: the progress is per set. */
        if (nufft && !o->tol && !o->quiet)
            cli_note("%zu points at %u^2 frequencies: using the NUFFT at --tol 1e-9", sp->n, sp->res);
        struct cli_progress pr;
        cli_progress_start(&pr, o->quiet, "sets");
        for (size_t s = 0; s < list.count && rc == SMP_OK; s++) {
            if (nufft)
                rc = smp_periodogram2_nufft(list.sets[s].x, list.sets[s].n, list.sets[s].d,
                                            o->dims[0], o->dims[1], &w, o->tol ? o->tol : 1e-9,
                                            sp->power);
            else
                rc = smp_periodogram1(list.sets[s].x, list.sets[s].n, list.sets[s].d, o->dims[0],
                                      &w, sp->power);
            cli_progress_update(&pr, (double)(s + 1) / (double)list.count);
        }
        cli_progress_done(&pr);
    } else {
        rc = run_threads(&list, o, sp);
    }
    if (rc != SMP_OK)
        cli_data_error("spectrum: %s", smp_strerror(rc));
    for (size_t i = 0; i < cells; i++)
        sp->power[i] /= (double)list.count;
    if (o->nodc)
        sp->power[sp->dim == 1 ? sp->res / 2 : sp->dim == 2 ? (size_t)(sp->res / 2) * sp->res + sp->res / 2
                  : ((size_t)(sp->res / 2) * sp->res + sp->res / 2) * sp->res + sp->res / 2] = 0;
    ps_list_free(&list);
}

/* ---- Images -------------------------------------------------------------- */

static void image_spectrum(const struct opts *o, struct spectrum *sp)
{
    struct image im = {0};
    char err[512];
    cli_stdin_notice(o->image, "an image");
    if (image_read(o->image, &im, err, sizeof err))
        cli_data_error("%s", err);
    size_t total = (size_t)im.w * (size_t)im.h;
    /* luminance, power and the transform's complex plane */
    cli_check_memory(32.0 * total + picture_bytes(o, (double)total), "%s: %dx%d pixels",
                     o->image, im.w, im.h);
    double *lum = malloc(total * sizeof *lum);
    sp->power = malloc(total * sizeof *sp->power);
    if (!lum || !sp->power)
        cli_data_error("%s: out of memory", o->image);
    for (size_t i = 0; i < total; i++) {
        /* luminance, Rec. 709 weights; alpha ignored */
        const float *p = im.px + i * (size_t)im.c;
        lum[i] = im.c >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
    }
    int rc = smp_image_spectrum(lum, (size_t)im.w, (size_t)im.h, o->nodc, sp->power);
    if (rc != SMP_OK)
        cli_data_error("%s: %s", o->image, smp_strerror(rc));
    sp->dim = 2;
    sp->w = (unsigned)im.w;
    sp->h = (unsigned)im.h;
    sp->res = im.w == im.h ? (unsigned)im.w : 0;
    sp->step = 1;
    sp->sets = 1;
    sp->n = total;
    free(lum);
    image_free(&im);
}

/* ---- Filters ------------------------------------------------------------- */

/* The response normalised to 1 at DC (the kernel's integral), its real part:
 * the kernels are even, so the imaginary part is rounding. */
static double filter_h(const smp_filter *f, double u, double v, double dc)
{
    double r[2];
    smp_filter_response2(f, u, v, r);
    return r[0] / dc;
}

/* The 2-D response H(u, v) on the window (1-D responses multiplied for
 * separable filters, the Hankel transform for radial ones), kept signed in
 * sp->power; the power |H|^2 for the anisotropy in sq. */
static void filter_spectrum(const struct opts *o, struct spectrum *sp, double **sq)
{
    smp_filter *f;
    char err[512];
    if (filter_from_spec(o->filter, &f, err, sizeof err))
        cli_usage_error("--filter: %s", err);
    unsigned res = o->res ? o->res : 257;
    double fmax = o->fmax ? o->fmax : 2.0;
    double dc = filter_h(f, 0, 0, 1.0);
    if (!(fabs(dc) > 0))
        cli_usage_error("--filter: '%s' integrates to 0: no response to normalise", o->filter);
    sp->dim = 2;
    sp->res = sp->w = sp->h = res;
    sp->step = fmax / (double)(res / 2);
    sp->sets = sp->n = 1;
    size_t cells = (size_t)res * res;
    cli_check_memory(16.0 * cells + picture_bytes(o, (double)cells), "-r %u", res);
    sp->power = malloc(cells * sizeof *sp->power);
    *sq = malloc(cells * sizeof **sq);
    double *axis = malloc(res * sizeof *axis);
    if (!sp->power || !*sq || !axis)
        cli_data_error("out of memory");
    for (unsigned a = 0; a < res; a++)
        axis[a] = filter_h(f, ((double)a - (double)(res / 2)) * sp->step, 0, dc) + 0.0;
    /* radial kernels: H depends on (|u|, |v|) unordered only -- an eighth */
    size_t c = res / 2, nc = c + 1;
    int separable = smp_filter_get_params(f)->shape == SMP_FILTER_SEPARABLE;
    double *oct = separable ? NULL : malloc(nc * nc * sizeof *oct);
    for (size_t i = 0; oct && i < nc; i++)
        for (size_t j = 0; j <= i; j++)
            oct[i * nc + j] = filter_h(f, (double)i * sp->step, (double)j * sp->step, dc) + 0.0;
    if (!separable && !oct)
        cli_data_error("out of memory");
    for (unsigned b = 0; b < res; b++)
        for (unsigned a = 0; a < res; a++) {
            size_t i = (size_t)labs((long)a - (long)c), j = (size_t)labs((long)b - (long)c);
            double h = oct ? (i >= j ? oct[i * nc + j] : oct[j * nc + i]) : axis[a] * axis[b];
            sp->power[(size_t)b * res + a] = h;
            (*sq)[(size_t)b * res + a] = h * h;
        }
    free(oct);
    free(axis);
    smp_filter_free(f);
}

/* ---- Outputs ------------------------------------------------------------- */

/* Display value of a power for the PNG: P / (1 + P) as the sRGB-encoded grey
 * (white noise's mean 1 is mid grey, a dark ring black, peaks white), handed
 * to image_write as the linear value that encodes to it. */
static float tone(double p)
{
    double t = p / (1 + p);
    return (float)(t <= 0.04045 ? t / 12.92 : pow((t + 0.055) / 1.055, 2.4));
}

static FILE *write_picture(const struct opts *o, const struct spectrum *sp)
{
    struct image im;
    if (image_alloc(&im, (int)sp->w, (int)sp->h, 1))
        cli_data_error("%s: out of memory", o->out);
    char ext[16];
    int png = strcmp(o->out, "-") && !strcmp(cli_extension(o->out, ext, sizeof ext), "png");
    /* images: power relative to its mean away from DC, so mid grey is the
     * average (point sets are already in those units: white noise is 1) */
    double scale = 1;
    if (o->image) {
        double s = 0;
        size_t total = (size_t)sp->w * sp->h, dc = (size_t)(sp->h / 2) * sp->w + sp->w / 2;
        for (size_t i = 0; i < total; i++)
            s += i == dc ? 0 : sp->power[i];
        scale = total > 1 && s > 0 ? (double)(total - 1) / s : 1;
    }
    for (unsigned b = 0; b < sp->h; b++)
        for (unsigned a = 0; a < sp->w; a++) {
            /* top row: the highest y frequency */
            double p = sp->power[(size_t)(sp->h - 1 - b) * sp->w + a];
            if (o->filter)   /* |H| as grey, clamped by image_write */
                im.px[(size_t)b * sp->w + a] = png ? (float)fabs(p) : (float)p;
            else
                im.px[(size_t)b * sp->w + a] = png ? tone(p * scale) : (float)p;
        }
    FILE *fp = cli_output_open(o->out);
    char err[512];
    if (image_write(fp, o->out, &im, err, sizeof err))
        cli_data_error("%s", err);
    image_free(&im);
    return fp;
}

/* Filters: the response along the u axis (signed, the seed's curve) and the
 * anisotropy of |H|^2 over each ring; point sets and images: ring means. */
static FILE *write_radial(const struct opts *o, const struct spectrum *sp, const double *sq)
{
    size_t nr = sp->res / 2 + 1;
    double *mean = malloc(nr * sizeof *mean), *anis = malloc(nr * sizeof *anis);
    if (!mean || !anis)
        cli_data_error("out of memory");
    int rc = smp_spectrum_radial(sq ? sq : sp->power, sp->res, sp->dim, nr, mean, anis, NULL);
    if (rc != SMP_OK)
        cli_data_error("radial average: %s", smp_strerror(rc));
    for (size_t r = 0; sq && r < nr; r++)
        mean[r] = sp->power[(size_t)(sp->res / 2) * sp->res + sp->res / 2 + r];
    /* PSA's frequency unit: N^(1/D), the mean spacing's inverse (sqrt(N) in 2-D) */
    double unit = o->normalize ? sp->step / pow((double)sp->n, 1.0 / sp->dim) : sp->step;
    FILE *fp = cli_output_open(o->radial);
    fprintf(fp, "# frequency%s %s%s\n", o->normalize ? "/N^(1/D)" : "", sq ? "response" : "power",
            o->anisotropy ? " anisotropy_dB" : "");
    for (size_t r = 0; r < nr; r++) {
        char f[32], p[32], a[32];
        ps_format_double((double)r * unit, f);
        ps_format_double(mean[r], p);
        if (o->anisotropy) {
            if (isnan(anis[r]))
                strcpy(a, "nan");
            else
                ps_format_double(anis[r], a);
            fprintf(fp, "%s %s %s\n", f, p, a);
        } else {
            fprintf(fp, "%s %s\n", f, p);
        }
    }
    free(mean);
    free(anis);
    return fp;
}

/* The command line, checked, with the default output: all of it before any
 * input is read (tests/fuzz/fuzz_opts_spectrum.c calls it alone).  Returns
 * the number of point-set files, which start at argv[optind]. */
static int read_args(int argc, char **argv, struct opts *o)
{
    *o = (struct opts){0};
    parse_args(argc, argv, o);
    int nfiles = argc - optind;
    check_args(o, nfiles);
    if (!o->out && !o->radial)
        o->radial = "-";
    return nfiles;
}

int main(int argc, char **argv)
{
    cli_init(argv[0]);
    struct opts o;
    int nfiles = read_args(argc, argv, &o);
    struct spectrum sp = {0};
    double *sq = NULL;
    if (o.filter)
        filter_spectrum(&o, &sp, &sq);
    else if (o.image)
        image_spectrum(&o, &sp);
    else
        point_spectrum(&o, nfiles, argv + optind, &sp);
    if (o.radial && !sp.res)
        cli_data_error("%s: --radial needs a square image (%ux%u)", o.image, sp.w, sp.h);
    /* both outputs written in full before either is renamed into place */
    FILE *pic = o.out ? write_picture(&o, &sp) : NULL;
    FILE *rad = o.radial ? write_radial(&o, &sp, sq) : NULL;
    if (pic)
        cli_output_commit(pic);
    if (rad)
        cli_output_commit(rad);
    free(sp.power);
    free(sq);
    return 0;
}
