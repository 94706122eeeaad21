#!/usr/bin/env bash
# Daily hours of direct sun for every day of a month: one Float32 GeoTIFF per day, named
# PREFIX_YYYYMMDD_sunhours.tif, from one `hillshadow series --date-range` run (the DEM is read
# once and the light vectors of every day are planned up front).
# usage: [STEP=15m] scripts/month-sunhours.sh DEM YYYY-MM OUT_DIR [extra series options, e.g. --tz Europe/Vilnius]
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 DEM YYYY-MM OUT_DIR [series options]" >&2; exit 2; }
dem=$1 month=$2 out=$3; shift 3
hillshadow=${HILLSHADOW:-hillshadow}
last=$(date -d "$month-01 +1 month -1 day" +%d)
mkdir -p "$out"
"$hillshadow" series "$dem" --date-range "$month-01..$month-$last" --step "${STEP:-15m}" --products sunhours \
  -o "$out/$(basename "${dem%.*}")" "$@"
ls "$out"/*_sunhours.tif | wc -l | xargs echo "month-sunhours: daily sun-hours rasters in $out:"
