#!/bin/sh
# Image error against samples per pixel and time: recon for each sampler and
# filter on zoneplate and checker against a high-spp reference (make bench;
# FULL=1 for 1..256 spp and a 1024-spp reference).  Writes
# bench/results/images.md, bench/out/images.tsv and, with gnuplot,
# bench/plots/images-*.png; the lecture notes' texture example as a picture,
# bench/plots/texture-example.png.
set -e
BIN=$1 BENCHBIN=$2
PATH="$BIN:$PATH"
mkdir -p bench/out/img bench/results bench/plots
if [ "${FULL:-0}" = 1 ]; then
    RES=256x256 SPPS="1 2 4 8 16 32 64 128 256" REFSPP=1024
    SAMPLERS="random jitter cmj pmj02 sobol halton bestcandidate"
else
    RES=128x128 SPPS="1 4 16 64" REFSPP=256
    SAMPLERS="random jitter pmj02 sobol halton"
fi
FILTERS="box mitchell gaussian"
tsv=bench/out/images.tsv md=bench/results/images.md
echo "scene	filter	sampler	spp	rmse	psnr	seconds	runs	spread" > "$tsv"
PIXELS=$(( ${RES%x*} * ${RES#*x} ))
for scene in zoneplate checker; do
    for f in $FILTERS; do
        ref=bench/out/img/ref-$scene-$f.exr
        recon -q --scene $scene -r $RES -f $f --sampler jitter --spp $REFSPP --seed 99 -o "$ref"
        for s in $SAMPLERS; do
            for spp in $SPPS; do
                # Three runs (the same image each time) and the median time,
                # except above 2^18 samples, where one run is long enough.
                reps=3; [ $((PIXELS * spp)) -gt 262144 ] && reps=1
                for rep in $(seq $reps); do
                    recon --scene $scene -r $RES -f $f --sampler $s --spp $spp --ref "$ref" --stats \
                        -o bench/out/img/$scene-$f-$s-$spp.exr 2>/dev/null
                done |
                awk -v sc=$scene -v f=$f -v s=$s -v spp=$spp '
                    $1 == "rmse" { r = $2 } $1 == "psnr" { p = $2 } $1 == "time" { t[++k] = $2 }
                    END { for (i = 2; i <= k; i++) for (j = i; j > 1 && t[j] < t[j-1]; j--) { x = t[j]; t[j] = t[j-1]; t[j-1] = x }
                          med = t[int((k + 1) / 2)]; sp = med > 0 ? (t[k] - t[1]) / med : 0
                          printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%d\t%.3f\n", sc, f, s, spp, r, p, med, k, sp }' >> "$tsv"
            done
        done
    done
done
{
    echo "## Image error against samples per pixel and time"
    echo
    echo "Command: \`make bench${FULL:+ FULL=$FULL}\` (bench/bench_images.sh), $(date -u +%Y-%m-%d), $(nproc) cores."
    echo "recon at $RES, against a reference of the same scene and filter at $REFSPP jittered spp;"
    echo "RMSE, and seconds of recon's own timing (sampling, scene and splatting)."
    echo
    printf "| scene | filter | sampler |"; for spp in $SPPS; do printf " %s spp |" $spp; done; echo
    printf "|---|---|---|"; for spp in $SPPS; do printf -- "---|"; done; echo
    awk -F'\t' 'NR > 1 { key = $1 " | " $2 " | " $3; if (!(key in seen)) { order[++n] = key; seen[key] = 1 }
                 cell[key] = cell[key] sprintf(" %.3g (%.2gs) |", $5, $7) }
                END { for (i = 1; i <= n; i++) print "| " order[i] " |" cell[order[i]] }' "$tsv"
    echo
    awk -F'\t' 'NR > 1 { n++; if ($8 > 1) m++; if ($9 > w) w = $9; if ($9 > 0.25) wide++ }
        END { printf "Each cell: RMSE (seconds: the median of 3 runs, or of one run for an image above 2^18\n"
              printf "samples: %d of the %d cells). The widest spread of the times, (max - min) / median, was %.0f%%;\n", n - m, n, 100 * w
              printf "%d cells spread more than 25%% (a busy machine; the RMSE is the same in every run).\n", wide }' "$tsv"
    echo
    echo "recon draws one base pattern of K points and shifts it at random in every pixel"
    echo "(Cranley-Patterson rotation, recon(1)), so a pixel's error is that of one pattern"
    echo "under a random shift.  For random, the RMSE at K spp is then the shift variance of"
    echo "a single draw of K points: it falls like K^-1/2 on average but not at every step"
    echo "(it may rise from one K to the next, as from 128 to 256 spp in the whole sweep)."
    echo
    echo "The lecture notes' texture example is bench/plots/texture-example.png:"
    echo "the exact image (256 spp) beside 1 and 4 spp of jitter and of best candidate."
    echo
} > "$md"
cat "$md"
# The texture example: exact 256 spp, then 1 and 4 spp jitter and best candidate.
tex=bench/out/img/texture
recon -q -r 512x512 --scene checker --sampler sobol --spp 16 -f gaussian -o $tex.exr
recon -q -r 128x128 --scene image:$tex.exr -f box --sampler jitter --spp 256 -o $tex-ref.png
for s in jitter bestcandidate; do
    for spp in 1 4; do
        recon -q -r 128x128 --scene image:$tex.exr -f box --sampler $s --spp $spp -o $tex-$s-$spp.png
    done
done
"$BENCHBIN/bench_montage" bench/plots/texture-example.png $tex-ref.png $tex-jitter-1.png \
    $tex-jitter-4.png $tex-bestcandidate-1.png $tex-bestcandidate-4.png
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "bench: gnuplot not installed: no plots (apt-get install gnuplot-nox)"
    exit 0
fi
for scene in zoneplate checker; do
  for axis in spp time; do
    out=bench/plots/images-$scene-mitchell-$axis.png
    if [ $axis = spp ]; then col=4; xl="samples per pixel"; else col=7; xl="seconds"; fi
    plots=""
    for s in $SAMPLERS; do
      awk -F'\t' -v sc=$scene -v s=$s '$1 == sc && $2 == "mitchell" && $3 == s { print $4, $5, $6, $7 }' "$tsv" \
        > bench/out/img/series-$scene-$s.dat
      c=$([ $col = 4 ] && echo 1 || echo 4)
      plots="$plots${plots:+, }'bench/out/img/series-$scene-$s.dat' using $c:2 with linespoints title '$s'"
    done
    gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output '$out'
set logscale xy
set key outside right
set xlabel '$xl'
set ylabel 'RMSE against the reference'
set title 'recon $scene, mitchell filter: RMSE against $axis'
plot $plots
GP
  done
done
echo "plots: bench/plots/images-*.png, bench/plots/texture-example.png"
