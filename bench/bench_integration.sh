#!/bin/sh
# Integration error against N and against time (make bench; FULL=1 for the
# whole sweep).  Writes bench/results/integration.md and, with gnuplot,
# bench/plots/integration-*.png.
set -e
BENCHBIN=$2
mkdir -p bench/out bench/results bench/plots
args=""
[ "${FULL:-0}" = 1 ] && args="--full"
tsv=bench/out/integration.tsv
md=bench/results/integration.md
{
    echo "## Integration error against N and time"
    echo
    echo "Command: \`make bench${FULL:+ FULL=$FULL}\` (bench/bench_integration.sh: \`bench_integration $args --tsv $tsv\`), $(date -u +%Y-%m-%d), $(nproc) cores, $(uname -m)."
    echo
    "$BENCHBIN/bench_integration" $args --tsv "$tsv"
    echo
} > "$md.tmp"
mv "$md.tmp" "$md"
cat "$md"
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "bench: gnuplot not installed: no plots (apt-get install gnuplot-nox)"
    exit 0
fi
# One data file per (d, integrand, sampler+scramble) series.
series=bench/out/series
rm -rf "$series"; mkdir -p "$series"
awk -F'\t' -v dir="$series" 'NR > 1 {
    f = dir "/" $1 "_" $4 "_" $2 "-" $3 ".dat"; print $5, $8, $7 > f }' "$tsv"
for d in 2 4 8; do
  for f in gaussian disk; do
    # The plots show one line for each family (every series is in the TSV and the table).
    files=""
    for s in random-none jitter-none nrooks-none cmj-none halton-xor hammersley-xor \
             sobol-none sobol-owen sobol-fastowen pmj02-none bridson-none bestcandidate-none; do
        [ -f "$series/${d}_${f}_$s.dat" ] && files="$files $series/${d}_${f}_$s.dat"
    done
    [ -n "$files" ] || continue
    for axis in N time; do
      out=bench/plots/integration-d$d-$f-$axis.png
      if [ $axis = N ]; then col=1; xl="N (points)"; else col=3; xl="seconds per point set"; fi
      plots=""
      for s in $files; do
        t=$(basename "$s" .dat | sed "s/^${d}_${f}_//")
        plots="$plots${plots:+, }'$s' using $col:2 with linespoints title '$t'"
      done
      gnuplot <<GP
set terminal pngcairo size 1000,650 noenhanced
set output '$out'
set logscale xy
set format x '%g'
set format y '%g'
set key outside right
set xlabel '$xl'
set ylabel 'RMSE'
set title 'integrand $f, d = $d: RMSE against $axis'
plot $plots
GP
    done
  done
done
echo "plots: bench/plots/integration-*.png"
