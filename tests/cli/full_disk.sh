#!/usr/bin/env bash
# A full file system under every output format: each run either succeeds with the very file a
# roomy disk gets, or exits 1 with one error line and leaves nothing (no output, no temporary).
# The disk is a small tmpfs filled to leave 0, 4 KiB, 8 KiB, ... free; where no tmpfs can be
# mounted (not root), `ulimit -f` with SIGXFSZ ignored makes writes past the limit fail alike.
# usage: full_disk.sh HILLSHADOW SAMPLE_DEM OUT_DIR
set -euo pipefail
hs=$1 sample=$2 work=$3/full_disk
rm -rf "$work"
mkdir -p "$work/disk"
disk=$work/disk
size_kib=4096
mounted=0
if [ -z "${HILLSHADOW_TEST_NO_MOUNT:-}" ] && [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=${size_kib}k hillshadow_test "$disk" 2>/dev/null; then
  mounted=1
  trap 'umount "$disk"' EXIT
fi
echo "full_disk: $([ $mounted -eq 1 ] && echo "a ${size_kib} KiB tmpfs" || echo "ulimit -f")"

clean() { find "$disk" -mindepth 1 -delete; }
# run_limited FREE_BYTES COMMAND...: runs the command with only FREE_BYTES of room for a file.
run_limited() {
  local free=$1; shift
  if [ $mounted -eq 1 ]; then
    head -c $((size_kib * 1024 - free)) /dev/zero >"$disk/filler" 2>/dev/null || true
    "$@"
  else
    ( trap '' XFSZ; ulimit -f $((free / 1024)); exec "$@" )
  fi
}

fail=0
check() {  # check NAME EXT COMMAND-ARGS...: sweeps the free space for one output
  local name=$1 ext=$2; shift 2
  local target=$disk/o.$ext
  clean
  "$hs" "$@" "$target" -q
  local ref=$work/$name.ref
  cp "$target" "$ref.$ext"
  ref=$ref.$ext
  local bytes
  bytes=$(stat -c %s "$ref")
  local free ok=0 failed=0 step=$(( (bytes / 12 + 4095) / 4096 * 4096 ))
  # About a dozen points across the file, and every page near its end (the last buffered chunk).
  local points
  points=$( { for ((free = 0; free < bytes; free += step)); do echo $free; done
              for ((free = bytes / 4096 * 4096 - 8192; free <= bytes + 8192; free += 4096)); do
                [ $free -ge 0 ] && echo $free; done; } | sort -nu)
  for free in $points; do
    clean
    set +e
    # stderr through a pipe: under `ulimit -f` a file could not take the message either.
    local err_text
    err_text=$(run_limited $free "$hs" "$@" "$target" -q 2>&1 >/dev/null)
    local rc=$?
    printf '%s\n' "$err_text" | sed '/^$/d' >"$work/err"
    set -e
    [ $mounted -eq 1 ] && rm -f "$disk/filler"
    local left
    left=$(ls -A "$disk")
    if [ $rc -eq 0 ]; then
      ok=$((ok + 1))
      # EXR headers carry the time of writing (capDate): those files are compared by pixels.
      if ! { [ "$ext" = exr ] && idiff -q "$ref" "$target" >/dev/null 2>&1; } && ! cmp -s "$target" "$ref"; then
        echo "FAIL: $name with $free bytes free: exit 0 but the file differs ($(stat -c %s "$target") of $bytes bytes)"
        fail=1
      fi
      [ "$left" = "o.$ext" ] || { echo "FAIL: $name with $free bytes free: left '$left'"; fail=1; }
    else
      failed=$((failed + 1))
      [ $rc -eq 1 ] || { echo "FAIL: $name with $free bytes free: exit status $rc, expected 1"; fail=1; }
      [ "$(wc -l <"$work/err")" -eq 1 ] || { echo "FAIL: $name with $free bytes free: stderr:"; cat "$work/err"; fail=1; }
      [ -z "$left" ] || { echo "FAIL: $name with $free bytes free: left '$left'"; fail=1; }
    fi
  done
  echo "$name ($bytes bytes): $failed failed cleanly, $ok complete"
  [ $failed -gt 0 ] || { echo "FAIL: $name never ran out of space"; fail=1; }
}

light=(--azimuth 110 --altitude 8)
check mask_gtiff tif mask "$sample" "${light[@]}"
check mask_exr exr mask "$sample" "${light[@]}"
check mask_png png mask "$sample" "${light[@]}"
check relief_exr exr relief "$sample" "${light[@]}"
check relief_png png relief "$sample" "${light[@]}"
[ $fail -eq 0 ] || exit 1
echo "ok: every failed write exited 1 and left nothing; every success wrote the whole file"
