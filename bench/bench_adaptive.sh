#!/bin/sh
# Adaptive sampling against uniform at the same sample count (issue 15):
# for every filter recon accepts (recon --help), every scene with something to
# gain (zoneplate checker edge disk defocus motion), progressive back-ends,
# `recon --adaptive TOL --spp 64` against uniform renders of the budget it
# spent, RMSE against a reference (the box filter on edge: the exact pixel
# averages; otherwise stratified at REFSPP spp).  recon --stats prints the
# samples; the budget n / (W H) spp is rarely an integer, so the uniform runs
# are at its floor and its ceiling, and adaptive must beat the ceiling (more
# samples than it spent) to win.  Writes bench/results/adaptive.md and
# bench/out/adaptive.tsv.  FULL=1: every progressive back-end of sampgen
# --list-pixel, tolerances 0.01 and 0.003, a 1024 spp reference.
set -e
BIN=$1 BENCHBIN=$2
PATH="$BIN:$PATH"
RES=128x128 KMAX=64
if [ "${FULL:-0}" = 1 ]; then
    SAMPLERS=$(sampgen --list-pixel | awk 'NR > 1 && $2 == "yes" { print $1 }') TOLS="0.01 0.003" REFSPP=1024
else
    SAMPLERS="independent halton sobol paddedsobol sobolbn pmj02" TOLS=0.01 REFSPP=256
