#!/usr/bin/env bash
# scripts/slurm-tiles.sh on a real one-node Slurm cluster (tests/cli/slurm_cluster.sh), as its
# usage lines say to run it, over 3x3 tiles of the sample DEM with a fixed light:
#  * one array task is cancelled (scancel) while it runs: it leaves no product and no
#    temporary file, and the other eight complete;
#  * the array resubmitted completes only what is missing (the eight others say "already
#    done"), and the mosaic equals the whole run pixel for pixel.
# Needs root and Debian's slurm-wlm and munge (scripts/install-deps.sh); without them it skips
# (77), or fails with HILLSHADOW_REQUIRE_TOOLS=1.
# usage: slurm_tiles.sh HILLSHADOW SOURCE_DIR SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$(realpath "$1") src=$(realpath "$2") sample=$3 work=$4/slurm_tiles
for tool in sbatch slurmctld slurmd munged; do
  command -v "$tool" >/dev/null && continue
  [ "${HILLSHADOW_REQUIRE_TOOLS:-}" = "1" ] && { echo "FAIL: $tool not installed (slurm-wlm, munge)"; exit 1; }
  echo "skipped: $tool not installed (slurm-wlm, munge)"; exit 77
done
if [ "$(id -u)" -ne 0 ]; then
  [ "${HILLSHADOW_REQUIRE_TOOLS:-}" = "1" ] && { echo "FAIL: the Slurm test needs root"; exit 1; }
  echo "skipped: the Slurm test needs root (its daemons)"; exit 77
fi
rm -rf "$work"; mkdir -p "$work/logs"
cluster=$src/tests/cli/slurm_cluster.sh
trap '"$cluster" stop "$work/slurm"' EXIT
"$cluster" start "$work/slurm"
export SLURM_CONF=$work/slurm/slurm.conf HILLSHADOW=$hs STEP=15s
fail() { echo "FAIL: $*"; tail -3 "$work"/logs/*.out 2>/dev/null; exit 1; }
same_pixels() {
  gdal_translate -q -of ENVI "$1" "$work/a.bin" && gdal_translate -q -of ENVI "$2" "$work/b.bin"
  cmp -s "$work/a.bin" "$work/b.bin"
}
# A fixed light for every tile, and a fixed window: the default window (sunrise to sunset at
# the DEM's centre) takes the SPA observer's height from the tile's centre, which moves the
# 15 s sample grid by a rounded second from tile to tile (one pixel, one step differed).
fixed=(--tz America/New_York --lat 36.6 --lon -84.2 --convergence 0 --pixel-size 75,92 --force-pixel-size
       --from 05:30 --to 21:00)
date=2026-06-21

"$src/scripts/cut-tiles.sh" "$sample" "$work/tiles" 135 115
gdalbuildvrt -q "$work/tiles/context.vrt" "$work/tiles"/*.tif  # the usage's first line
n=$(ls "$work"/tiles/*.tif | wc -l)
[ "$n" -eq 9 ] || fail "cut-tiles.sh wrote $n tiles, expected 9"

# The array, two tasks at a time; task 4 is cancelled while it runs.
job=$(timeout 30 sbatch --parsable --array=0-$((n - 1))%2 --output="$work/logs/first_%a.out" \
  "$src/scripts/slurm-tiles.sh" "$work/tiles" "$work/out" "$date" "${fixed[@]}")
running=""
for _ in $(seq 600); do
  running=$(timeout 5 squeue -h -j "$job" -t R -o '%K' 2>/dev/null | tr '\n' ' ')
  [[ " $running " == *" 4 "* ]] && break
  sleep 0.05
done
[[ " $running " == *" 4 "* ]] || fail "task 4 of job $job was never seen running"
sleep 0.5  # into its computation
timeout 30 scancel "${job}_4"
for _ in $(seq 600); do
  [ -z "$(timeout 5 squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.1
done
[ -z "$(timeout 5 squeue -h -j "$job" 2>/dev/null)" ] || fail "job $job did not finish"
[ ! -e "$work/out/t_01_01_sunhours.tif" ] || fail "the cancelled task (t_01_01) left a product"
leftovers=$(find "$work/out" -name '.*.tmp.*' | wc -l)
[ "$leftovers" -eq 0 ] || fail "the cancelled task left $leftovers temporary file(s)"
done_first=$(ls "$work"/out/*_sunhours.tif | wc -l)
[ "$done_first" -eq 8 ] || fail "$done_first products after the cancel, expected the 8 other tiles"
echo "ok: scancel of a running task (t_01_01) left nothing; the 8 other tasks completed"

# Resubmitted: only the missing tile is computed.
timeout 120 sbatch --wait --quiet --array=0-$((n - 1)) --output="$work/logs/second_%a.out" \
  "$src/scripts/slurm-tiles.sh" "$work/tiles" "$work/out" "$date" "${fixed[@]}" || fail "the resubmitted array failed"
skipped=$(grep -l "already done" "$work"/logs/second_*.out | wc -l)
[ "$skipped" -eq 8 ] || fail "$skipped tasks of the resubmission skipped their tile, expected 8"
[ -e "$work/out/t_01_01_sunhours.tif" ] || fail "the resubmission did not complete t_01_01"
echo "ok: the resubmitted array computed only t_01_01 (8 tasks: already done)"

gdalbuildvrt -q "$work/out/sunhours.vrt" "$work"/out/*_sunhours.tif
"$hs" series "$sample" -o "$work/whole" --date "$date" --step "$STEP" --products sunhours "${fixed[@]}" -q
same_pixels "$work/out/sunhours.vrt" "$work/whole_sunhours.tif" || fail "the Slurm mosaic differs from the whole run"
echo "ok: the mosaic of the Slurm array equals the whole run"
