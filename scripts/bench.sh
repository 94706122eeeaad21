#!/usr/bin/env bash
# Benchmark, not a test: builds Release and prints, measured in this one run on this machine,
#  1. per engine (SMap improved, SMap paper by sweep and by doubling, brute force early exit):
#     SMap build ms, query ns per pixel, samples per query, mismatches against brute force;
#  2. wall time and peak RSS of `hillshadow mask` against `gdaldem hillshade` on the same file.
# DEMs: a 2048x2048 synthetic fBm and the largest shared DEM (when ../shared is there).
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
largest=$(ls -S ../shared/data/dem/*.tif 2>/dev/null | head -1 || true)

echo
echo "== 1. engines (threads: all cores; ms and ns are wall-clock)"
printf "%-34s %6s %5s  %-16s %9s %9s %10s %9s %10s\n" dem az alt engine build_ms query_ms query_ns samples/q mismatches
alts=5,15,45; [ $quick -eq 1 ] && alts=15
$bench "$fbm" --alt $alts --az 315
if [ -n "$largest" ]; then
  if [ $quick -eq 1 ]; then $bench "$largest" --alt 15 --az 315 --no-brute; else $bench "$largest" --alt 5,15 --az 315; fi
fi

echo
echo "== 2. wall time (best of 3) and peak RSS: hillshadow mask vs gdaldem hillshade, az 315 alt 15"
printf "%-34s %8s %9s %8s %9s %7s %12s\n" dem pixels gdaldem_s RSS_MiB mask_s RSS_MiB mask/gdaldem
for dem in "$fbm" $largest; do
  read -r g_s g_rss < <(scripts/measure.py 3 gdaldem hillshade "$dem" "$work/hs.tif" -az 315 -alt 15 -q)
  read -r m_s m_rss < <(scripts/measure.py 3 $hs mask "$dem" "$work/mask.tif" --az 315 --alt 15 -q)
  read -r w h < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
  printf "%-34s %8s %9s %8s %9s %7s %12s\n" "$(basename "$dem")" "$((w * h))" "$g_s" "$g_rss" "$m_s" "$m_rss" \
    "$(python3 -c "print(f'{$m_s / $g_s:.2f}x')")"
  echo "   peak RSS of mask: $(python3 -c "print(f'{$m_rss * 1048576 / ($w * $h):.1f}')") bytes per DEM pixel"
done
