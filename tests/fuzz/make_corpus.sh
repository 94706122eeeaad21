#!/usr/bin/env bash
# How the small seeds of corpus/ were made (kept for reference; the files are committed): tiny
# variants of the bundled sample DEM in every layout the readers handle, and crafted headers
# of the kinds that once broke them (huge claims, truncation, +-Inf, 8-byte files).
# usage: make_corpus.sh   (from anywhere; needs gdal-bin, openimageio-tools, python3)
set -euo pipefail
export GDAL_PAM_ENABLED=NO  # no .aux.xml files beside the seeds
here=$(cd "$(dirname "$0")" && pwd)
sample=$here/../data/jacksboro_fault_3as.tif
t=$here/corpus/tiff o=$here/corpus/oiio
mkdir -p "$t" "$o"
small() { gdal_translate -q -srcwin 100 100 24 18 "$@"; }
small -ot Int16 -co COMPRESS=DEFLATE "$sample" "$t/int16_deflate.tif"
small -ot UInt16 -co COMPRESS=LZW -co PREDICTOR=2 "$sample" "$t/uint16_lzw_pred2.tif"
small -ot Float32 -co COMPRESS=DEFLATE -co PREDICTOR=3 -a_nodata -9999 "$sample" "$t/float32_pred3_nodata.tif"
small -ot Float64 -co TILED=YES -co BLOCKXSIZE=16 -co BLOCKYSIZE=16 "$sample" "$t/float64_tiled.tif"
small -ot Int32 -co COMPRESS=PACKBITS -co BIGTIFF=YES "$sample" "$t/int32_packbits_bigtiff.tif"
small -ot UInt16 -co NBITS=12 "$sample" "$t/uint16_nbits12.tif"
small -ot Int16 -co COMPRESS=ZSTD "$sample" "$t/int16_zstd.tif"
gdal_translate -q -srcwin 100 100 16 12 -b 1 -b 1 -co INTERLEAVE=BAND "$sample" "$t/two_bands_separate.tif"
gdal_translate -q -srcwin 100 100 16 12 -b 1 -b 1 -co INTERLEAVE=PIXEL -co COMPRESS=DEFLATE "$sample" "$t/two_bands_pixel.tif"
head -c 700 "$t/int16_deflate.tif" >"$t/truncated.tif"
oiiotool "$sample" --cut 24x18+100+100 -d float --compression zip -o "$o/float_zip.exr"
oiiotool "$sample" --cut 20x16+100+100 -d half --compression piz -o "$o/half_piz.exr"
oiiotool "$sample" --cut 20x16+100+100 -d float --compression none -o "$o/float_none.exr"
oiiotool "$sample" --cut 16x16+100+100 -d float --compression rle --tile 8 8 -o "$o/float_rle_tiled.exr"
oiiotool "$sample" --cut 16x16+100+100 -d uint16 -o "$o/uint16.png"
printf '\x89PNG\r\n\x1a\n' >"$o/eight_bytes.png"
printf 'v/1\x01\x02\x00\x00\x00' >"$o/eight_bytes.exr"
python3 - "$t" "$o" <<'PY'
import os, struct, sys, zlib
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])), "..", "..", "cli"))
from huge_claims import tiff, png  # the crafted headers of tests/cli/huge_claims.py
t, o = sys.argv[1], sys.argv[2]
side = 46341
tiff(os.path.join(t, "huge_deflate_strip.tif"), side, side, strips=[zlib.compress(b"\0" * 256)])
tiff(os.path.join(t, "huge_strip_past_end.tif"), side, side, compression=1, fake=[(8, 0xFFFFFFF0)])
tiff(os.path.join(t, "huge_strips.tif"), side, side, compression=1, rows_per_strip=4096,
     fake=[(8 + i * 64, 4096 * side * 4) for i in range(12)])
inf = [float("inf"), -float("inf"), float("nan"), 1.0, 2.5, -3.0] * 4
tiff(os.path.join(t, "float32_inf.tif"), 6, 4, compression=1, strips=[struct.pack("<24f", *inf)])
png(os.path.join(o, "huge.png"), 100000, 100000)
PY
