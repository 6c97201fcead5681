/* Point sets in files: text (UTK-compatible), .f64, .bin (UTK binary), .exr.
 * The format follows the file name's extension; "-" is standard input/output
 * as text.
 *
 * Conventions (details in pointio.c, pointio_text.c, pointio_write.c):
 *  text  one point a line, coordinates separated by spaces or tabs, CRLF
 *        accepted, blank lines ignored, '#' lines before a set are comments
 *        and a '#' line after points ends the set.  Numbers: decimal (strtod
 *        syntax); hex floats, nan and inf are refused.  A file without
 *        points is an error ("no points").  Written: the shortest decimal
 *        that reads back exactly (ps_format_double), "#" between sets.
 *  .f64  raw little-endian doubles, point-major, no header; one set unless
 *        a sidecar says otherwise.  Dimension: "NAME.dD.f64" names it, else
 *        the sidecar "NAME.f64.dims" holding "D" or "D N" (N points per set),
 *        else opts->dims, else an error (a sidecar that exists and cannot be
 *        read is one too).  The writer writes neither: name the file or
 *        write the sidecar (ps_f64_write_sidecar).
 *  .bin  UTK: uint32 magic 0x214B5455 "UTK!", uint8 type (0 int32, 1 int64,
 *        2 uint32, 3 uint64, 4 float32, 5 float64), 3 zero bytes, uint32
 *        sets, points per set, dimensions; values set after set, point-major,
 *        little-endian.  Any type read, float64 written.
 *  .exr  one scanline part, FLOAT channels x0 .. x(D-1), one pixel per point,
 *        one row per set (width = points per set, height = sets); written
 *        uncompressed, each value rounded down to a float (so [0,1) stays
 *        [0,1)); any compression and half channels read. */
#ifndef POINTIO_H
#define POINTIO_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

enum ps_format { PS_TEXT, PS_F64, PS_BIN, PS_EXR };

/* The format a path names: .txt/.dat/.pts/none/"-" text, .f64, .bin, .exr;
 * -1 for an extension that names no point-set format. */
int ps_format_of(const char *path);

/* One set: n points of d coordinates, point-major (x[i*d + j]). */
struct ps_set {
    size_t n;
    unsigned d;
    double *x;
};

/* Every set of one or more files, in input order. */
struct ps_list {
    struct ps_set *sets;
    size_t count;
};

/* What a reader may be told and must check. */
struct ps_read_opts {
    unsigned dims;    /* .f64 only: coordinates per point when neither name nor sidecar says (0: an error) */
    double lo, hi;    /* every coordinate must lie in [lo, hi] ... */
    int hi_open;      /* ... or in [lo, hi) when set */
    int check_range;  /* apply lo/hi at all */
    unsigned range_coords; /* ... to the first range_coords coordinates only (0: all) */
    double rest_max;  /* > 0: the coordinates past range_coords must have |v| <= rest_max */
};

/* Appends the sets of one file ("-" = stdin) to list.  On failure returns -1
 * with one line in err naming the file and, for text, the line at fault
 * ("pts.txt:12: 3 coordinates, expected 2"); list keeps what it had. */
int ps_read(const char *path, const struct ps_read_opts *opts, struct ps_list *list,
            char *err, size_t errlen);
void ps_list_free(struct ps_list *list);

/* A streaming writer: points are written as they come, in constant memory.
 * .bin and .exr need the counts up front (sets x points per set). */
struct ps_writer;
struct ps_writer *ps_writer_open(FILE *fp, enum ps_format fmt, unsigned dims,
                                 uint64_t points_per_set, unsigned sets,
                                 char *err, size_t errlen);
/* n points of the current set; 0 on success, -1 on a write error. */
int ps_writer_points(struct ps_writer *w, const double *x, size_t n);
/* Ends the current set (text: a "#" line between sets). */
int ps_writer_end_set(struct ps_writer *w);
/* Finishes the file (flushes what a format buffers) and frees w; the caller
 * then commits fp.  0 on success, -1 with err on failure. */
int ps_writer_close(struct ps_writer *w, char *err, size_t errlen);

/* D from a name ending ".dD.f64", or 0. */
unsigned ps_f64_dims_from_name(const char *path);

/* Writes the .f64 sidecar PATH.dims ("D" for one set, "D N" for sets of N
 * points) that lets ps_read know a .f64 file's layout; written to a
 * temporary and renamed, so it appears whole.  Call it after committing the
 * .f64 itself.  0, or -1 with one line in err. */
int ps_f64_write_sidecar(const char *path, unsigned dims, uint64_t points_per_set,
                         unsigned sets, char *err, size_t errlen);

#endif
