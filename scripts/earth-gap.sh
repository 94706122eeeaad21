#!/usr/bin/env bash
# How far hillshadow's masks are from the real Earth: the independent oracle
# (tests/oracle/earth_oracle.py: each pixel's ray a straight line in Earth-centred coordinates
# along the sun's one direction, optionally refracted, every sample taken back to the grid
# through PROJ) against `hillshadow mask` on three shared DEMs of about 100 km, at suns of 3, 5,
# 10 and 20 degrees. Prints one Markdown row per case: pixels whose shadow state differs, how
# many of them beyond the tie tolerance, and their |clearance| (median / max, metres).
# Measures, asserts nothing (the flat-model checks of the same oracle are CTest's oracle.*).
# usage: scripts/earth-gap.sh [SAMPLES] [REFRACTION_K]     (default 20000 pixels, K = 0)
set -euo pipefail
cd "$(dirname "$0")/.."
samples=${1:-20000} k=${2:-0}
dems=../shared/data/dem
[ -x build/hillshadow ] || scripts/build.sh --target hillshadow --target hillshadow_oiio
echo "real-Earth oracle (K = $k, $samples random pixels, tie 0.5 m) vs hillshadow mask; $(nproc) cores, $(date -u +%FT%TZ)"
echo "| DEM | sun az / alt | hillshadow shadow % | differ (% of pixels) | beyond tie | abs clearance median / max (m) |"
echo "|---|---|---|---|---|---|"
for dem in ventoux_srtm3_utm31n_90m srtm3_N42E001_pyrenees_voids srtm1_N48W125_olympic_halfvoid; do
  for alt in 3 5 10 20; do
    for az in 100 250; do
      python3 tests/oracle/earth_oracle.py --hillshadow build/hillshadow --dem "$dems/$dem.tif" --azimuth $az \
        --altitude $alt --samples "$samples" --refraction "$k" --sampler grid --row
    done
  done
done
