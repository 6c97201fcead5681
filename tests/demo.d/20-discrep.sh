# discrep: how uniform are the samples?  Random against scrambled Sobol'.
echo "== discrep: 4096 points, Owen-scrambled Sobol'"
sampgen -s sobol --scramble owen -n 4096 -o "$OUT/sobol4096.txt"
discrep -m star,l2star,cd,mindist,nmindist "$OUT/sobol4096.txt"
