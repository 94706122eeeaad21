#!/usr/bin/env bash
# The pipeline examples of scripts/ on small data: tiles.mk with make -j2 over four tiles of the
# sample DEM (then gdalbuildvrt), month-sunhours.sh over a short month-like range, and 48
# parallel jobs writing into one new folder.
# usage: pipelines.sh HILLSHADOW SOURCE_DIR SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$1 src=$2 sample=$3 out=$4/pipelines
rm -rf "$out"; mkdir -p "$out/tiles"
for tile in "0 0" "200 0" "0 170" "200 170"; do
  set -- $tile
  gdal_translate -q -srcwin "$1" "$2" 203 174 "$sample" "$out/tiles/t_$1_$2.tif"
done
make -s -f "$src/scripts/tiles.mk" -j2 HILLSHADOW="$hs" TILES="$out/tiles" OUT="$out/sun" DATE=2026-06-21 STEP=1h
n=$(ls "$out"/sun/*_sunhours.tif | wc -l)
[ "$n" -eq 4 ] || { echo "FAIL: $n tile products, expected 4"; exit 1; }
grep -q "Size is 403, 344" <<<"$(gdalinfo "$out/sun/sunhours.vrt")" || { echo "FAIL: the mosaic is not the sample's extent"; exit 1; }
# A second make does nothing: every product is up to date.
[ -z "$(make -s -f "$src/scripts/tiles.mk" -n HILLSHADOW="$hs" TILES="$out/tiles" OUT="$out/sun" DATE=2026-06-21 STEP=1h)" ] ||
  { echo "FAIL: make wants to rebuild"; exit 1; }
echo "ok: tiles.mk built 4 tiles and the mosaic"
STEP=2h HILLSHADOW=$hs "$src/scripts/month-sunhours.sh" "$sample" 2026-02 "$out/month" -q
n=$(ls "$out"/month/*_sunhours.tif | wc -l)
[ "$n" -eq 28 ] || { echo "FAIL: $n daily rasters for February, expected 28"; exit 1; }
echo "ok: month-sunhours.sh wrote 28 daily rasters"
# Parallel jobs of one batch create their one output folder at once (as `parallel` and
# slurm-tiles.sh run them): none may fail for finding it made by another between its test and
# its creation. A race: the previous build failed here in some runs, not all (4 to 9 of its
# jobs when it did).
mkdir -p "$out/race"
for i in $(seq 1 48); do ln -sf "$(realpath "$sample")" "$out/race/job$i.tif"; done
fails=0 pids=()
for i in $(seq 1 48); do
  "$hs" series "$out/race/job$i.tif" --date 2026-06-21 --tz Europe/Vilnius --step 6h --products sunhours \
    --outdir "$out/race/new/folder" -q --threads 1 & pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || fails=$((fails + 1)); done
n=$(ls "$out"/race/new/folder/*_sunhours.tif | wc -l)
[ "$fails" -eq 0 ] && [ "$n" -eq 48 ] || { echo "FAIL: $fails of 48 parallel jobs failed, $n products"; exit 1; }
echo "ok: 48 parallel jobs made their one output folder together"
