# Sequences: the first points of Sobol' (plain: the hand-checkable 0, 1/2,
# 1/4 3/4 ...; then Owen-scrambled) and of Halton with digit permutations.
echo "== sequences: sobol, 4 points in 3-D, plain then --scramble owen"
sampgen -s sobol -n 4 -d 3
sampgen -s sobol -n 4 -d 3 --scramble owen --seed 7
echo "== sequences: halton --scramble xor, 4 points in 3-D"
sampgen -s halton -n 4 -d 3 --scramble xor --seed 7
sampgen -s sobol -n 4096 -d 2 --scramble owen -o "$OUT/sobol-owen-4096.txt"
echo "wrote $OUT/sobol-owen-4096.txt (a (0,12,2)-net)"
