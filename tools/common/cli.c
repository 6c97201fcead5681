/* Messages, exit codes, strict number parsing and atomic output files. */
#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *progname = "sampling";

/* Output files not yet committed: removed on every error exit. */
#define MAX_OUTPUTS 8
/* tmp is NULL for a device or pipe written in place. */
static struct pending { FILE *fp; char *tmp; char *final; } pending[MAX_OUTPUTS];

void cli_cleanup(void)
{
    for (int k = 0; k < MAX_OUTPUTS; k++) {
        if (!pending[k].final)
            continue;
        if (pending[k].fp)
            fclose(pending[k].fp);
        if (pending[k].tmp)
            unlink(pending[k].tmp);
        free(pending[k].tmp);
        free(pending[k].final);
        pending[k] = (struct pending){0};
    }
}

void cli_init(const char *name)
{
    const char *slash = strrchr(name, '/');
    progname = slash ? slash + 1 : name;
    static int registered;
    if (!registered && atexit(cli_cleanup) == 0)
        registered = 1;
}

const char *cli_progname(void) { return progname; }

static void vsay(const char *fmt, va_list ap)
{
    /* Compose first so the line reaches stderr in one write. */
    char line[1024];
    int len = snprintf(line, sizeof line, "%s: ", progname);
    vsnprintf(line + len, sizeof line - (size_t)len, fmt, ap);
    fprintf(stderr, "%s\n", line);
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

int cli_parse_double(const char *s, double *out)
{
    if (!s || !*s || isspace((unsigned char)s[0]))
        return -1;
    errno = 0;
    char *end;
    double v = strtod(s, &end);
    if (*end || errno == ERANGE || !isfinite(v))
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
        cli_usage_error("%s: '%s' is not a finite number", opt, arg ? arg : "");
    return v;
}

FILE *cli_output_open(const char *path)
{
    if (!path || strcmp(path, "-") == 0)
        return stdout;
    int slot = -1;
    for (int k = 0; k < MAX_OUTPUTS && slot < 0; k++)
        if (!pending[k].final)
            slot = k;
    if (slot < 0)
        cli_usage_error("too many output files");
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* A device or a pipe (/dev/null, /dev/full, a FIFO) is written in
         * place: renaming a file over it would replace the device. */
        FILE *fp = fopen(path, "wb");
        if (!fp)
            cli_data_error("%s: cannot open: %s", path, strerror(errno));
        char *final = strdup(path);
        if (!final)
            cli_data_error("out of memory");
        pending[slot] = (struct pending){fp, NULL, final};
        return fp;
    }
    size_t len = strlen(path);
    char *tmp = malloc(len + 16), *final = strdup(path);
    if (!tmp || !final)
        cli_data_error("out of memory");
    /* The temporary sits beside the target so that rename() is atomic. */
    snprintf(tmp, len + 16, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        free(final);
        cli_data_error("%s: cannot create: %s", path, strerror(e));
    }
    /* mkstemp makes the file 0600; give it the mode a plain fopen would. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    FILE *fp = fdopen(fd, "wb");
    if (!fp) {
        close(fd);
        unlink(tmp);
        cli_data_error("%s: %s", path, strerror(errno));
    }
    pending[slot] = (struct pending){fp, tmp, final};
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
            cli_data_error("%s: write error: %s", pending[k].final, strerror(e));
        if (pending[k].tmp && rename(pending[k].tmp, pending[k].final) != 0)
            cli_data_error("%s: cannot rename into place: %s", pending[k].final, strerror(errno));
        free(pending[k].tmp);
        free(pending[k].final);
        pending[k] = (struct pending){0};
        return;
    }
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
