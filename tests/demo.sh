#!/bin/sh
# make demo: the main pipeline on built-in defaults, with output a person reads.
set -e
BIN=$1
OUT=demo-out
mkdir -p "$OUT"
PATH="$BIN:$PATH"
echo "== sampgen: the first 8 points of the 2-D sequence (default sampler)"
sampgen -n 8
sampgen -n 4096 -o "$OUT/points.txt"
echo "== wrote $OUT/points.txt ($(wc -l < "$OUT/points.txt") points)"
