#!/usr/bin/env bash
# Writes into DIR the inputs that the README's examples name, made from the bundled sample DEM
# (or SAMPLE): what scripts/demo.sh leaves in out/examples/ and what cli.readme_examples runs
# the examples on, so that the README, the demo and the test agree on one list.
#   dem.tif       the sample DEM (geographic, Int16 metres)
#   heights.exr   the same heights as a float OpenEXR with no georeferencing
#   dem_tiles/    four tiles of it, t_00_00.tif .. t_01_01.tif (scripts/cut-tiles.sh)
#   dem_tiles.vrt their VRT (gdalbuildvrt), the --context of the tile examples
#   points.csv    two id,lon,lat,height_above_ground points on it
#   out/          an empty folder for the examples' outputs
# usage: scripts/example-inputs.sh DIR [SAMPLE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dir=$1 sample=${2:-$here/../tests/data/jacksboro_fault_3as.tif}
mkdir -p "$dir/out"
cp "$sample" "$dir/dem.tif"
# OpenImageIO reads the Int16 sample as normalised floats: scale back to metres.
oiiotool "$sample" --ch 0 --mulc 32767 -d float -o "$dir/heights.exr"
rm -rf "$dir/dem_tiles"
"$here/cut-tiles.sh" "$sample" "$dir/dem_tiles" 202 172 >/dev/null  # t_00_00 .. t_01_01
(cd "$dir" && gdalbuildvrt -q -overwrite dem_tiles.vrt dem_tiles/*.tif)
printf 'id,lon,lat,height_above_ground\nridge,-84.25,36.60,0\nvalley,-84.15,36.52,2\n' >"$dir/points.csv"
