#!/usr/bin/env bash
# Builds the readers' libFuzzer targets with Clang (AddressSanitizer, UBSan) into build-fuzz/
# and runs each for SECONDS (default 60): fuzz_tiff (the GeoTIFF reader), fuzz_oiio (the
# OpenImageIO reader: OpenEXR, PNG) and fuzz_vrt (the VRT mosaics' scan and parse). Seeds: tests/fuzz/corpus/<target> (inputs that once
# failed, and small crafted files), tests/data, and the shared real DEMs when present
# (../shared/data/dem, read in place). New interesting inputs collect in build-fuzz/corpus/.
# A crash, sanitizer report, timeout or out-of-memory fails the run; the input is written to
# build-fuzz/artifacts/ and belongs in tests/fuzz/corpus/<target>/ once fixed.
# usage: scripts/fuzz.sh [SECONDS] [TARGET...]     (TARGET: tiff, oiio, vrt; default all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(tiff oiio vrt)
build=build-fuzz
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHILLSHADOW_FUZZ=ON -DHILLSHADOW_TESTS=OFF -DHILLSHADOW_VULKAN=OFF >/dev/null
fi
cmake --build "$build" --parallel --target "${targets[@]/#/fuzz_}"
mkdir -p "$build/artifacts" "$build/logs"
shared=../shared/data/dem
# The readers refuse rasters beyond the memory budget (src/io/raster_budget.hpp): keep it
# under libFuzzer's RSS limit, so that a plausible huge raster is an error and not an OOM.
export HILLSHADOW_MEMORY_MB=1500
# tests/fuzz/lsan.supp names functions: a stack without symbols matches none of its lines, and
# a known library leak would fail the run. So the symbolizer (llvm-14) is required, by path.
symbolizer=${ASAN_SYMBOLIZER_PATH:-/usr/lib/llvm-14/bin/llvm-symbolizer}
[ -x "$symbolizer" ] || { echo "fuzz.sh: $symbolizer not found (scripts/install-deps.sh installs llvm-14)" >&2; exit 1; }
export ASAN_SYMBOLIZER_PATH=$symbolizer
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0}
status=0
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t
  mkdir -p "$corpus"
  seeds=(tests/fuzz/corpus/$t tests/data)
  [ -d "$shared" ] && seeds+=("$shared")
  log=$build/logs/$t.log
  # Sanitizer reports are files named by process id: only this run's may be shown.
  rm -f "$log" "$build/logs/$t.asan".*
  echo "fuzz_$t: ${seconds}s, seeds ${seeds[*]}"
  set +e
  # The OpenImageIO reader keeps libpng's stderr lines away while it reads: sanitizer reports
  # go to a log file as well, so that none is lost.
  ASAN_OPTIONS="$ASAN_OPTIONS:log_path=$build/logs/$t.asan" \
    "$build/fuzz_$t" "$corpus" "${seeds[@]}" -max_total_time="$seconds" -max_len=262144 \
      -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$t-" >"$log" 2>&1
  rc=$?
  set -e
  # The last status line (cov: edges, ft: features, exec/s) and the execution count.
  { grep -E '^#[0-9]+' "$log" | tail -1 | sed "s/^/fuzz_$t: /"; } || true
  { grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb' "$log" |
      sed "s/^/fuzz_$t: /"; } || true
  if [ $rc -ne 0 ]; then
    echo "fuzz_$t: FAILED (exit $rc); see $log, $build/logs/$t.asan.* and $build/artifacts/"
    tail -40 "$log"
    cat "$build/logs/$t.asan".* 2>/dev/null | head -60 || true
    status=1
  fi
done
exit $status
