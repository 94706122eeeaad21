#!/usr/bin/env python3
"""For every DEM in a folder: `hillshadow mask` it, then check with `gdalinfo -json` (a real
GDAL client, not our reader) that the output has the input's CRS, geotransform and pixel
registration, declares nodata 255, and has exactly as many valid pixels as the input.

usage: georef_roundtrip.py HILLSHADOW DEM_DIR WORK_DIR   (exit 77 = skipped: no DEM_DIR)
"""
import json
import os
import subprocess
import sys


def gdalinfo(path, stats=False):
    args = ["gdalinfo", "-json"] + (["-hist"] if stats else []) + [path]
    env = dict(os.environ, GDAL_PAM_ENABLED="NO")  # never write .aux.xml next to the inputs
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True, env=env).stdout)


def valid_pixels(info):
    """The histogram counts the pixels that are not nodata (statistics stored in a file may be
    stale, so they are not used)."""
    return sum(info["bands"][0]["histogram"]["buckets"])


def check(hillshadow, dem, out):
    exr = dem.endswith(".exr")
    # GDAL has no EXR driver here: compare an EXR with the GeoTIFF it was made from (same
    # pixels, nodata as NaN), except for the georeferencing, which EXR inputs do not carry.
    src = gdalinfo(dem.replace("_f32.exr", ".tif") if exr else dem, stats=True)
    cmd = [hillshadow, "mask", dem, out, "--azimuth", "135", "--altitude", "20", "-q"]
    if exr or "geoTransform" not in src:
        cmd += ["--pixel-size", "30"]
    subprocess.run(cmd, check=True)
    dst = gdalinfo(out, stats=True)
    problems = []
    if exr:
        src = dict(src)
        src.pop("coordinateSystem", None)
    if src.get("coordinateSystem", {}).get("wkt", "") != dst.get("coordinateSystem", {}).get("wkt", ""):
        problems.append("CRS differs")
    sgt, dgt = src.get("geoTransform"), dst.get("geoTransform")
    if exr:
        sgt = None  # EXR inputs carry no georeferencing
    if (sgt is None) != (dgt is None) or (sgt and any(abs(a - b) > 1e-9 * max(1.0, abs(a)) for a, b in zip(sgt, dgt))):
        problems.append(f"geotransform {dgt} != {sgt}")
    area = lambda i: i.get("metadata", {}).get("", {}).get("AREA_OR_POINT")
    if not exr and area(src) != area(dst):
        problems.append(f"AREA_OR_POINT {area(dst)} != {area(src)}")
    if dst["bands"][0].get("noDataValue") != 255:
        problems.append(f"noDataValue {dst['bands'][0].get('noDataValue')} != 255")
    if dst["bands"][0]["type"] != "Byte":
        problems.append("type is not Byte")
    if valid_pixels(src) != valid_pixels(dst):
        problems.append(f"valid pixels {valid_pixels(dst):.0f} != {valid_pixels(src):.0f}")
    return problems


def main():
    hillshadow, dem_dir, work = sys.argv[1:4]
    if not os.path.isdir(dem_dir):
        print(f"skipped: {dem_dir} is absent")
        return 77
    os.makedirs(work, exist_ok=True)
    dems = sorted(f for f in os.listdir(dem_dir) if f.endswith((".tif", ".exr")))
    failed = 0
    for name in dems:
        out = os.path.join(work, os.path.splitext(name)[0] + "_mask.tif")
        problems = check(hillshadow, os.path.join(dem_dir, name), out)
        print(f"{'FAIL' if problems else 'ok  '} {name}: {'; '.join(problems) or 'CRS, geotransform, nodata kept'}")
        failed += bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
