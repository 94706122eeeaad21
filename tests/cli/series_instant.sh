#!/usr/bin/env bash
# `hillshadow series --time T`: one instant's irradiances in W/m2. Each product equals, pixel for
# pixel, the day series of the single sample T that weighs one hour (--from T --to T+1h with a
# 2 h step: one sample, its weight the whole hour), on the real Earth and with --flat-earth;
# its masks band equals `mask --time T`; the bands say what they hold; the products of days are
# refused, as are the options of days.
# usage: series_instant.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/series_instant
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
same_pixels() {  # two single-band rasters, compared by GDAL's text of every pixel
  gdal_translate -q -of XYZ "$1" "$out/a.xyz"
  gdal_translate -q -of XYZ "$2" "$out/b.xyz"
  cmp -s "$out/a.xyz" "$out/b.xyz"
}
products=beam,incidence,diffuse,reflected,global
for model in "" --flat-earth; do
  "$hs" series "$dem" --time 2026-06-21T10:00 --tz America/Chicago --products masks,$products -o "$out/inst" -q $model
  "$hs" series "$dem" --date 2026-06-21 --tz America/Chicago --from 10:00 --to 11:00 --step 2h --products masks,$products \
    -o "$out/day" -q $model
  [ "$(gdalinfo "$out/day_masks.tif" | grep -c '^Band ')" -eq 1 ] || fail "the day has more than one sample"
  for p in masks ${products//,/ }; do
    same_pixels "$out/inst_$p.tif" "$out/day_$p.tif" || fail "$p at the instant differs from the day's one-hour sample ($model)"
  done
  "$hs" mask "$dem" "$out/mask.tif" --time 2026-06-21T10:00 --tz America/Chicago -q $model
  same_pixels "$out/inst_masks.tif" "$out/mask.tif" || fail "the instant's mask differs from mask --time ($model)"
  echo "ok: the instant equals the day's one-hour sample and mask --time ${model:-(real Earth)}"
done
gdalinfo "$out/inst_global.tif" | grep -q "Description = global irradiance, W/m2, at 2026-06-21T10:00:00-05:00" ||
  fail "the global band does not say what it holds"
gdalinfo "$out/inst_incidence.tif" | grep -q "Description = cosine of the beam's incidence at 2026-06-21T10:00:00-05:00" ||
  fail "the incidence band does not say what it holds"
# The default product is global; a clear June morning gives hundreds of W/m2 on the terrain.
"$hs" series "$dem" --time 2026-06-21T15:00Z -o "$out/default" -q
[ -f "$out/default_global.tif" ] && [ "$(ls "$out"/default_* | wc -l)" -eq 1 ] || fail "the default products are not global alone"
mean=$(gdalinfo -stats "$out/default_global.tif" | sed -n 's/.*STATISTICS_MEAN=//p')
awk -v m="$mean" 'BEGIN { exit !(m > 300 && m < 1100) }' || fail "mean global irradiance $mean W/m2 at noon in June"
echo "ok: default global, mean $mean W/m2"
# What an instant does not have.
expect_refused() {  # expected message, then the arguments
  local want=$1; shift
  if msg=$("$hs" series "$dem" "$@" -o "$out/no" -q 2>&1); then fail "accepted: $*"; fi
  grep -q -- "$want" <<<"$msg" || fail "'$*' said: $msg"
  ls "$out"/no_* >/dev/null 2>&1 && fail "'$*' wrote a file"
  return 0
}
expect_refused "sunhours, firstlight and lastlight need a day" --time 2026-06-21T15:00Z --products sunhours
expect_refused "excludes" --time 2026-06-21T15:00Z --step 1h
expect_refused "excludes" --time 2026-06-21T15:00Z --date 2026-06-21
expect_refused "excludes" --time 2026-06-21T15:00Z --from 10:00
expect_refused "has no UTC offset" --time 2026-06-21T15:00
expect_refused "step is required\|--step" --date 2026-06-21
echo "ok: the products and options of days are refused with --time"