fi
# Every filter of recon's usage text ("Filters: a b ...; keys ...", which may
# run over two lines).
FILTERS=$(recon --help 2>&1 | tr '\n' ' ' | sed -n 's/.*Filters: \([^;]*\);.*/\1/p')
[ -n "$FILTERS" ] || { echo "bench_adaptive: no filter list in recon --help"; exit 1; }
SCENES="zoneplate checker edge disk defocus motion"
PIXELS=$(( ${RES%x*} * ${RES#*x} ))
o=bench/out/adaptive tsv=bench/out/adaptive.tsv md=bench/results/adaptive.md
mkdir -p $o bench/results
t0=$(date +%s)
echo "filter	scene	sampler	tol	samples	spp	rmse	floor_spp	floor_rmse	ceil_spp	ceil_rmse" > "$tsv"
val() { awk -v k="$1" '{ v = $NF; $NF = ""; sub(/ +$/, ""); if ($0 == k) print v }'; }
for f in $FILTERS; do
    # recon refuses a filter whose integral is zero (cosc: recon(1)), which
    # cannot normalise a reconstruction: nothing to compare
    if ! recon -q -r 4x4 -f $f --sampler independent --spp 1 -o $o/probe.exr 2>/dev/null; then
        echo "bench_adaptive: recon refuses -f $f (its integral is zero): skipped"
        continue
    fi
    for scene in $SCENES; do
        if [ $f = box ] && [ $scene = edge ]; then
            ref="--ref-spp 1"   # recon: the exact pixel averages, for box on edge
        else
            recon -q --scene $scene -r $RES -f $f --sampler stratified --spp $REFSPP --seed 1001 -o $o/ref.exr
            ref="--ref $o/ref.exr"
        fi
        for s in $SAMPLERS; do
            for tol in $TOLS; do
                # shellcheck disable=SC2086
                recon -q --scene $scene -r $RES -f $f --sampler $s --spp $KMAX --adaptive $tol $ref --stats > $o/a.txt
                n=$(val samples < $o/a.txt) ea=$(val rmse < $o/a.txt)
                u=$(val "uniform spp" < $o/a.txt) eu=$(val "uniform rmse" < $o/a.txt)
                lo=$((n / PIXELS)) hi=$(( (n + PIXELS - 1) / PIXELS ))
                [ $lo -ge 1 ] || lo=1
                # recon ran one of floor and ceiling (the nearest); the other here.
                for k in $lo $hi; do
                    if [ $k = $u ]; then e=$eu; else
                        # shellcheck disable=SC2086
                        e=$(recon -q --scene $scene -r $RES -f $f --sampler $s --spp $k $ref | val rmse)
                    fi
                    [ $k = $lo ] && elo=$e
                    [ $k = $hi ] && ehi=$e
                done
                printf "%s\t%s\t%s\t%s\t%s\t%.3f\t%s\t%s\t%s\t%s\t%s\n" $f $scene $s $tol $n \
                    "$(echo "$n $PIXELS" | awk '{ print $1 / $2 }')" $ea $lo $elo $hi $ehi >> "$tsv"
            done
        done
    done
done
secs=$(( $(date +%s) - t0 ))
{
    echo "## Adaptive sampling against uniform at the same sample count (issue 15)"
    echo
    echo "Command: \`make bench${FULL:+ FULL=$FULL} ONLY=adaptive\` (bench/bench_adaptive.sh), $(date -u +%Y-%m-%d), $(nproc) cores, ${secs} s."
    echo "\`recon --scene S -r $RES -f F --sampler B --spp $KMAX --adaptive TOL --ref REF --stats\` (seed 1), tolerance $TOLS,"
    echo "every filter of \`recon --help\` at its defaults, scenes $SCENES, back-ends $SAMPLERS."
    echo "Reference: the same scene and filter, stratified at $REFSPP spp (seed 1001); box on edge: the"
    echo "exact pixel averages (\`--ref-spp\`).  The adaptive run spends n samples, a budget of b = n / (W H)"
    echo "spp; uniform runs of the same back-end at the floor and the ceiling of b.  Uniform at exactly b"
    echo "would give a share t = b - floor(b) of the pixels the ceiling's count: its MSE is taken as"
    echo "(1 - t) MSE(floor) + t MSE(ceiling) (pixel errors independent, the filter's mixing of"
    echo "neighbours aside).  Each cell: the win ratio **RMSE(uniform at b) / RMSE(adaptive)**, above 1"
    echo "a win; LOSS below 1.  A ratio with \"(ceil x)\" beside it: adaptive wins at b but loses (x < 1)"
    echo "against uniform at the ceiling, more samples than it spent.  The reference's own noise is in"
    echo "both RMSEs alike and pulls every ratio towards 1.  Raw RMSEs: bench/out/adaptive.tsv."
    for tol in $TOLS; do
        echo
        echo "**tolerance $tol**"
        echo
        printf "| filter | scene | budget spp |"; for s in $SAMPLERS; do printf " %s |" $s; done; echo
        printf "|---|---|---|"; for s in $SAMPLERS; do printf -- "---|"; done; echo
        awk -F'\t' -v tol=$tol -v samplers="$SAMPLERS" 'NR > 1 && $4 == tol {
                 key = $1 " | " $2; if (!(key in seen)) { order[++n] = key; seen[key] = 1; lo[key] = 1e9; hi[key] = 0 }
                 t = $6 - $8; eb = sqrt((1 - t) * $9 * $9 + t * $11 * $11)
                 w = $7 > 0 ? eb / $7 : 0; wc = $7 > 0 ? $11 / $7 : 0
                 cell[key, $3] = w < 1 ? sprintf("**%.2f LOSS**", w) : (wc < 1 ? sprintf("%.2f (ceil %.2f)", w, wc) : sprintf("%.2f", w))
                 if ($6 < lo[key]) lo[key] = $6; if ($6 > hi[key]) hi[key] = $6 }
            END { ns = split(samplers, S, " ")
                  for (i = 1; i <= n; i++) { k = order[i]; line = sprintf("| %s | %.1f-%.1f |", k, lo[k], hi[k])
                      for (j = 1; j <= ns; j++) line = line " " cell[k, S[j]] " |"
                      print line } }' "$tsv"
    done
    echo
    awk -F'\t' 'NR > 1 { t = $6 - $8; w = sqrt((1 - t) * $9 * $9 + t * $11 * $11) / $7; wc = $11 / $7
                         if ($1 == "cosc") { if (w < 1) cl = cl sprintf(" %s %s tol %s (%.2f);", $2, $3, $4, w); next }
                         n++; if (w < 1) { l++; lst = lst sprintf(" %s %s %s tol %s (%.3f);", $1, $2, $3, $4, w) }
                         if (wc < 1) lc++
                         if (n == 1 || w < mn) mn = w; if (n == 1 || w > mx) mx = w; lw += log(w) }
        END { printf "Every filter recon takes: %d comparisons, %d losses at the budget (%d against the ceiling);\n", n, l, lc
              printf "win ratio %.2f to %.2f, geometric mean %.2f.%s\n", mn, mx, exp(lw / n), l ? " Losses:" lst : ""
              if (cl != "") printf "cosc ratios below 1 (not meaningful, below):%s\n", cl }' "$tsv"
    echo
    echo "cosc is odd and its integral is zero (smp_filter(3)): it cannot normalise a reconstruction and"
    echo "recon refuses it as -f (recon(1)), so it has no row.  constant (exact whatever the sampling)"
    echo "and image:FILE (a texture: checker and zoneplate have its kinds of content) are not measured."
    echo
} > "$md"
cat "$md"
