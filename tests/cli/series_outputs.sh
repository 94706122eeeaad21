#!/usr/bin/env bash
# series writes all or nothing, with one name per sample:
#  * --separate at 30 s steps over 5 minutes: 11 samples, 11 files (names carry seconds);
#  * --separate over a fall-back night (Europe/Vilnius, 2026-10-25 02:30-05:00, 10 min): 22
#    samples, 22 files, the repeated hour's names carrying their UTC offset;
#  * a later product that cannot be written (its path is a directory): exit 1, none of the
#    new files appears and an earlier product of the same name stays as it was;
#  * --step below the 1 s floor is a usage error.
# usage: series_outputs.sh HILLSHADOW SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/series_outputs
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }

"$hs" series "$dem" --date 2026-06-21 --tz America/New_York --from 12:00 --to 12:05 --step 30s \
  --products masks --separate -o "$out/s30/day" -q
n=$(ls "$out"/s30/day_*.tif | wc -l)
[ "$n" -eq 11 ] || fail "--separate at 30 s wrote $n files for 11 samples"
[ -e "$out/s30/day_120030.tif" ] || fail "no day_120030.tif (names with seconds): $(ls "$out/s30")"
echo "ok: --separate at 30 s steps: 11 samples, 11 files"

"$hs" series "$dem" --date 2026-10-25 --tz Europe/Vilnius --from 02:30 --to 05:00 --step 10m \
  --products masks --separate -o "$out/dst/night" -q --lat 54.7 --lon 25.3
n=$(ls "$out"/dst/night_*.tif | wc -l)
[ "$n" -eq 22 ] || fail "--separate over the fall-back night wrote $n files for 22 samples"
[ -e "$out/dst/night_0330+0300.tif" ] && [ -e "$out/dst/night_0330+0200.tif" ] ||
  fail "the repeated 03:30 is not named by its offset: $(ls "$out/dst" | tr '\n' ' ')"
echo "ok: --separate over a fall-back night: 22 samples, 22 files"

mkdir -p "$out/fail"
"$hs" series "$dem" --date 2026-06-21 --step 2h --products sunhours -o "$out/fail/day" -q
cp "$out/fail/day_sunhours.tif" "$out/before.tif"
mkdir "$out/fail/day_lastlight.tif"
rc=0; err=$("$hs" series "$dem" --date 2026-06-21 --step 1h --products sunhours,firstlight,lastlight \
  -o "$out/fail/day" -q 2>&1) || rc=$?
[ $rc -eq 1 ] || fail "a failing product: exit $rc, expected 1 ($err)"
[ "$(wc -l <<<"$err")" -eq 1 ] || fail "not one line: $err"
[ ! -e "$out/fail/day_firstlight.tif" ] || fail "firstlight was renamed into place although lastlight failed"
cmp -s "$out/fail/day_sunhours.tif" "$out/before.tif" || fail "the earlier sunhours was replaced although the run failed"
ls -A "$out/fail" | grep -vqx -e day_sunhours.tif -e day_lastlight.tif && fail "left behind: $(ls -A "$out/fail")"
echo "ok: a failing product leaves no new file and the earlier one intact"

rc=0; "$hs" series "$dem" --date 2026-06-21 --step 0.5s -o "$out/floor" -q 2>/dev/null || rc=$?
[ $rc -eq 2 ] || fail "--step 0.5s: exit $rc, expected 2"
echo "ok: --step has a 1 s floor"
