#!/usr/bin/env bash
# `hillshadow relief --no-cast-shadows` against the real `gdaldem hillshade` with the same
# options, read back by GDAL (gdal_translate -of XYZ): every pixel within +-1 and >= 99.9 %
# identical (the issue's tolerance; in practice 100 %). Also: cast shadows only darken.
# usage: relief_matches_gdaldem.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/relief
mkdir -p "$out"
compare() {  # label, then the options in gdaldem's spelling (shared by both tools)
  local label=$1; shift
  "$hs" relief "$dem" "$out/hs.tif" --no-cast-shadows -q "$@"
  gdaldem hillshade "$dem" "$out/gd.tif" -q "$@"
  gdal_translate -q -of XYZ "$out/hs.tif" "$out/hs.xyz"
  gdal_translate -q -of XYZ "$out/gd.tif" "$out/gd.xyz"
  paste -d' ' "$out/hs.xyz" "$out/gd.xyz" | awk -v label="$label" '
    { d = $3 - $6; if (d < 0) d = -d; if (d > max) max = d; if (d == 0) same++; n++ }
    END { frac = same / n; printf "%s: max |diff| %d, identical %.4f %%\n", label, max, 100 * frac
          if (max > 1 || frac < 0.999) exit 1 }'
}
# gdaldem 3.6 refuses -az with -multidirectional and -alt with -igor.
light_for() { case $1 in -multidirectional) echo "-alt 25" ;; -igor) echo "-az 110" ;; *) echo "-az 110 -alt 25" ;; esac; }
for alg in Horn ZevenbergenThorne; do
  for mode in "" -combined -multidirectional -igor; do
    compare "$alg ${mode:-plain}" -alg $alg $mode -s 111120 $(light_for "$mode")
    compare "$alg ${mode:-plain} -compute_edges" -alg $alg $mode -s 111120 -compute_edges
  done
done
"$hs" relief "$dem" "$out/cast.tif" -s 111120 -az 110 -alt 8 -q
"$hs" relief "$dem" "$out/local.tif" -s 111120 -az 110 -alt 8 --no-cast-shadows -q
gdal_translate -q -of XYZ "$out/cast.tif" "$out/cast.xyz"
gdal_translate -q -of XYZ "$out/local.tif" "$out/local.xyz"
paste -d' ' "$out/cast.xyz" "$out/local.xyz" | awk '
  { if ($3 > $6) brighter++; if ($3 < $6) darker++ }
  END { printf "cast shadows: %d pixels darker, %d brighter\n", darker, brighter; if (brighter > 0 || darker == 0) exit 1 }'
