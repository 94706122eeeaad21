#!/usr/bin/env bash
# Inputs that are not regular files, and files no reader should probe: every command fails at
# once (well within a timeout) with exit 1, exactly one stderr line naming the problem, and no
# output file. Before, a FIFO blocked in fopen and /dev/zero or random bytes spun forever in
# OpenImageIO's format probing; an 8-byte PNG printed libpng's own line before ours.
# usage: special_inputs.sh HILLSHADOW OUT_DIR
set -uo pipefail
hs=$1 work=$2/special_inputs
rm -rf "$work"
mkdir -p "$work/out"
fifo=$work/dem.tif
mkfifo "$fifo"
head -c 65536 /dev/urandom >"$work/random.bin"
cp "$work/random.bin" "$work/random.png"
cp "$work/random.bin" "$work/random.exr"
printf '\x89PNG\r\n\x1a\n' >"$work/eight.png"
printf 'v/1\x01\x02\x00\x00\x00' >"$work/eight.exr"

fail=0
# expect INPUT REGEX: every command on INPUT
expect() {
  local input=$1 regex=$2
  local cmd
  for cmd in info mask relief series; do
    local args=()
    case $cmd in
      info) args=(info "$input") ;;
      mask) args=(mask "$input" "$work/out/o.tif" --azimuth 110 --altitude 8) ;;
      relief) args=(relief "$input" "$work/out/o.png" --azimuth 110 --altitude 8) ;;
      series) args=(series "$input" --date 2026-06-21 --step 1h --lat 36 --lon -84 --outdir "$work/out" -q) ;;
    esac
    local start=$SECONDS
    timeout -k 2 10 "$hs" "${args[@]}" >/dev/null 2>"$work/err"
    local rc=$?
    local what="$cmd $(basename "$input")"
    if [ $rc -ne 1 ]; then echo "FAIL: $what: exit status $rc, expected 1 (124: hung)"; fail=1; fi
    if [ "$(wc -l <"$work/err")" -ne 1 ]; then echo "FAIL: $what: $(wc -l <"$work/err") stderr lines:"; cat "$work/err"; fail=1; fi
    if ! grep -Eq -- "$regex" "$work/err"; then echo "FAIL: $what: stderr does not match /$regex/:"; cat "$work/err"; fail=1; fi
    if [ -n "$(ls -A "$work/out")" ]; then echo "FAIL: $what: left $(ls -A "$work/out")"; fail=1; rm -rf "$work/out"/* "$work/out"/.[!.]*; fi
    [ $((SECONDS - start)) -le 5 ] || { echo "FAIL: $what took $((SECONDS - start)) s"; fail=1; }
  done
}

expect "$fifo" "error: .*dem.tif: is a FIFO \(named pipe\), not a regular file"
expect /dev/zero "error: /dev/zero: is a character device, not a regular file"
expect /dev/urandom "error: /dev/urandom: is a character device, not a regular file"
expect /dev/null "error: /dev/null: is a character device, not a regular file"
expect "$work" "error: .*: is a directory, not a raster"
expect "$work/random.bin" "error: .*random.bin: not a readable raster \(not a GeoTIFF, OpenEXR or PNG file\)"
expect "$work/random.png" "error: .*random.png: not a readable raster"
expect "$work/random.exr" "error: .*random.exr: not a readable raster"
expect "$work/eight.png" "error: .*eight.png: not a readable raster"
expect "$work/eight.exr" "error: .*eight.exr: not a readable raster"
[ $fail -eq 0 ] || exit 1
echo "ok: devices, FIFOs, directories and unreadable files fail at once with one line"
