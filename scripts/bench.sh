#!/usr/bin/env bash
# Benchmark, not a test: builds Release and prints, measured in this one run on this machine,
#  1. per engine (SMap improved, SMap paper by sweep and by doubling, brute force early exit):
#     SMap build ms, query ns per pixel, samples per query, mismatches against brute force;
#  2. wall time and peak RSS of `hillshadow mask` against `gdaldem hillshade` on the same file;
#  3. `hillshadow relief` (with and without cast shadows, multidirectional) against gdaldem;
#  4. a day series at 10-minute steps: per-step cost against a standalone `mask` run;
#  5. Vulkan (when built with it and a device exists, e.g. lavapipe) against the CPU: the SMap,
#     and the horizon's walk (bit for bit on a crop);
#  7. sun on the ground: beam on top of a day series, and 10 000 points over that day
#     against the series (both engines of `points`);
#  6. seamless tiles: per-tile cost of `mask --context` against the same tile alone, over a 3x3
#     tiling of the largest shared DEM at 10 and 30 degrees, with the windows read;
#  9. horizons and sky view: one `horizon` direction and `skyview --directions 16` against a
#     `mask` of the same DEM, and `horizon --points` with 10 000 points and 48 directions;
# 10. the sky's light: global (beam, diffuse through the sky view of 16 directions, reflected)
#     on top of a sun-hours day series, and 10 000 points with global against that series;
#  8. scale: `mask` time and peak RSS from 1024^2 to 16384^2 fBm (8192^2 with --quick), with
#     the per-pixel targets and a log-log plot, bench-scale.png (scripts/bench-scale.sh).
# DEMs: a 2048x2048 synthetic fBm (Float32, and an Int16 copy for section 2) and the largest
# shared DEM (when ../shared is there).
# usage: scripts/bench.sh [--quick]   (--quick: fewer lights, no brute force on the large DEM)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0; [ "${1:-}" = "--quick" ] && quick=1
scripts/build.sh >/dev/null
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
hs=build/hillshadow bench=build/tests/hillshadow_bench_smap

echo "== machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(free -g | awk '/^Mem:/{print $2}') GiB; $(date -u +%Y-%m-%dT%H:%MZ)"
echo "== hillshadow $($hs --version | cut -d' ' -f2), $(gdalinfo --version)"

