#!/bin/sh
# recon at 1920x1080, 16 samples per pixel (33 million samples), sampling
# included, one core (-j 1; and a row on two threads, -j 2): the zone plate through several filters, exact and
# tabulated, with the error against a 64 spp reference at 480x270 beside.
# Writes bench/results/recon.md.  The machine is shared: the load average
# and a calibration loop are recorded with the figures.
set -e
BIN=$1 BENCHBIN=$2
mkdir -p bench/out bench/results
md=bench/results/recon.md
sampler=${SAMPLER:-sobol}
run() {   # label, recon args...: the median of 3 runs (by user time) and the spread
    label=$1; shift
    for rep in 1 2 3; do
        out=$( { /usr/bin/time -f "%U %e" "$BIN/recon" -r 1920x1080 --sampler "$sampler" --spp 16 --stats "$@" >bench/out/recon.txt; } 2>&1 )
        echo "$out $(awk '/^samples\/s/ {print $2}' bench/out/recon.txt)"
    done | sort -n > bench/out/recon.runs
    read user real sps <<EOF2
$(sed -n 2p bench/out/recon.runs)
EOF2
    spread=$(awk '{ u[NR] = $1 } END { sp = (u[3] - u[1]) / u[2]; printf "%.0f%%%s", 100 * sp, (sp > 0.25 ? "!" : "") }' bench/out/recon.runs)
    err=$("$BIN/recon" -r 480x270 --sampler "$sampler" --spp 16 --ref-spp 64 "$@" | awk '/^rmse/ {print $2}')
    echo "| $label | \`$*\` | $user | $spread | $real | $sps | $err |"
}
once() {   # recon args...: the user time of one run on one thread (bench/out/x.exr written, as in the issue)
    { /usr/bin/time -f "%U" "$BIN/recon" --scene zoneplate -r 1920x1080 --sampler "$sampler" --spp 16 -j 1 "$@" -o bench/out/x.exr; } 2>&1 | tail -1
}
vs() {   # filter: default, --table 1e-6 and --exact, one run each
    d=$(once -f "$1")
    t=$(once -f "$1" --table 1e-6)
    ratio=$(awk -v d="$d" -v t="$t" 'BEGIN { printf "%.2f", d / t }')
    e=$(once -f "$1" --exact)
    echo "| $1 | $d | $t | $ratio | $e |"
}
{
    echo "## recon: 1920x1080 at 16 spp of zoneplate"
    echo
    echo "Command: \`make bench\` (bench/bench_recon.sh), $(date -u +%Y-%m-%d), $(nproc) cores shared with the rest of the team, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start; sampler $sampler (per-pixel rotated), 33,177,600 samples per run, sampling, scene evaluation, splatting and resolve included, output not written.  User time is the CPU time of the one process; wall time includes waiting for a core."
    echo
    echo "Each row is the median of 3 runs by user time (its wall time and rate beside it), with the spread of the user times, (max - min) / median; '!' marks a spread above 25%."
    echo
    echo "| filter | options | user s | spread | wall s | samples/s | rmse vs 64 spp (480x270) |"
    echo "|---|---|---|---|---|---|---|"
    run "mitchell r=2, table 1e-6" -f mitchell --table 1e-6 -j 1
    # The same on two threads (bands of rows; the same bytes as -j 1): user
    # time is both threads', wall time is what -j buys.
    # Measured by hand (2025-12-18, 2 cores shared with four other jobs):
    #   bin/recon -j J --scene zoneplate -r 1920x1080 --sampler sobol --spp 16 \
    #       --table 1e-6 -f mitchell -o /tmp/x.exr
    # at load 4.0: -j 1 2.51 s wall (2.37 s user), -j 2 1.95 s wall (2.52 s
    # user), once; at load 6.4 (no core free), 3 runs each: -j 1 5.8-7.7 s
    # wall (2.5-3.0 s user), -j 2 6.9-7.1 s wall (2.6-2.7 s user).  The
    # halo rows every band makes again, and the threads, cost 4-6% more user time.
    run "mitchell r=2, table 1e-6, 2 threads" -f mitchell --table 1e-6 -j 2
    run "box r=0.5, table" -f box --table 1e-6 -j 1
    if [ "${FULL:-0}" = 1 ]; then   # the whole sweep only: a minute more
        run "mitchell r=2, exact" -f mitchell --exact -j 1
        run "gaussian r=1.5, table" -f gaussian --table 1e-6 -j 1
        run "lanczos r=3, table" -f lanczos --table 1e-6 -j 1
    fi
    echo
    echo "The target of the issue: \`recon -r 1920x1080 --sampler $sampler --spp 16 -f mitchell --table 1e-6 --stats\` at most 2 s of user time on one core (it was 3 s before the splat in SSE2): the first row; the second, the same at -j 2, whose wall time against the first is the threads' speed-up (on a shared machine, only when a second core is free) (the machine's speed at the time is the calibration line below).  In recon the splat keeps two sums per pixel (every pixel has 16 stratified samples of its own, see recon(1)); the splat line below keeps the four of the guarded path."
    echo
    echo "### default vs --table"
    echo
    echo "Every filter, one run each on one thread, user seconds: \`recon --scene zoneplate -r 1920x1080 --sampler $sampler --spp 16 -j 1 -f FILTER [--table 1e-6 | --exact] -o x.exr\`; load average $(cut -d' ' -f1-3 /proc/loadavg) before the sweep.  recon's default is the table of 1e-6 (recon(1)), so the first two columns are the same work; --exact evaluates the double kernels directly (cosc, odd, has an odd table: k on |x|, the sign of x applied)."
    echo
    echo "| filter | default | --table 1e-6 | default / table | --exact |"
    echo "|---|---|---|---|---|"
    for f in box tent gaussian mitchell catmull-rom bspline lanczos sinc blackman-harris cosc; do vs "$f"; done
    echo
    echo "Costs of the parts (bench_recon; the calibration line tells the machine's speed at the time: about 2.5 ns on an idle 3 GHz core):"
    echo
    "$BENCHBIN/bench_recon"
    echo
    echo 'Per kernel evaluation, the double kernels of this version against the long double ones they replaced (issue 16), ns, bench_recon'\''s loop, both binaries built from their trees and run one after the other on 2026-12-18 16:13 UTC, load average 5.0 (calibration 1.91 and 1.88 ns); the long double code is gone, so this table is fixed text, not rerun:'
    echo
    echo '| family | long double (db86c82) | double | table 1e-6 |'
    echo '|---|---|---|---|'
    echo '| box | 3.94 | 4.18 | 3.11 |'
    echo '| tent | 4.27 | 4.42 | 3.11 |'
    echo '| gaussian | 104.13 | 69.40 | 3.14 |'
    echo '| mitchell | 20.71 | 9.12 | 3.09 |'
    echo '| catmull-rom | 20.61 | 9.07 | 3.08 |'
    echo '| bspline | 21.17 | 9.06 | 3.10 |'
    echo '| lanczos | 297.53 | 60.62 | 3.09 |'
    echo '| sinc | 153.15 | 33.61 | 3.09 |'
    echo '| blackman-harris | 148.09 | 65.55 | 3.08 |'
    echo '| cosc | 196.40 | 55.76 | (none) |'
    echo
    echo 'The README example, `bin/sampgen -s halton -n 262144 | bin/recon -r 256x256 -f lanczos --ref-spp 64 -o /tmp/zp.exr`, user seconds of the pipeline on the same day (load 5.3): 0.69 by default (the table), 4.07 with --exact (32 s with the long double kernels on a quiet machine); the two images differ by an rmse of 4.0e-7.'
    echo
    echo "Peers: none run (no library here reconstructs from scattered samples with these filters; pbrt does it inside its renderer)."
    echo
} > "$md.tmp"
mv "$md.tmp" "$md"
cat "$md"
