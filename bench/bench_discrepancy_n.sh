#!/bin/sh
# Discrepancy against N for every sampler in 2-D (make bench; FULL=1 to 2^18).
# Writes bench/results/discrepancy-n.md and, with gnuplot, bench/plots/discrepancy-n.png.
set -e
BENCHBIN=$2
mkdir -p bench/out bench/results bench/plots
args=""
[ "${FULL:-0}" = 1 ] && args="--full"
tsv=bench/out/discrepancy-n.tsv md=bench/results/discrepancy-n.md
{
    echo "## Discrepancy against N"
    echo
    echo "Command: \`make bench${FULL:+ FULL=$FULL}\` (bench/bench_discrepancy_n.sh: \`bench_discrepancy_n $args\`), $(date -u +%Y-%m-%d)."
    echo
    "$BENCHBIN/bench_discrepancy_n" $args --tsv "$tsv"
    echo
} > "$md.tmp"
mv "$md.tmp" "$md"
cat "$md"
command -v gnuplot >/dev/null 2>&1 || { echo "bench: gnuplot not installed: no plots"; exit 0; }
plots=""
for s in random jitter cmj halton-none sobol-owen pmj02 bridson bestcandidate; do
    name=${s%%-*}; sc=${s#*-}; [ "$sc" = "$s" ] && sc=none
    f=bench/out/discrepancy-n-$s.dat
    awk -F'\t' -v n=$name -v sc=$sc '$1 == n && $2 == sc { print $3, $5, $6 }' "$tsv" > "$f"
    [ -s "$f" ] && plots="$plots${plots:+, }'$f' using 1:2 with linespoints title '$name $sc'"
done
gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output 'bench/plots/discrepancy-n.png'
set logscale xy
set key outside right
set xlabel 'N'
set ylabel 'L2-star discrepancy (RMS over randomizations)'
set title 'L2-star discrepancy against N, 2-D'
plot $plots
GP
echo "plot: bench/plots/discrepancy-n.png"
