/* Shared by the four tools: messages and exit codes, number parsing, and
 * output files that appear whole or not at all. */
#ifndef CLI_H
#define CLI_H

#include <stdint.h>
#include <stdio.h>

enum { EXIT_DATA = 1, EXIT_USAGE = 2 };

/* Sets the program name used in messages and arranges that pending output
 * files are removed on every error exit. */
void cli_init(const char *progname);
const char *cli_progname(void);
/* Removes every output file not yet committed (run at exit). */
void cli_cleanup(void);

/* One line "prog: message" on stderr, pending outputs removed, then exit 2
 * (usage) or 1 (data or I/O). */
_Noreturn void cli_usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
_Noreturn void cli_data_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* A line redrawn in place is (1) or is no longer (0) on stderr: the
 * messages below clear it first (common/progress tells). */
void cli_set_line_open(int open);
/* A warning or note on stderr, "prog: message". */
void cli_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Before a large allocation: exits with a data error ("WHAT: needs 3.2 GiB
 * of memory, 1.1 GiB available") when bytes exceed what the machine has free
 * or ulimit -v allows, so that the refusal comes before the memory is taken,
 * not from the OOM killer once it is touched. */
void cli_check_memory(double bytes, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Strict parsers: the whole string must be the number; 0 on success, -1 if not. */
int cli_parse_u64(const char *s, uint64_t *out);
int cli_parse_unsigned(const char *s, unsigned *out);
int cli_parse_double(const char *s, double *out);

/* Same, exiting with a usage error naming the option on failure. */
uint64_t cli_opt_u64(const char *opt, const char *arg);
unsigned cli_opt_unsigned(const char *opt, const char *arg);
double cli_opt_double(const char *opt, const char *arg);

/* Where an output named path is written: 1 with target set to the regular
 * file finally written (every symbolic link followed; it need not exist
 * yet), written through a temporary beside it and renamed; 0 for a device,
 * FIFO, /dev/std*, /dev/fd/N or /proc/... name, written in place; -1 with
 * errno when the links cannot be followed. */
int cli_output_target(const char *path, char *target, size_t len);

/* An output file written to a temporary beside it (beside a link's target) and renamed into place by
 * cli_output_commit().  "-" or NULL is stdout.  On any error exit (cli_*_error)
 * every uncommitted temporary is removed, so no partial file is ever left. */
FILE *cli_output_open(const char *path);
/* Flushes, checks for write errors (a full disk), closes and renames; exits
 * with a data error naming the file when any step fails. */
void cli_output_commit(FILE *fp);

/* Before writing a file of known size: exits with a data error when its
 * file system has less than bytes free (a 16 PiB request is refused at
 * once, not after filling the disk).  Devices, pipes and stdout pass. */
void cli_check_space(FILE *fp, const char *path, double bytes);

/* ---- What the four tools share on their command lines (the COMMON
 * OPTIONS section of every man page says the same) ---------------------- */

/* -j/--jobs N, -q/--quiet, -h/--help in getopt_long's table. */
#define CLI_COMMON_LONGOPTS \
    {"jobs", required_argument, 0, 'j'}, {"quiet", no_argument, 0, 'q'}, \
    {"help", no_argument, 0, 'h'}

/* The messages for getopt_long's ':' (a value missing) and '?' (unknown):
 * the option quoted and escaped, and a hint at --help. */
_Noreturn void cli_bad_option(int c, char **argv, int optind_now);

/* "-" as the messages name it: "<stdin>", else the path itself. */
const char *cli_input_name(const char *path);

/* Before reading path ("-" is standard input): when that is a terminal, a
 * one-line notice that the tool now reads it, so that it does not seem to
 * hang. */
void cli_stdin_notice(const char *path, const char *what);

/* -o - of a binary format (an EXR image): refused with a usage error when
 * standard output is a terminal, as gzip refuses. */
void cli_binary_stdout(const char *opt, const char *path, const char *format);

/* The extension of a path, lower-case, without the dot ("" if none). */
const char *cli_extension(const char *path, char *buf, size_t len);

#endif
