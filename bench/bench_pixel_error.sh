#!/bin/sh
# Image error of every pixel back-end (sampgen --list-pixel) against samples
# per pixel (issue 17, the error part): recon with the box filter on
# zoneplate, checker, edge and disk, RMSE against a reference (edge: its exact
# pixel averages; the others: a high-spp stratified render), averaged over
# seeds; the error image's power spectrum (the share of its power below 1/8
# cycle per pixel, against white noise's) and its RMSE after a Gaussian blur
# of 1 to 4 pixels, where blue-noise error pays off.  The error images go
# through bench/bench_pixel_error.c (smp_image_spectrum).  Writes
# bench/results/pixel_error.md, bench/out/pixel_error.tsv and, with gnuplot,
# bench/plots/pixel-error-*.png.  FULL=1: 256x256, 8 seeds, 4096 spp reference.
set -e
BIN=$1 BENCHBIN=$2
PATH="$BIN:$PATH"
EB=$BENCHBIN/bench_pixel_error
if [ "${FULL:-0}" = 1 ]; then
    RES=256x256 SEEDS="1 2 3 4 5 6 7 8" REFSPP=4096
else
    RES=128x128 SEEDS="1 2 3" REFSPP=1024
fi
SPPS="1 2 4 8 16 32 64"
# recon's four 2-D scenes, whose pixels hold edges or fast oscillation, and
# two whose integrand is smooth over a pixel: the zone plate at a tenth of
# its frequency and defocus (the disk through a lens, 4 dimensions), where
# a blue-noise dither of the samples becomes blue-noise error (Heitz and
# Belcour 2019: it carries over where the pixel's integrand is nearly the
# same function from one pixel to the next).
SCENES="zoneplate checker edge disk zoneplate:f=0.05 defocus"
BACKENDS=$(sampgen --list-pixel | awk 'NR > 1 { print $1 }')
BN="sobolbn pmj02bn latticebn zsobol"
o=bench/out/pixerr tsv=bench/out/pixel_error.tsv md=bench/results/pixel_error.md
mkdir -p $o bench/results bench/plots
t0=$(date +%s)
echo "scene	sampler	spp	seeds	rmse	blur1	blur2	blur3	blur4	low	white" > "$tsv"
refnote=""
tag() { echo "$1" | tr ':=' '-_'; }
for scene in $SCENES; do
    t=$(tag $scene)
    if [ $scene = edge ]; then
        refarg="--exact edge -r $RES"
    else
        # The reference, and a second one of other seeds: their difference
        # over sqrt(2) is the reference's own RMSE, in the floor of the table.
        recon -q --scene $scene -r $RES -f box --sampler stratified --spp $REFSPP --seed 1001 -o $o/ref-$t.exr
        recon -q --scene $scene -r $RES -f box --sampler stratified --spp $REFSPP --seed 1002 -o $o/ref2-$t.exr
        d=$("$EB" --ref $o/ref-$t.exr $o/ref2-$t.exr | awk '{ printf "%.2g", $2 / sqrt(2) }')
        refnote="$refnote${refnote:+, }$scene $d"
        refarg="--ref $o/ref-$t.exr"
    fi
    for s in $BACKENDS; do
        seeds=$SEEDS
        [ $s = grid ] && seeds=1   # deterministic: the same image for every seed
        for spp in $SPPS; do
            files=""
            for seed in $seeds; do
                f=$o/$t-$s-$spp-$seed.exr
                recon -q --scene $scene -r $RES -f box --sampler $s --spp $spp --seed $seed -o $f
                files="$files $f"
            done
            rad=""
            case $spp in 1|4) rad="--radial $o/radial-$t-$s-$spp.dat" ;; esac
            # shellcheck disable=SC2086
            "$EB" $refarg $rad $files |
                awk -v sc=$scene -v s=$s -v spp=$spp -v n="$(echo $seeds | wc -w)" '
                    { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", sc, s, spp, n, $2, $4, $6, $8, $10, $12, $14 }' >> "$tsv"
            # shellcheck disable=SC2086
            rm -f $files
        done
    done
done
secs=$(( $(date +%s) - t0 ))
{
    echo "## Pixel samplers: image error, its spectrum and its blur (issue 17)"
    echo
    echo "Command: \`make bench${FULL:+ FULL=$FULL} ONLY=pixel_error\` (bench/bench_pixel_error.sh, error images through"
    echo "bench/bench_pixel_error.c), $(date -u +%Y-%m-%d), $(nproc) cores, ${secs} s."
    echo "\`recon --scene S -r $RES -f box --sampler B --spp K --seed N -o img.exr\` for every back-end of"
    echo "\`sampgen --list-pixel\` at K = 1 .. 64 spp, seeds $SEEDS (grid, deterministic: one), against a"
    echo "reference: edge its exact pixel averages; the others stratified at $REFSPP spp (seed 1001), whose own"
    echo "RMSE, from a second reference of seed 1002, is $refnote: the floor of the RMSE below."
    echo "The box filter of one pixel: each sample counts for its own pixel, so a pixel's error is that"
    echo "of its own samples and the back-ends' decorrelation across pixels shows in the error image."
    echo "stratified and cmj take any count (an n x m grid), so every K is a power of two for all."
    echo
    echo "### RMSE against samples per pixel"
    echo
    echo "RMSE over all pixels and seeds (its square is the mean of the seeds' MSE), and in"
    echo "parentheses the ratio to independent at the same K (below 1: better)."
    for scene in $SCENES; do
        echo
        echo "**$scene**"
        echo
        printf "| sampler |"; for spp in $SPPS; do printf " %s spp |" $spp; done; echo
        printf "|---|"; for spp in $SPPS; do printf -- "---|"; done; echo
        awk -F'\t' -v sc=$scene 'NR > 1 && $1 == sc { if (!($2 in seen)) { order[++n] = $2; seen[$2] = 1 }
                 r[$2, $3] = $5; ks[$3] = 1 }
            END { split("1 2 4 8 16 32 64", K, " ")
                  for (i = 1; i <= n; i++) { s = order[i]; line = "| " s " |"
                      for (j = 1; j <= 7; j++) { k = K[j]; ind = r["independent", k]
                          line = line sprintf(" %.3g (%.2f) |", r[s, k], ind > 0 ? r[s, k] / ind : 0) }
                      print line } }' "$tsv"
    done
    echo
    echo "### Low-frequency error power at 1 and 4 spp"
    echo
    echo "The share of the error image's power (its mean removed; periodograms of the seeds summed)"
    echo "at radial frequencies below 1/8 cycle per pixel.  White noise puts the share of the"
    echo "frequencies there, $(awk -F'\t' 'NR == 2 { print $11 }' "$tsv") (about pi/64); below it, blue-noise error."
    echo "In parentheses the share over white's; the blue-noise back-ends ($BN) in bold."
    echo
    printf "| sampler |"; for scene in $SCENES; do printf " %s 1 spp | %s 4 spp |" $scene $scene; done; echo
    printf "|---|"; for scene in $SCENES; do printf -- "---|---|"; done; echo
    awk -F'\t' -v scenes="$SCENES" -v bn=" $BN " 'NR > 1 { if (!($2 in seen)) { order[++n] = $2; seen[$2] = 1 }
             low[$1, $2, $3] = $10; white = $11 }
        END { ns = split(scenes, S, " ")
              for (i = 1; i <= n; i++) { s = order[i]; b = index(bn, " " s " ") ? "**" : ""
                  line = "| " b s b " |"
                  for (j = 1; j <= ns; j++) for (k = 1; k <= 4; k *= 4) {
                      v = low[S[j], s, k]; line = line sprintf(" %s%.4f (%.2f)%s |", b, v, v / white, b) }
                  print line } }' "$tsv"
    echo
    echo "A blue-noise dither makes the samples' positions blue across pixels; the error follows only"
    echo "where it is a smooth function of those positions, nearly the same from pixel to pixel (Heitz"
    echo "and Belcour 2019): hence the two smooth scenes beside recon's four, whose pixels hold edges"
    echo "or oscillation at the pixel's scale."
    echo
    echo "Summary per scene: the blue-noise back-ends' low-frequency share over white's and their"
    echo "RMSE after the sigma = 4 blur over that of the same back-end without the blue-noise dither"
    echo "(sobolbn, zsobol: sobol; pmj02bn: pmj02; latticebn: lattice), geometric means over $BN;"
    echo "beside them independent's own share over white's (1 but for the noise of the estimate)."
    echo
    echo "| scene | independent 1 spp | bn 1 spp | independent 4 spp | bn 4 spp | bn/base blur 4, 1 spp | bn/base blur 4, 4 spp |"
    echo "|---|---|---|---|---|---|---|"
    awk -F'\t' -v scenes="$SCENES" -v bn="$BN" 'NR > 1 { low[$1, $2, $3] = $10 / $11; b4[$1, $2, $3] = $9 }
        END { ns = split(scenes, S, " "); nb = split(bn, B, " ")
              base["sobolbn"] = "sobol"; base["pmj02bn"] = "pmj02"; base["latticebn"] = "lattice"; base["zsobol"] = "sobol"
              for (j = 1; j <= ns; j++) { sc = S[j]; line = "| " sc " |"
                  for (k = 1; k <= 4; k *= 4) { g = 0; for (i = 1; i <= nb; i++) g += log(low[sc, B[i], k])
                      line = line sprintf(" %.2f | %.2f |", low[sc, "independent", k], exp(g / nb)) }
                  for (k = 1; k <= 4; k *= 4) { g = 0; for (i = 1; i <= nb; i++) g += log(b4[sc, B[i], k] / b4[sc, base[B[i]], k])
                      line = line sprintf(" %.2f |", exp(g / nb)) }
                  print line } }' "$tsv"
    echo
    echo "### RMSE after a Gaussian blur of the error image"
    echo
    echo "The error image blurred by a Gaussian of sigma 1 to 4 pixels (truncated at 4 sigma,"
    echo "renormalised at the border), then its RMSE: the error seen from a distance.  White"
    echo "noise falls like 1/(2 sqrt(pi) sigma) (0.28 at sigma 1); blue-noise error faster."
    echo "Each cell: the blurred RMSE and its ratio to independent's at the same K and sigma."
    for spp in 1 4; do
        echo
        echo "**$spp spp**"
        echo
        printf "| sampler |"; for scene in $SCENES; do printf " %s s=1 | s=2 | s=4 |" $scene; done; echo
        printf "|---|"; for scene in $SCENES; do printf -- "---|---|---|"; done; echo
        awk -F'\t' -v scenes="$SCENES" -v spp=$spp -v bn=" $BN " 'NR > 1 && $3 == spp {
                 if (!($2 in seen)) { order[++n] = $2; seen[$2] = 1 }
                 b1[$1, $2] = $6; b2[$1, $2] = $7; b4[$1, $2] = $9 }
            END { ns = split(scenes, S, " ")
                  for (i = 1; i <= n; i++) { s = order[i]; b = index(bn, " " s " ") ? "**" : ""
                      line = "| " b s b " |"
                      for (j = 1; j <= ns; j++) { sc = S[j]
                          line = line sprintf(" %.2g (%.2f) | %.2g (%.2f) | %.2g (%.2f) |",
                              b1[sc, s], b1[sc, s] / b1[sc, "independent"], b2[sc, s], b2[sc, s] / b2[sc, "independent"],
                              b4[sc, s], b4[sc, s] / b4[sc, "independent"]) }
                      print line } }' "$tsv"
    done
    echo
    echo "sigma 3 is in bench/out/pixel_error.tsv with the rest (column blur3)."
    echo "Plots: bench/plots/pixel-error-rmse-SCENE.png (RMSE against spp, log-log) and"
    echo "bench/plots/pixel-error-spectrum-SCENE-Kspp.png (the radially averaged error spectrum at"
    echo "1 and 4 spp, divided by its mean: white noise is flat at 1)."
    echo
} > "$md"
cat "$md"
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "bench: gnuplot not installed: no plots (apt-get install gnuplot-nox)"
    exit 0
