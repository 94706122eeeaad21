#!/usr/bin/env bash
# The beam of `hillshadow series` against GRASS r.sun's beam irradiation (mode 2, a whole day)
# on a shared UTM DEM: the same day, place, Linke turbidity and a 3-minute step in both. The
# differences that come from the models are measured, printed (lines "rsun: ...") and bounded,
# not hidden; rsun_compare.py explains them. Each tool runs twice, with its terrain shadows and
# without (hillshadow --above-ground 100000, r.sun -p), so that "sunlit all day" is known pixel
# by pixel in both and the models can be compared apart from the shadows.
# usage: rsun_compare.sh HILLSHADOW OUT_DIR SHARED_DEM_DIR
#   (exit 77 = skipped: no shared DEM folder, or no GRASS unless HILLSHADOW_REQUIRE_TOOLS=1)
set -euo pipefail
hs=$1 out=$2/rsun shared=$3
dem=$shared/ventoux_srtm3_utm31n_90m.tif
[ -f "$dem" ] || { echo "skipped: $dem not found (the shared DEMs are absent)"; exit 77; }
if ! command -v grass >/dev/null 2>&1; then
  if [ "${HILLSHADOW_REQUIRE_TOOLS:-}" = "1" ]; then
    echo "FAIL: grass (grass-core) not installed, and HILLSHADOW_REQUIRE_TOOLS=1 requires it"; exit 1
  fi
  echo "skipped: grass (grass-core) not installed"; exit 77
fi
rm -rf "$out"; mkdir -p "$out/home"
start=$SECONDS

# Mont Ventoux's summit ridge and the valleys around it: 200 x 200 pixels of 90 m (18 km),
# 220..1900 m, no nodata. The same cropped file goes to both tools, so that neither sees terrain outside it.
x0=130 y0=900 w=200 h=200
gdal_translate -q -srcwin "$x0" "$y0" "$w" "$h" "$dem" "$out/dem.tif"
# One pixel more on every side for r.slope.aspect only, so that r.sun has the slope of the
# crop's outer ring too (without it that ring would be nodata to r.sun, and a nodata cell ends
# its shadow rays: the ring would cast no shadow there, unlike in hillshadow).
gdal_translate -q -srcwin $((x0 - 1)) $((y0 - 1)) $((w + 2)) $((h + 2)) "$dem" "$out/dem_ring.tif"
# The day: a solstice, when the declination hardly changes within the day (r.sun holds one
# declination for the whole day; hillshadow computes the sun at every sample). Day of the year
# for r.sun from the same date; its step in hours (3 minutes).
date=2026-06-21 linke=3.0 step_h=0.05
doy=$(date -u -d "$date" +%-j)

"$hs" series "$out/dem.tif" --date "$date" --tz Europe/Paris --step 3m --linke $linke \
  --products sunhours,beam -o "$out/hs" -q
# The sky's light of the same day (rsun_sky_compare.py): isotropic, the model closest to r.sun's
# on open ground, and the default perez; the sky view (skyfactor) that weighs them.
for model in isotropic perez; do
  "$hs" series "$out/dem.tif" --date "$date" --tz Europe/Paris --step 3m --linke $linke \
    --products diffuse,reflected,global --diffuse-model $model -o "$out/hs_$model" -q
done
"$hs" skyview "$out/dem.tif" "$out/hs_skyview.tif" --products skyfactor -q
# The same beam with no terrain shadow: every pixel tested 100 km above the ground (the normals
# stay the ground's), so that "never terrain-shadowed" is known pixel by pixel for hillshadow.
"$hs" series "$out/dem.tif" --date "$date" --tz Europe/Paris --step 3m --linke $linke \
  --products beam --above-ground 100000 -o "$out/hs_open" -q

# GRASS in a throwaway location made from the DEM (its CRS and region), with its own HOME so
# that no configuration outside OUT_DIR is read or written. r.sun derives each pixel's
# latitude and longitude from the location's CRS. Mode 2 (no time=) integrates over the solar
# day, from its own sunrise to its own sunset, whatever the time zone: civil_time (which needs a
# longitude raster) only places mode 1's single instant, so it is not given.
export HOME=$out/home
grass -c "$out/dem.tif" "$out/grassdb/loc" -e >"$out/grass.log" 2>&1
cat >"$out/rsun_job.sh" <<EOF
set -euo pipefail
r.in.gdal -o input="$out/dem.tif" output=dem --quiet
r.in.gdal -o input="$out/dem_ring.tif" output=dem_ring --quiet
# Horn's slope and aspect (degrees; aspect counter-clockwise from east, 0 where flat): what
# r.sun expects; on the larger grid, then r.sun on the crop's (the same cells).
g.region raster=dem_ring
r.slope.aspect elevation=dem_ring slope=slope aspect=aspect --quiet
g.region raster=dem
r.sun elevation=dem slope=slope aspect=aspect linke_value=$linke day=$doy step=$step_h \
  beam_rad=beam insol_time=insol diff_rad=diff refl_rad=refl glob_rad=glob --quiet
r.sun -p elevation=dem slope=slope aspect=aspect linke_value=$linke day=$doy step=$step_h \
  beam_rad=beam_open --quiet
r.info -h beam >"$out/rsun_history.txt"
for m in beam insol beam_open slope aspect diff refl glob; do
  r.out.gdal -c input=\$m output="$out/rs_\$m.tif" format=GTiff type=Float32 --quiet
done
EOF
grass "$out/grassdb/loc/PERMANENT" --exec bash "$out/rsun_job.sh" >>"$out/grass.log" 2>&1 ||
  { echo "FAIL: GRASS r.sun did not run:"; tail -20 "$out/grass.log"; exit 1; }
grep -E 'Declination|Extraterrestrial|Sunrise|Sunset|Latitude' "$out/rsun_history.txt" | sed 's/^ */rsun: r.sun history: /'

# Every raster as raw Float32 (native byte order, ENVI), read by the plain-Python comparison.
for r in hs_beam hs_sunhours hs_open_beam rs_beam rs_insol rs_beam_open rs_slope rs_aspect dem \
         rs_diff rs_refl rs_glob hs_isotropic_diffuse hs_isotropic_reflected hs_isotropic_global \
         hs_perez_diffuse hs_perez_reflected hs_perez_global hs_skyview; do
  gdal_translate -q -of ENVI -ot Float32 "$out/$r.tif" "$out/$r.f32"
done
status=0
python3 "$(dirname "$0")/rsun_compare.py" "$out" "$doy" "$linke" || status=$?
python3 "$(dirname "$0")/rsun_sky_compare.py" "$out" || status=$?
echo "rsun: run time $((SECONDS - start)) s"
exit $status
