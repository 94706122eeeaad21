#!/usr/bin/env bash
# Regenerates docs/relief_comparison.png, the README's picture: the bundled sample DEM shaded
# at a low sun, gdaldem-style (local shading only, left) next to hillshadow relief with exact
# cast shadows (right). Needs a built hillshadow (scripts/build.sh) and gdal-bin.
# usage: scripts/readme-figure.sh [OUT_PNG]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/relief_comparison.png}
hs=${HILLSHADOW:-build/hillshadow}
dem=tests/data/jacksboro_fault_3as.tif
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
light=(--grid-azimuth 110 --altitude 6 -s 111120 -q)
"$hs" relief "$dem" "$work/local.tif" --no-cast-shadows "${light[@]}"
"$hs" relief "$dem" "$work/cast.tif" "${light[@]}"
read -r w h < <(gdalinfo -json "$dem" | python3 -c 'import json,sys; print(*json.load(sys.stdin)["size"])')
gap=8
# Two rasters side by side in one VRT (pixel offsets, no georeferencing needed).
cat >"$work/pair.vrt" <<VRT
<VRTDataset rasterXSize="$((2 * w + gap))" rasterYSize="$h">
  <VRTRasterBand dataType="Byte" band="1">
    <NoDataValue>255</NoDataValue>
    <SimpleSource><SourceFilename>$work/local.tif</SourceFilename><SourceBand>1</SourceBand>
      <SrcRect xOff="0" yOff="0" xSize="$w" ySize="$h"/><DstRect xOff="0" yOff="0" xSize="$w" ySize="$h"/></SimpleSource>
    <SimpleSource><SourceFilename>$work/cast.tif</SourceFilename><SourceBand>1</SourceBand>
      <SrcRect xOff="0" yOff="0" xSize="$w" ySize="$h"/><DstRect xOff="$((w + gap))" yOff="0" xSize="$w" ySize="$h"/></SimpleSource>
  </VRTRasterBand>
</VRTDataset>
VRT
mkdir -p "$(dirname "$out")"
gdal_translate -q -of PNG "$work/pair.vrt" "$out"
rm -f "$out.aux.xml"
echo "readme-figure: wrote $out ($(du -k "$out" | cut -f1) KB)"
