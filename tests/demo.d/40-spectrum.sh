# spectrum: why stratified and Poisson-disk sets alias less -- their power
# spectra, averaged over 10 sets: a dark hole around DC instead of white noise.
echo "== spectrum: radial power, 10 sets of 1024 points (ring: frequency power anisotropy_dB)"
for s in jitter bridson; do
    if ! sampgen -s $s -n 1024 -m 10 -o "$OUT/$s.txt" 2>/dev/null; then
        echo "   ($s: not in this build of sampgen, skipped)"
        continue
    fi
    spectrum --anisotropy --radial "$OUT/$s-radial.txt" -o "$OUT/$s-spectrum.png" "$OUT/$s.txt"
    echo "   $s (picture: $OUT/$s-spectrum.png)"
    awk '!/^#/ && ($1 == 4 || $1 == 16 || $1 == 32 || $1 == 64 || $1 == 128) { printf "     f=%-4s P=%.3f A=%.1f dB\n", $1, $2, $3 }' \
        "$OUT/$s-radial.txt"
done
