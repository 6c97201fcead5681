#!/bin/sh
# ps_format_double vs printf, and the point-set text/.f64 writer and text
# reader throughput.  Usage: bench_format.sh BIN_DIR BENCH_BIN_DIR [N]
# (BIN_DIR unused: the benchmark links the tools' common code directly).
set -e
BENCHBIN=$2
N=${3:-$([ "${FULL:-0}" = 1 ] && echo 2000000 || echo 300000)}   # make bench: 3e5; FULL=1: 2e6
TMPD=${TMPDIR:-/tmp}
echo "bench_format: $N numbers per kind; best of 3 runs; shared machine: timings are noisy"
"$BENCHBIN/bench_format" "$N" "$TMPD"

# Peers: numpy's text writer and readers on the same 1M x 2 uniform points.
P=$((N / 2))
if python3 -c 'import numpy' 2>/dev/null; then
    python3 - "$P" "$TMPD" <<'PY'
import sys, time, numpy as np
n, d = int(sys.argv[1]), sys.argv[2]
x = np.random.default_rng(1).random((n, 2))
f = d + "/bench_format_np.txt"
t = time.perf_counter(); np.savetxt(f, x, fmt="%.17g"); tw = time.perf_counter() - t
t = time.perf_counter(); y = np.loadtxt(f); tl = time.perf_counter() - t
t = time.perf_counter(); z = np.fromfile(f, sep=" "); tf = time.perf_counter() - t
t = time.perf_counter(); x.tofile(d + "/bench_format_np.f64"); tb = time.perf_counter() - t
print("\nnumpy %s, %d points x 2:" % (np.__version__, n))
print("  savetxt %%.17g  %8.1f ns/number" % (tw * 1e9 / (2 * n)))
print("  loadtxt        %8.1f ns/number" % (tl * 1e9 / (2 * n)))
print("  fromfile sep   %8.1f ns/number" % (tf * 1e9 / (2 * n)))
print("  tofile (.f64)  %8.1f ns/number" % (tb * 1e9 / (2 * n)))
import os; os.remove(f); os.remove(d + "/bench_format_np.f64")
PY
else
    echo "numpy not importable: peer rows skipped"
fi
