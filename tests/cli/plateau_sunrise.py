#!/usr/bin/env python3
"""A flat 1000 m plateau 153 km wide (UTM 31N, 90 m pixels, 1700 x 200): on the real Earth each
pixel's `series` firstlight is within one step of the moment its own refracted sun centre rises
(apparent elevation 0, NREL SPA at that pixel's latitude and longitude, found by bisection with
`hillshadow sun`), at the west and east edges, the centre and the corners. Under --flat-earth the
whole plateau gets the centre's one sunrise, which this test shows is minutes off at the edges.
usage: plateau_sunrise.py HILLSHADOW OUT_DIR"""
import json, os, subprocess, sys
from datetime import datetime, timedelta, timezone

hs, out = sys.argv[1], os.path.join(sys.argv[2], "plateau_sunrise")
os.makedirs(out, exist_ok=True)
W, H, PX = 1700, 200, 90.0
X0, Y0 = 667000.0 - W / 2 * PX, 4890000.0 + H / 2 * PX
dem = os.path.join(out, "plateau.tif")
subprocess.run(["gdal_create", "-q", "-of", "GTiff", "-outsize", str(W), str(H), "-bands", "1", "-ot", "Float32",
                "-burn", "1000", "-a_srs", "EPSG:32631", "-a_ullr", str(X0), str(Y0), str(X0 + W * PX), str(Y0 - H * PX),
                dem], check=True)
DATE, STEP = "2026-12-21", 60.0  # one-minute steps
STEP_ARG = "1m"


def series(prefix, *extra):
    subprocess.run([hs, "series", dem, "--date", DATE, "--step", STEP_ARG, "--products", "firstlight", "-o", prefix, "-q",
                    *extra], check=True)
    xyz = subprocess.run(["gdal_translate", "-q", "-of", "XYZ", prefix + "_firstlight.tif", "/vsistdout/"],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    return [float(line.split()[2]) for line in xyz if line.strip()]


def lonlat(col, row):
    x, y = X0 + (col + 0.5) * PX, Y0 - (row + 0.5) * PX
    r = subprocess.run(["gdaltransform", "-s_srs", "EPSG:32631", "-t_srs", "EPSG:4326", "-output_xy"],
                       input=f"{x} {y}\n", capture_output=True, text=True, check=True).stdout.split()
    return float(r[1]), float(r[0])


def elevation(lat, lon, t):
    r = subprocess.run([hs, "sun", "--lat", repr(lat), "--lon", repr(lon), "--time", t.strftime("%Y-%m-%dT%H:%M:%SZ"),
                        "--json"], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["elevation"]


def centre_rise_hours(lat, lon):
    """UTC clock hours at which the refracted centre's elevation crosses 0 (bisection to 1 s)."""
    lo = datetime(2026, 12, 21, 4, 0, tzinfo=timezone.utc)
    hi = datetime(2026, 12, 21, 10, 0, tzinfo=timezone.utc)
    while (hi - lo).total_seconds() > 1:
        mid = lo + (hi - lo) / 2
        lo, hi = (mid, hi) if elevation(lat, lon, mid) <= 0 else (lo, mid)
    return hi.hour + hi.minute / 60 + hi.second / 3600


earth = series(os.path.join(out, "earth"))
flat = series(os.path.join(out, "flat"), "--flat-earth")
fail = 0
worst_flat = 0.0
for col, row in [(0, 100), (W - 1, 100), (W // 2, 100), (0, 0), (W - 1, H - 1), (W // 4, 50)]:
    lat, lon = lonlat(col, row)
    rise = centre_rise_hours(lat, lon)
    got = earth[row * W + col]
    off = (got - rise) * 60.0
    worst_flat = max(worst_flat, abs(flat[row * W + col] - rise) * 60.0)
    ok = -1e-6 <= off <= STEP / 60.0 + 1e-6  # the first lit sample is at or after the rise, within a step
    print(f"{'ok' if ok else 'FAIL'}: pixel ({col}, {row}) at {lat:.4f} N {lon:.4f} E: the sun's centre rises "
          f"{rise:.4f} h UTC, firstlight {got:.4f} h ({off:+.2f} min); flat model {flat[row * W + col]:.4f} h")
    fail |= not ok
if worst_flat < 2.0:
    print(f"FAIL: the flat model is only {worst_flat:.1f} min off at worst: the test cannot tell the models apart")
    fail = 1
else:
    print(f"ok: the flat model's one sunrise is {worst_flat:.1f} min off at worst")
sys.exit(1 if fail else 0)
