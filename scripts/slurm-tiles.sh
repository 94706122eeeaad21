#!/usr/bin/env bash
# A Slurm job array over a folder of DEM tiles: one array task per tile, each with the whole
# folder as --context (seamless shadows), then a mosaic once every task has finished.
#
#   sbatch --array=0-$(( $(ls dem_tiles/*.tif | wc -l) - 1 )) scripts/slurm-tiles.sh dem_tiles out 2026-06-21
#   # when the array is done (or chain it: sbatch --dependency=afterok:<array job id> ...):
#   gdalbuildvrt out/sunhours.vrt out/*_sunhours.tif
#
# Each task writes its products atomically, so a task that is cancelled or runs out of time
# leaves no partial raster; resubmitting the array skips the tiles already done.
#SBATCH --job-name=hillshadow-tiles
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=01:00:00
set -euo pipefail
tiles_dir=${1:?usage: slurm-tiles.sh TILES_DIR OUT_DIR DATE [series options...]}
out=${2:?usage: slurm-tiles.sh TILES_DIR OUT_DIR DATE [series options...]}
date=${3:?usage: slurm-tiles.sh TILES_DIR OUT_DIR DATE [series options...]}
shift 3
tiles=("$tiles_dir"/*.tif)
tile=${tiles[${SLURM_ARRAY_TASK_ID:?run this with sbatch --array}]}
product="$out/$(basename "$tile" .tif)_sunhours.tif"
[ -e "$product" ] && { echo "$product: already done"; exit 0; }
mkdir -p "$out"
exec "${HILLSHADOW:-hillshadow}" series "$tile" --date "$date" --step 15m --products sunhours --outdir "$out" \
  --threads "${SLURM_CPUS_PER_TASK:-0}" -q "$@" --context "${tiles[@]}"
