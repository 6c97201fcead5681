# spectrum: why stratified, Poisson-disk and scrambled low-discrepancy sets
# alias less than white noise -- their power spectra, averaged over 10 sets,
# have a dark hole around DC (white noise: power 1, anisotropy -10 dB).
echo "== spectrum: radial power, 10 sets of 1024 points (ring: frequency power anisotropy_dB)"
for s in "jitter" "bridson" "sobol --scramble owen"; do
    name=${s%% *}
    if ! sampgen -s $s -n 1024 -m 10 -o "$OUT/$name.txt" 2>/dev/null; then
        echo "   ($name: not in this build of sampgen, skipped)"
        continue
    fi
    spectrum --anisotropy --radial "$OUT/$name-radial.txt" -o "$OUT/$name-spectrum.png" "$OUT/$name.txt"
    echo "   $s (picture: $OUT/$name-spectrum.png)"
    awk '!/^#/ && ($1 == 4 || $1 == 16 || $1 == 32 || $1 == 64 || $1 == 128) { printf "     f=%-4s P=%.3f A=%.1f dB\n", $1, $2, $3 }' \
        "$OUT/$name-radial.txt"
done
echo "== spectrum --filter: reconstruction kernels in the frequency domain (H at f = 0.25, 0.5, 1 cycles/pixel)"
for f in box tent mitchell lanczos gaussian; do
    spectrum --filter $f --fmax 2 -r 257 --radial "$OUT/filter-$f.txt"
    awk -v f=$f '!/^#/ && ($1 == 0.25 || $1 == 0.5 || $1 == 1) { h = h sprintf(" %8.4f", $2) } END { printf "   %-9s%s\n", f, h }' \
        "$OUT/filter-$f.txt"
done
if command -v recon >/dev/null 2>&1; then
    recon -q --scene zoneplate -r 256x256 -f box --sampler grid --spp 1 -o "$OUT/zoneplate-grid.exr"
    spectrum --image "$OUT/zoneplate-grid.exr" --nodc -o "$OUT/zoneplate-grid-spectrum.png"
    echo "   aliasing of a zone plate on a 1-spp grid: $OUT/zoneplate-grid-spectrum.png"
fi
