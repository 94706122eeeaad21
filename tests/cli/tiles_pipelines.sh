#!/usr/bin/env bash
# The tile pipelines of scripts/ and the README on a 3x3 tiling of a shared DEM:
#  * make -f scripts/tiles.mk -j2 with a fixed light: the VRT mosaic equals the whole run;
#  * make -f scripts/srcwin.mk -j2 over the whole DEM (jobs that do not divide it): the same;
#  * the README's GNU parallel line gives the same files as tiles.mk with the same settings.
# usage: tiles_pipelines.sh HILLSHADOW SOURCE_DIR OUT_DIR DEM
set -euo pipefail
[ -f "$4" ] || { echo "skipped: $4 not found (the shared DEMs are absent)"; exit 77; }
hs=$1 src=$2 out=$3/tiles_pipelines dem=$4
rm -rf "$out"; mkdir -p "$out/dem_tiles"
fail() { echo "FAIL: $*"; exit 1; }
same_pixels() {
  gdal_translate -q -of ENVI "$1" "$out/a.bin" && gdal_translate -q -of ENVI "$2" "$out/b.bin"
  cmp -s "$out/a.bin" "$out/b.bin"
}
read -r W H < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
"$src/scripts/cut-tiles.sh" "$dem" "$out/dem_tiles" $(((W + 2) / 3)) $(((H + 2) / 3))
fixed="--lat 39.2 --lon 42.1 --convergence 0 --pixel-size 70,90 --force-pixel-size"
day=(DATE=2026-06-21 STEP=1h TZ=Europe/Istanbul)

"$hs" series "$dem" -o "$out/whole" --date 2026-06-21 --tz Europe/Istanbul --step 1h --products sunhours $fixed -q
make -s -f "$src/scripts/tiles.mk" -j2 HILLSHADOW="$hs" TILES="$out/dem_tiles" OUT="$out/fixed" "${day[@]}" SERIES_FLAGS="$fixed"
same_pixels "$out/fixed/sunhours.vrt" "$out/whole_sunhours.tif" || fail "tiles.mk: the mosaic differs from the whole run"
echo "ok: make -f scripts/tiles.mk -j2: the mosaic of 9 tiles equals the whole run"

make -s -f "$src/scripts/srcwin.mk" -j2 HILLSHADOW="$hs" DEM="$dem" OUT="$out/jobs" JOB=$((W / 2 - 7)) "${day[@]}" SERIES_FLAGS="$fixed"
n=$(ls "$out"/jobs/job_*_sunhours.tif | wc -l)
[ "$n" -eq 9 ] || fail "srcwin.mk wrote $n jobs, expected 9"
same_pixels "$out/jobs/sunhours.vrt" "$out/whole_sunhours.tif" || fail "srcwin.mk: the mosaic differs from the whole run"
echo "ok: make -f scripts/srcwin.mk -j2: 9 windows of one DEM equal the whole run"

# The README's line, run as written from a folder holding dem_tiles/ (hillshadow on PATH).
line=$(grep -m1 '| parallel hillshadow series' "$src/README.md") || fail "no GNU parallel line in the README"
mkdir -p "$out/readme/bin" && ln -sf "$(realpath "$hs")" "$out/readme/bin/hillshadow" && ln -s ../dem_tiles "$out/readme/dem_tiles"
(cd "$out/readme" && PATH="$out/readme/bin:$PATH" bash -c "set -euo pipefail; $line")
make -s -f "$src/scripts/tiles.mk" -j2 HILLSHADOW="$hs" TILES="$out/dem_tiles" OUT="$out/make" DATE=2026-06-21 TZ=Europe/Vilnius STEP=15m
for f in "$out"/make/*_sunhours.tif; do
  same_pixels "$f" "$out/readme/out/tiles/$(basename "$f")" || fail "the README's parallel line and tiles.mk differ on $(basename "$f")"
done
echo "ok: the README's GNU parallel line gives the same 9 files as tiles.mk"
