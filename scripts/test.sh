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
# the "skipped: ..." line of a CLI test), and the by-design reasons they come to. A skip for any
# other reason fails the run: a test that skips is a test that does not exist.
python3 - "$junit" <<'PY' || status=1
import re
import sys
import xml.etree.ElementTree as ET

# The only skips by design, each recognised by its message.
BY_DESIGN = [
    ("no shared DEM folder", re.compile(r"shared DEM|\.tif absent|is absent$")),
    ("EXR in gdaldem", re.compile(r"gdaldem cannot read EXR")),
]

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
    why = next((label for label, pattern in BY_DESIGN if pattern.search(reason)), None)
    skipped.append((case.get("name").split("  #")[0], reason, why))
counts = {}
for _, _, why in skipped:
    counts[why or "NOT BY DESIGN"] = counts.get(why or "NOT BY DESIGN", 0) + 1
summary = ", ".join(f"{label} x{n}" for label, n in counts.items())
print(f"test.sh: {len(skipped)} of {len(cases)} tests skipped" + (f" ({summary})" if skipped else ""))
for name, reason, why in skipped:
    print(f"  skipped{'' if why else ' (not by design)'}: {name}" + (f" -- {reason}" if reason else ""))
if any(why is None for _, _, why in skipped):
    sys.exit("test.sh: FAILED: a test skipped for a reason that is not by design (see above)")
PY
# The readers' fuzz targets, briefly (scripts/fuzz.sh fuzzes longer): 30 s each.
scripts/fuzz.sh 30 || status=$?
exit $status
