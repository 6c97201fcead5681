/* Shortest-double formatting, for every tool that prints numbers. */
#ifndef FORMAT_DOUBLE_H
#define FORMAT_DOUBLE_H

/* The shortest decimal that reads back to the same double, NUL-terminated in
 * buf (at least 32 bytes); returns its length. */
int ps_format_double(double v, char *buf);

#endif
