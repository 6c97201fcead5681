# sampgen: sequences as text and as EXR
echo "== sampgen: the first 8 points of the 2-D Sobol' sequence (the default sampler)"
sampgen -n 8
sampgen -n 4096 -o "$OUT/points.txt"
sampgen -n 4096 -o "$OUT/points.exr"
echo "   wrote $OUT/points.txt ($(grep -vc '^#' "$OUT/points.txt") points) and $OUT/points.exr ($(wc -c < "$OUT/points.exr") bytes, float channels x0 x1)"
