#!/usr/bin/env python3
"""`hillshadow horizon` against GRASS r.horizon on a shared UTM DEM (Mont Ventoux, 200 x 200
pixels of 90 m): 8 directions, both tools on the same cropped file, r.horizon in degrees with
its default sampling (a step of one cell, no distance limit). The agreement is printed per
direction ("rhorizon: ..." lines) and bounded, not hidden: r.horizon steps each ray a cell at a
time from the pixel and reads the terrain by its own interpolation, hillshadow samples every
line of the ray's major axis with the mask's interpolation, so they differ most where the horizon
is near and steep (a sample's position moves the angle there), and agree on far horizons.
usage: rhorizon_compare.py HILLSHADOW OUT_DIR SHARED_DEM_DIR
  (exit 77 = skipped: no shared DEM folder, or no GRASS unless HILLSHADOW_REQUIRE_TOOLS=1)"""
import os, shutil, struct, subprocess, sys

hs, out, shared = sys.argv[1], os.path.join(sys.argv[2], "rhorizon"), sys.argv[3]
dem = os.path.join(shared, "ventoux_srtm3_utm31n_90m.tif")
if not os.path.exists(dem):
    print(f"skipped: {dem} not found (the shared DEMs are absent)")
    sys.exit(77)
if not shutil.which("grass"):
    if os.environ.get("HILLSHADOW_REQUIRE_TOOLS") == "1":
        sys.exit("FAIL: grass (grass-core) not installed, and HILLSHADOW_REQUIRE_TOOLS=1 requires it")
    print("skipped: grass (grass-core) not installed")
    sys.exit(77)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(os.path.join(out, "home"))
crop = os.path.join(out, "dem.tif")
subprocess.run(["gdal_translate", "-q", "-srcwin", "130", "900", "200", "200", dem, crop], check=True)
AZIMUTHS = [0, 45, 90, 135, 180, 225, 270, 315]  # grid azimuths, clockwise from grid north


def pixels(path, band=1):
    raw = os.path.join(out, "read.bin")
    subprocess.run(["gdal_translate", "-q", "-of", "ENVI", "-ot", "Float32", "-b", str(band), path, raw], check=True)
    data = open(raw, "rb").read()
    return struct.unpack("<%df" % (len(data) // 4), data)


# GRASS in a throwaway location made from the crop, with its own HOME (as rsun_compare.sh).
env = dict(os.environ, HOME=os.path.join(out, "home"))
subprocess.run(["grass", "-c", crop, os.path.join(out, "grassdb", "loc"), "-e"], env=env, check=True,
               capture_output=True)
job = os.path.join(out, "job.sh")
with open(job, "w") as f:
    f.write("set -e\nr.in.gdal -o input=%s output=dem --quiet\ng.region raster=dem\n" % crop)
    for a in AZIMUTHS:
        # r.horizon's direction is counter-clockwise from (grid) east.
        f.write("r.horizon -d elevation=dem direction=%g output=hz%d --quiet\n" % ((90 - a) % 360, a))
        f.write("r.out.gdal input=$(g.list raster pattern='hz%d_*' | head -1) output=%s/rh%d.tif --quiet 2>/dev/null\n"
                % (a, out, a))
subprocess.run(["grass", os.path.join(out, "grassdb", "loc", "PERMANENT"), "--exec", "bash", job], env=env, check=True,
               capture_output=True)

mine = {}
for model in ("--flat-earth", None):
    path = os.path.join(out, "hs.tif")
    args = [hs, "horizon", crop, path, "-q"] + sum((["--grid-azimuth", str(a)] for a in AZIMUTHS), [])
    subprocess.run(args + ([model] if model else []), check=True)
    mine[model or "real Earth"] = [pixels(path, b) for b in range(1, len(AZIMUTHS) + 1)]

failures = 0
for model, bands in mine.items():
    worst_median = 0.0
    for a, h in zip(AZIMUTHS, bands):
        g = pixels(os.path.join(out, "rh%d.tif" % a))
        # Pixels both tools give a horizon for (r.horizon writes -90 at the edge facing the
        # direction, as hillshadow does where its ray meets no line).
        d = sorted(x - y for x, y in zip(h, g) if x > -90 and y > -90 and x == x and y == y)
        ad = sorted(abs(x) for x in d)
        n = len(d)
        med, p95 = ad[n // 2], ad[int(0.95 * n)]
        within = sum(1 for x in ad if x <= 1.0) / n
        print(f"rhorizon: {model}, azimuth {a:3d}: {n} pixels, hillshadow - r.horizon median {d[n // 2]:+.3f} deg, "
              f"|diff| median {med:.3f}, 95th percentile {p95:.3f}, within 1 deg {100 * within:.1f} %")
        worst_median = max(worst_median, med)
    # The bound: the two sample the same terrain differently, not a different terrain.
    if worst_median > 0.5:
        print(f"FAIL: {model}: a direction's median |difference| to r.horizon is {worst_median:.3f} deg (> 0.5)")
        failures += 1
sys.exit(1 if failures else 0)
