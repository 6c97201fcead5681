#!/bin/sh
# make bench: every bench/bench_*.sh in turn (never run by make test).
# Each takes the tools' directory and the bench programs' directory, prints
# its tables, and records them in BENCHMARKS.md by hand or by its own means.
set -e
BIN=$1 BENCHBIN=$2
mkdir -p bench/out
for b in bench/bench_*.sh; do
    [ -f "$b" ] || continue
    echo "== $b"
    sh "$b" "$BIN" "$BENCHBIN"
done
