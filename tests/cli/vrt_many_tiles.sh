#!/usr/bin/env bash
# A job's cost does not grow with the mosaic: one tile's mask with a VRT context of 20 000
# tiles equals, pixel for pixel, the same job with a 3x3 VRT of its neighbours, reads only
# the rasters its reach meets (the -v line's "from N of M rasters"), and takes at most 1.5x as
# long (best of 5, interleaved; the test fails only above 2.5x, a regression to opening or
# parsing every tile: timings on a shared machine are for scripts/bench-tiles.sh, which reports
# the ratio against its 1.5x target). The VRT is synthetic: 200 x 100 tiles of 64^2, the job's tile
# at (100, 50) and every other place filled by one small tile cut from the sample (a VRT may
# place one file many times), so the test makes two GeoTIFFs, not 20 000.
# usage: vrt_many_tiles.sh HILLSHADOW SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$1 sample=$2 work=$3/vrt_many_tiles
rm -rf "$work"; mkdir -p "$work"
gdal_translate -q -srcwin 160 140 64 64 "$sample" "$work/tile.tif"
gdal_translate -q -srcwin 0 0 64 64 "$sample" "$work/filler.tif"
vrt=$(dirname "$0")/../../scripts/synthetic-vrt.py
python3 "$vrt" "$work/tile.tif" "$work/filler.tif" "$work/n3.vrt" 3 3 1 1
python3 "$vrt" "$work/tile.tif" "$work/filler.tif" "$work/all.vrt" 200 100 100 50
light=(--grid-azimuth 135 --altitude 30 --threads 1)
run() { "$hs" mask "$work/tile.tif" "$work/$1.tif" "${light[@]}" --context "$work/$1.vrt" -v 2>&1 | grep 'context:'; }
small=$(run n3) big=$(run all)
echo "3x3:    $small"
echo "20 000: $big"
fail=0
from=$(sed -n 's/.*from \([0-9]*\) of \([0-9]*\) rasters.*/\1 \2/p' <<<"$big")
read -r met total <<<"$from"
[ "$total" = 20001 ] || { echo "FAIL: the 20 000-tile VRT gives $total rasters, expected 20001 (the input included)"; fail=1; }
[ "$met" -le 25 ] || { echo "FAIL: the job meets $met rasters of the 20 000-tile VRT, expected its reach (<= 25)"; fail=1; }
dump() { gdal_translate -q -of ENVI "$work/$1.tif" "$work/$1.bin" && cat "$work/$1.bin"; }
cmp -s <(dump n3) <(dump all) || { echo "FAIL: the mask with the 20 000-tile VRT differs from the 3x3 one"; fail=1; }
# The scan reads DstRect however XML may spell it (attributes reordered, other spacing,
# decimals), and refuses what it could misread (a comment inside the band).
sed -E 's|<DstRect xOff="([0-9]+)" yOff="([0-9]+)" xSize="([0-9]+)" ySize="([0-9]+)" />|<DstRect  ySize="\4.0"\n xSize="\3" yOff="\2"   xOff="\1"/>|' \
  "$work/n3.vrt" >"$work/respelled.vrt"
run respelled >/dev/null
cmp -s <(dump n3) <(dump respelled) || { echo "FAIL: the respelled DstRects give another mask"; fail=1; }
# A comment anywhere (in the band or in the header) could hide a '<' the scan would read.
sed 's|<ComplexSource>|<!-- a tile --><ComplexSource>|' "$work/n3.vrt" >"$work/commented.vrt"
sed 's|<VRTRasterBand|<!-- <VRTRasterBand band="1"><ComplexSource> --><VRTRasterBand|' "$work/n3.vrt" >"$work/commented_header.vrt"
for name in commented commented_header; do
  if err=$("$hs" mask "$work/tile.tif" "$work/$name.tif" "${light[@]}" --context "$work/$name.vrt" 2>&1); then
    echo "FAIL: $name.vrt, a VRT with a comment, was accepted"; fail=1
  elif ! grep -q "$name.vrt: VRT with comments, CDATA or processing instructions is not supported" <<<"$err"; then
    echo "FAIL: unexpected error for $name.vrt: $err"; fail=1
  fi
done
ratio=$(python3 - "$hs" "$work" "${light[@]}" <<'PY'
import subprocess, sys, time
hs, work, light = sys.argv[1], sys.argv[2], sys.argv[3:]
best = {}
for _ in range(5):
    for ctx in ("n3", "all"):
        t0 = time.perf_counter()
        subprocess.run([hs, "mask", f"{work}/tile.tif", f"{work}/t_{ctx}.tif", *light, "-q", "--context", f"{work}/{ctx}.vrt"], check=True)
        best[ctx] = min(best.get(ctx, 1e9), time.perf_counter() - t0)
print(f"{best['all'] / best['n3']:.2f} {best['n3'] * 1e3:.1f} {best['all'] * 1e3:.1f}")
PY
)
read -r r t3 t20 <<<"$ratio"
echo "best of 5: 3x3 VRT $t3 ms, 20 000-tile VRT $t20 ms: ${r}x"
python3 -c "import sys; sys.exit(0 if $r <= 2.5 else 1)" || { echo "FAIL: ${r}x > 2.5x: the job's cost grows with the mosaic"; fail=1; }
[ $fail -eq 0 ] && echo "ok: the 20 000-tile VRT job equals the 3x3 one, meets $met rasters, ${r}x its time"
exit $fail
