#!/bin/sh
# Determinism (issue #8): the tools write the same bytes on every run, for
# every thread count, and from an -O0 build as from the -O2 one.
# usage: determinism.sh BIN BIN_O0
#   BIN, BIN_O0: directories holding sampgen, discrep, spectrum and recon.
# A fixed list of commands (every sampler; every randomization of sobol,
# halton and zerotwo with seeds 0 and 2^64 - 1, near index 2^52; every
# discrep measure; a spectrum; reconstructions: sampled, adaptive, filter
# importance sampled, from points, with values, and a reference; every pixel
# sampler through sampgen --pixel and recon --sampler) is run with BIN at -j 1,
# again at -j 1, at -j 4, and with BIN_O0 at -j 3; every output file must be
# the same bytes.  Prints one line; exit status 1 on a difference.
set -u
bin=$1 bin0=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/smpdet.XXXXXX") || exit 1
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT

# run BIN THREADS OUTDIR: every command, each output in its own file.
run() {
    b=$1 j=$2 o=$3
    mkdir -p "$o" || return 1
    "$b/sampgen" --list >"$o/list" || return 1
    # name (before any |alias), max-d, randomizations
    tail -n +2 "$o/list" | awk '{ split($1, n, "|"); print n[1], $3, $6 }' >"$o/names"
    while read -r s maxd scr; do
        d=$maxd
        [ "$d" -gt 3 ] && d=3
        "$b/sampgen" -s "$s" -n 300 -d "$d" --seed 7 -j "$j" >"$o/$s.txt" 2>&1
        case $s in sobol|halton|zerotwo|kronecker) ;; *) continue ;; esac
        for r in $(echo "$scr" | tr , ' '); do
            for seed in 0 18446744073709551615; do
                "$b/sampgen" -s "$s" -n 257 -d 5 --scramble "$r" --seed "$seed" -j "$j" \
                    >"$o/$s-$r-$seed.txt" 2>&1
                [ "$s" = zerotwo ] && continue
                "$b/sampgen" -s "$s" -n 100 -d 4 --scramble "$r" --seed "$seed" \
                    --start 4503599627370496 -j "$j" -o "$o/$s-$r-$seed-far.f64" 2>"$o/$s-$r-$seed-far.err"
            done
        done
    done <"$o/names"
    # the warps (sin/cos in turns, the arctangent of their inverses' users)
    # and the spherical cap discrepancy of a warped set
    for w in disk triangle sphere hemisphere cosine; do
        "$b/sampgen" -s sobol -n 300 --scramble owen --warp "$w" -j "$j" >"$o/warp-$w.txt" 2>&1
    done
    "$b/discrep" -m capstar "$o/warp-sphere.txt" >"$o/capstar.txt" 2>&1
    # lattice's randomizations (the shift, the baker's transform) and
    # kronecker's own generators (--alpha), far indices included
    for r in shift baker; do
        "$b/sampgen" -s lattice -n 257 -d 5 --scramble "$r" --seed 18446744073709551615 -j "$j" \
            >"$o/lattice-$r.txt" 2>&1
        "$b/sampgen" -s lattice -n 100 -d 4 --scramble "$r" --seed 3 --start 4294967000 -j "$j" \
            -o "$o/lattice-$r-far.f64" 2>"$o/lattice-$r-far.err"
    done
    "$b/sampgen" -s kronecker -n 300 -d 3 --alpha 0.41421356237309503,0.7548776662466927,0.5698402909980532 \
        --seed 3 -j "$j" >"$o/kronecker-alpha.txt" 2>&1
    "$b/sampgen" -s kronecker -n 100 -d 2 --alpha 0.1234567890123,0.987654321 --scramble shift --seed 9 \
        --start 4503599627370496 -j "$j" -o "$o/kronecker-alpha-far.f64" 2>"$o/kronecker-alpha-far.err"
    "$b/sampgen" -s sobol -n 256 -d 2 --scramble owen --seed 5 -o "$o/set2.txt" &&
    "$b/discrep" -m all -j "$j" "$o/set2.txt" >"$o/discrep.txt" 2>&1
    "$b/discrep" -m star,l2star,cd,wd,md,sd,gl2,ul2,diaphony,mindist,meandist -j "$j" \
        "$o/halton.txt" >"$o/discrep-3d.txt" 2>&1
    "$b/discrep" -m l2star,cd,wd,md,sd,gl2,ul2,diaphony,mindist,meandist -j "$j" \
        "$o/sobol-owen-0.txt" >"$o/discrep-5d.txt" 2>&1
    "$b/discrep" -m l2star,cd,wd,md,sd,gl2,ul2,diaphony --squared -j "$j" "$o/random.txt" \
        >"$o/discrep-squared.txt" 2>&1
    "$b/spectrum" -r 24 -j "$j" "$o/pmj02.txt" >"$o/spectrum.txt" 2>&1
    "$b/recon" -r 48x32 --sampler sobol --spp 4 -f lanczos -q -j "$j" -o "$o/recon.exr" >/dev/null 2>&1
    "$b/recon" -r 48x32 -f gaussian -q -j "$j" -o "$o/recon-points.exr" "$o/bestcandidate.txt" >/dev/null 2>&1
    # Tall enough for several bands of rows at -j 3 and 4 (recon's threads):
    # the tiled splat, the guarded one, adaptive, filter importance sampling,
    # points with values, and the reference.
    "$b/recon" -r 40x150 --sampler pmj02 --spp 16 -f mitchell --table 1e-6 -q -j "$j" \
        -o "$o/recon-tiles.exr" >/dev/null 2>&1
    "$b/recon" -r 40x150 --sampler sobol --spp 32 --adaptive 0.02 -f lanczos:shape=radial -q -j "$j" \
        -o "$o/recon-adaptive.exr" --ref-spp 4 >"$o/recon-adaptive.txt" 2>&1
    "$b/recon" -r 40x150 --sampler halton --spp 8 --fis -f catmull-rom -q -j "$j" \
        -o "$o/recon-fis.exr" >/dev/null 2>&1
    "$b/recon" -r 30x120 -f gaussian --values -q -j "$j" -o "$o/recon-values.exr" \
        "$o/sobol-owen-0.txt" >/dev/null 2>&1
    # every pixel sampler (sampgen --list-pixel): one pixel's samples from
    # the start and far on, and a reconstruction through it (recon's bands)
    "$b/sampgen" --list-pixel >"$o/list-pixel" || return 1
    for s in $(tail -n +2 "$o/list-pixel" | awk '{ print $1 }'); do
        "$b/sampgen" --pixel 13,6 --image 21x9 -s "$s" -n 16 -d 7 --seed 7 -j "$j" \
            >"$o/pixel-$s.txt" 2>&1
        "$b/sampgen" --pixel 0,8 --image 21x9 -s "$s" -n 8 -d 3 --seed 18446744073709551615 \
            --start 1000 -j "$j" -o "$o/pixel-$s-far.f64" 2>"$o/pixel-$s-far.err"
        "$b/recon" -r 20x70 --sampler "$s" --spp 4 -f mitchell -q -j "$j" \
            -o "$o/recon-pixel-$s.exr" 2>"$o/recon-pixel-$s.err" >/dev/null
    done
    rm -f "$o/list" "$o/names" "$o/list-pixel"
}

run "$bin" 1 "$tmp/a" && run "$bin" 1 "$tmp/b" && run "$bin" 4 "$tmp/c" && run "$bin0" 3 "$tmp/d" || {
    echo "determinism: could not run the commands"; exit 1; }
if [ -n "$(find "$tmp/a" -name '*.err' -size +0)" ] || [ -n "$(find "$tmp/a" -size 0 ! -name '*.err')" ]; then
    echo "determinism: a command failed: $(cat "$tmp"/a/*.err | head -n 1)"; exit 1
fi
files=$(ls "$tmp/a" | wc -l)
for other in b c d; do
    if ! diff -r "$tmp/a" "$tmp/$other" >"$tmp/diff" 2>&1; then
        case $other in b) what="a second run" ;; c) what="-j 4" ;; *) what="the -O0 build at -j 3" ;; esac
        echo "determinism: $what differs from the first run: $(head -n 1 "$tmp/diff")"
        exit 1
    fi
done
echo "determinism: $files outputs, the same bytes on a second run, at -j 4 and from the -O0 build"
