/* What every point-set reader shares (pointio.c, pointio_text.c) and the
 * writer's messages: the list of sets, the range check and the error line.
 * Needs nothing else of pointio, so the readers call it and never the
 * other way round. */
#include "pointio/pointio_impl.h"
#include "common/format_double.h"

#include <stdarg.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>

void ps_seterr(char *err, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
}

void ps_list_free(struct ps_list *list)
{
    for (size_t k = 0; k < list->count; k++)
        free(list->sets[k].x);
    free(list->sets);
    list->sets = NULL;
    list->count = 0;
}

int ps_push_set(struct ps_list *list, struct ps_set s)
{
    struct ps_set *p = realloc(list->sets, (list->count + 1) * sizeof *p);
    if (!p) {
        free(s.x);
        return -1;
    }
    p[list->count++] = s;
    list->sets = p;
    return 0;
}

/* The coordinates past range_coords (the values recon --values carries). */
static int past_range(const struct ps_read_opts *opts, size_t coord)
{
    return opts->range_coords && coord >= opts->range_coords;
}

int ps_in_range(const struct ps_read_opts *opts, size_t coord, double v)
{
    if (opts && opts->rest_max > 0 && past_range(opts, coord))
        return fabs(v) <= opts->rest_max;
    if (!opts || !opts->check_range || past_range(opts, coord))
        return 1;
    return v >= opts->lo && (opts->hi_open ? v < opts->hi : v <= opts->hi);
}

const char *ps_range_text(const struct ps_read_opts *opts, size_t coord, char *buf, size_t len)
{
    char lo[32], hi[32];
    if (opts->rest_max > 0 && past_range(opts, coord)) {
        ps_format_double(opts->rest_max, hi);
        snprintf(buf, len, "[-%s, %s]", hi, hi);
        return buf;
    }
    ps_format_double(opts->lo, lo);
    ps_format_double(opts->hi, hi);
    snprintf(buf, len, "[%s, %s%c", lo, hi, opts->hi_open ? ')' : ']');
    return buf;
}
