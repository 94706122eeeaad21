#!/usr/bin/env bash
# Fresh Debian 12 machine to a shadow mask of the bundled sample DEM: dependencies, Release
# build, then `hillshadow mask` at a low morning sun. Outputs go to ./out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
dem=tests/data/jacksboro_fault_3as.tif
build/hillshadow mask "$dem" out/jacksboro_mask.tif --azimuth 110 --altitude 8
gdal_translate -q -of PNG -scale 0 1 230 40 out/jacksboro_mask.tif out/jacksboro_mask.png  # light = sunlit
echo "demo: wrote $(pwd)/out/jacksboro_mask.tif (GeoTIFF: 1 = shadow, 0 = sunlit, 255 = nodata)"
echo "demo: wrote $(pwd)/out/jacksboro_mask.png (quick look)"
