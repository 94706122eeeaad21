#!/usr/bin/env bash
# A Slurm job array over a folder of DEM tiles: one array task per tile, each with the tile
# folder's VRT as --context (seamless shadows; a job reads only the tiles its reach meets, so
# its cost does not grow with the folder), then a mosaic once every task has finished.
#
#   gdalbuildvrt -q dem_tiles/context.vrt dem_tiles/*.tif     # once, before the array
#   sbatch --array=0-$(( $(ls dem_tiles/*.tif | wc -l) - 1 )) scripts/slurm-tiles.sh dem_tiles out 2026-06-21
#   # when the array is done (or chain it: sbatch --dependency=afterok:<array job id> ...):
#   gdalbuildvrt out/sunhours.vrt out/*_sunhours.tif
#
# The defaults below fit a small node for tiles of a mosaic with --max-distance 30000 (which a
# continent-wide mosaic needs: see the README's "A continent on paper"): 1 core and 2 GB hold a
# day's sun hours of a 3601^2 1" tile with its 3x3 context on the real Earth (1.3 GB measured;
# the job's own memory check asks 1.8 GB). The full reach needs --mem=3G (1.9 GB measured, 2.5 GB
# checked; under --flat-earth 1.2 GB). Override them on the
# command line, which wins over the #SBATCH lines, e.g.
# `sbatch --cpus-per-task=4 --mem=8G --array=... scripts/slurm-tiles.sh ...`. To size a task,
# ask one tile's job with --dry-run (no computation): it prints the window the job reads and
# its peak memory estimate as JSON, e.g.
#   hillshadow series dem_tiles/t_00_00.tif --date 2026-06-21 --step 15m --products sunhours --context dem_tiles/context.vrt --dry-run A task that asks for more than any node has pends forever (squeue's
# reason: PartitionConfig or Resources).
# Extra arguments go to `hillshadow series` (e.g. --tz Europe/Vilnius, or a fixed light).
# Each task writes its products atomically, so a task that is cancelled or runs out of time
# leaves no partial raster; resubmitting the array skips the tiles already done.
#SBATCH --job-name=hillshadow-tiles
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
set -euo pipefail
usage="usage: slurm-tiles.sh TILES_DIR OUT_DIR DATE [series options...]"
tiles_dir=${1:?$usage} out=${2:?$usage} date=${3:?$usage}
shift 3
context=${CONTEXT:-$tiles_dir/context.vrt}
[ -f "$context" ] || { echo "slurm-tiles.sh: $context not found: build it once with gdalbuildvrt -q $context $tiles_dir/*.tif" >&2; exit 1; }
tiles=("$tiles_dir"/*.tif)
tile=${tiles[${SLURM_ARRAY_TASK_ID:?run this with sbatch --array}]}
product="$out/$(basename "$tile" .tif)_sunhours.tif"
[ -e "$product" ] && { echo "$product: already done"; exit 0; }
mkdir -p "$out"
exec "${HILLSHADOW:-hillshadow}" series "$tile" --date "$date" --step "${STEP:-15m}" --products sunhours --outdir "$out" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" -q "$@" --context "$context"
