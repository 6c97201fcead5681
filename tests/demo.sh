#!/bin/sh
# make demo: the main pipeline on built-in defaults, with output a person reads.
# Each step is a file tests/demo.d/NN-topic.sh, run in order with the tools on
# PATH and $OUT the output directory.
set -e
BIN=$1
OUT=${OUT:-demo-out}
mkdir -p "$OUT"
PATH="$BIN:$PATH"
export PATH OUT
for step in tests/demo.d/*.sh; do
    sh -e "$step"
done
echo "== demo done: files in $OUT/"
