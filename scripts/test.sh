#!/usr/bin/env bash
# Fresh Debian 12 machine to a full test run: dependencies, Release build, every CTest test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
# The Vulkan tests must run (on lavapipe, a CPU Vulkan device, when there is no GPU): no skipping.
export HILLSHADOW_REQUIRE_VULKAN=1
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900
# The readers' fuzz targets, briefly (scripts/fuzz.sh fuzzes longer): 45 s each.
scripts/fuzz.sh 45
