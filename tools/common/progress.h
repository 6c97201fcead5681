/* A progress line on stderr for long work, shared by the four tools: drawn
 * only when stderr is a terminal and the user did not ask for quiet, redrawn
 * in place with '\r' at most a few times a second, and cleared when the work
 * is done, so that nothing of it stays in a log or a terminal's scrollback
 * and the tools' outputs never depend on it. */
#ifndef PROGRESS_H
#define PROGRESS_H

#include <pthread.h>

struct cli_progress {
    int on;                  /* drawing at all */
    int drawn;               /* something is on the line */
    double t0, shown;        /* start, last redraw (monotonic seconds) */
    const char *what;        /* "rows", "frequencies", ... */
    pthread_mutex_t lock;    /* one thread draws at a time */
    /* The ticker (cli_progress_tick_start): a thread redrawing the elapsed
     * time around one long call that reports nothing. */
    pthread_t ticker;
    pthread_cond_t wake;
    int ticking, stop;
};

/* Starts a line for `what` (kept, not copied), drawn at once when on:
 * !quiet and isatty(2). */
void cli_progress_start(struct cli_progress *p, int quiet, const char *what);
/* Done so far, in [0, 1] (a negative fraction: unknown, the elapsed time
 * alone).  Safe from any thread; throttled, and skipped when another
 * thread is drawing. */
void cli_progress_update(struct cli_progress *p, double fraction);
/* Clears the line and releases what start took. */
void cli_progress_done(struct cli_progress *p);
/* Around one long call with no progress of its own: a thread redraws the
 * elapsed time until cli_progress_tick_stop(). */
void cli_progress_tick_start(struct cli_progress *p);
void cli_progress_tick_stop(struct cli_progress *p);

/* The thread count: the default (the processors online, at most
 * CLI_MAX_JOBS) and -j/--jobs N parsed, 1..CLI_MAX_JOBS. */
enum { CLI_MAX_JOBS = 256 };
unsigned cli_default_jobs(void);
unsigned cli_opt_jobs(const char *opt, const char *arg);

#endif
