/* Shared by the point-set readers (pointio.c, pointio_text.c): building the
 * list, range checks and messages (pointio_set.c), and the text reader
 * (pointio_text.c).  Calls run one way: pointio.c -> pointio_text.c ->
 * pointio_set.c. */
#ifndef POINTIO_IMPL_H
#define POINTIO_IMPL_H

#include "pointio/pointio.h"

#include <stdarg.h>

/* UTK's binary point-set header (.bin): magic, type, counts. */
#define PS_BIN_MAGIC 0x214B5455u   /* "UTK!" little-endian */
#define PS_BIN_HEADER 20
enum { PS_BIN_I32, PS_BIN_I64, PS_BIN_U32, PS_BIN_U64, PS_BIN_F32, PS_BIN_F64 };

void ps_seterr(char *err, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Appends a set (taking x); -1 when out of memory (x freed). */
int ps_push_set(struct ps_list *list, struct ps_set s);
/* 1 when v passes opts' range check (always when opts asks none). */
int ps_in_range(const struct ps_read_opts *opts, size_t coord, double v);
/* "[0, 1)" for messages. */
const char *ps_range_text(const struct ps_read_opts *opts, size_t coord, char *buf, size_t len);
/* The text reader. */
int ps_read_text(FILE *fp, const char *name, const struct ps_read_opts *opts,
                 struct ps_list *list, char *err, size_t errlen);

#endif
