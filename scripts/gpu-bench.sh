#!/usr/bin/env bash
# GPU benchmark, not a test: builds Release with the Vulkan backend (into build-gpu, or
# $HILLSHADOW_BUILD_DIR) and runs hillshadow_bench_vulkan on 2048x2048 and 8192x8192 synthetic
# fBm DEMs. Per light it prints the CPU path's SMap build and query ms (all cores) against the
# Vulkan engine's (best of 3 after a first compute, which alone uploads the DEM), and the
# pixels where the two masks differ: that column must read 0.
# usage: scripts/gpu-bench.sh [--device N] [--threads N] [--az A,..] [--alt A,..]
#        (arguments go to the benchmark; `vulkaninfo --summary` lists the device indices)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${HILLSHADOW_BUILD_DIR:-build-gpu}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHILLSHADOW_VULKAN=ON >/dev/null
cmake --build "$build" --parallel --target hillshadow_bench_vulkan
bench=$build/tests/hillshadow_bench_vulkan

echo "== machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u +%Y-%m-%dT%H:%MZ)"
for n in 2048 8192; do
  echo
  echo "== fbm ${n}x${n} (ms are wall-clock; build_x, query_x: CPU time / Vulkan time)"
  "$bench" "fbm:$n" --az 315,100.37 --alt 5,15,45 "$@"
done
