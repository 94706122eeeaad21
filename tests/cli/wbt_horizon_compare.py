#!/usr/bin/env python3
"""`hillshadow horizon` against WhiteboxTools' horizon_angle (whitebox-workflows, the test-only
oracle that scripts/install-deps.sh puts in .oracle-venv) on a shared UTM DEM (Mont Ventoux,
the 200 x 200 pixels of 90 m that cli.rhorizon_compare crops), as a Float32 copy (horizon_angle
writes its angles in the input's sample type), flat model, directions given as grid azimuths
(horizon_angle's azimuth is the grid's).

Both tools take the maximum elevation angle over samples of the terrain interpolated linearly
along grid lines. hillshadow samples the lines of the ray's major axis (the paper's ray cast,
which the masks share); horizon_angle samples every grid line the ray crosses, both families,
so its samples include hillshadow's and its horizon is never lower. Along the grid's axes the
two sample sets are the same cells and the angles agree at every pixel; off the axes they agree
wherever the highest sample lies on a major line, and elsewhere horizon_angle is higher by what
its extra samples (on the minor lines) see. The agreement is printed per direction ("wbt: ..."
lines) and bounded.
usage: wbt_horizon_compare.py HILLSHADOW OUT_DIR SHARED_DEM_DIR
  (exit 77 = skipped: no shared DEM folder)"""
import os, shutil, statistics, struct, subprocess, sys

hs, out, shared = sys.argv[1], os.path.join(sys.argv[2], "wbt_horizon"), sys.argv[3]
dem = os.path.join(shared, "ventoux_srtm3_utm31n_90m.tif")
if not os.path.exists(dem):
    print(f"skipped: {dem} not found (the shared DEMs are absent)")
    sys.exit(77)
import whitebox_workflows  # the oracle venv's: a missing module fails the test, never skips it

shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
crop = os.path.join(out, "dem.tif")
subprocess.run(["gdal_translate", "-q", "-ot", "Float32", "-srcwin", "130", "900", "200", "200", dem, crop], check=True)
AXES = [0, 90, 180, 270]
OFF_AXIS = [10, 30, 45, 100, 200, 225, 300, 315]
EQUAL = 1e-3  # degrees: the two tools' own roundings of one angle
NO_SAMPLE = -90.0  # hillshadow's value where the ray meets no sample (the grid's last line)


def pixels(path, band=1):
    raw = os.path.join(out, "read.bin")
    subprocess.run(["gdal_translate", "-q", "-of", "ENVI", "-ot", "Float32", "-b", str(band), path, raw], check=True)
    data = open(raw, "rb").read()
    return struct.unpack("<%df" % (len(data) // 4), data)


directions = AXES + OFF_AXIS
mine = os.path.join(out, "hs.tif")
subprocess.run([hs, "horizon", crop, mine, "-q", "--flat-earth"] +
               sum((["--grid-azimuth", str(a)] for a in directions), []), check=True)
wbe = whitebox_workflows.WbEnvironment()
terrain = wbe.read_raster(crop)
failures = 0
for band, azimuth in enumerate(directions, start=1):
    theirs_path = os.path.join(out, f"wbt{azimuth}.tif")
    wbe.write_raster(wbe.horizon_angle(terrain, azimuth=float(azimuth)), theirs_path)
    pairs = [(h, w) for h, w in zip(pixels(mine, band), pixels(theirs_path)) if h > NO_SAMPLE and w > -1000]
    diff = [w - h for h, w in pairs]
    equal = sum(abs(d) <= EQUAL for d in diff) / len(diff)
    lower = sum(d < -EQUAL for d in diff)
    higher = [d for d in diff if d > EQUAL]
    print(f"wbt: grid azimuth {azimuth:3d}: {len(diff)} pixels, {100 * equal:.2f} % equal within {EQUAL} deg, "
          f"horizon_angle higher at {100 * len(higher) / len(diff):.2f} % (median {statistics.median(higher) if higher else 0:.2f} deg, "
          f"max {max(higher, default=0):.2f}), lower at {lower}")
    if lower:
        print(f"FAIL: grid azimuth {azimuth}: horizon_angle is lower than hillshadow at {lower} pixels, "
              "but its samples include hillshadow's")
        failures += 1
    if azimuth in AXES and equal < 1.0:
        print(f"FAIL: grid azimuth {azimuth}: along an axis both tools read the same cells, "
              f"yet only {100 * equal:.2f} % of the pixels agree")
        failures += 1
    if azimuth not in AXES and equal < 0.6:  # measured 72-97 %: the minor lines decide the rest
        print(f"FAIL: grid azimuth {azimuth}: only {100 * equal:.2f} % of the pixels agree")
        failures += 1
sys.exit(1 if failures else 0)
