/* Messages, exit codes, strict number parsing and atomic output files. */
#include "common/cli.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

static const char *progname = "sampling";

/* Output files not yet committed: removed on every error exit. */
#define MAX_OUTPUTS 8
/* tmp is NULL for a device or pipe written in place. */
/* final: the file renamed into place (a link's target); shown: the name
 * the user gave, for messages. */
static struct pending { FILE *fp; char *tmp; char *final; char *shown; } pending[MAX_OUTPUTS];

void cli_cleanup(void)
{
    for (int k = 0; k < MAX_OUTPUTS; k++) {
        if (!pending[k].shown)
            continue;
        if (pending[k].fp)
            fclose(pending[k].fp);
        char *tmp = pending[k].tmp;
        if (tmp)
            unlink(tmp);
        pending[k].tmp = NULL;   /* before the free: the signal handler reads it */
        free(tmp);
        free(pending[k].final);
        free(pending[k].shown);
        pending[k] = (struct pending){0};
    }
}

/* A signal ends the tool with its temporaries removed (unlink and _exit are
 * async-signal-safe; a slot's tmp is cleared only after its rename, so at
 * worst a name already renamed is unlinked in vain).  A closed pipe
 * (`tool | head -1`) means the reader has all it wants: the tool stops
 * quietly, as seq(1) does, but with status 1 since its output is cut short
 * -- a status, not a message, for pipefail scripts.  SIGINT, SIGTERM and
 * SIGHUP are raised again, so that the shell sees the tool was stopped. */
static void on_signal(int sig)
{
    for (int k = 0; k < MAX_OUTPUTS; k++)
        if (pending[k].tmp)
            unlink(pending[k].tmp);
    if (sig == SIGPIPE)
        _exit(EXIT_DATA);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void catch_signals(void)
{
    static const int sigs[] = {SIGPIPE, SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        struct sigaction old;
        /* a signal the caller ignores (nohup, a background job) stays ignored */
        if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler == SIG_IGN && sigs[k] != SIGPIPE)
            continue;
        sigaction(sigs[k], &sa, NULL);
    }
    /* Past ulimit -f a write fails with EFBIG, reported and cleaned up like
     * a full disk, instead of the signal killing the tool mid-file. */
    signal(SIGXFSZ, SIG_IGN);
}

void cli_init(const char *name)
{
    const char *slash = strrchr(name, '/');
    progname = slash ? slash + 1 : name;
    static int registered;
    if (!registered && atexit(cli_cleanup) == 0)
        registered = 1;
    catch_signals();
}

const char *cli_progname(void) { return progname; }

/* A line redrawn in place (common/progress) is on stderr: a message clears
 * it first, so that it starts at the left margin. */
static int line_open;

void cli_set_line_open(int open)
{
    line_open = open;
}

/* The length of the well-formed UTF-8 sequence at p (RFC 3629: no
 * overlong forms, no surrogates, at most U+10FFFF), or 0. */
static int utf8_length(const unsigned char *p)
{
    int n = p[0] >= 0xf0 && p[0] <= 0xf4 ? 4 : p[0] >= 0xe0 ? 3 : p[0] >= 0xc2 && p[0] < 0xe0 ? 2 : 0;
    if (p[0] >= 0xf5)
        n = 0;
    for (int k = 1; k < n; k++)
        if ((p[k] & 0xc0) != 0x80)
            return 0;
    if ((n == 3 && p[0] == 0xe0 && p[1] < 0xa0) || (n == 3 && p[0] == 0xed && p[1] >= 0xa0) ||
        (n == 4 && p[0] == 0xf0 && p[1] < 0x90) || (n == 4 && p[0] == 0xf4 && p[1] >= 0x90))
        return 0;
    return n;
}

/* One line whatever a file name or a file's bytes hold (a PNG read as
 * text echoes its signature): control bytes and bytes that are not
 * UTF-8 written as \xNN, so nothing reaches the terminal raw. */
