/* A libFuzzer harness around a tool's main(): the input, split at NUL bytes,
 * becomes argv.  exit() is wrapped (-Wl,--wrap=exit) to return here, so each
 * input runs the real option parser and error paths.  Inputs that would ask
 * for big work (a run of 5 or more digits) or name other directories are
 * skipped.  After every failed run no file may remain: "no partial output
 * file" is checked. */
#include <dirent.h>
#include <getopt.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

int TOOL_MAIN(int argc, char **argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);
void __wrap_exit(int status);

static jmp_buf back;
static int in_tool;

void __wrap_exit(int status)
{
    void __real_exit(int);
    cli_cleanup();
    if (in_tool)
        longjmp(back, status + 1);
    __real_exit(status);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc; (void)argv;
    char dir[] = "/tmp/smpfuzz-opts-XXXXXX";
    if (!mkdtemp(dir) || chdir(dir) != 0)
        abort();
    if (!freopen("/dev/null", "w", stdout))
        abort();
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
    for (size_t k = 0, run = 0; k < size; k++) {
        run = (buf[k] >= '0' && buf[k] <= '9') ? run + 1 : 0;
        if (run >= 5 || buf[k] == '/')
            return 0;
    }
    char *argv[18] = {"tool"};
    int argc = 1;
    for (char *p = buf; p < buf + size && argc < 17; p += strlen(p) + 1)
        argv[argc++] = p;
    argv[argc] = NULL;
    optind = 0; /* glibc: a full re-initialisation of getopt */
    in_tool = 1;
    int failed = setjmp(back);
    if (failed == 0)
        failed = TOOL_MAIN(argc, argv) != 0;
    else
        failed = failed - 1 != 0;
    in_tool = 0;
    fflush(stdout);
    if (failed)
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
