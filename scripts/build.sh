#!/usr/bin/env bash
# Configures and builds hillshadow (Release) into ./build. Used by demo.sh, test.sh and bench.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build --parallel
