#!/bin/sh
# ps_format_double vs printf, and the point-set text/.f64 writer and text
# reader throughput.  Usage: bench_format.sh BIN_DIR BENCH_BIN_DIR [N]
# (BIN_DIR unused: the benchmark links the tools' common code directly).
set -e
BENCHBIN=$2
N=${3:-2000000}
TMPD=${TMPDIR:-/tmp}
echo "bench_format: $N numbers per kind; best of 3 runs; shared machine: timings are noisy"
"$BENCHBIN/bench_format" "$N" "$TMPD"