fbm=$work/fbm2048.tif
$bench --write-fbm "$fbm" 2048
# The same terrain as Int16 metres from 500 to 4000 m: high mountains stored as most DEMs are
# (reading Int16 halves gdaldem's decoding, so its ratio is the harder one).
fbm16=$work/fbm2048_int16.tif
gdal_translate -q -ot Int16 -scale -480 480 500 4000 -co COMPRESS=DEFLATE "$fbm" "$fbm16"
# The largest shared DEM by pixel count (not file size: most are compressed).
largest=$(for f in ../shared/data/dem/*.tif; do [ -e "$f" ] || continue
  gdalinfo -json "$f" | python3 -c 'import json,sys; w,h=json.load(sys.stdin)["size"]; print(w*h, sys.argv[1])' "$f"
done | sort -n | tail -1 | cut -d' ' -f2)

echo
echo "== 1. engines (threads: all cores; ms and ns are wall-clock)"
printf "%-34s %6s %5s  %-16s %9s %9s %10s %9s %10s\n" dem az alt engine build_ms query_ms query_ns samples/q mismatches
alts=5,15,45; [ $quick -eq 1 ] && alts=15
{
  $bench "$fbm" --alt $alts --az 315
  if [ -n "$largest" ]; then
    if [ $quick -eq 1 ]; then $bench "$largest" --alt 15 --az 315 --no-brute; else $bench "$largest" --alt 5,15 --az 315; fi
  fi
} | tee "$work/engines.txt"
# (SMap build + query) / early-exit brute force query, per DEM and light.
python3 - "$work/engines.txt" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if len(l.split()) == 9]
brute = {(r[0], r[1], r[2]): float(r[5]) for r in rows if r[3] == "brute-early-exit"}
for r in rows:
    key = (r[0], r[1], r[2])
    if r[3] == "smap-improved" and key in brute:
        ratio = (float(r[4]) + float(r[5])) / brute[key]
        target = "  (target <= 0.10 at altitude 15)" if float(r[2]) == 15 else ""
        print(f"   {r[0]} az {r[1]} alt {r[2]}: SMap build + query / brute force = {ratio:.3f} ({1 / ratio:.1f}x faster){target}")
PY

echo
# Best of 11: single runs of 0.13-0.2 s on a shared machine varied by a third; the ratio of the
# two best is steadier than any one pair.
echo "== 2. wall time (best of 11, runs interleaved) and peak RSS: hillshadow mask vs gdaldem hillshade, az 315 alt 15"
printf "%-34s %8s %9s %8s %9s %7s %12s\n" dem pixels gdaldem_s RSS_MiB mask_s RSS_MiB mask/gdaldem
for dem in "$fbm" "$fbm16" $largest; do
  { read -r g_s g_rss; read -r m_s m_rss; } < <(scripts/measure.py 11 gdaldem hillshade "$dem" "$work/hs.tif" -az 315 -alt 15 -q \
    :: $hs mask "$dem" "$work/mask.tif" -az 315 -alt 15 -q)
  read -r w h < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
  printf "%-34s %8s %9s %8s %9s %7s %12s\n" "$(basename "$dem")" "$((w * h))" "$g_s" "$g_rss" "$m_s" "$m_rss" \
    "$(python3 -c "print(f'{$m_s / $g_s:.2f}x')") (target <= 1.0x)"
  echo "   peak RSS of mask: $(python3 -c "print(f'{$m_rss * 1048576 / ($w * $h):.1f}')") bytes per DEM pixel"
done
# The sun's azimuth changes the work: 315 is diagonal in the grid (Lu = 1: whole cells sampled,
# the grid read as it is stored), 100 and 60 transpose it, 330 and 150 read it row by row with
# interpolated samples.
echo "   $(basename "$fbm16") by azimuth, alt 15 (best of 7, interleaved with gdaldem at the same azimuth):"
for az in 315 330 150 100 60; do
  { read -r g_s _; read -r m_s _; } < <(scripts/measure.py 7 gdaldem hillshade "$fbm16" "$work/hs.tif" -az $az -alt 15 -q \
    :: $hs mask "$fbm16" "$work/mask.tif" -az $az -alt 15 -q)
  echo "     az $az: gdaldem $g_s s, mask $m_s s: $(python3 -c "print(f'{$m_s / $g_s:.2f}x')")"
done

# The real Earth (the default for these located DEMs) against its own --flat-earth run.
echo "   the real Earth against --flat-earth (best of 5, interleaved; targets <= 1.15x):"
for dem in "$fbm" $largest; do
  for alt in 5 15; do
    { read -r f_s _; read -r e_s _; } < <(scripts/measure.py 5 $hs mask "$dem" "$work/flat.tif" -az 100 -alt $alt -q --flat-earth \
      :: $hs mask "$dem" "$work/earth.tif" -az 100 -alt $alt -q)
    echo "     $(basename "$dem") mask az 100 alt $alt: flat $f_s s, real Earth $e_s s ($($hs mask "$dem" "$work/earth.tif" -az 100 -alt $alt -q -v 2>&1 | grep -o '[0-9]* frames')): $(python3 -c "print(f'{$e_s / $f_s:.2f}x')")"
  done
done
day=(--date 2026-06-21 --tz America/Chicago --step 30m --products sunhours,firstlight,lastlight -q)
for dem in "$fbm" $largest; do
  { read -r f_s _; read -r e_s _; } < <(scripts/measure.py 2 $hs series "$dem" "${day[@]}" -o "$work/flat_day" --flat-earth \
    :: $hs series "$dem" "${day[@]}" -o "$work/earth_day")
  echo "     $(basename "$dem") a day at 30-minute steps: flat $f_s s, real Earth $e_s s: $(python3 -c "print(f'{$e_s / $f_s:.2f}x')")"
done

fbm_pixels=$((2048 * 2048))
echo
echo "== 3. relief on $(basename "$fbm") (best of 5, runs interleaved): ratio to gdaldem hillshade with the same light"
{ read -r g_s _; read -r r_local _; read -r r_cast _; read -r r_multi _; } < <(scripts/measure.py 5 \
  gdaldem hillshade "$fbm" "$work/hs.tif" -az 315 -alt 15 -q \
  :: $hs relief "$fbm" "$work/r.tif" -az 315 -alt 15 --no-cast-shadows -q \
  :: $hs relief "$fbm" "$work/r.tif" -az 315 -alt 15 -q \
  :: $hs relief "$fbm" "$work/r.tif" -alt 15 -multidirectional -q)
python3 - "$g_s" "$r_local" "$r_cast" "$r_multi" <<'PY'
import sys
g, local, cast, multi = map(float, sys.argv[1:])
print(f"   gdaldem hillshade                {g:.3f} s")
print(f"   relief --no-cast-shadows         {local:.3f} s   {local / g:.2f}x gdaldem   (target <= 1.0x)")
print(f"   relief (cast shadows)            {cast:.3f} s   {cast / g:.2f}x gdaldem   (target <= 1.3x)")
print(f"   relief --multidirectional (cast) {multi:.3f} s   {multi / cast:.2f}x plain relief with shadows (target <= 4x)")
PY

echo
echo "== 4. a day at 10-minute steps on $(basename "$fbm") (2026-06-21 in America/Chicago, UTM 16N, the place from the CRS)"
# The day, a standalone mask and gdaldem, interleaved (best of 2 each).
{ read -r total _; read -r one_s _; read -r g_day _; } < <(scripts/measure.py 2 \
  $hs series "$fbm" --date 2026-06-21 --tz America/Chicago --step 10m --products sunhours,firstlight,lastlight -o "$work/day" -q \
  :: $hs mask "$fbm" "$work/m.tif" --time 2026-06-21T12:00Z -q :: gdaldem hillshade "$fbm" "$work/hs.tif" -az 315 -alt 15 -q)
python3 - "$one_s" "$total" "$work/day_sunhours.tif" "$hs" "$fbm" "$g_day" <<'PY'
import json, subprocess, sys
one, total, gdaldem = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[6])
sun = json.loads(subprocess.run([sys.argv[4], "sun", "--dem", sys.argv[5], "--time", "2026-06-21T12:00", "--tz", "America/Chicago", "--json"],
                                capture_output=True, text=True).stdout)
from datetime import datetime
rise, sset = (datetime.fromisoformat(sun[k]) for k in ("sunrise", "sunset"))
steps = int((sset - rise).total_seconds() // 600) + 1
print(f"   {steps} steps in {total:.2f} s: {total / steps:.3f} s per step; standalone mask {one:.3f} s;"
      f" per-step / mask = {total / steps / one:.2f}x (target <= 0.5x)")
print(f"   whole day {total:.1f} s / one gdaldem hillshade ({gdaldem:.3f} s) = {total / gdaldem:.0f}x (target <= 35x)")
print(f"   whole day {total:.1f} s vs 221 s for WhiteboxTools TimeInDaylight (measured once, not in this run): {221 / total:.0f}x faster (target >= 10x)")
PY

if [ -n "$largest" ]; then
  echo
  scripts/bench-tiles.sh "$largest"
fi

echo
echo "== 7. sun on the ground, $(basename "$fbm"), a day at 10-minute steps (2026-06-21, America/Chicago)"
python3 - "$fbm" "$work/points.csv" <<'PY'
import json, random, subprocess, sys
g = json.loads(subprocess.check_output(["gdalinfo", "-json", sys.argv[1]]))["geoTransform"]
random.seed(1)
with open(sys.argv[2], "w") as f:
    f.write("id,x,y\n")
    for i in range(10000):
        c, r = random.uniform(0, 2047), random.uniform(0, 2047)
        f.write(f"{i},{g[0] + (c + 0.5) * g[1]},{g[3] + (r + 0.5) * g[5]}\n")
PY
day=(--date 2026-06-21 --tz America/Chicago --step 10m -q)
# Best of 2, interleaved.
{ read -r s_hours _; read -r s_beam _; read -r p_auto _; } < <(scripts/measure.py 2 \
  $hs series "$fbm" "${day[@]}" --products sunhours -o "$work/d1" :: $hs series "$fbm" "${day[@]}" --products sunhours,beam -o "$work/d2" \
  :: $hs points "$fbm" "$work/points.csv" "${day[@]}" -o "$work/p_auto.csv")
read -r p_smap _ < <(scripts/measure.py 1 $hs points "$fbm" "$work/points.csv" "${day[@]}" -o "$work/p_smap.csv" --engine smap)
cmp -s "$work/p_auto.csv" "$work/p_smap.csv" && same="identical" || same="DIFFERENT"
python3 - "$s_hours" "$s_beam" "$p_auto" "$p_smap" "$same" <<'PY'
import sys
hours, beam, auto, smap = map(float, sys.argv[1:5])
print(f"   series sunhours {hours:.2f} s, with beam {beam:.2f} s: beam adds {100 * (beam / hours - 1):.1f} % (target <= 15 %)")
print(f"   points, 10 000 points: {auto:.2f} s (auto engine) = {100 * auto / hours:.1f} % of the series (target <= 10 %);"
      f" SMap engine {smap:.2f} s; the two tables {sys.argv[5]}")
PY

echo
echo "== 9. horizons and sky view, $(basename "$fbm") (best of 3, interleaved; the real Earth, this located DEM's default)"
{ read -r m_s _; read -r h_s _; read -r hf_s _; } < <(scripts/measure.py 3 \
  $hs mask "$fbm" "$work/m9.tif" --grid-azimuth 315 --altitude 15 -q :: $hs horizon "$fbm" "$work/h9.tif" --grid-azimuth 315 -q \
  :: $hs horizon "$fbm" "$work/hf9.tif" --grid-azimuth 315 --flat-earth -q)
{ read -r s_s _; } < <(scripts/measure.py 1 $hs skyview "$fbm" "$work/s9.tif" --directions 16 -q)
{ read -r p_s _; } < <(scripts/measure.py 1 $hs horizon "$fbm" --points "$work/points.csv" --directions 48 -q -o "$work/p9.csv")
python3 - "$m_s" "$h_s" "$hf_s" "$s_s" "$p_s" <<'PY'
import sys
mask, hz, hz_flat, sky, pts = map(float, sys.argv[1:6])
print(f"   mask {mask:.2f} s; horizon, one direction {hz:.2f} s = {hz / mask:.1f}x a mask (--flat-earth {hz_flat / mask:.1f}x; target <= 3x)")
print(f"   skyview --directions 16: {sky:.2f} s = {sky / mask:.1f}x a mask (target <= 40x)")
print(f"   horizon --points, 10 000 points x 48 directions: {pts:.2f} s (target <= 5 s)")
PY

echo
echo "== 10. the sky's light, $(basename "$fbm"), the day of section 7 (best of 2, interleaved)"
{ read -r g_hours _; read -r g_global _; read -r g_points _; } < <(scripts/measure.py 2 \
  $hs series "$fbm" "${day[@]}" --products sunhours -o "$work/g1" \
  :: $hs series "$fbm" "${day[@]}" --products sunhours,global -o "$work/g2" \
  :: $hs points "$fbm" "$work/points.csv" "${day[@]}" --products sunhours,beam,global -o "$work/g_points.csv")
python3 - "$g_hours" "$g_global" "$g_points" <<'PY'
import sys
hours, glob, pts = map(float, sys.argv[1:4])
print(f"   series sunhours {hours:.2f} s, with global {glob:.2f} s: global adds {100 * (glob / hours - 1):.1f} % (target <= 30 %)")
print(f"   points, 10 000 points with global: {pts:.2f} s = {100 * pts / hours:.1f} % of the series (target <= 10 %)")
PY

if [ -x build/tests/hillshadow_bench_vulkan ]; then
  echo
  echo "== 5. Vulkan vs CPU (device: $($hs devices | head -1))"
  build/tests/hillshadow_bench_vulkan fbm:2048 || echo "   (no usable Vulkan device)"
  # The horizon's walk on the device: its rasters against the CPU sweep's, raw bytes (a 512^2
  # crop: a CPU device such as lavapipe is slow; scripts/gpu-bench.sh times a real GPU).
  gdal_translate -q -srcwin 768 768 512 512 "$fbm" "$work/crop5.tif"
  for earth in "" --flat-earth; do
    $hs horizon "$work/crop5.tif" "$work/hv5.tif" --directions 4 $earth --backend vulkan -q
    $hs horizon "$work/crop5.tif" "$work/hc5.tif" --directions 4 $earth -q
    gdal_translate -q -of ENVI "$work/hv5.tif" "$work/hv5.raw" && gdal_translate -q -of ENVI "$work/hc5.tif" "$work/hc5.raw"
    echo "   horizon --backend vulkan, 512^2 crop, 4 directions${earth:+ $earth}: $(cmp -s "$work/hv5.raw" "$work/hc5.raw" && echo "the CPU's bits" || echo "DIFFERS from the CPU")"
  done
fi

echo
echo "== 8. scale"
scripts/bench-scale.sh --max "$([ $quick -eq 1 ] && echo 8192 || echo 16384)" --plot bench-scale.png
