# Stratified and blue-noise point sets (smp_stratified(3)): 1024 points each,
# written for discrep/spectrum; a disk that cannot hold N says so (exit 1).
echo "== stratified and blue-noise samplers"
for s in random jitter nrooks cmj hexjitter pmj02 poisson bridson bestcandidate; do
    sampgen -s "$s" -n 1024 -o "$OUT/$s.txt"
    echo "   $s: $(wc -l < "$OUT/$s.txt") points -> $OUT/$s.txt"
done
echo "   a radius too large for N is refused (exit 1, and no file is written):"
sampgen -s bridson -n 1000 -r 0.1 -o "$OUT/never.txt" 2>&1 | sed 's/^/   /' || true
[ ! -e "$OUT/never.txt" ] && echo "   ($OUT/never.txt does not exist)"
