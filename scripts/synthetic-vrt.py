#!/usr/bin/env python3
"""A gdalbuildvrt-like VRT of COLS x ROWS tiles of TILE's size on TILE's grid, with TILE at
(AT_COL, AT_ROW) and FILLER (a raster of the same size, CRS and type) at every other place: a
mosaic of any size from two files, since a VRT may place one file many times. For the tests
and benchmarks of a job's cost against the size of its context (cli.vrt_many_tiles,
scripts/bench-tiles.sh).

usage: synthetic-vrt.py TILE FILLER OUT.vrt COLS ROWS AT_COL AT_ROW
"""
import json
import os
import subprocess
import sys
from xml.sax.saxutils import escape


def main():
    if len(sys.argv) != 8:
        sys.exit(__doc__.strip().splitlines()[-1])
    tile, filler, out = sys.argv[1:4]
    cols, rows, at_col, at_row = map(int, sys.argv[4:8])
    info = json.loads(subprocess.check_output(["gdalinfo", "-json", tile]))
    gt, wkt = info["geoTransform"], info["coordinateSystem"]["wkt"]
    w, h = info["size"]
    kind = info["bands"][0]["type"]
    x0, y0 = gt[0] - at_col * w * gt[1], gt[3] - at_row * h * gt[5]
    rel = {p: os.path.relpath(os.path.abspath(p), os.path.dirname(os.path.abspath(out))) for p in (tile, filler)}
    lines = [f'<VRTDataset rasterXSize="{cols * w}" rasterYSize="{rows * h}">',
             f"  <SRS>{escape(wkt)}</SRS>",
             f"  <GeoTransform>{x0!r}, {gt[1]!r}, 0, {y0!r}, 0, {gt[5]!r}</GeoTransform>",
             f'  <VRTRasterBand dataType="{kind}" band="1">']
    for r in range(rows):
        for c in range(cols):
            name = rel[tile] if (c, r) == (at_col, at_row) else rel[filler]
            lines += ["    <ComplexSource>",
                      f'      <SourceFilename relativeToVRT="1">{escape(name)}</SourceFilename>',
                      "      <SourceBand>1</SourceBand>",
                      f'      <SrcRect xOff="0" yOff="0" xSize="{w}" ySize="{h}" />',
                      f'      <DstRect xOff="{c * w}" yOff="{r * h}" xSize="{w}" ySize="{h}" />',
                      "    </ComplexSource>"]
    lines += ["  </VRTRasterBand>", "</VRTDataset>"]
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
