#!/usr/bin/env bash
# `hillshadow series` products equal composing `hillshadow mask --time <band description>`:
# each multi-band mask band, and the sun hours (midpoint rule) rebuilt from the bands.
# Also a polar night and a midnight-sun day (--lat 78.2 overrides the place).
# With SHARED_DEM_DIR, the band check runs on several real DEMs and days too.
# usage: series_matches_mask.sh HILLSHADOW DEM OUT_DIR [SHARED_DEM_DIR]
set -euo pipefail
hs=$1 dem=$2 out=$3/series shared=${4:-}
rm -rf "$out"; mkdir -p "$out"
"$hs" series "$dem" --date 2026-06-21 --tz America/New_York --from 06:00 --to 09:00 --step 30m \
  --products masks,sunhours,firstlight,lastlight -o "$out/day" -q
bands=$(gdalinfo "$out/day_masks.tif" | grep -c '^Band ')
[ "$bands" -eq 7 ] || { echo "FAIL: $bands bands, expected 7"; exit 1; }
for b in 1 4 7; do
  t=$(gdalinfo "$out/day_masks.tif" | grep -A1 "^Band $b " | sed -n 's/.*Description = //p')
  "$hs" mask "$dem" "$out/m$b.tif" --time "$t" -q
  gdal_translate -q -of XYZ -b $b "$out/day_masks.tif" "$out/s$b.xyz"
  gdal_translate -q -of XYZ "$out/m$b.tif" "$out/m$b.xyz"
  cmp -s "$out/s$b.xyz" "$out/m$b.xyz" || { echo "FAIL: band $b ($t) differs from mask --time"; exit 1; }
  echo "ok: band $b = mask --time $t"
done
# Sun hours: weights 0.25 h at both ends, 0.5 h inside; rebuilt from the 7 bands.
for b in $(seq 1 7); do gdal_translate -q -of XYZ -b $b "$out/day_masks.tif" "$out/b$b.xyz"; done
gdal_translate -q -of XYZ "$out/day_sunhours.tif" "$out/hours.xyz"
paste -d' ' "$out"/b{1..7}.xyz "$out/hours.xyz" | awk '
  { w[1]=0.25; w[7]=0.25; h = 0; for (b = 1; b <= 7; b++) if ($(3*b) == 0) h += (b == 1 || b == 7) ? 0.25 : 0.5
    d = h - $24; if (d < 0) d = -d; if (d > 1e-4) bad++; n++ }
  END { printf "sun hours rebuilt from the masks: %d of %d pixels differ\n", bad, n; exit bad > 0 }'
# High latitude: no sample on a polar night (sun hours 0), the whole day under the midnight sun.
"$hs" series "$dem" --date 2026-12-21 --step 1h --lat 78.2 --lon 15.6 --products sunhours,firstlight -o "$out/polar" -q
max=$(gdalinfo -stats "$out/polar_sunhours.tif" | sed -n 's/.*STATISTICS_MAXIMUM=//p')
[ "$max" = "0" ] || { echo "FAIL: polar night has $max sun hours"; exit 1; }
"$hs" series "$dem" --date 2026-06-21 --step 2h --lat 78.2 --lon 15.6 --products masks -o "$out/msun" -q
bands=$(gdalinfo "$out/msun_masks.tif" | grep -c '^Band ')
[ "$bands" -eq 13 ] || { echo "FAIL: midnight sun gave $bands samples, expected 13 (00:00..24:00)"; exit 1; }
echo "ok: polar night 0 sun hours; midnight sun sampled over the whole day"

# Several DEMs (UTM south, geographic with nodata, PixelIsPoint) and days: first and last band.
if [ -n "$shared" ] && [ -d "$shared" ]; then
  for spec in "olinda_dem_utm25s.tif 2026-12-21 America/Recife" "luxembourg_elev_30as_nodata.tif 2026-03-20 Europe/Luxembourg" \
              "copernicus_grenoble_500.tif 2026-09-01 Europe/Paris"; do
    set -- $spec
    "$hs" series "$shared/$1" --date "$2" --tz "$3" --from 07:30 --to 18:30 --step 55m --products masks -o "$out/real" -q
    n=$(gdalinfo "$out/real_masks.tif" | grep -c '^Band ')
    for b in 1 $n; do
      t=$(gdalinfo "$out/real_masks.tif" | grep -A1 "^Band $b " | sed -n 's/.*Description = //p')
      "$hs" mask "$shared/$1" "$out/real_m.tif" --time "$t" -q
      gdal_translate -q -of XYZ -b $b "$out/real_masks.tif" "$out/real_s.xyz"
      gdal_translate -q -of XYZ "$out/real_m.tif" "$out/real_m.xyz"
      cmp -s "$out/real_s.xyz" "$out/real_m.xyz" || { echo "FAIL: $1 band $b ($t) differs from mask --time"; exit 1; }
    done
    echo "ok: $1 $2: bands 1 and $n = mask --time"
  done
fi
