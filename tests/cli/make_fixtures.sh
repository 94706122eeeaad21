#!/usr/bin/env bash
# Builds the bad-input fixtures of the CLI tests from the bundled sample DEM, with GDAL.
# usage: make_fixtures.sh SAMPLE_DEM OUT_DIR
set -euo pipefail
sample=$1 dir=$2
mkdir -p "$dir"
echo "this is not a raster" >"$dir/text.tif"
head -c 50000 "$sample" >"$dir/truncated.tif"
# One DEFLATE strip per row (many blocks: decoded in parallel) with 64 bytes in the middle
# of the strip data overwritten: the zlib checksum fails in one strip.
gdal_translate -q -co COMPRESS=DEFLATE -co BLOCKYSIZE=1 "$sample" "$dir/corrupt_strip.tif"
python3 - "$dir/corrupt_strip.tif" <<'PY'
import os, sys
with open(sys.argv[1], "r+b") as f:
    f.seek(os.path.getsize(sys.argv[1]) // 2)
    f.write(b"\xff" * 64)
PY
gdal_translate -q -b 1 -b 1 "$sample" "$dir/two_bands.tif"
gdal_translate -q -a_ullr 10 20 10 20 "$sample" "$dir/zero_pixel.tif"
cat >"$dir/rotated.vrt" <<VRT
<VRTDataset rasterXSize="403" rasterYSize="344">
  <SRS>EPSG:4326</SRS>
  <GeoTransform>-84.0, 0.000833, 0.0001, 36.7, 0.0001, -0.000833</GeoTransform>
  <VRTRasterBand dataType="Int16" band="1">
    <SimpleSource><SourceFilename relativeToVRT="0">$(realpath "$sample")</SourceFilename><SourceBand>1</SourceBand></SimpleSource>
  </VRTRasterBand>
</VRTDataset>
VRT
gdal_translate -q "$dir/rotated.vrt" "$dir/rotated.tif"
# Georeferencing that cannot be on the Earth: a NaN corner, a subnormal and a vanishing pixel
# size, a UTM northing of -1e8 m (PROJ's inverse alone reads it as 0.3 N 93 E).
gdal_translate -q -a_srs EPSG:4326 -a_ullr -84.5 36.7 nan 36.4 "$sample" "$dir/nan_geotransform.tif"
sed "s/-84.0, 0.000833, 0.0001/-84.0, 5e-324, 0/; s/0.0001, -0.000833/0, -0.000833/" "$dir/rotated.vrt" >"$dir/subnormal.vrt"
gdal_translate -q "$dir/subnormal.vrt" "$dir/subnormal_pixel.tif"
gdal_translate -q -a_srs EPSG:4326 -a_ullr -84.5 36.7 -84.49999999999999 36.4 "$sample" "$dir/vanishing_pixel.tif"
gdal_translate -q -a_srs EPSG:32616 -a_ullr 500000 -100000000 536000 -100030000 "$sample" "$dir/off_earth.tif"
gdalwarp -q -overwrite -t_srs EPSG:32616 -tr 90 90 "$sample" "$dir/utm.tif"  # metres horizontally
GDAL_PAM_ENABLED=NO gdal_translate -q -co PROFILE=BASELINE "$sample" "$dir/plain_grid.tif"  # no georeferencing
mkdir -p "$dir/readonly" && chmod 555 "$dir/readonly"
