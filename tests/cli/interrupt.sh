#!/usr/bin/env bash
# SIGINT in the middle of a run: the process dies of the signal, no temporary file is left,
# and an output written by an earlier run is still intact.
# usage: interrupt.sh HILLSHADOW SAMPLE_DEM OUT_DIR
set -euo pipefail
set -m  # job control: a background job would otherwise start with SIGINT ignored
hs=$1 sample=$2 dir=$3/interrupt
mkdir -p "$dir"
big=$dir/big.tif
[ -s "$big" ] || gdal_translate -q -outsize 3000 3000 -r bilinear "$sample" "$big"
"$hs" mask "$sample" "$dir/out.tif" --azimuth 110 --altitude 8 -q
before=$(md5sum <"$dir/out.tif")
"$hs" mask "$big" "$dir/out.tif" --azimuth 110 --altitude 1 --backend brute --threads 1 -q &
pid=$!
sleep 1.5
kill -INT $pid
set +e
wait $pid
rc=$?
set -e
[ $rc -eq 130 ] || { echo "FAIL: exit status $rc after SIGINT, expected 130"; exit 1; }
left=$(ls -a "$dir" | grep '\.tmp\.' || true)
[ -z "$left" ] || { echo "FAIL: temporary files left: $left"; exit 1; }
[ "$(md5sum <"$dir/out.tif")" = "$before" ] || { echo "FAIL: the earlier output was changed"; exit 1; }
echo "ok: interrupted run left no partial file and kept the earlier output"
