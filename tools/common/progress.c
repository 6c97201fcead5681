/* The shared progress line and thread count. */
#include "common/progress.h"

#include <errno.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "common/cli.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Redraws are at least this far apart: often enough to look alive, rarely
 * enough to cost nothing next to the work. */
#define PROGRESS_PERIOD 0.25

static void draw(struct cli_progress *p, double fraction, double t)
{
    if (fraction >= 0)
        fprintf(stderr, "\r%s: %s %3.0f%%\033[K", cli_progname(), p->what,
                100.0 * (fraction > 1 ? 1 : fraction));
    else
        fprintf(stderr, "\r%s: %s %.0f s\033[K", cli_progname(), p->what, t - p->t0);
    fflush(stderr);
    p->drawn = 1;
    cli_set_line_open(1);
    p->shown = t;
}

void cli_progress_start(struct cli_progress *p, int quiet, const char *what)
{
    p->on = !quiet && isatty(2);
    p->drawn = p->ticking = p->stop = 0;
    p->what = what;
    p->t0 = p->shown = now();
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    /* Drawn at once, so that a run shows it has started (and a test on a
     * pseudo-terminal sees the line however fast the machine). */
    if (p->on)
        draw(p, 0.0, p->t0);
}

void cli_progress_update(struct cli_progress *p, double fraction)
{
    if (!p->on || pthread_mutex_trylock(&p->lock))
        return;
    double t = now();
    if (t - p->shown >= PROGRESS_PERIOD)
        draw(p, fraction, t);
    pthread_mutex_unlock(&p->lock);
}

void cli_progress_done(struct cli_progress *p)
{
    cli_progress_tick_stop(p);
    if (p->on && p->drawn) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
        cli_set_line_open(0);
    }
    p->on = p->drawn = 0;
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->wake);
}

static void *tick(void *arg)
{
    struct cli_progress *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->stop) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_sec += (time_t)1;   /* about every second: the figure is whole seconds */
        if (pthread_cond_timedwait(&p->wake, &p->lock, &ts) == ETIMEDOUT && !p->stop)
            draw(p, -1.0, now());
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

void cli_progress_tick_start(struct cli_progress *p)
{
    if (!p->on || p->ticking)
        return;
    p->stop = 0;
    p->ticking = pthread_create(&p->ticker, NULL, tick, p) == 0;
}

void cli_progress_tick_stop(struct cli_progress *p)
{
    if (!p->ticking)
        return;
    pthread_mutex_lock(&p->lock);
    p->stop = 1;
    pthread_cond_signal(&p->wake);
    pthread_mutex_unlock(&p->lock);
    pthread_join(p->ticker, NULL);
    p->ticking = 0;
}

unsigned cli_default_jobs(void)
{
    long c = sysconf(_SC_NPROCESSORS_ONLN);
    return c < 1 ? 1 : c > CLI_MAX_JOBS ? CLI_MAX_JOBS : (unsigned)c;
}

unsigned cli_opt_jobs(const char *opt, const char *arg)
{
    unsigned j = cli_opt_unsigned(opt, arg);
    if (j < 1 || j > CLI_MAX_JOBS)
        cli_usage_error("%s %s: N must be in 1..%d", opt, arg, CLI_MAX_JOBS);
    return j;
}