static void escape_line(const char *in, char *out)
{
    const unsigned char *p = (const unsigned char *)in;
    while (*p) {
        int n = *p >= 0x80 ? utf8_length(p) : 1;
        if (*p < 0x20 || *p == 0x7f || n == 0) {
            sprintf(out, "\\x%02x", *p);
            out += strlen(out);
            p++;
            continue;
        }
        memcpy(out, p, (size_t)n);
        out += n;
        p += n;
    }
    *out = '\0';
}

static void vsay(const char *fmt, va_list ap)
{
    /* Compose first so the line reaches stderr in one write. */
    char line[1024], safe[4 * sizeof line];
    int len = snprintf(line, sizeof line, "%s: ", progname);
    vsnprintf(line + len, sizeof line - (size_t)len, fmt, ap);
    escape_line(line, safe);
    if (line_open)
        fputs("\r\033[K", stderr);
    line_open = 0;
    fprintf(stderr, "%s\n", safe);
}

void cli_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(fmt, ap);
    va_end(ap);
    exit(EXIT_USAGE);
}

void cli_data_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(fmt, ap);
    va_end(ap);
    exit(EXIT_DATA);
}

void cli_note(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(fmt, ap);
    va_end(ap);
}

/* The value after "key:" in /proc/meminfo, in bytes; -1 when absent. */
static double meminfo(const char *text, const char *key)
{
    const char *at = strstr(text, key);
    double kib;
    return at && sscanf(at + strlen(key), " %lf", &kib) == 1 ? kib * 1024.0 : -1.0;
}

/* Bytes the process may still take: what the machine has free (Linux:
 * MemAvailable, which counts reclaimable cache, plus free swap; elsewhere all
 * of the physical memory), and no more than ulimit -v leaves. */
static double memory_available(void)
{
    double avail = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    char text[4096] = "";
    FILE *fp = fopen("/proc/meminfo", "r");
    if (fp) {
        text[fread(text, 1, sizeof text - 1, fp)] = '\0';
        fclose(fp);
    }
    double mem = meminfo(text, "MemAvailable:"), swap = meminfo(text, "SwapFree:");
    if (mem >= 0)
        avail = mem + (swap > 0 ? swap : 0);
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
        double mapped = 0, pages;   /* what is mapped already counts against the limit */
        fp = fopen("/proc/self/statm", "r");
        if (fp && fscanf(fp, "%lf", &pages) == 1)
            mapped = pages * (double)sysconf(_SC_PAGESIZE);
        if (fp)
            fclose(fp);
        avail = fmin(avail, (double)rl.rlim_cur - mapped);
    }
    return avail;
}

static const char *human_bytes(double b, char *buf, size_t len)
{
    static const char *const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    for (; b >= 1024 && u < 6; u++)
        b /= 1024;
    snprintf(buf, len, u ? "%.1f %s" : "%.0f %s", b, units[u]);
    return buf;
}

void cli_check_memory(double bytes, const char *fmt, ...)
{
    double avail = memory_available();
    if (bytes <= avail)
        return;
    char what[512], need[32], have[32];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    cli_data_error("%s: needs %s of memory, %s available", what,
                   human_bytes(bytes, need, sizeof need), human_bytes(fmax(avail, 0), have, sizeof have));
}

int cli_parse_u64(const char *s, uint64_t *out)
{
    if (!s || !isdigit((unsigned char)s[0]))
        return -1;
    errno = 0;
    char *end;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || *end)
        return -1;
    *out = v;
    return 0;
}

int cli_parse_unsigned(const char *s, unsigned *out)
{
    uint64_t v;
    if (cli_parse_u64(s, &v) || v > 0xffffffffu)
        return -1;
    *out = (unsigned)v;
    return 0;
}

/* Decimal only, as in the point-set files: no hex floats, nan or inf.  A
 * value below the smallest double (1e-400) is its correct rounding, 0 or a
 * subnormal, and accepted like any other; one beyond the largest is not. */
