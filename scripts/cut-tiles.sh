#!/usr/bin/env bash
# Cuts a DEM into tiles of TILE_W x TILE_H pixels (the last column and row narrower where the
# size does not divide), named OUT_DIR/t_RR_CC.tif (row and column from 00), with
# gdal_translate: the tiles keep the DEM's CRS, pixel grid and nodata, as --context needs.
# usage: scripts/cut-tiles.sh DEM OUT_DIR TILE_W TILE_H
set -euo pipefail
dem=${1:?usage: cut-tiles.sh DEM OUT_DIR TILE_W TILE_H} out=${2:?} tw=${3:?} th=${4:?}
mkdir -p "$out"
read -r W H < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
for ((y = 0, r = 0; y < H; y += th, r++)); do
  for ((x = 0, c = 0; x < W; x += tw, c++)); do
    w=$((x + tw > W ? W - x : tw)) h=$((y + th > H ? H - y : th))
    gdal_translate -q -srcwin $x $y $w $h "$dem" "$out/$(printf 't_%02d_%02d.tif' $r $c)"
  done
done
