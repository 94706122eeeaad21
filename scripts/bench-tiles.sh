#!/usr/bin/env bash
# Benchmark section 6 of scripts/bench.sh (runs alone too): seamless tiles. A 3x3 tiling of a
# DEM; each tile's `mask --context <the tile folder>` against the same tile alone (best of 3
# wall times), at a 10 and a 30 degree sun, with the window each tile read.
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
    win=$($hs mask "$t" "$work/o.tif" "${light[@]}" -v --context "$work"/tiles/*.tif 2>&1 | sed -n 's/.*, read \([-0-9 ]*\) (\([0-9.]*\) Mpx).*/\1 (\2 Mpx)/p')
    printf "   %-5s %-7s %9s %9s %6.2fx  %s\n" "$alt" "$(basename "$t" .tif)" "$a" "$b" "$(python3 -c "print($b / $a)")" "$win"
    sum_alone=$(python3 -c "print($sum_alone + $a)") sum_ctx=$(python3 -c "print($sum_ctx + $b)")
  done
  python3 -c "print(f'   alt $alt: all 9 tiles {$sum_ctx:.3f} s with context vs {$sum_alone:.3f} s alone: {$sum_ctx / $sum_alone:.2f}x per tile (target <= ' + ('2' if $alt == 10 else '1.3') + 'x)')"
done
