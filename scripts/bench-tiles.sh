#!/usr/bin/env bash
# Benchmark section 6 of scripts/bench.sh (runs alone too): seamless tiles. A 3x3 tiling of a
# DEM; each tile's `mask --context <the tile folder>` against the same tile alone (best of 3
# wall times), at a 10 and a 30 degree sun, with the window each tile read. Then (6b) a job's
# cost against the size of its mosaic: the centre tile of 30x30 tiles of 128^2 (the DEM
# resampled to 3840^2) at a 30 degree sun with a 3x3 VRT, the 900-tile VRT and the folder's
# glob, and a tile with a synthetic VRT of 20 000 tiles (scripts/synthetic-vrt.py) against
# its 3x3 one (best of 7).
# usage: scripts/bench-tiles.sh DEM   (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
largest=${1:?usage: bench-tiles.sh DEM}
hs=build/hillshadow
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
echo
echo "== 6. seamless tiles: 3x3 tiles of $(basename "$largest"), mask --context (the tile folder) vs the tile alone (best of 3, runs interleaved)"
read -r W H < <(gdalinfo -json "$largest" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
scripts/cut-tiles.sh "$largest" "$work/tiles" $(((W + 2) / 3)) $(((H + 2) / 3))
printf "   %-5s %-7s %9s %9s %7s  %s\n" alt tile alone_s ctx_s ratio "window read: XOFF YOFF XSIZE YSIZE in the tile's pixel grid (Mpx)"
for alt in 10 30; do
  light=(--grid-azimuth 135 --altitude $alt -q)
  sum_alone=0 sum_ctx=0
  for t in "$work"/tiles/t_*.tif; do
    { read -r a _; read -r b _; } < <(scripts/measure.py 3 $hs mask "$t" "$work/o.tif" "${light[@]}" \
      :: $hs mask "$t" "$work/o.tif" "${light[@]}" --context "$work"/tiles/*.tif)
    win=$($hs mask "$t" "$work/o.tif" "${light[@]}" -v --context "$work"/tiles/*.tif 2>&1 | sed -n 's/.*, read \([-0-9 ]*\) (\([0-9.]*\) Mpx[^)]*).*/\1 (\2 Mpx)/p')
    printf "   %-5s %-7s %9s %9s %6.2fx  %s\n" "$alt" "$(basename "$t" .tif)" "$a" "$b" "$(python3 -c "print($b / $a)")" "$win"
    sum_alone=$(python3 -c "print($sum_alone + $a)") sum_ctx=$(python3 -c "print($sum_ctx + $b)")
  done
  python3 -c "print(f'   alt $alt: all 9 tiles {$sum_ctx:.3f} s with context vs {$sum_alone:.3f} s alone: {$sum_ctx / $sum_alone:.2f}x per tile (target <= ' + ('2' if $alt == 10 else '1.3') + 'x)')"
done

echo
echo "== 6b. a job's cost against the size of its mosaic: the centre tile of 30x30 tiles of 128^2 at a 30 degree sun (best of 7, interleaved)"
gdal_translate -q -outsize 3840 3840 -r bilinear "$largest" "$work/big.tif"
scripts/cut-tiles.sh "$work/big.tif" "$work/m" 128 128
gdalbuildvrt -q "$work/n3.vrt" "$work"/m/t_1{4,5,6}_1{4,5,6}.tif
gdalbuildvrt -q "$work/all.vrt" "$work"/m/t_*.tif
centre=(mask "$work/m/t_15_15.tif" "$work/o.tif" --grid-azimuth 135 --altitude 30 -q --threads 1 --context)
python3 scripts/synthetic-vrt.py "$work/m/t_15_15.tif" "$work/m/t_00_00.tif" "$work/s3.vrt" 3 3 1 1
python3 scripts/synthetic-vrt.py "$work/m/t_15_15.tif" "$work/m/t_00_00.tif" "$work/s20000.vrt" 200 100 100 50
{ read -r n3 _; read -r all _; read -r glob _; read -r s3 _; read -r s20000 _; } < <(scripts/measure.py 7 \
  $hs "${centre[@]}" "$work/n3.vrt" :: $hs "${centre[@]}" "$work/all.vrt" :: $hs "${centre[@]}" "$work"/m/t_*.tif :: \
  $hs "${centre[@]}" "$work/s3.vrt" :: $hs "${centre[@]}" "$work/s20000.vrt")
python3 - "$n3" "$all" "$glob" "$s3" "$s20000" <<'PY'
import sys
n3, all_, glob, s3, s20000 = map(float, sys.argv[1:])
print(f"   3x3 VRT {n3 * 1e3:.1f} ms; 900-tile VRT {all_ * 1e3:.1f} ms: {all_ / n3:.2f}x (target <= 1.25x); "
      f"the folder's glob of 900 tiles {glob * 1e3:.1f} ms: {glob / n3:.2f}x (target <= 1.5x)")
print(f"   synthetic 3x3 VRT {s3 * 1e3:.1f} ms; synthetic 20 000-tile VRT {s20000 * 1e3:.1f} ms: {s20000 / s3:.2f}x (target <= 1.5x)")
PY