int cli_parse_double(const char *s, double *out)
{
    if (!s || !*s || isspace((unsigned char)s[0]))
        return -1;
    const char *digits = s + (*s == '+' || *s == '-');
    if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
        return -1;
    errno = 0;
    char *end;
    double v = strtod(s, &end);
    if (*end || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

uint64_t cli_opt_u64(const char *opt, const char *arg)
{
    uint64_t v;
    if (cli_parse_u64(arg, &v))
        cli_usage_error("%s: '%s' is not a non-negative integer", opt, arg ? arg : "");
    return v;
}

unsigned cli_opt_unsigned(const char *opt, const char *arg)
{
    unsigned v;
    if (cli_parse_unsigned(arg, &v))
        cli_usage_error("%s: '%s' is not an integer in 0..4294967295", opt, arg ? arg : "");
    return v;
}

double cli_opt_double(const char *opt, const char *arg)
{
    double v;
    if (cli_parse_double(arg, &v))
        cli_usage_error("%s: '%s' is not a finite decimal number", opt, arg ? arg : "");
    return v;
}

/* Names that stand for an open descriptor or a process's view of one
 * (/dev/stdout is a link to /proc/self/fd/1, itself a "magic" link to
 * whatever fd 1 is): written in place, never renamed over -- a rename there
 * would replace the system's /dev/stdout with a regular file, or a file the
 * shell opened for `> f` with a new one the shell's descriptor never sees. */
static int descriptor_name(const char *p)
{
    return !strcmp(p, "/dev/stdin") || !strcmp(p, "/dev/stdout") || !strcmp(p, "/dev/stderr") ||
           !strncmp(p, "/dev/fd/", 8) || !strncmp(p, "/proc/", 6);
}

int cli_output_target(const char *path, char *target, size_t len)
{
    char cur[4096], link[4096];
    if (strlen(path) >= sizeof cur) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(cur, path);
    /* Each symbolic link followed by hand (the kernel's limit is 40 hops),
     * a relative target taken from the link's own directory, so that the
     * temporary file and the rename happen beside the file finally written
     * and the links stay links. */
    for (int hops = 0;; hops++) {
        if (descriptor_name(cur))
            return 0;
        struct stat st;
        if (lstat(cur, &st) != 0)
            break;   /* nothing there yet (a dangling link's target): created */
        if (!S_ISLNK(st.st_mode)) {
            if (!S_ISREG(st.st_mode))
                return 0;   /* a device, FIFO or socket (/dev/null, /dev/full) */
            break;
        }
        if (hops == 40) {
            errno = ELOOP;
            return -1;
        }
        ssize_t n = readlink(cur, link, sizeof link - 1);
        if (n < 0)
            return -1;
        link[n] = '\0';
        size_t dir = 0;
        if (link[0] != '/') {
            const char *slash = strrchr(cur, '/');
            dir = slash ? (size_t)(slash - cur) + 1 : 0;
        }
        if (dir + (size_t)n >= sizeof cur) {
            errno = ENAMETOOLONG;
            return -1;
        }
        memcpy(cur + dir, link, (size_t)n + 1);
    }
    if (strlen(cur) >= len) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(target, cur);
    return 1;
}

FILE *cli_output_open(const char *path)
{
    if (!path || strcmp(path, "-") == 0)
        return stdout;
    if (!*path)
        cli_usage_error("an empty output file name");
    int slot = -1;
    for (int k = 0; k < MAX_OUTPUTS && slot < 0; k++)
        if (!pending[k].shown)
            slot = k;
    if (slot < 0)
        cli_usage_error("too many output files");
    char *shown = strdup(path), *target = malloc(4096);
    if (!shown || !target)
        cli_data_error("out of memory");
    int kind = cli_output_target(path, target, 4096);
    if (kind < 0) {
        free(target);
        free(shown);
        cli_data_error("%s: cannot resolve: %s", path, strerror(errno));
    }
    if (kind == 0) {
        /* A device, a pipe or a descriptor's name is written in place:
         * renaming a file over it would replace it. */
        free(target);
        FILE *fp = fopen(path, "wb");
        if (!fp) {
            int e = errno;
            free(shown);
            cli_data_error("%s: cannot open: %s", path, strerror(e));
        }
        pending[slot] = (struct pending){fp, NULL, NULL, shown};
        return fp;
    }
    size_t len = strlen(target);
    char *tmp = malloc(len + 16);
    if (!tmp)
        cli_data_error("out of memory");
    /* The temporary sits beside the target so that rename() is atomic. */
    snprintf(tmp, len + 16, "%s.tmp.XXXXXX", target);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        free(target);
        free(shown);
        cli_data_error("%s: cannot create: %s", path, strerror(e));
    }
    /* mkstemp makes the file 0600; give it the mode a plain fopen would. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    FILE *fp = fdopen(fd, "wb");
    if (!fp) {
        int e = errno;
        close(fd);
        unlink(tmp);
        cli_data_error("%s: %s", path, strerror(e));
    }
    pending[slot] = (struct pending){fp, tmp, target, shown};
    return fp;
}

void cli_output_commit(FILE *fp)
{
    if (fp == stdout) {
        if (fflush(stdout) != 0 || ferror(stdout))
            cli_data_error("standard output: write error: %s", strerror(errno));
        return;
    }
    for (int k = 0; k < MAX_OUTPUTS; k++) {
        if (pending[k].fp != fp)
            continue;
        int bad = fflush(fp) != 0 || ferror(fp);
        int e = errno;
        pending[k].fp = NULL;
        if (fclose(fp) != 0 && !bad) {
            bad = 1;
            e = errno;
        }
        if (bad)
            cli_data_error("%s: write error: %s", pending[k].shown, strerror(e));
        if (pending[k].tmp && rename(pending[k].tmp, pending[k].final) != 0)
            cli_data_error("%s: cannot rename into place: %s", pending[k].shown, strerror(errno));
        char *tmp = pending[k].tmp;
        pending[k].tmp = NULL;   /* renamed: the signal handler must not see it */
        free(tmp);
        free(pending[k].final);
        free(pending[k].shown);
        pending[k] = (struct pending){0};
        return;
    }
}

