#!/usr/bin/env bash
# Each catchable terminating signal, sent while the output's temporary file exists: the process
# dies of that signal, no temporary is left, and the output of an earlier run is intact. (Only
# SIGINT, SIGTERM and SIGHUP used to clean up; SIGQUIT, SIGXFSZ, SIGPIPE, SIGALRM, SIGUSR1, ...
# left the temporary behind.)
# usage: signals.sh HILLSHADOW SAMPLE_DEM OUT_DIR
set -euo pipefail
set -m  # job control: a background job would otherwise start with SIGINT and SIGQUIT ignored
ulimit -c 0  # SIGQUIT dumps core by default
hs=$1 sample=$2 dir=$3/signals
mkdir -p "$dir"
big=$dir/big.tif
[ -s "$big" ] || gdal_translate -q -outsize 4000 4000 -r bilinear "$sample" "$big"
out=$dir/out.exr
"$hs" mask "$sample" "$out" --azimuth 110 --altitude 8 -q
before=$(md5sum <"$out")
fail=0
for name in QUIT XFSZ PIPE ALRM USR1 USR2 VTALRM PROF XCPU TERM HUP INT; do
  sig=$(kill -l "$name")
  caught=0
  for attempt in 1 2 3; do
    "$hs" mask "$big" "$out" --azimuth 110 --altitude 8 -q &
    pid=$!
    # Wait for the temporary (it exists while the output is written), then send the signal.
    while kill -0 $pid 2>/dev/null; do
      if compgen -G "$dir/.out.tmp.*" >/dev/null; then kill -"$name" $pid; caught=1; break; fi
      sleep 0.005
    done
    set +e
    wait $pid
    rc=$?
    set -e
    [ $caught -eq 1 ] && break
    echo "note: SIG$name attempt $attempt: the run ended before its temporary was seen"
    "$hs" mask "$sample" "$out" --azimuth 110 --altitude 8 -q  # the earlier output again
    before=$(md5sum <"$out")
  done
  if [ $caught -ne 1 ]; then echo "FAIL: SIG$name: never caught a run writing"; fail=1; continue; fi
  ok=1
  [ $rc -eq $((128 + sig)) ] || { echo "FAIL: SIG$name: exit status $rc, expected $((128 + sig))"; ok=0; }
  left=$(ls -A "$dir" | grep '^\.' || true)
  [ -z "$left" ] || { echo "FAIL: SIG$name: temporary files left: $left"; ok=0; rm -f "$dir"/.out.tmp.*; }
  [ "$(md5sum <"$out")" = "$before" ] || { echo "FAIL: SIG$name: the earlier output was changed"; ok=0; }
  [ $ok -eq 1 ] && echo "SIG$name: killed while writing, nothing left" || fail=1
done
[ $fail -eq 0 ] || exit 1
echo "ok: every terminating signal removed the temporary and kept the earlier output"