fi
for scene in $SCENES; do
    t=$(tag $scene)
    plots=""
    for s in $BACKENDS; do
        awk -F'\t' -v sc=$scene -v s=$s '$1 == sc && $2 == s { print $3, $5 }' "$tsv" > $o/series-$t-$s.dat
        plots="$plots${plots:+, }'$o/series-$t-$s.dat' using 1:2 with linespoints title '$s'"
    done
    gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output 'bench/plots/pixel-error-rmse-$t.png'
set logscale xy
set key outside right
set xlabel 'samples per pixel'
set ylabel 'RMSE against the reference'
set title 'recon $scene, $RES, box filter: RMSE against spp (mean of the seeds)'
plot $plots
GP
    for spp in 1 4; do
        plots=""
        for s in independent stratified sobol pmj02 $BN; do
            plots="$plots${plots:+, }'$o/radial-$t-$s-$spp.dat' using 1:2 with lines title '$s'"
        done
        gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output 'bench/plots/pixel-error-spectrum-$t-${spp}spp.png'
set logscale y
set key outside right
set xlabel 'frequency (cycles per pixel)'
set ylabel 'error power / its mean (white = 1)'
set title 'recon $scene, $RES, box filter, $spp spp: radially averaged spectrum of the error image'
plot $plots, 1 with lines dt 2 lc rgb 'gray' title 'white'
GP
    done
done
echo "plots: bench/plots/pixel-error-*.png"
