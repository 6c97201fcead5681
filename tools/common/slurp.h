/* Whole files into memory, for the formats that are parsed from a buffer
 * (.exr, .bin, .f64): one allocation when the size is known, growth otherwise. */
#ifndef SLURP_H
#define SLURP_H

#include <stddef.h>
#include <stdio.h>

/* Reads all of fp into *data (malloc'd; the caller frees) and its length into
 * *len.  name is for messages.  0, or -1 with one line in err. */
int io_slurp(FILE *fp, const char *name, unsigned char **data, size_t *len,
             char *err, size_t errlen);

/* Opens path for reading ("-": standard input), slurps it and closes it. */
int io_slurp_path(const char *path, unsigned char **data, size_t *len,
                  char *err, size_t errlen);

#endif
