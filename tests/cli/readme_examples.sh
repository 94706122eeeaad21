#!/usr/bin/env bash
# The README's examples work as written. Every command line of its ```sh code blocks that runs
# hillshadow (directly, or through GNU parallel, xargs, ...) is run by bash, with this build's
# hillshadow first on PATH (no installation needed), each in a fresh directory that holds what
# the examples name, made by scripts/example-inputs.sh as scripts/demo.sh makes out/examples/
# (dem.tif, heights.exr, dem_tiles/, dem_tiles.vrt, points.csv, out/).
# Each must exit 0 within 5 minutes. The lines are listed as they run; a failure shows the
# line and its stderr. A line that needs GNU parallel is not run without it (the test then
# skips, status 77), unless HILLSHADOW_REQUIRE_TOOLS=1, when that fails.
# usage: readme_examples.sh HILLSHADOW README SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$(realpath "$1") readme=$2 sample=$(realpath "$3") out=$4/readme_examples
rm -rf "$out"; mkdir -p "$out/inputs/dem_tiles" "$out/bin"
ln -s "$hs" "$out/bin/hillshadow"  # PATH gets the build's binary under its plain name

# Command lines of ```sh blocks, backslash continuations joined, comments dropped, that call
# hillshadow as a command word (not build/hillshadow, hillshadow_*, hillshadow.1).
mapfile -t lines < <(awk '
  /^```/ { inblock = ($0 ~ /^```(sh|bash|shell)[[:space:]]*$/) && !inblock; line = ""; next }
  !inblock { next }
  { if (sub(/\\$/, "")) { line = line $0; next } line = line $0 }
  { sub(/(^|[[:space:]])#.*$/, "", line); gsub(/^[[:space:]]+|[[:space:]]+$/, "", line) }
  line ~ /(^|[[:space:]|;&(`\047\042])hillshadow([[:space:]]|$)/ { print line }
  { line = "" }' "$readme")
[ ${#lines[@]} -gt 0 ] || { echo "FAIL: no hillshadow command line in the sh code blocks of $readme"; exit 1; }

# The inputs the examples name: the ones scripts/demo.sh leaves in out/examples/.
inputs=$out/inputs
"$(dirname "$0")/../../scripts/example-inputs.sh" "$inputs" "$sample"

echo "README: ${#lines[@]} hillshadow command lines; in each run's folder: dem.tif, heights.exr, dem_tiles/*.tif, points.csv, out/"
failed=0 not_run=0 n=0
for line in "${lines[@]}"; do
  n=$((n + 1))
  if grep -qE '(^|[[:space:]|;&(])parallel([[:space:]]|$)' <<<"$line" && ! command -v parallel >/dev/null; then
    if [ "${HILLSHADOW_REQUIRE_TOOLS:-}" = "1" ]; then
      echo "FAIL [$n] GNU parallel not installed (HILLSHADOW_REQUIRE_TOOLS=1): $line"; failed=$((failed + 1))
    else
      echo "skip [$n] GNU parallel not installed: $line"; not_run=$((not_run + 1))
    fi
    continue
  fi
  dir=$out/run$n
  cp -r "$inputs" "$dir"
  set +e
  (cd "$dir" && HOME=$dir PATH="$out/bin:$PATH" timeout 300 bash -o pipefail -c "$line" </dev/null >"$dir.stdout" 2>"$dir.stderr")
  rc=$?
  set -e
  if [ $rc -eq 0 ]; then
    echo "ok   [$n] $line"
  else
    echo "FAIL [$n] exit status $rc: $line"
    sed 's/^/       stderr: /' "$dir.stderr" | head -5
    failed=$((failed + 1))
  fi
done
if [ $failed -gt 0 ]; then
  echo "FAIL: $failed of ${#lines[@]} README command lines failed (inputs the test provides: dem.tif, heights.exr, points.csv, dem_tiles.vrt," \
       "dem_tiles/*.tif, out/; a README example naming another input needs it added here)"
  exit 1
fi
if [ $not_run -gt 0 ]; then echo "skipped: $not_run README line(s) need GNU parallel"; exit 77; fi
echo "ok: all ${#lines[@]} README command lines exit 0"
