#!/usr/bin/env bash
# One meaning per spelling: --azimuth is a true azimuth, gdaldem's -az is a grid azimuth (the
# same as --grid-azimuth), -alt is --altitude, and the ambiguous --az and --alt are refused as
# usage errors (status 2, one line, no output). A meridian convergence (--convergence) turns
# --azimuth, and only --azimuth, into a different grid azimuth.
# usage: azimuth_spellings.sh HILLSHADOW DEM OUT_DIR
set -euo pipefail
hs=$1 dem=$2 out=$3/spellings
rm -rf "$out"; mkdir -p "$out"
fail=0
say() { echo "FAIL: $*"; fail=1; }
for spelling in "--az 110 --altitude 8" "--azimuth 110 --alt 8"; do
  set +e; "$hs" mask "$dem" "$out/refused.tif" $spelling 2>"$out/err"; rc=$?; set -e
  word=$(cut -d' ' -f1 <<<"$spelling"); [ "$word" = "--azimuth" ] && word=--alt
  if [ $rc -ne 2 ]; then say "mask $spelling: exit status $rc, expected 2 (usage error)"
  elif [ "$(wc -l <"$out/err")" -ne 1 ] || ! grep -q -- "$word" "$out/err"; then say "mask $spelling: stderr is not one line naming $word: $(cat "$out/err")"
  elif [ -e "$out/refused.tif" ]; then say "mask $spelling wrote an output"
  else echo "ok: $word is refused: $(cat "$out/err")"; fi
done
pixels() { gdal_translate -q -of XYZ "$out/$1.tif" "$out/$1.xyz"; }
# The flat model: its one light is what a spelling and a convergence turn into a grid azimuth.
run() { local name=$1; shift; "$hs" mask "$dem" "$out/$name.tif" -q --flat-earth "$@"; pixels "$name"; }
run gdal -az 110 -alt 8
run grid --grid-azimuth 110 --altitude 8
run true_c0 --azimuth 110 --altitude 8 --convergence 0
run true_c5 --azimuth 110 --altitude 8 --convergence 5
run grid_c5 --grid-azimuth 110 --altitude 8 --convergence 5
cmp -s "$out/gdal.xyz" "$out/grid.xyz" || say "-az 110 -alt 8 differs from --grid-azimuth 110 --altitude 8"
cmp -s "$out/gdal.xyz" "$out/true_c0.xyz" || say "-az 110 differs from --azimuth 110 at zero convergence"
cmp -s "$out/gdal.xyz" "$out/grid_c5.xyz" || say "--convergence changed a grid azimuth"
cmp -s "$out/gdal.xyz" "$out/true_c5.xyz" && say "--azimuth 110 with 5 deg of convergence gives the mask of grid azimuth 110"
[ $fail -eq 0 ] && echo "ok: -az = --grid-azimuth (convergence ignored), -alt = --altitude, --azimuth is a true azimuth"
exit $fail
