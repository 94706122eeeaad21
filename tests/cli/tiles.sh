#!/usr/bin/env bash
# Seamless tiles: a DEM cut into tiles, each tile computed with the tile folder (or a VRT of it)
# as --context, mosaicked with gdalbuildvrt, equals the run on the whole mosaic bit for bit —
# for mask, relief (with and without -compute_edges, multidirectional) and every series (a day, one --time)
# product; --srcwin and --projwin equal the cropped whole run; every output keeps its target's
# georeferencing (gdalinfo). Lights are fixed (grid azimuth, --pixel-size --force-pixel-size,
# series at a given --lat/--lon/--convergence) so that every tile uses the whole run's light.
# usage: tiles.sh HILLSHADOW OUT_DIR DEM TILE_X TILE_Y [CROP_W CROP_H]   (SERIES_STEP: default 30m)
set -euo pipefail
[ -f "$3" ] || { echo "skipped: $3 not found (the shared DEMs are absent)"; exit 77; }
hs=$1 out=$2/tiles_$(basename "$3" .tif) dem=$3 tx=$4 ty=$5
rm -rf "$out"; mkdir -p "$out/tiles" "$out/t"
fail() { echo "FAIL: $*"; exit 1; }

# The whole mosaic, cropped first when asked (so that the tiles divide it).
if [ $# -ge 7 ]; then gdal_translate -q -srcwin 0 0 "$6" "$7" "$dem" "$out/src.tif"; else cp "$dem" "$out/src.tif"; fi
read -r W H < <(gdalinfo -json "$out/src.tif" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
"$(dirname "$0")/../../scripts/cut-tiles.sh" "$out/src.tif" "$out/tiles" "$tx" "$ty"
tiles=("$out"/tiles/*.tif)
gdalbuildvrt -q "$out/tiles.vrt" "${tiles[@]}"
gdal_translate -q "$out/tiles.vrt" "$out/whole.tif"
echo "$(basename "$dem"): ${W}x${H} in ${#tiles[@]} tiles of ${tx}x${ty}"

# Pixels of two rasters (all bands), compared byte for byte after gdal_translate to raw.
same_pixels() {
  gdal_translate -q -of ENVI "$1" "$out/a.bin" && gdal_translate -q -of ENVI "$2" "$out/b.bin"
  cmp -s "$out/a.bin" "$out/b.bin"
}
# Size, geotransform (1e-9 of a pixel) and CRS of two rasters, as gdalinfo reads them.
same_georef() {
  python3 - "$1" "$2" <<'PY'
import json, subprocess, sys
def info(p):
    j = json.loads(subprocess.check_output(["gdalinfo", "-json", p]))
    return j["size"], j["geoTransform"], j["coordinateSystem"]["wkt"]
a, b = info(sys.argv[1]), info(sys.argv[2])
ok = a[0] == b[0] and a[2] == b[2] and all(abs(p - q) <= 1e-9 * abs(a[1][1]) for p, q in zip(a[1], b[1]))
sys.exit(0 if ok else 1)
PY
}
nodata_of() { gdalinfo "$1" | sed -n 's/.*NoData Value=//p'; }
georef_checked=0
run_tiles() {  # run_tiles LABEL CONTEXT_FORM COMMAND [ARGS...]; outputs $out/t/<tile>.tif
  local label=$1 form=$2 cmd=$3; shift 3
  georef_checked=$((georef_checked + 1))  # the georeferencing of the first run's outputs (one writer for all)
  rm -f "$out"/t/*
  for t in "${tiles[@]}"; do
    local ctx=("${tiles[@]}")
    [ "$form" = vrt ] && ctx=("$out/tiles.vrt")
    "$hs" "$cmd" "$t" "$out/t/$(basename "$t")" "$@" -q --context "${ctx[@]}" || fail "$label: $cmd failed on $t"
    [ $georef_checked -gt 1 ] || same_georef "$t" "$out/t/$(basename "$t")" ||
      fail "$label: georeferencing of $(basename "$t") differs from the tile's"
  done
  gdalbuildvrt -q -overwrite "$out/mosaic.vrt" "$out"/t/*.tif
}
compare_whole() {  # compare_whole LABEL COMMAND [ARGS...]
  local label=$1 cmd=$2; shift 2
  "$hs" "$cmd" "$out/whole.tif" "$out/whole_out.tif" "$@" -q
  same_pixels "$out/mosaic.vrt" "$out/whole_out.tif" || fail "$label: the tiled mosaic differs from the whole run"
  [ "$(nodata_of "$out/whole_out.tif")" = "$(nodata_of "$out/t/$(basename "${tiles[0]}")")" ] || fail "$label: nodata differs from the whole run's"
  echo "ok: $label"
}

fixed=(--pixel-size 70,90 --force-pixel-size)
lights=("100 2" "135 3.5" "200 5" "260 7" "300 10" "10 20" "45 35" "170 60")
for l in "${lights[@]}"; do
  set -- $l
  run_tiles "mask az $1 alt $2" list mask --grid-azimuth "$1" --altitude "$2" "${fixed[@]}"
  compare_whole "mask az $1 alt $2 (tile list)" mask --grid-azimuth "$1" --altitude "$2" "${fixed[@]}"
done
run_tiles "mask vrt" vrt mask --grid-azimuth 77 --altitude 4 "${fixed[@]}"
compare_whole "mask az 77 alt 4 (VRT context)" mask --grid-azimuth 77 --altitude 4 "${fixed[@]}"
run_tiles "relief" vrt relief -az 120 -alt 6 -compute_edges -s 1 "${fixed[@]}"
compare_whole "relief -compute_edges (VRT context)" relief -az 120 -alt 6 -compute_edges -s 1 "${fixed[@]}"
run_tiles "relief" list relief -az 290 -alt 3 -multidirectional -s 1 "${fixed[@]}"
compare_whole "relief -multidirectional, no -compute_edges (tile list)" relief -az 290 -alt 3 -multidirectional -s 1 "${fixed[@]}"
# Horizons and sky view read the whole context (unlimited distance): each tile with the whole
# mosaic as context equals the whole run, flat and on the real Earth. A flat frame's true
# azimuths are grid ones at the target centre's convergence: fixed by --convergence here.
run_tiles "horizon" vrt horizon --grid-azimuth 30 --grid-azimuth 200 "${fixed[@]}"
compare_whole "horizon, 2 grid directions (VRT context)" horizon --grid-azimuth 30 --grid-azimuth 200 "${fixed[@]}"
run_tiles "skyview" list skyview --directions 4 --convergence 0.5 "${fixed[@]}"
compare_whole "skyview, 4 directions (tile list)" skyview --directions 4 --convergence 0.5 "${fixed[@]}"
run_tiles "horizon (real Earth)" vrt horizon --azimuth 20 --azimuth 250
compare_whole "horizon on the real Earth (VRT context)" horizon --azimuth 20 --azimuth 250
run_tiles "skyview (real Earth)" vrt skyview --directions 3 --products svf,skyfactor
compare_whole "skyview on the real Earth (VRT context)" skyview --directions 3 --products svf,skyfactor

# The real Earth (no forced pixel size): each tile's frames are the whole run's, the lattice being
# anchored to the CRS; the sun from the clock at each frame's anchor (a low one, mid-morning and
# evening on the equinox, in the DEM's own solar time), or a fixed direction seen from one place.
lon=$(gdalinfo -json "$out/src.tif" | python3 -c 'import json,sys
c=json.load(sys.stdin)["wgs84Extent"]["coordinates"][0]; print(sum(p[0] for p in c[:4]) / 4)')
for solar in 6.4 10 17.6; do
  when=$(python3 -c "import sys; m=round(($solar - $lon / 15) * 60) % 1440; print('2026-03-20T%02d:%02dZ' % (m // 60, m % 60))")
  run_tiles "mask real Earth --time $when" list mask --time "$when"
  compare_whole "mask real Earth --time $when (tile list)" mask --time "$when"
done
run_tiles "relief real Earth" vrt relief --time "$when" -compute_edges
compare_whole "relief --time $when, the real Earth's cast shadows (VRT context)" relief --time "$when" -compute_edges
run_tiles "mask real Earth fixed light" vrt mask --azimuth 100 --altitude 3 --lat 44 --lon 5
compare_whole "mask real Earth --azimuth 100 --altitude 3 seen from 44 N 5 E (VRT context)" mask --azimuth 100 --altitude 3 --lat 44 --lon 5

# series: every product of a day (about 30 lights, sunrise and sunset included).
sun=(--date 2026-06-21 --step "${SERIES_STEP:-30m}" --lat 44.2 --lon 5.3 --convergence 0.7 "${fixed[@]}" --products masks,sunhours,firstlight,lastlight)
"$hs" series "$out/whole.tif" -o "$out/whole_day" "${sun[@]}" -q
rm -rf "$out/day"; mkdir -p "$out/day"
for t in "${tiles[@]}"; do
  "$hs" series "$t" -o "$out/day/$(basename "$t" .tif)" "${sun[@]}" -q --context "${tiles[@]}" || fail "series failed on $t"
done
for p in masks sunhours firstlight lastlight; do
  gdalbuildvrt -q -overwrite "$out/day_$p.vrt" "$out"/day/*_$p.tif
  same_pixels "$out/day_$p.vrt" "$out/whole_day_$p.tif" || fail "series $p: the tiled mosaic differs from the whole run"
done
echo "ok: series masks, sunhours, firstlight, lastlight ($(gdalinfo "$out/whole_day_masks.tif" | grep -c '^Band ') samples)"

# The real Earth's day: no fixed place, no forced pixel size; every product, beam, incidence and
# the sky's included (each pixel's frame's sun, the DNI and the sky at its own height, the sky
# view read through the context), equals the whole run.
earth_day=(--date 2026-06-21 --tz UTC --step "${SERIES_STEP:-30m}" --directions 3
           --products masks,sunhours,firstlight,lastlight,beam,incidence,diffuse,reflected,global)
"$hs" series "$out/whole.tif" -o "$out/whole_earth" "${earth_day[@]}" -q
rm -rf "$out/earth"; mkdir -p "$out/earth"
for t in "${tiles[@]}"; do
  "$hs" series "$t" -o "$out/earth/$(basename "$t" .tif)" "${earth_day[@]}" -q --context "$out/tiles.vrt" || fail "real-Earth series failed on $t"
done
for p in masks sunhours firstlight lastlight beam incidence diffuse reflected global; do
  gdalbuildvrt -q -overwrite "$out/earth_$p.vrt" "$out"/earth/*_$p.tif
  same_pixels "$out/earth_$p.vrt" "$out/whole_earth_$p.tif" || fail "real-Earth series $p: the tiled mosaic differs from the whole run"
done
echo "ok: real-Earth series masks, sunhours, firstlight, lastlight, beam, incidence, diffuse, reflected, global ($(gdalinfo "$out/whole_earth_masks.tif" | grep -c '^Band ') samples)"

# One instant's irradiances (series --time, W/m2) at a low morning sun, the day's third sample
# (wherever the DEM is): the same.
when=$(gdalinfo "$out/whole_earth_masks.tif" | grep -A1 '^Band 3 ' | sed -n 's/.*Description = //p')
instant=(--time "$when" --directions 3 --products masks,beam,incidence,diffuse,reflected,global)
"$hs" series "$out/whole.tif" -o "$out/whole_instant" "${instant[@]}" -q
rm -rf "$out/instant"; mkdir -p "$out/instant"
for t in "${tiles[@]}"; do
  "$hs" series "$t" -o "$out/instant/$(basename "$t" .tif)" "${instant[@]}" -q --context "$out/tiles.vrt" || fail "series --time failed on $t"
done
for p in masks beam incidence diffuse reflected global; do
  gdalbuildvrt -q -overwrite "$out/instant_$p.vrt" "$out"/instant/*_$p.tif
  same_pixels "$out/instant_$p.vrt" "$out/whole_instant_$p.tif" || fail "series --time $p: the tiled mosaic differs from the whole run"
done
lit=$(gdalinfo -stats "$out/whole_instant_beam.tif" | sed -n 's/.*STATISTICS_MAXIMUM=//p')
awk -v m="$lit" 'BEGIN { exit !(m > 0) }' || fail "series --time $when: no beam anywhere (the sun should be up)"
echo "ok: real-Earth series --time $when masks, beam, incidence, diffuse, reflected, global (beam up to $lit W/m2)"

# --srcwin and --projwin: a window of the whole DEM, the rest of it as context.
read -r X0 Y0 WW WH <<<"$((W / 3 + 1)) $((H / 4 + 3)) $((W / 3)) $((H / 2))"
for l in "100 3" "250 8"; do
  set -- $l
  "$hs" mask "$out/whole.tif" "$out/whole_m.tif" --grid-azimuth "$1" --altitude "$2" "${fixed[@]}" -q
  gdal_translate -q -srcwin $X0 $Y0 $WW $WH "$out/whole_m.tif" "$out/crop.tif"
  "$hs" mask "$out/whole.tif" "$out/win.tif" --grid-azimuth "$1" --altitude "$2" "${fixed[@]}" -q --srcwin $X0 $Y0 $WW $WH
  same_pixels "$out/crop.tif" "$out/win.tif" || fail "--srcwin differs from the cropped whole run (az $1 alt $2)"
  same_georef "$out/crop.tif" "$out/win.tif" || fail "--srcwin georeferencing differs from gdal_translate -srcwin's"
done
read -r ULX ULY LRX LRY < <(gdalinfo -json "$out/crop.tif" | python3 -c '
import json,sys; j=json.load(sys.stdin); g=j["geoTransform"]; w,h=j["size"]
print(g[0], g[3], g[0]+w*g[1], g[3]+h*g[5])')
"$hs" mask "$out/whole.tif" "$out/projwin.tif" --grid-azimuth 250 --altitude 8 "${fixed[@]}" -q --projwin $ULX $ULY $LRX $LRY
same_pixels "$out/crop.tif" "$out/projwin.tif" || fail "--projwin differs from the cropped whole run"
echo "ok: --srcwin and --projwin equal the cropped whole run"
