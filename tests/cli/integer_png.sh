#!/usr/bin/env bash
# Integer PNG heightmaps (8-bit and 16-bit greyscale, as OpenImageIO reads them) are DEMs whose
# heights are the stored integers: `info` reports their type and exact range, and `mask` and
# `relief -z` give the same pixels as from a Float32 GeoTIFF of the same values (converted by
# GDAL, an independent PNG reader). The PNGs are written here with python3's zlib.
# usage: integer_png.sh HILLSHADOW OUT_DIR
set -euo pipefail
hs=$1 out=$2/integer_png
rm -rf "$out"; mkdir -p "$out"
export GDAL_PAM_ENABLED=NO  # no .aux.xml beside the files
python3 - "$out" <<'PY'
import math, struct, sys, zlib

def write_png(path, width, height, bits, rows):
    pack = (lambda r: bytes(r)) if bits == 8 else (lambda r: b"".join(struct.pack(">H", v) for v in r))
    raw = b"".join(b"\0" + pack(r) for r in rows)  # filter type 0 on every row
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data +
                                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", width, height, bits, 0, 0, 0, 0)  # greyscale
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))

def terrain(width, height, low, high):
    """Two peaks: the lowest value in the corners, exactly `high` on the first peak."""
    def h(x, y):
        a = max(0.0, 1 - math.hypot(x - 20, y - 20) / 18)
        b = 0.6 * max(0.0, 1 - math.hypot(x - 55, y - 38) / 15)
        return round(low + (high - low) * max(a, b))
    return [[h(x, y) for x in range(width)] for y in range(height)]

out = sys.argv[1]
write_png(f"{out}/h8.png", 80, 60, 8, terrain(80, 60, 3, 250))
write_png(f"{out}/h16.png", 80, 60, 16, terrain(80, 60, 1000, 65535))
PY
fail=0
say() { echo "FAIL: $*"; fail=1; }
json_field() { python3 -c 'import json, sys; print(json.load(sys.stdin)[sys.argv[1]])' "$1"; }
same_pixels() {  # two rasters, compared by GDAL
  gdal_translate -q -of XYZ "$1" "$1.xyz" && gdal_translate -q -of XYZ "$2" "$2.xyz" && cmp -s "$1.xyz" "$2.xyz"
}
for spec in "h8 uint8 3 250 1" "h16 uint16 1000 65535 0.004"; do
  set -- $spec
  name=$1 type=$2 lo=$3 hi=$4 z=$5 png=$out/$1.png
  info=$("$hs" info "$png" --json) || { say "$name.png: info failed"; continue; }
  [ "$(json_field type <<<"$info")" = "$type" ] || say "$name.png: type $(json_field type <<<"$info"), expected $type"
  [ "$(json_field min <<<"$info")" = "$lo" ] && [ "$(json_field max <<<"$info")" = "$hi" ] ||
    say "$name.png: heights $(json_field min <<<"$info")..$(json_field max <<<"$info"), expected the stored $lo..$hi"
  gdal_translate -q -ot Float32 "$png" "$out/$name.tif"
  light=(--pixel-size 2 --grid-azimuth 300 --altitude 20 -z "$z" -q)
  "$hs" mask "$png" "$out/${name}_png_mask.tif" "${light[@]}"
  "$hs" mask "$out/$name.tif" "$out/${name}_tif_mask.tif" "${light[@]}"
  same_pixels "$out/${name}_png_mask.tif" "$out/${name}_tif_mask.tif" || say "$name.png: mask differs from the GeoTIFF's"
  shadow=$(awk '$3 == 1' "$out/${name}_png_mask.tif.xyz" | wc -l)
  [ "$shadow" -gt 0 ] || say "$name.png: no cast shadow at all"
  "$hs" relief "$png" "$out/${name}_png_relief.tif" "${light[@]}"
  "$hs" relief "$out/$name.tif" "$out/${name}_tif_relief.tif" "${light[@]}"
  same_pixels "$out/${name}_png_relief.tif" "$out/${name}_tif_relief.tif" || say "$name.png: relief differs from the GeoTIFF's"
  echo "ok: $name.png read as $type, heights $lo..$hi as stored; mask ($shadow pixels in shadow) and relief -z $z as from Float32"
done
exit $fail
