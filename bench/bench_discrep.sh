#!/bin/sh
# discrep against scipy: every measure, N = 2^10..2^20, d = 2, 4, 8.
# Usage: bench_discrep.sh BIN BENCHBIN [quick]; prints a markdown table.
BIN=$1 BENCHBIN=$2
if ! command -v python3 >/dev/null 2>&1 || ! python3 -c 'import numpy' 2>/dev/null; then
    echo "bench_discrep: python3 with numpy not found: skipped"
    exit 0
fi
# make bench: the quick sweep (N to 2^14); FULL=1: N to 2^20.
quick=${3:-$([ "${FULL:-0}" = 1 ] || echo quick)}
python3 bench/discrep_bench.py "$BIN" "$BENCHBIN" $quick
