#!/bin/sh
# The jittered BCC lattice in 3-D beside jitter, random, kronecker and
# Owen-scrambled Sobol': integration RMSE and L2 discrepancies (make bench;
# FULL=1: 128 seeds and N to 10^4).  Writes bench/results/bcc.md.
set -e
BENCHBIN=$2
mkdir -p bench/out bench/results
args=""
[ "${FULL:-0}" = 1 ] && args="--full"
md=bench/results/bcc.md
{
    echo "## Jittered BCC lattice in 3-D: integration error and discrepancy"
    echo
    echo "Command: \`make bench ONLY=bcc${FULL:+ FULL=$FULL}\` (bench/bench_bcc.sh: \`bench_bcc $args --tsv bench/out/bcc.tsv\`), $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m)."
    echo
    "$BENCHBIN/bench_bcc" $args --tsv bench/out/bcc.tsv
    echo
} > "$md.tmp"
mv "$md.tmp" "$md"
cat "$md"
