#!/usr/bin/env bash
# Configures and builds hillshadow (Release) into ./build. Used by demo.sh, test.sh and bench.sh.
# usage: scripts/build.sh [--target TARGET]... [CMAKE_CONFIGURE_ARGS...]
#   --target: build only these targets (demo.sh: the program and its OpenImageIO module);
#   default: everything, the test suites and benchmarks included.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=() configure=()
while [ $# -gt 0 ]; do
  case "$1" in
    --target) targets+=(--target "$2"); shift 2 ;;
    *) configure+=("$1"); shift ;;
  esac
done
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${configure[@]}" >/dev/null
cmake --build build --parallel "${targets[@]}"
