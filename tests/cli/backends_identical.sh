#!/usr/bin/env bash
# smap, smap-paper and brute give identical masks through the CLI, read back by GDAL
# (gdal_translate -of XYZ): tolerance 0 differing pixels.
# usage: backends_identical.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/backends
mkdir -p "$out"
for light in "110 8" "300 3" "45 30"; do
  set -- $light
  for b in smap smap-paper brute; do
    "$hs" mask "$dem" "$out/$b.tif" --azimuth "$1" --altitude "$2" --backend "$b" -q
    gdal_translate -q -of XYZ "$out/$b.tif" "$out/$b.xyz"
  done
  for b in smap-paper brute; do
    n=$(diff "$out/smap.xyz" "$out/$b.xyz" | grep -c '^<' || true)
    [ "$n" -eq 0 ] || { echo "FAIL: az=$1 alt=$2: smap and $b differ on $n pixels"; exit 1; }
  done
  shadow=$(awk '$3 == 1' "$out/smap.xyz" | wc -l)
  echo "ok: az=$1 alt=$2: 3 backends identical ($shadow pixels in shadow)"
  [ "$shadow" -gt 0 ] || { echo "FAIL: no shadow at all at az=$1 alt=$2"; exit 1; }
done
