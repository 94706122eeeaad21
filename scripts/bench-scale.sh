#!/usr/bin/env bash
# Benchmark, not a test: how `hillshadow mask DEM OUT -az 315 -alt 15 -q` grows with the DEM.
# For synthetic fBm DEMs of 1024^2, 2048^2, 4096^2, 8192^2 and 16384^2 pixels (up to --max):
# wall time (best of 3 runs up to 4096^2, of 2 at 8192^2, one run above) and peak RSS, per
# pixel and against 2048^2, with the scale targets checked (ns/px at 8192^2 <= 1.1x that at 2048^2; peak RSS
# <= 20 bytes per DEM pixel at 2048^2 and 8192^2), and a log-log plot (scripts/plot-scale.py).
# Each DEM is written by the bench program into a temporary folder and deleted after its run.
# usage: scripts/bench-scale.sh [--max SIZE] [--plot FILE.png]   (after scripts/build.sh)
set -euo pipefail
max=16384 plot=bench-scale.png
while [ $# -gt 0 ]; do
  case $1 in
    --max) max=${2:?--max SIZE}; shift 2 ;;
    --plot) plot=${2:?--plot FILE.png}; shift 2 ;;
    *) echo "usage: bench-scale.sh [--max SIZE] [--plot FILE.png]" >&2; exit 2 ;;
  esac
done
plot=$(realpath -m "$plot")  # relative to where the script was started
cd "$(dirname "$0")/.."
hs=build/hillshadow writer="build/tests/hillshadow_bench_smap --write-fbm"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
csv=$work/scale.csv
echo "size,pixels,wall_s,rss_mib" >"$csv"

echo "== machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(free -g | awk '/^Mem:/{print $2}') GiB; $(date -u +%Y-%m-%dT%H:%MZ)"
echo "== hillshadow $($hs --version | cut -d' ' -f2); mask -az 315 -alt 15 on fBm DEMs (Float32 GeoTIFF, 10 m pixels)"
for n in 1024 2048 4096 8192 16384; do
  [ "$n" -le "$max" ] || break
  # The target compares 8192^2 with a best of 3 at 2048^2: one run would carry all the
  # noise of a shared machine (1.16-1.26x single runs against 1.02-1.08x interleaved).
  runs=3; [ "$n" -gt 4096 ] && runs=2; [ "$n" -gt 8192 ] && runs=1
  dem=$work/fbm$n.tif
  need=$((n * n * 5))  # the Float32 DEM and the 8-bit mask, uncompressed
  if [ "$(df --output=avail -B1 "$work" | tail -1)" -lt "$need" ]; then
    echo "   ${n}^2: skipped, $((need >> 20)) MiB of disk needed in $work" >&2; break
  fi
  t0=$(date +%s.%N)
  $writer "$dem" "$n"
  echo "   ${n}^2: fBm written in $(python3 -c "import time; print(f'{time.time() - $t0:.1f}')") s ($(du -m "$dem" | cut -f1) MiB), mask x$runs ..." >&2
  if ! read -r wall rss < <(scripts/measure.py $runs $hs mask "$dem" "$work/out.tif" -az 315 -alt 15 -q); then
    echo "   ${n}^2: hillshadow mask failed (above); the table stops here" >&2; break
  fi
  echo "$n,$((n * n)),$wall,$rss" >>"$csv"
  rm -f "$dem" "$work/out.tif"
done

echo
awk -F, 'NR > 1 { n++; size[n] = $1; px[n] = $2; wall[n] = $3; rss[n] = $4; ns[n] = $3 * 1e9 / $2
                  bpp[n] = $4 * 1048576 / $2; if ($1 == 2048) ref = ns[n]; at[$1] = n }
  END {
    printf "   %7s %11s %9s %8s %9s %10s %8s\n", "size", "pixels", "wall_s", "ns/px", "vs_2048", "rss_MiB", "B/px"
    for (i = 1; i <= n; i++)
      printf "   %7s %11d %9.3f %8.1f %9s %10.1f %8.2f\n", size[i] "^2", px[i], wall[i], ns[i],
             ref ? sprintf("%.2fx", ns[i] / ref) : "-", rss[i], bpp[i]
    if (ref && (8192 in at)) {
      i = at[8192]; j = at[2048]
      printf "   ns/px 8192^2 / 2048^2 = %.2fx (target <= 1.1x): %s\n", ns[i] / ref, ns[i] / ref <= 1.1 ? "met" : "NOT met"
      printf "   peak RSS bytes/px at 2048^2 and 8192^2 = %.2f and %.2f (target <= 20): %s\n", bpp[j], bpp[i],
             bpp[j] <= 20 && bpp[i] <= 20 ? "met" : "NOT met"
    }
    if (ref && (16384 in at)) {
      i = at[16384]
      printf "   16384^2: ns/px %.2fx that at 2048^2, peak RSS %.2f bytes/px\n", ns[i] / ref, bpp[i]
    }
  }' "$csv"
scripts/plot-scale.py "$csv" "$plot"
echo "   plot: $plot"
