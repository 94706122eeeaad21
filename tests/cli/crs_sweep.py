#!/usr/bin/env python3
"""Every CRS that PROJ knows: hillshadow against PROJ's and GeographicLib's own tools, on shared
DEMs warped into the CRSs national mapping agencies publish (gdalwarp at test time), or given a
synthetic georeference in the CRS's area of use (gdal_translate -a_srs -a_ullr) where no shared
DEM lies in it (polar and national grids).

  sweep        for each CRS: the centre (`info --json`) against `gdaltransform` of the centre
               pixel to the CRS's own geographic CRS (1e-9 deg); the convergence against the
               "Convergence" of `proj -V` at that point (1e-7 deg); the ground pixel size
               against `GeodSolve -i` between neighbouring pixel centres (1e-6 relative); and
               `mask --time`, `series` and `sun --dem` run and agree (light vector, bands).
  feet         heights and coordinates in US survey feet give the mask of the same terrain
               in metres (and the same relief).
  unlocatable  an engineering CRS: the documented error, exit status 1, no output.

Prints a table of the worst error per quantity.
usage: crs_sweep.py {sweep|feet|unlocatable} HILLSHADOW SHARED_DEM_DIR WORK_DIR
exit 77 = skipped (no shared DEM folder)
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

VENTOUX = "srtm3_N44E005_ventoux_voids.tif"      # EPSG:4326, 44-45 N, 5-6 E
TUJUNGA = "bigtujunga_srtm30_utm11n.tif"          # EPSG:32611, San Gabriel Mountains, California
OLINDA = "olinda_dem_utm25s.tif"                  # user-defined UTM 25S (ProjectionGeoKey), Brazil

# GeodSolve -e for the CRS's ellipsoid.
WGS84, GRS80 = "", "-e 6378137 1/298.257222101"
AIRY, BESSEL, INTL = "-e 6377563.396 1/299.3249646", "-e 6377397.155 1/299.1528128", "-e 6378388 1/297"

USER_LCC = "+proj=lcc +lat_1=43 +lat_2=46 +lat_0=44.5 +lon_0=5.5 +x_0=100000 +y_0=200000 +ellps=intl +units=m +no_defs"

EUROPE, CALIFORNIA, BRAZIL = "2026-06-21T07:00Z", "2026-06-21T15:00Z", "2026-06-21T12:00Z"


class Case:
    def __init__(self, label, source, srs, geographic, ellipsoid, time, ul=None, pixel=90.0, assign=None):
        self.label, self.source, self.srs, self.geographic = label, source, srs, geographic
        self.ellipsoid, self.time, self.ul, self.pixel, self.assign = ellipsoid, time, ul, pixel, assign


CASES = [
    # Warped from a shared DEM that lies in the CRS's area of use.
    Case("EPSG:3035", VENTOUX, "EPSG:3035", "EPSG:4258", GRS80, EUROPE),
    Case("EPSG:3034", VENTOUX, "EPSG:3034", "EPSG:4258", GRS80, EUROPE),
    Case("EPSG:2154", VENTOUX, "EPSG:2154", "EPSG:4171", GRS80, EUROPE),
    Case("EPSG:4258", VENTOUX, "EPSG:4258", "EPSG:4258", GRS80, EUROPE),
    Case("EPSG:3857", VENTOUX, "EPSG:3857", "EPSG:4326", WGS84, EUROPE),
    Case("user-defined LCC", VENTOUX, USER_LCC, "+proj=longlat +ellps=intl +no_defs", INTL, EUROPE),
    Case("EPSG:26911", TUJUNGA, "EPSG:26911", "EPSG:4269", GRS80, CALIFORNIA),
    Case("EPSG:26911+5703", TUJUNGA, "EPSG:26911", "EPSG:4269", GRS80, CALIFORNIA, assign="EPSG:26911+5703"),
    Case("EPSG:3310", TUJUNGA, "EPSG:3310", "EPSG:4269", GRS80, CALIFORNIA),
    Case("EPSG:2228 (ftUS)", TUJUNGA, "EPSG:2228", "EPSG:4269", GRS80, CALIFORNIA),
    Case("EPSG:5070", TUJUNGA, "EPSG:5070", "EPSG:4269", GRS80, CALIFORNIA),
    Case("EPSG:4269", TUJUNGA, "EPSG:4269", "EPSG:4269", GRS80, CALIFORNIA),
    Case("EPSG:31985", OLINDA, "EPSG:31985", "EPSG:4674", GRS80, BRAZIL),
    Case("EPSG:5880", OLINDA, "EPSG:5880", "EPSG:4674", GRS80, BRAZIL),
    Case("user-defined UTM 25S", OLINDA, None, "+proj=longlat +ellps=GRS80 +no_defs", GRS80, BRAZIL),
    # Synthetic georeference (upper-left corner, 90 m pixels) inside the area of use.
    Case("EPSG:27700", VENTOUX, "EPSG:27700", "EPSG:4277", AIRY, EUROPE, ul=(320000, 520000)),
    Case("EPSG:28992", VENTOUX, "EPSG:28992", "EPSG:4289", BESSEL, EUROPE, ul=(150000, 470000)),
    Case("EPSG:2056", VENTOUX, "EPSG:2056", "EPSG:4150", BESSEL, EUROPE, ul=(2600000, 1200000)),
    Case("EPSG:31467", VENTOUX, "EPSG:31467", "EPSG:4314", BESSEL, EUROPE, ul=(3500000, 5520000)),
    Case("EPSG:25832", VENTOUX, "EPSG:25832", "EPSG:4258", GRS80, EUROPE, ul=(500000, 5320000)),
    Case("EPSG:3413", VENTOUX, "EPSG:3413", "EPSG:4326", WGS84, "2026-06-21T14:00Z", ul=(150000, -1900000)),
    Case("EPSG:5041", VENTOUX, "EPSG:5041", "EPSG:4326", WGS84, "2026-06-21T09:00Z", ul=(2380000, 1620000)),
    Case("EPSG:3031", VENTOUX, "EPSG:3031", "EPSG:4326", WGS84, "2026-12-21T06:00Z", ul=(1440000, 840000)),
]

TOLERANCE = {"centre": 1e-9, "convergence": 1e-7, "pixel": 1e-6}
failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def run(args, check=True, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if check and r.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: status {r.returncode}: {r.stderr.strip()}")
    return r


def numbers(text):
    out = []
    for token in text.split():
        try:
            out.append(float(token))
        except ValueError:
            pass
    return out


def make_fixture(case, shared, work):
    src = os.path.join(shared, case.source)
    out = os.path.join(work, re.sub(r"[^A-Za-z0-9]+", "_", case.label) + ".tif")
    if case.srs is None:
        shutil.copy(src, out)
    elif case.ul:
        x, y = case.ul
        p = case.pixel
        run(["gdal_translate", "-q", "-srcwin", "400", "400", "200", "200", "-a_srs", case.srs,
             "-a_ullr", str(x), str(y), str(x + 200 * p), str(y - 200 * p), src, out])
    else:
        run(["gdalwarp", "-q", "-overwrite", "-t_srs", case.srs, "-ts", "200", "0", "-r", "bilinear", src, out])
    if case.assign:
        assigned = out[:-4] + "_assigned.tif"
        run(["gdal_translate", "-q", "-a_srs", case.assign, out, assigned])
        out = assigned
    return out


def info(hs, path):
    return json.loads(run([hs, "info", path, "--json"]).stdout)


def gdal_lonlat(path, geographic, pixels):
    lines = "".join(f"{c!r} {r!r}\n" for c, r in pixels)
    v = numbers(run(["gdaltransform", "-t_srs", geographic, path], input=lines).stdout)
    return [(v[i], v[i + 1]) for i in range(0, len(v), 3)]


def proj_string(path):
    words = run(["gdalsrsinfo", "-o", "proj4", path]).stdout.split()
    return [w for w in words if not w.startswith(("+vunits", "+geoidgrids", "+type"))]


def proj_convergence(definition, lon, lat):
    out = run(["proj", "-V"] + definition, input=f"{lon!r} {lat!r}\n").stdout
    m = re.search(r"Convergence.*\[\s*([-0-9.eE+]+)\s*\]", out)
    return float(m.group(1)) if m else None


def geodsolve(ellipsoid, a, b):
    args = ["GeodSolve", "-i", "-p", "12"] + ellipsoid.split()
    return numbers(run(args, input=f"{a[1]!r} {a[0]!r} {b[1]!r} {b[0]!r}\n").stdout)[2]


def lon_diff(a, b):
    return math.remainder(a - b, 360.0)


def same_pixels(a, b, work):
    """The pixel values of two rasters, byte for byte (raw ENVI bands: no coordinates)."""
    xa, xb = os.path.join(work, "a.bin"), os.path.join(work, "b.bin")
    run(["gdal_translate", "-q", "-of", "ENVI", a, xa])
    run(["gdal_translate", "-q", "-of", "ENVI", b, xb])
    with open(xa, "rb") as fa, open(xb, "rb") as fb:
        return fa.read() == fb.read()


def light_of_mask(stderr):
    """grid azimuth, convergence, Lu and s from `mask -v`."""
    az = re.search(r"grid azimuth ([-0-9.]+) deg", stderr)
    conv = re.search(r"convergence ([-0-9.]+) deg", stderr)
    light = re.search(r"Lu ([-0-9.]+), s ([-0-9.]+)", stderr)
    if not (az and conv and light):
        raise RuntimeError("mask -v did not report the light: " + stderr)
    return float(az.group(1)), float(conv.group(1)), float(light.group(1)), float(light.group(2))


def commands_agree(hs, path, case, work, label):
    """mask --time, series (one sample at the same instant) and sun --dem: the one sun of the flat model."""
    mask = os.path.join(work, "mask.tif")
    r = run([hs, "mask", path, mask, "--time", case.time, "-v", "--flat-earth"])
    m_az, m_conv, m_lu, m_s = light_of_mask(r.stderr)
    sun = json.loads(run([hs, "sun", "--dem", path, "--time", case.time, "--json"]).stdout)
    date, clock = case.time[:10], case.time[11:16]
    prefix = os.path.join(work, "series")
    run([hs, "series", path, "--date", date, "--from", clock, "--to", clock, "--step", "1h",
         "--products", "masks", "-o", prefix, "-q", "--flat-earth"])
    band = os.path.join(work, "band1.tif")
    run(["gdal_translate", "-q", "-b", "1", prefix + "_masks.tif", band])
    ok = True
    for what, a, b, tol in (("grid azimuth", m_az, sun["grid_azimuth"], 2e-6), ("convergence", m_conv, sun["convergence"], 2e-6),
                            ("Lu", m_lu, sun["Lu"], 2e-9), ("s", m_s, sun["s"], 2e-9 * max(1.0, abs(m_s)))):
        if abs(a - b) > tol:
            fail(f"{label}: mask -v {what} {a} != sun --dem {b}")
            ok = False
    if not same_pixels(mask, band, work):
        fail(f"{label}: series band 1 differs from mask --time {case.time}")
        ok = False
    return ok, m_conv


def sweep(hs, shared, work):
    rows = []
    worst = {"centre": (0.0, ""), "convergence": (0.0, ""), "pixel": (0.0, "")}
    for case in CASES:
        path = make_fixture(case, shared, work)
        j = info(hs, path)
        if j["center_lat"] is None:
            fail(f"{case.label}: not located ({j['crs']})")
            continue
        w, h = j["width"], j["height"]
        c, r = math.floor(w / 2) + 0.5, math.floor(h / 2) + 0.5
        centre, right, below = gdal_lonlat(path, case.geographic, [(c, r), (c + 1, r), (c, r + 1)])
        e_centre = max(abs(j["center_lat"] - centre[1]), abs(lon_diff(j["center_lon"], centre[0])))
        definition = proj_string(path)
        if "+proj=longlat" in definition:
            reference = 0.0  # proj -V takes no geographic CRS; the convergence is 0 by definition
        else:
            reference = proj_convergence(definition, centre[0], centre[1])
            if reference is None:
                fail(f"{case.label}: proj -V {' '.join(definition)} gave no convergence")
                continue
        e_conv = abs(j["convergence"] - reference)
        sx, sy = geodsolve(case.ellipsoid, centre, right), geodsolve(case.ellipsoid, centre, below)
        px, py = j["pixel_size_m"]
        e_pixel = max(abs(px - sx) / sx, abs(py - sy) / sy)
        for what, e in (("centre", e_centre), ("convergence", e_conv), ("pixel", e_pixel)):
            if e > TOLERANCE[what]:
                fail(f"{case.label}: {what} error {e:.3g} > {TOLERANCE[what]:g}")
            if e >= worst[what][0]:
                worst[what] = (e, case.label)
        agree, mask_conv = commands_agree(hs, path, case, work, case.label)
        if abs(mask_conv - j["convergence"]) > 2e-6:
            fail(f"{case.label}: mask -v convergence {mask_conv} != info {j['convergence']}")
            agree = False
        rows.append((case.label, j["crs"], j["horizontal_unit"], e_centre, e_conv, e_pixel, agree))
    print(f"{'CRS':<22} {'centre (deg)':>12} {'gamma (deg)':>12} {'pixel (rel)':>12}  mask=series=sun  unit  PROJ's CRS")
    for label, crs, unit, ec, eg, ep, agree in rows:
        print(f"{label:<22} {ec:12.2e} {eg:12.2e} {ep:12.2e}  {'yes' if agree else 'NO':<15}  {unit}  {crs}")
    for what, (e, label) in worst.items():
        print(f"[ worst ] {what}: {e:.3g} ({label}); tolerance {TOLERANCE[what]:g}")
    print(f"{len(rows)} of {len(CASES)} CRSs located and checked")


def feet(hs, shared, work):
    """The same terrain in metres (EPSG:26911+5703) and in US survey feet (a user-defined UTM 11N
    in ftUS + NAVD88 height (ftUS), EPSG:6360): coordinates and heights times 3937/1200."""
    k = 3937.0 / 1200.0
    src = os.path.join(shared, TUJUNGA)
    warped = os.path.join(work, "tujunga_26911.tif")
    run(["gdalwarp", "-q", "-overwrite", "-t_srs", "EPSG:26911", "-ts", "200", "0", "-r", "bilinear", "-ot", "Float32",
         "-dstnodata", "None", src, warped])
    metres = os.path.join(work, "metres.tif")
    run(["gdal_translate", "-q", "-a_srs", "EPSG:26911+5703", "-a_nodata", "none", warped, metres])
    meta = json.loads(run(["gdalinfo", "-json", metres]).stdout)
    gt, (w, h) = meta["geoTransform"], meta["size"]
    ulx, uly, lrx, lry = gt[0], gt[3], gt[0] + w * gt[1], gt[3] + h * gt[5]
    horizontal = run(["projinfo", "-q", "-o", "WKT1_GDAL", "+proj=utm +zone=11 +datum=NAD83 +units=us-ft +type=crs"]).stdout
    vertical = run(["projinfo", "-q", "-o", "WKT1_GDAL", "EPSG:6360"]).stdout
    wkt = 'COMPD_CS["NAD83 / UTM zone 11N (ftUS) + NAVD88 height (ftUS)",' + horizontal.strip() + "," + vertical.strip() + "]"
    ft = os.path.join(work, "feet.tif")
    run(["gdal_translate", "-q", "-a_srs", wkt, "-a_ullr", repr(ulx * k), repr(uly * k), repr(lrx * k), repr(lry * k),
         "-scale", "0", "1200", "0", "3937", "-ot", "Float32", "-a_nodata", "none", metres, ft])
    jm, jf = info(hs, metres), info(hs, ft)
    print(f"metres: crs {jm['crs']}, units {jm['horizontal_unit']} / {jm['vertical_unit']}")
    print(f"feet:   crs {jf['crs']}, units {jf['horizontal_unit']} / {jf['vertical_unit']}")
    if (jm["horizontal_unit"], jm["vertical_unit"]) != ("metre", "metre"):
        fail(f"metric twin's units {jm['horizontal_unit']} / {jm['vertical_unit']}")
    if (jf["horizontal_unit"], jf["vertical_unit"]) != ("US survey foot", "US survey foot"):
        fail(f"foot twin's units {jf['horizontal_unit']} / {jf['vertical_unit']}")
    for key in ("center_lat", "center_lon", "convergence"):
        if abs(jm[key] - jf[key]) > 1e-9:
            fail(f"{key}: metres {jm[key]} vs feet {jf[key]}")
    for a, b in zip(jm["pixel_size_m"], jf["pixel_size_m"]):
        if abs(a - b) > 1e-9 * a:
            fail(f"ground pixel size: metres {a} vs feet {b}")
    if abs(jf["max"] / jm["max"] - k) > 1e-6:
        fail(f"heights were not rescaled: max {jf['max']} ft vs {jm['max']} m")
    differing = 0
    for time in ("2026-06-21T14:00Z", "2026-12-21T16:00Z", "2026-03-20T23:30Z"):
        mm, mf = os.path.join(work, "mask_m.tif"), os.path.join(work, "mask_ft.tif")
        lm = light_of_mask(run([hs, "mask", metres, mm, "--time", time, "-v", "--flat-earth"]).stderr)
        lf = light_of_mask(run([hs, "mask", ft, mf, "--time", time, "-v", "--flat-earth"]).stderr)
        if abs(lf[3] / lm[3] - k) > 1e-8:
            fail(f"{time}: ray rise s {lf[3]} ft vs {lm[3]} m per step: not 3937/1200 times")
        if not same_pixels(mm, mf, work):
            fail(f"{time}: the mask in feet differs from the mask in metres")
            differing += 1
        else:
            print(f"ok: {time}: same mask in feet and in metres (s {lm[3]:.6f} m, {lf[3]:.6f} ft per step)")
    # relief: gdaldem's shading takes the geotransform's units with -s 1 (feet over feet here)
    # and the cast shadows are the mask's: the same relief within one grey level.
    rm, rf = os.path.join(work, "relief_m.tif"), os.path.join(work, "relief_ft.tif")
    run([hs, "relief", metres, rm, "--time", "2026-06-21T14:00Z", "-q"])
    run([hs, "relief", ft, rf, "--time", "2026-06-21T14:00Z", "-q"])
    xm, xf = os.path.join(work, "rm.xyz"), os.path.join(work, "rf.xyz")
    run(["gdal_translate", "-q", "-of", "XYZ", rm, xm])
    run(["gdal_translate", "-q", "-of", "XYZ", rf, xf])
    with open(xm) as a, open(xf) as b:
        diffs = [abs(float(p.split()[2]) - float(q.split()[2])) for p, q in zip(a, b)]
    same = sum(d == 0 for d in diffs) / len(diffs)
    print(f"relief in feet vs metres: max |diff| {max(diffs):g}, identical {100 * same:.3f} %")
    if max(diffs) > 1 or same < 0.999:
        fail("relief in feet differs from relief in metres")


def unlocatable(hs, shared, work):
    """An engineering CRS (GDAL's LOCAL_CS: a citation and a linear unit, no model)."""
    path = os.path.join(work, "engineering.tif")
    run(["gdal_translate", "-q", "-srcwin", "0", "0", "50", "50", "-a_srs",
         'LOCAL_CS["Mine grid",UNIT["metre",1],AXIS["Easting",EAST],AXIS["Northing",NORTH]]',
         "-a_ullr", "1000", "2000", "2500", "500", os.path.join(shared, VENTOUX), path])
    expected = (r"^hillshadow: error: .*an engineering \(local\) CRS has no latitude and longitude: cannot locate CRS "
                r"'Mine grid' on the ellipsoid: give --lat/--lon \(and --convergence\)\n$")
    out = os.path.join(work, "engineering_mask.tif")
    for args in ([hs, "mask", path, out, "--time", EUROPE], [hs, "sun", "--dem", path, "--time", EUROPE],
                 [hs, "relief", path, out, "--time", EUROPE],
                 [hs, "series", path, "-o", os.path.join(work, "engineering_day"), "--date", "2026-06-21", "--step", "1h"]):
        r = run(args, check=False)
        name = " ".join(args[1:2])
        if r.returncode != 1 or not re.match(expected, r.stderr) or r.stdout or os.path.exists(out):
            fail(f"{name}: status {r.returncode}, stderr {r.stderr!r}, stdout {r.stdout!r}")
        else:
            print(f"ok: {name}: {r.stderr.strip()}")
    j = info(hs, path)
    if j["crs"] != "Mine grid" or j["center_lat"] is not None or j["horizontal_unit"] != "metre":
        fail(f"info --json: {j}")
    # --lat/--lon (and --convergence) still serve.
    r = run([hs, "mask", path, out, "--time", EUROPE, "--lat", "44.5", "--lon", "5.5", "--convergence", "0", "-q"], check=False)
    if r.returncode != 0 or not os.path.exists(out):
        fail(f"mask with --lat/--lon: status {r.returncode}: {r.stderr}")
    else:
        print("ok: mask --time with --lat/--lon/--convergence on the engineering CRS")


def main():
    mode, hs, shared, work = sys.argv[1:5]
    if not os.path.isdir(shared):
        print(f"skipped: shared DEM folder absent: {shared}")
        return 77
    work = os.path.join(work, "crs_" + mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    {"sweep": sweep, "feet": feet, "unlocatable": unlocatable}[mode](hs, shared, work)
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
