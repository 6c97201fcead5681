#!/bin/sh
# Draw cost per sample dimension, ours and OpenQMC's side by side in one run
# (issue #17).  The peer is the Rust port openqmc-rs (crates.io; the same
# values as OpenQMC's C++ headers), built here with cargo in
# bench/openqmc_peer: a benchmark peer only, never a dependency of the
# library, its tools or make test.  Not a test.
#   sh bench/bench_pixel_draw.sh BIN_DIR BENCH_BIN_DIR
# Writes bench/results/pixel-draw.md.  SPP and DIMS (default 16, 256) set the
# loop: a 16 x 16 tile, SPP samples a pixel, DIMS dimensions a sample
# (OpenQMC: DIMS / 4 domains of draw_sample::<4>()).
set -e
BENCHBIN=${2:-build/rel/bench}
SPP=${SPP:-16} DIMS=${DIMS:-256}
B=$BENCHBIN/bench_pixel_draw
[ -x "$B" ] || { echo "bench_pixel_draw.sh: $B not built (make bench-bin)" >&2; exit 1; }
mkdir -p bench/results bench/out
md=bench/results/pixel-draw.md

# The peer: cargo build --release (offline once the crate is in cargo's
# cache); target-cpu=native as OpenQMC's AVX2 build.
peer=bench/openqmc_peer/target/release/openqmc_peer
peer_ok=0
if command -v cargo >/dev/null 2>&1 &&
   (cd bench/openqmc_peer && RUSTFLAGS="-C target-cpu=native" cargo build --release -q) \
       > bench/out/openqmc_peer_build.log 2>&1; then
    peer_ok=1
fi

ours=$("$B" "$SPP" "$DIMS")
{
    echo "## pixel-draw: draw cost per sample dimension, ours and OpenQMC's"
    echo
    echo "Command: \`make bench ONLY=pixel_draw\` (bench/bench_pixel_draw.sh: \`bench_pixel_draw $SPP $DIMS\` and"
    echo "\`bench/openqmc_peer/target/release/openqmc_peer S $SPP $DIMS 7\` for S = sobol, pmj, lattice, sobolbn, pmjbn, latticebn), $(date -u '+%Y-%m-%d %H:%M UTC'),"
    echo "commit $(git rev-parse --short HEAD 2>/dev/null || echo '?'), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the start."
    echo "A 16 x 16 tile, $SPP samples a pixel, $DIMS dimensions a sample, every value summed (so none is"
    echo "optimised away); ns per dimension, both the median of 7 runs in process CPU time (spread)."
    echo "Ours through smp_sampler_value: one global sequence, index = pixel * SPP + sample (lattice: 128"
    echo "dimensions, taken mod 128). Pixel back-ends through smp_pixel_sample(s, x, y, sample, dim) (the"
    echo "lattice ones take 128 dimensions: drawn mod 128). OpenQMC (openqmc-rs 0.2.4, target-cpu=native): for each sample,"
    echo "DIMS / 4 domains new_domain(k).draw_sample::<4>()."
    echo
    echo "| draw | ns/dim | spread |"
    echo "|---|---|---|"
    echo "$ours" | awk -F'\t' 'NR > 1 { printf "| ours: %s | %s | %s |\n", $1, $2, $3 }'
    if [ $peer_ok = 1 ]; then
        for s in sobol pmj lattice sobolbn pmjbn latticebn; do
            "$peer" $s "$SPP" "$DIMS" 7 | awk '{ printf "| OpenQMC %s | %s | %s |\n", $1, $2, $3 }'
        done
    else
        echo "| OpenQMC | not built (cargo or crates.io unavailable: bench/out/openqmc_peer_build.log) | |"
    fi
    echo
} > "$md.tmp"
# Ratios ours / OpenQMC for the matching pairs.
if [ $peer_ok = 1 ]; then
    awk -F'|' '
        function num(x) { gsub(/ /, "", x); return x }
        $2 ~ /^ ours: / { n = $2; sub(/^ ours: /, "", n); sub(/ +$/, "", n); ours[n] = num($3) }
        $2 ~ /^ OpenQMC / { n = $2; sub(/^ OpenQMC /, "", n); sub(/ +$/, "", n); peer[n] = num($3) }
        END {
            print "Ratios, ours / OpenQMC (ns a dimension; above 1: ours is slower):"; print ""
            print "| ours | OpenQMC | ratio |"; print "|---|---|---|"
            r("value sobol owen", "sobol"); r("value sobol fastowen", "sobol")
            r("value pmj02", "pmj"); r("value lattice shift", "lattice")
            r("pixel sobol", "sobol"); r("pixel paddedsobol", "sobol"); r("pixel sobolbn", "sobolbn")
            r("pixel pmj02", "pmj"); r("pixel pmj02bn", "pmjbn")
            r("pixel lattice", "lattice"); r("pixel latticebn", "latticebn")
            r("pixel lattice (128 dims, mod 128)", "lattice"); r("pixel latticebn (128 dims, mod 128)", "latticebn")
        }
        function r(a, b) { if (ours[a] + 0 > 0 && peer[b] + 0 > 0) printf "| %s | %s | %.1fx |\n", a, b, ours[a] / peer[b] }
    ' "$md.tmp" > "$md.tmp2"
    cat "$md.tmp2" >> "$md.tmp"; echo >> "$md.tmp"; rm -f "$md.tmp2"
fi
mv "$md.tmp" "$md"
cat "$md"
