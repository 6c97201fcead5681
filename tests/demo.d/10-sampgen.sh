# sampgen: sequences as text and as EXR
echo "== sampgen: the first 8 points of the 2-D sequence (default sampler)"
sampgen -n 8
sampgen -n 4096 -o "$OUT/points.txt"
echo "   wrote $OUT/points.txt ($(grep -vc '^#' "$OUT/points.txt") points)"
