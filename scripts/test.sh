#!/usr/bin/env bash
# Fresh Debian 12 machine to a full test run: dependencies, Release build, every CTest test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900
