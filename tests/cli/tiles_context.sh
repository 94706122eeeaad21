#!/usr/bin/env bash
# --context's documented behaviour beyond plain equality: a hole in the context is no
# terrain; misaligned, resampled or foreign-CRS context and windows outside the input are one-
# line errors with exit status 1 (2 for malformed options) and no output; reads are bounded by
# the shadow reach (a high-sun tile must not read the whole mosaic) and peak memory by the
# window read; --max-distance narrows the read.
# usage: tiles_context.sh HILLSHADOW OUT_DIR DEM
set -euo pipefail
[ -f "$3" ] || { echo "skipped: $3 not found (the shared DEMs are absent)"; exit 77; }
hs=$1 out=$2/tiles_context dem=$3
rm -rf "$out"; mkdir -p "$out/tiles"
fail() { echo "FAIL: $*"; exit 1; }
read -r W H < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
"$(dirname "$0")/../../scripts/cut-tiles.sh" "$dem" "$out/tiles" $(((W + 2) / 3)) $(((H + 2) / 3))
fixed=(--pixel-size 70,90 --force-pixel-size -q)

# Expect: status, one line on stderr matching a regex, no output file.
expect_error() {
  local status=$1 regex=$2 output=$3; shift 3
  local err rc=0
  err=$("$hs" "$@" 2>&1 >/dev/null) || rc=$?
  [ "$rc" -eq "$status" ] || fail "exit $rc (expected $status): $*: $err"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "not one line: $err"
  grep -Eq -- "$regex" <<<"$err" || fail "message '$err' does not match '$regex'"
  [ ! -e "$output" ] || fail "$output was written"
  ls "$(dirname "$output")" | grep -q '\.tmp' && fail "a temporary file was left in $(dirname "$output")"
  echo "ok: $regex"
}
centre=$out/tiles/t_01_01.tif
gdal_translate -q -a_ullr $(gdalinfo -json "$out/tiles/t_00_01.tif" | python3 -c '
import json,sys; j=json.load(sys.stdin); g=j["geoTransform"]; w,h=j["size"]
print(g[0]+0.5*g[1], g[3], g[0]+(w+0.5)*g[1], g[3]+h*g[5])') "$out/tiles/t_00_01.tif" "$out/shifted.tif"
gdal_translate -q -tr $(gdalinfo -json "$dem" | python3 -c 'import json,sys; g=json.load(sys.stdin)["geoTransform"]; print(2*g[1], -2*g[5])') "$out/tiles/t_00_01.tif" "$out/coarse.tif"
gdal_translate -q -a_srs EPSG:32617 "$out/tiles/t_00_01.tif" "$out/other_crs.tif"
gdalbuildvrt -q -tr $(gdalinfo -json "$dem" | python3 -c 'import json,sys; g=json.load(sys.stdin)["geoTransform"]; print(0.5*g[1], -0.5*g[5])') "$out/resampled.vrt" "$out"/tiles/*.tif
o=$out/o.tif
expect_error 1 "shifted.tif: origin is not a whole number of pixels" "$o" mask "$centre" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --context "$out/shifted.tif"
expect_error 1 "coarse.tif: pixel size .* differs from the input's" "$o" mask "$centre" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --context "$out/coarse.tif"
expect_error 1 "other_crs.tif: CRS \(EPSG:32617\) differs from the input's" "$o" mask "$centre" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --context "$out/other_crs.tif"
expect_error 1 "resampled.vrt: .*resampled|resampled.vrt: pixel size" "$o" mask "$centre" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --context "$out/resampled.vrt"
expect_error 1 "nothing.tif: no such file" "$o" mask "$centre" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --context "$out/nothing.tif"
expect_error 1 "--srcwin window .* is not inside" "$o" mask "$dem" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --srcwin $((W - 10)) 0 20 20
expect_error 2 "--srcwin" "$o" mask "$dem" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --srcwin 0 0 20
expect_error 2 "--srcwin|--projwin" "$o" mask "$dem" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --srcwin 0 0 20 20 --projwin 0 1 1 0
expect_error 2 "--max-distance" "$o" mask "$dem" "$o" --grid-azimuth 90 --altitude 5 "${fixed[@]}" --max-distance -3

# A hole: without the west tile, the centre tile equals the whole run over the mosaic with a
# nodata hole there (gdalbuildvrt fills holes with the tiles' nodata).
holed=("$out"/tiles/t_00_*.tif "$out"/tiles/t_01_01.tif "$out"/tiles/t_01_02.tif "$out"/tiles/t_02_*.tif)
gdalbuildvrt -q "$out/holed.vrt" "${holed[@]}"
gdal_translate -q "$out/holed.vrt" "$out/holed.tif"
light=(--grid-azimuth 270 --altitude 3 "${fixed[@]}")
"$hs" mask "$out/holed.tif" "$out/holed_mask.tif" "${light[@]}"
"$hs" mask "$centre" "$out/centre_holed.tif" "${light[@]}" --context "${holed[@]}"
read -r cx cy cw ch < <(python3 - "$out/holed.tif" "$centre" <<'PY'
import json, subprocess, sys
m, t = (json.loads(subprocess.check_output(["gdalinfo", "-json", p])) for p in sys.argv[1:])
g, h = m["geoTransform"], t["geoTransform"]
print(round((h[0] - g[0]) / g[1]), round((h[3] - g[3]) / g[5]), *t["size"])
PY
)
gdal_translate -q -of ENVI -srcwin $cx $cy $cw $ch "$out/holed_mask.tif" "$out/a.bin"
gdal_translate -q -of ENVI "$out/centre_holed.tif" "$out/b.bin"
cmp -s "$out/a.bin" "$out/b.bin" || fail "a hole in the context is not the same as a nodata hole in the mosaic"
"$hs" mask "$centre" "$out/centre_full.tif" "${light[@]}" --context "$out"/tiles/*.tif
gdal_translate -q -of ENVI "$out/centre_full.tif" "$out/c.bin"
cmp -s "$out/b.bin" "$out/c.bin" && fail "the west tile casts no shadow at a 3 degree sun from the west: the hole test shows nothing"
echo "ok: a hole in the context is no terrain"

# Bounded reads: the window read (-v) at a 30 degree sun is far smaller than the mosaic, and
# grows toward the sun as the sun gets lower; --max-distance caps it.
read_pixels() { "$hs" mask "$centre" "$o" "$@" -v --context "$out"/tiles/*.tif 2>&1 >/dev/null |
  sed -n 's/.*, read [-0-9]* [-0-9]* \([0-9]*\) \([0-9]*\) .*/\1 \2/p' | awk '{print $1 * $2}'; }
mosaic=$((W * H)) tile=$(gdalinfo -json "$centre" | python3 -c 'import json,sys; w,h=json.load(sys.stdin)["size"]; print(w*h)')
high=$(read_pixels --grid-azimuth 135 --altitude 30 "${fixed[@]}")
low=$(read_pixels --grid-azimuth 135 --altitude 2 "${fixed[@]}")
capped=$(read_pixels --grid-azimuth 135 --altitude 2 "${fixed[@]}" --max-distance 3000)
echo "read: tile $tile px, 30 deg $high px, 2 deg $low px, 2 deg within 3 km $capped px, mosaic $mosaic px"
[ -n "$high" ] && [ "$high" -lt "$mosaic" ] || fail "a 30 degree sun reads the whole mosaic ($high of $mosaic pixels)"
[ "$high" -le $((tile * 5 / 2)) ] || fail "a 30 degree sun reads $high pixels for a $tile pixel tile"
[ "$low" -gt "$high" ] || fail "a 2 degree sun reads no more than a 30 degree sun"
[ "$capped" -lt "$low" ] || fail "--max-distance does not narrow the read"

# Peak memory within 20 bytes per pixel read of the fixed baseline (a 3x3 DEM's run).
gdal_translate -q -srcwin 0 0 3 3 "$dem" "$out/tiny.tif"
rss() { /usr/bin/time -f %M "$hs" mask "$@" 2>&1 >/dev/null | tail -1; }
base=$(rss "$out/tiny.tif" "$out/tiny_mask.tif" --grid-azimuth 135 --altitude 2 "${fixed[@]}")
peak=$(rss "$centre" "$o" --grid-azimuth 135 --altitude 2 "${fixed[@]}" --context "$out"/tiles/*.tif)
echo "peak RSS: $peak KiB, baseline $base KiB, $(( (peak - base) * 1024 / low )) bytes per pixel read"
[ $(( (peak - base) * 1024 )) -le $((20 * low)) ] || fail "peak memory above 20 bytes per pixel read"
echo "ok: reads bounded by the shadow reach"
