#!/usr/bin/env bash
# GPU benchmark, not a test: builds Release with the Vulkan backend (into build-gpu, or
# $HILLSHADOW_BUILD_DIR) and runs hillshadow_bench_vulkan on 2048x2048 and 8192x8192 synthetic
# fBm DEMs. Per light it prints the CPU path's SMap build and query ms (all cores) against the
# Vulkan engine's (best of 3 after a first compute, which alone uploads the DEM), and the
# pixels where the two masks differ: that column must read 0. Then, through the CLI on the
# 2048x2048 fBm (best of 3, CPU and device interleaved): one horizon direction, a 16-direction
# sky view and a day's series with global, each with --backend sweep/smap (CPU) and vulkan,
# against a mask on each, and whether the device's rasters equal the CPU's bit for bit.
# usage: scripts/gpu-bench.sh [--device N] [--threads N] [--az A,..] [--alt A,..]
#        (arguments go to the benchmark; `vulkaninfo --summary` lists the device indices)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${HILLSHADOW_BUILD_DIR:-build-gpu}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHILLSHADOW_VULKAN=ON >/dev/null
cmake --build "$build" --parallel --target hillshadow_bench_vulkan hillshadow_bench_smap hillshadow
bench=$build/tests/hillshadow_bench_vulkan hs=$build/hillshadow
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

echo "== machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(date -u +%Y-%m-%dT%H:%MZ)"
for n in 2048 8192; do
  echo
  echo "== fbm ${n}x${n} (ms are wall-clock; build_x, query_x: CPU time / Vulkan time)"
  "$bench" "fbm:$n" --az 315,100.37 --alt 5,15,45 "$@"
done

n=${HILLSHADOW_GPU_BENCH_CLI_SIZE:-2048}  # a smaller DEM for a smoke run on lavapipe
echo
echo "== the CLI on fbm ${n}x${n} (seconds, best of 3, interleaved; ratios to a mask on the same backend)"
dem=$work/fbm$n.tif
"$build"/tests/hillshadow_bench_smap --write-fbm "$dem" "$n"
day=(--date 2026-06-21 --tz America/Chicago --step 30m -q)
{ read -r m_cpu _; read -r m_gpu _; read -r h_cpu _; read -r h_gpu _; read -r s_cpu _; read -r s_gpu _;
  read -r d_cpu _; read -r d_gpu _; read -r g_cpu _; read -r g_gpu _; } < <(scripts/measure.py 3 \
  $hs mask "$dem" "$work/m_cpu.tif" --grid-azimuth 315 --altitude 15 -q \
  :: $hs mask "$dem" "$work/m_gpu.tif" --grid-azimuth 315 --altitude 15 --backend vulkan -q \
  :: $hs horizon "$dem" "$work/h_cpu.tif" --grid-azimuth 315 -q \
  :: $hs horizon "$dem" "$work/h_gpu.tif" --grid-azimuth 315 --backend vulkan -q \
  :: $hs skyview "$dem" "$work/s_cpu.tif" --directions 16 -q \
  :: $hs skyview "$dem" "$work/s_gpu.tif" --directions 16 --backend vulkan -q \
  :: $hs series "$dem" "${day[@]}" --products sunhours -o "$work/d_cpu" \
  :: $hs series "$dem" "${day[@]}" --products sunhours --backend vulkan -o "$work/d_gpu" \
  :: $hs series "$dem" "${day[@]}" --products sunhours,global -o "$work/g_cpu" \
  :: $hs series "$dem" "${day[@]}" --products sunhours,global --backend vulkan -o "$work/g_gpu")
same() { command -v gdal_translate >/dev/null || { echo "not compared (no gdal_translate)"; return; }
         gdal_translate -q -of ENVI "$1" "$work/a.raw" && gdal_translate -q -of ENVI "$2" "$work/b.raw" &&
         cmp -s "$work/a.raw" "$work/b.raw" && echo "bit for bit" || echo "DIFFERENT"; }
python3 - "$m_cpu" "$m_gpu" "$h_cpu" "$h_gpu" "$s_cpu" "$s_gpu" "$d_cpu" "$d_gpu" "$g_cpu" "$g_gpu" <<'PY'
import sys
m_c, m_g, h_c, h_g, s_c, s_g, d_c, d_g, g_c, g_g = map(float, sys.argv[1:])
print(f"   mask: CPU {m_c:.3f} s, Vulkan {m_g:.3f} s ({m_c / m_g:.1f}x)")
print(f"   horizon, one direction: CPU {h_c:.3f} s = {h_c / m_c:.1f}x its mask, Vulkan {h_g:.3f} s = {h_g / m_g:.1f}x its mask ({h_c / h_g:.1f}x the CPU; target <= 3x a mask)")
print(f"   skyview --directions 16: CPU {s_c:.2f} s = {s_c / m_c:.0f}x, Vulkan {s_g:.2f} s = {s_g / m_g:.0f}x its mask ({s_c / s_g:.1f}x the CPU; target <= 40x)")
print(f"   series sunhours: CPU {d_c:.2f} s, Vulkan {d_g:.2f} s; with global: CPU +{100 * (g_c / d_c - 1):.0f} %, Vulkan +{100 * (g_g / d_g - 1):.0f} % (target <= 30 %)")
PY
echo "   device = CPU: mask $(same "$work/m_gpu.tif" "$work/m_cpu.tif"), horizon $(same "$work/h_gpu.tif" "$work/h_cpu.tif"), skyview $(same "$work/s_gpu.tif" "$work/s_cpu.tif"), global $(same "$work/g_gpu_global.tif" "$work/g_cpu_global.tif")"
