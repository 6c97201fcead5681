/* A libFuzzer harness around a tool's main(): the input, split at NUL bytes,
 * becomes argv.  exit() is wrapped (-Wl,--wrap=exit) to return here, so each
 * input runs the real option parser and error paths.  Inputs that could ask
 * for big work (more than 3 digits) or name other directories are skipped,
 * unless the harness defines OPTS_PARSE_ONLY: its TOOL_MAIN stops
 * after the command line is parsed and checked, so any argv is fair.
 * Standard input is /dev/null, so a tool that reads it finds it empty and
 * never waits.  A failed run must exit 1 or 2 with exactly one line on
 * standard error (captured to an unlinked file; set SMPFUZZ_STDERR to see
 * it, e.g. when replaying a crash) and leave no file behind: "no partial
 * output file". */
#include <dirent.h>
#include <fcntl.h>
#include <getopt.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "common/cli.h"

int TOOL_MAIN(int argc, char **argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);
void __wrap_exit(int status);

static jmp_buf back;
static int in_tool, exit_code;
static int saved_stderr = -1, capture = -1;   /* capture < 0: stderr as is */

void __wrap_exit(int status)
{
    void __real_exit(int);
    cli_cleanup();
    if (in_tool) {
        exit_code = status;
        longjmp(back, 1);
    }
    __real_exit(status);
}

static void capture_open(void)
{
    if (getenv("SMPFUZZ_STDERR"))
        return;
    char path[64];
    snprintf(path, sizeof path, "%s/smpfuzz-err-%ld",
             access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (long)getpid());
    capture = open(path, O_RDWR | O_CREAT | O_TRUNC, 0600);
    saved_stderr = dup(2);
    if (capture < 0 || saved_stderr < 0 || unlink(path) != 0)
        abort();
}

static void capture_begin(void)
{
    if (capture < 0)
        return;
    if (ftruncate(capture, 0) != 0 || lseek(capture, 0, SEEK_SET) != 0 || dup2(capture, 2) < 0)
        abort();
}

/* Restores stderr; for a failed run, what the tool said must be one line. */
static void capture_end(int failed, int argv_has_newline)
{
    if (capture < 0)
        return;
    fflush(stderr);
    if (dup2(saved_stderr, 2) < 0)
        abort();
    char text[2048];
    ssize_t n = pread(capture, text, sizeof text - 1, 0);
    if (!failed || argv_has_newline || n < 0)
        return;
    text[n] = '\0';
    if (n == 0 || text[n - 1] != '\n' || memchr(text, '\n', (size_t)n - 1)) {
        fprintf(stderr, "not one line on stderr: [%s]\n", text);
        abort();
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc; (void)argv;
    char dir[] = "/tmp/smpfuzz-opts-XXXXXX";
    if (!mkdtemp(dir) || chdir(dir) != 0)
        abort();
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "r", stdin))
        abort();
    capture_open();
    return 0;
}

/* The working directory is emptied before every run, so after a failed run
 * it must still be empty: neither the target nor a temporary may remain. */
static void assert_empty_directory(void)
{
    DIR *d = opendir(".");
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            abort();
    if (d)
        closedir(d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 512)
        return 0;
    char buf[513];
    memcpy(buf, data, size);
    buf[size] = '\0';
#ifndef OPTS_PARSE_ONLY
    /* At most 3 digits in all: the numbers multiply (sets x points x
     * dimensions), so a bound on each alone still let through runs of many
     * seconds. */
    for (size_t k = 0, digits = 0; k < size; k++) {
        digits += buf[k] >= '0' && buf[k] <= '9';
        if (digits > 3 || buf[k] == '/')
            return 0;
    }
#endif
    char *argv[18] = {"tool"};
    int argc = 1;
    for (char *p = buf; p < buf + size && argc < 17; p += strlen(p) + 1)
        argv[argc++] = p;
    argv[argc] = NULL;
    optind = 0; /* glibc: a full re-initialisation of getopt */
    in_tool = 1;
    capture_begin();
    if (setjmp(back) == 0)
        exit_code = TOOL_MAIN(argc, argv);
    in_tool = 0;
    fflush(stdout);
    capture_end(exit_code != 0, memchr(buf, '\n', size) != NULL);
    if (exit_code != 0 && exit_code != 1 && exit_code != 2)
        abort();
    if (exit_code != 0)
        assert_empty_directory();
    /* remove whatever output files a valid command made */
    DIR *d = opendir(".");
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlink(e->d_name);
    if (d)
        closedir(d);
    return 0;
}
