#!/bin/sh
# bench_strat.sh BIN BENCHBIN: the stratified and blue-noise samplers of
# smp_stratified(3), timed on one core, with scipy's qmc.PoissonDisk side by
# side.  The machine is shared: wall times are noisy, CPU times less so.
# Radii: our r is the seed's (points at least 2r apart); scipy's `radius` is
# the minimum distance between points, i.e. 2r.  scipy radius 0.005 = our
# -r 0.0025, both filling the unit square (quick sweep: 0.01 and 0.005).
BIN=$1 BENCHBIN=$2
B=$BENCHBIN/bench_strat
LIMIT=${BENCH_LIMIT:-120}
row() { printf '%-34s %10s %10s %10s %12s %8s\n' "$@"; }
# label, then bench_strat arguments: the median of 3 runs by CPU time and
# the spread of the CPU times, (max - min) / median, '!' above 25%; one run
# (1-run) where the first takes 2 s or more.
run() {
    label=$1; shift
    first=$(timeout "$LIMIT" "$B" "$@" 2>/dev/null) || { row "$label" "-" "timeout" "-" "-" "-"; return; }
    runs=$first
    if awk -v c="$(echo "$first" | cut -d' ' -f5)" 'BEGIN { exit !(c < 2) }'; then
        runs=$(printf '%s\n%s\n%s\n' "$first" "$("$B" "$@")" "$("$B" "$@")")
    fi
    set -- $(echo "$runs" | sort -g -k5 | awk '{ l[NR] = $0; c[NR] = $5 }
        END { m = int((NR + 1) / 2); sp = c[m] > 0 ? (c[NR] - c[1]) / c[m] : 0
              print l[m], (NR > 1 ? sprintf("%.0f%%%s", 100 * sp, (sp > 0.25 ? "!" : "")) : "1-run") }')
    row "$label" "$3" "$4" "$5" "$6" "$7"
}
row "case" "points" "wall s" "cpu s" "points/s" "spread"
run "cmj 5x10^7, 2-D"                  cmj 50000000
run "jitter 10^7, 2-D"                 jitter 10000000
run "nrooks 10^7, 2-D"                 nrooks 10000000
run "random 10^7, 2-D"                 random 10000000
run "pmj02 10^6, 2-D"                  pmj02 1000000
run "hexjitter 10^7"                   hexjitter 10000000
run "bridson N=10^6 (r from N)"        bridson 1000000
run "poisson N=10^6 (r from N)"        poisson 1000000
run "bridson fill, r=0.0025"           bridson 60000000 0.0025
run "bridson fill, r=0.0025, torus"    bridson 60000000 0.0025 1
run "poisson fill, r=0.0025"           poisson 60000000 0.0025
run "bestcandidate N=10^3"             bestcandidate 1000
run "bestcandidate N=3x10^3"           bestcandidate 3000
run "bestcandidate N=10^4"             bestcandidate 10000
run "bestcandidate N=3x10^4"           bestcandidate 30000
run "bestcandidate N=10^5"             bestcandidate 100000
# Mitchell's algorithm as usually written (a grid for the nearest point):
# the same distribution, k N^2 / 2 nearest-point queries.
run "literal Mitchell N=10^3 (grid)"   mitchell-literal 1000
if [ "${FULL:-0}" = 1 ]; then   # tens of seconds: only in the whole sweep
    run "literal Mitchell N=3x10^3 (grid)" mitchell-literal 3000
    run "bestcandidate N=10^6"             bestcandidate 1000000
fi
# scipy's fill at radius 0.005 takes about 36 s here: the whole sweep only;
# the quick one compares at radius 0.01 (a quarter of the points), beside
# our fill at the same radius.
if [ "${FULL:-0}" = 1 ]; then SR=0.005; else SR=0.01; run "bridson fill, r=0.005" bridson 60000000 0.005; fi
if python3 -c 'import scipy.stats.qmc' 2>/dev/null; then
    SR=$SR timeout "$LIMIT" python3 - <<'PY' || row "scipy PoissonDisk radius=$SR" "-" "timeout" "-" "-"
import os, time
from scipy.stats import qmc
r = float(os.environ["SR"])
t = time.time(); c = time.process_time()
pts = qmc.PoissonDisk(d=2, radius=r, seed=1).fill_space()
w, u = time.time() - t, time.process_time() - c
print('%-34s %10d %10.4f %10.4f %12.4g %8s' % ('scipy PoissonDisk radius=%g' % r, len(pts), w, u, len(pts) / u, '1-run'))
PY
else
    echo "scipy not importable: peer skipped"
fi
