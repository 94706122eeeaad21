#!/usr/bin/env bash
# Writes into DIR the inputs that the README's examples name, made from the bundled sample DEM
# (or SAMPLE): what scripts/demo.sh leaves in out/examples/ and what cli.readme_examples runs
# the examples on, so that the README, the demo and the test agree on one list.
#   dem.tif       the sample DEM (geographic, Int16 metres)
#   heights.exr   the same heights as a float OpenEXR with no georeferencing
#   dem_tiles/    four tiles of it, t_00_00.tif .. t_01_01.tif (scripts/cut-tiles.sh)
#   dem_tiles.vrt their VRT (gdalbuildvrt), the --context of the tile examples
#   points.csv    two id,lon,lat,height_above_ground points on it
#   weather.csv   a measured irradiance series stamped in UTC (time,dni,dhi every hour, GHI by closure,
#                 2026-06-20 to 2026-06-22: a clear day's shape, made up, not measured)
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
python3 - "$dir/weather.csv" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("time,dni,dhi\n")
    for hour in range(72):
        day, h = divmod(hour, 24)
        up = max(0.0, math.sin(math.pi * (h - 10) / 14)) if 10 <= h <= 24 else 0.0  # daylight in the Americas
        dni, dhi = 850 * up ** 0.3 if up else 0.0, 40 + 80 * up if up else 0.0
        f.write(f"2026-06-{20 + day:02d}T{h:02d}:00:00Z,{dni:.1f},{dhi:.1f}\n")
PY
