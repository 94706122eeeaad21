#!/usr/bin/env bash
# Fresh Debian 12 machine to results on the bundled sample DEM: dependencies, Release build,
# installation of the binary and man page (cmake --install: /usr/local, or $PREFIX; with sudo
# when not root), then a shadow mask, shaded relief with and without cast shadows (PNG previews
# to compare), and the hours of direct sun on the summer solstice. Outputs go to ./out/. It builds
# only the program and its OpenImageIO module (scripts/test.sh builds the rest). After it, the
# README's examples run as written in out/examples/, which holds the inputs they name
# (`hillshadow` is on PATH, `man hillshadow` works).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target hillshadow --target hillshadow_oiio
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo cmake --install build ${PREFIX:+--prefix "$PREFIX"} >/dev/null
installed=$(grep '/bin/hillshadow$' build/install_manifest.txt)
man_page=$(grep '/man1/hillshadow.1$' build/install_manifest.txt)
mkdir -p out
hs=build/hillshadow dem=tests/data/jacksboro_fault_3as.tif
low_sun=(--grid-azimuth 110 --altitude 6 -s 111120 -q)
$hs mask "$dem" out/jacksboro_mask.tif --time 2026-06-21T07:00 --tz America/New_York -q
$hs relief "$dem" out/jacksboro_relief.tif "${low_sun[@]}"
$hs relief "$dem" out/jacksboro_relief_cast_shadows.png "${low_sun[@]}"
$hs relief "$dem" out/jacksboro_relief_local_only.png --no-cast-shadows "${low_sun[@]}"
$hs series "$dem" --date 2026-06-21 --tz America/New_York --step 15m --outdir out -q
scripts/example-inputs.sh out/examples "$dem"
echo "demo: outputs in $(pwd)/out/:"
echo "  jacksboro_mask.tif                  cast shadows at 07:00 on 21 June (1 = shadow, 0 = sunlit, 255 = nodata)"
echo "  jacksboro_relief.tif                shaded relief with exact cast shadows (GeoTIFF, Byte, as gdaldem)"
echo "  jacksboro_relief_cast_shadows.png   the same as a picture, sun at 6 degrees from the east-south-east"
echo "  jacksboro_relief_local_only.png     gdaldem-style shading of the same light, without cast shadows"
echo "  jacksboro_fault_3as_sunhours.tif    hours of direct sun on 21 June, per pixel"
echo "  jacksboro_fault_3as_firstlight.tif  terrain sunrise (local clock hours), _lastlight.tif terrain sunset"
echo "  examples/                           the inputs of the README's examples: cd out/examples and run them"
echo "demo: installed $installed ($("$installed" --version)) and $man_page (man hillshadow)"
on_path=$(command -v hillshadow || true)
[ "$on_path" = "$installed" ] || echo "demo: note: 'hillshadow' on PATH is ${on_path:-nothing}; add $(dirname "$installed") to PATH"
