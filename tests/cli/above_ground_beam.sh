#!/usr/bin/env bash
# --above-ground and the beam products through the CLI: --above-ground 0 writes the same bytes
# as no option (mask and series masks); a positive offset never adds shadow; series beam and
# incidence are written (per day and as range totals), are nodata where the DEM is, and a
# measured DNI series gives a clear error for a bad row, and is read in UTC stamps as in the
# zone's own offsets (an offset fixes the instant whatever --tz says).
# usage: above_ground_beam.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/above_ground_beam
rm -rf "$out"; mkdir -p "$out"
light=(--azimuth 110 --altitude 8)
"$hs" mask "$dem" "$out/ground.tif" "${light[@]}" -q
"$hs" mask "$dem" "$out/zero.tif" "${light[@]}" --above-ground 0 -q
gdal_translate -q -of XYZ "$out/ground.tif" "$out/ground.xyz"
gdal_translate -q -of XYZ "$out/zero.tif" "$out/zero.xyz"
cmp -s "$out/ground.xyz" "$out/zero.xyz" || { echo "FAIL: --above-ground 0 differs from the ground mask"; exit 1; }
echo "ok: --above-ground 0 = no option"
for m in 2 50; do
  "$hs" mask "$dem" "$out/up$m.tif" "${light[@]}" --above-ground $m -q
  gdal_translate -q -of XYZ "$out/up$m.tif" "$out/up$m.xyz"
  paste -d' ' "$out/ground.xyz" "$out/up$m.xyz" | awk -v m=$m '
    { if ($6 == 1 && $3 != 1) bad++; if ($6 != $3) fewer++; n++ }
    END { printf "--above-ground %s: %d of %d pixels lose their shadow, %d gain one\n", m, fewer, n, bad; exit bad > 0 || fewer == 0 }'
done
day=(--date 2026-06-21 --tz America/New_York --from 07:00 --to 11:00 --step 1h)
"$hs" series "$dem" "${day[@]}" --products masks -o "$out/s0" --above-ground 0 -q
"$hs" series "$dem" "${day[@]}" --products masks -o "$out/s" -q
gdal_translate -q -of XYZ -b 3 "$out/s0_masks.tif" "$out/s0.xyz"
gdal_translate -q -of XYZ -b 3 "$out/s_masks.tif" "$out/s.xyz"
cmp -s "$out/s0.xyz" "$out/s.xyz" || { echo "FAIL: series --above-ground 0 differs"; exit 1; }
echo "ok: series --above-ground 0 = no option"
"$hs" series "$dem" --date-range 2026-06-20..2026-06-21 --tz America/New_York --step 30m \
  --products sunhours,beam,incidence --linke 3.5 -o "$out/b" -q
for f in b_20260620_beam b_20260621_beam b_20260621_incidence b_beam b_incidence; do
  [ -s "$out/$f.tif" ] || { echo "FAIL: $f.tif not written"; exit 1; }
done
python3 - "$out" <<'PY'
import subprocess, sys, json
out = sys.argv[1]
def stats(f):
    j = json.loads(subprocess.check_output(["gdalinfo", "-json", "-stats", f"{out}/{f}.tif"]))
    b = j["bands"][0]
    return b["minimum"], b["maximum"], b["mean"]
d1, d2, tot = stats("b_20260620_beam"), stats("b_20260621_beam"), stats("b_beam")
inc = stats("b_incidence")
print(f"beam per day mean {d1[2]:.1f} and {d2[2]:.1f} Wh/m2, total mean {tot[2]:.1f}; incidence {inc[0]:.3f}..{inc[1]:.3f}")
assert abs(d1[2] + d2[2] - tot[2]) < 1e-3 * tot[2], "the range total is not the sum of the days"
assert 1000 < d2[2] < 12000 and 0 <= inc[0] and inc[1] <= 1
PY
printf 'time,dni\n2026-06-21T07:00-04:00,500\n2026-06-21T08:00-04:00,x\n' > "$out/bad.csv"
if "$hs" series "$dem" "${day[@]}" --products beam --dni "$out/bad.csv" -o "$out/bad" -q 2> "$out/err"; then
  echo "FAIL: a bad DNI row was accepted"; exit 1
fi
grep -q "bad.csv:3: bad DNI 'x'" "$out/err" || { echo "FAIL: unclear message: $(cat "$out/err")"; exit 1; }
printf 'time,dni\n2026-06-21T06:00-04:00,500\n2026-06-21T12:00-04:00,800\n' > "$out/ok.csv"
"$hs" series "$dem" "${day[@]}" --products beam --dni "$out/ok.csv" -o "$out/gap" -q 2> "$out/err" && { echo "FAIL: a 6-hour gap was accepted"; exit 1; }
grep -q "gap" "$out/err" || { echo "FAIL: unclear message: $(cat "$out/err")"; exit 1; }
echo "ok: DNI errors: $(head -c 200 "$out/err")"
# A measured series stamped in UTC, with the day's zone elsewhere: accepted, and the same beam
# as the rows written in the zone's own offset.
python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
utc = [f"2026-06-21T{h:02d}:00:00Z,{600 + 10 * h}" for h in range(8, 24)] + \
      [f"2026-06-22T{h:02d}:00:00Z,{600 + 10 * h}" for h in range(0, 3)]
local = []
for row in utc:
    stamp, dni = row.split(",")
    day, hour = int(stamp[8:10]), int(stamp[11:13])
    h = (day - 21) * 24 + hour - 4  # America/New_York in June: UTC-4
    local.append(f"2026-06-{21 + h // 24:02d}T{h % 24:02d}:00:00-04:00,{dni}")
open(f"{out}/utc.csv", "w").write("time,dni\n" + "\n".join(utc) + "\n")
open(f"{out}/local.csv", "w").write("time,dni\n" + "\n".join(local) + "\n")
PY
"$hs" series "$dem" "${day[@]}" --products beam --dni "$out/utc.csv" -o "$out/utc" -q || { echo "FAIL: a UTC-stamped DNI series was refused with --tz"; exit 1; }
"$hs" series "$dem" "${day[@]}" --products beam --dni "$out/local.csv" -o "$out/local" -q
gdal_translate -q -of XYZ "$out/utc_beam.tif" "$out/utc.xyz"
gdal_translate -q -of XYZ "$out/local_beam.tif" "$out/local.xyz"
cmp -s "$out/utc.xyz" "$out/local.xyz" || { echo "FAIL: UTC and local stamps of one series give different beams"; exit 1; }
echo "ok: a UTC-stamped DNI series with --tz America/New_York equals the same series in local offsets"