void cli_check_space(FILE *fp, const char *path, double bytes)
{
    struct stat st;
    struct statvfs vs;
    if (fp == stdout || fstat(fileno(fp), &st) != 0 || !S_ISREG(st.st_mode) ||
        fstatvfs(fileno(fp), &vs) != 0)
        return;
    double avail = (double)vs.f_bavail * (double)vs.f_frsize;
    char need[32], have[32];
    if (bytes > avail)
        cli_data_error("%s: needs at least %s, %s free on its file system", path,
                       human_bytes(bytes, need, sizeof need), human_bytes(avail, have, sizeof have));
}

const char *cli_extension(const char *path, char *buf, size_t len)
{
    buf[0] = '\0';
    if (!path)
        return buf;
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(path, '.');
    if (!dot || (slash && dot < slash) || len == 0)
        return buf;
    size_t k = 0;
    for (dot++; *dot && k + 1 < len; dot++)
        buf[k++] = (char)tolower((unsigned char)*dot);
    buf[k] = '\0';
    return buf;
}

void cli_bad_option(int c, char **argv, int optind_now)
{
    const char *opt = optind_now > 0 ? argv[optind_now - 1] : "?";
    if (c == ':')
        cli_usage_error("option '%s' needs a value (see %s --help)", opt, progname);
    cli_usage_error("unknown option '%s' (see %s --help)", opt, progname);
}

const char *cli_input_name(const char *path)
{
    return !path || strcmp(path, "-") == 0 ? "<stdin>" : path;
}

void cli_stdin_notice(const char *path, const char *what)
{
    if ((!path || strcmp(path, "-") == 0) && isatty(0))
        cli_note("reading %s from standard input (end with Ctrl-D; see %s --help)", what, progname);
}

void cli_binary_stdout(const char *opt, const char *path, const char *format)
{
    if (path && strcmp(path, "-") == 0 && isatty(1))
        cli_usage_error("%s -: will not write %s to a terminal (redirect or pipe it)", opt, format);
}
