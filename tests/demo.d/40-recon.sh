# recon: images of scenes from samples, with their error (RMSE, PSNR).
echo "== recon: the lecture notes' texture example, exact (256 spp) against 1 and 4 spp"
recon -r 512x512 --scene checker --sampler sobol --spp 16 -f gaussian -o "$OUT/texture.exr"
for s in stratified bestcandidate; do
    for spp in 1 4; do
        echo "-- $s, $spp sample(s) per pixel, box filter:"
        recon -r 128x128 --scene image:"$OUT/texture.exr" -f box --sampler $s --spp $spp \
            --ref-spp 256 -o "$OUT/texture-$s-${spp}spp.png"
    done
done
echo "== recon: sampgen's points through a Lanczos filter, the zone plate"
sampgen -s halton -n 65536 -d 2 | recon -r 128x128 -f lanczos --ref-spp 64 -o "$OUT/zoneplate.png"
echo "== recon: adaptive sampling on the slanted edge, against a uniform run of the same budget"
recon -r 128x128 --scene edge --sampler sobol --spp 64 --adaptive 0.01 -f box --ref-spp 256 --stats
