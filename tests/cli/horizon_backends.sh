#!/usr/bin/env bash
# horizon and skyview give the same rasters with --backend sweep, brute and vulkan (the device
# is lavapipe in CI), and series global the same sky with --backend smap and vulkan: every band
# read back by GDAL as raw bytes and compared with cmp (0 differing bytes), real Earth and
# flat, several directions.
# usage: horizon_backends.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/horizon_backends
mkdir -p "$out"
raw() { gdal_translate -q -of ENVI "$1" "$2"; }
same() {  # same NAME A B: the rasters A and B have the same pixels, bit for bit
  raw "$2" "$out/a.raw"
  raw "$3" "$out/b.raw"
  cmp -s "$out/a.raw" "$out/b.raw" || { echo "FAIL: $1: $2 and $3 differ"; exit 1; }
  echo "ok: $1"
}
for earth in "" "--flat-earth"; do
  tag=${earth:-real}
  for b in sweep brute vulkan; do
    "$hs" horizon "$dem" "$out/h_${b}_$tag.tif" --directions 5 $earth --backend "$b" -q
  done
  same "horizon $tag: brute = sweep" "$out/h_brute_$tag.tif" "$out/h_sweep_$tag.tif"
  same "horizon $tag: vulkan = sweep" "$out/h_vulkan_$tag.tif" "$out/h_sweep_$tag.tif"
  for b in sweep vulkan; do
    "$hs" skyview "$dem" "$out/s_${b}_$tag.tif" --directions 6 $earth --backend "$b" -q
  done
  same "skyview $tag: vulkan = sweep" "$out/s_vulkan_$tag.tif" "$out/s_sweep_$tag.tif"
done
day=(--date 2026-06-21 --tz America/Chicago --step 2h --products global --directions 4 -q)
for b in smap vulkan; do
  "$hs" series "$dem" "${day[@]}" --backend "$b" -o "$out/g_$b"
done
same "series global: vulkan = smap" "$out/g_vulkan_global.tif" "$out/g_smap_global.tif"
