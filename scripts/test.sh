#!/usr/bin/env bash
# Fresh Debian 12 machine to a full test run: dependencies, Release build, every CTest test.
# Nothing that install-deps.sh installs may be missing: the Vulkan tests must run (on lavapipe,
# a CPU Vulkan device, when there is no GPU) and a test that would skip for a missing program
# (gdalinfo, gdaldem, proj, GeoConvert, man, parallel, ...) fails instead. The skips that remain
# are by design: tests of the shared DEM folder (../shared/data/dem) when it is absent, and the
# shared EXR DEMs in the gdaldem comparison (gdaldem cannot read EXR). They are listed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
export HILLSHADOW_REQUIRE_VULKAN=1 HILLSHADOW_REQUIRE_TOOLS=1
junit=$PWD/build/ctest-junit.xml
rm -f "$junit"
status=0
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900 --output-junit "$junit" || status=$?
# The skipped tests, each with the first line of its reason (GoogleTest's "Skipped" message, or
# the "skipped: ..." line of a CLI test).
python3 - "$junit" <<'PY'
import sys
import xml.etree.ElementTree as ET

try:
    cases = list(ET.parse(sys.argv[1]).getroot().iter("testcase"))
except (OSError, ET.ParseError) as e:
    sys.exit(f"test.sh: no JUnit report from ctest ({e})")
skipped = []
for case in cases:
    if case.find("skipped") is None and case.get("status") not in ("notrun", "disabled"):
        continue
    lines = [l.strip() for l in (case.findtext("system-out") or "").splitlines()]
    reason = next((lines[i + 1] for i, l in enumerate(lines[:-1]) if l.endswith(": Skipped")), "")
    reason = reason or next((l for l in lines if l.lower().startswith("skipped")), "")
    skipped.append((case.get("name").split("  #")[0], reason))
print(f"test.sh: {len(skipped)} of {len(cases)} tests skipped (by design: no shared DEM folder, EXR in gdaldem)")
for name, reason in skipped:
    print(f"  skipped: {name}" + (f" -- {reason}" if reason else ""))
PY
# The readers' fuzz targets, briefly (scripts/fuzz.sh fuzzes longer): 45 s each.
scripts/fuzz.sh 45 || status=$?
exit $status
