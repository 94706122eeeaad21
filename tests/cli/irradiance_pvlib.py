#!/usr/bin/env python3
"""`series --products beam,diffuse,reflected,global` against pvlib's get_total_irradiance, the
plane-of-array models of photovoltaic practice, on terrain that casts no shadow:
 * three tilted planes (slope and aspect) under a constant measured series stamped in UTC on
   a June day at 10-minute steps: diffuse and global equal pvlib's poa_sky_diffuse and
   poa_global summed over the same samples within 1e-3 (isotropic, haydavies) and 2e-3 (perez),
   reflected its poa_ground_diffuse; pvlib is handed the same extraterrestrial irradiance
   (ESRA's I0 eps(j)) and air mass (Kasten and Young 1989) that hillshadow uses, and the sun
   that hillshadow's -v reports the place of (pvlib's own SPA, the same delta T, pressure and
   temperature);
 * a flat plain: global is GHI's own sum, reflected 0;
 * a V-valley floor (isotropic): diffuse is DHI's sum times the floor's analytic sky view
   factor, and reflected > 0;
 * the same series stamped in UTC, with an offset, and in local time with --tz give the same
   rasters; a bad row and a gap name their lines;
 * --albedo FILE scales the reflected light; a raster of another size is refused; three
   columns that break the closure are reported;
 * --date-range writes each day's products and their totals;
 * one instant (--time) gives the irradiances themselves, W/m2, equal to pvlib's at that
   instant within the same tolerances.
The samples with the sun at or below the horizon bring nothing (hillshadow's convention, as
r.sun), so pvlib's sums run over the samples with the sun above it.
usage: irradiance_pvlib.py HILLSHADOW OUT_DIR"""
import json, math, os, re, struct, subprocess, sys

import numpy as np
import pandas as pd
import pvlib

hs, out = sys.argv[1], os.path.join(sys.argv[2], "irradiance_pvlib")
os.makedirs(out, exist_ok=True)
failures = 0
PX, W = 10.0, 41               # pixel size (m) and width of the test DEMs
DATE, STEP_MIN = "2026-06-21", 10
FROM, TO = "03:00", "21:00"    # UTC, wider than the day at 44 N
DNI, DHI = 700.0, 120.0        # the constant measured series
DELTA_T, PRESSURE, TEMPERATURE = 69.0, 1013.25, 15.0
X0 = 500000.0 - W * PX / 2     # centred on UTM 31N's central meridian: no grid convergence
Y0 = 4880000.0 + W * PX / 2


def fail(msg):
    global failures
    failures += 1
    print("FAIL:", msg)


def run(*args, check=True):
    r = subprocess.run([hs, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        sys.exit(f"FAIL: hillshadow {' '.join(args)}: {r.stderr.strip()}")
    return r


def make_dem(name, z):
    """A Float32 GeoTIFF of z(east, north) metres (relative to the centre), via ENVI raw."""
    raw = os.path.join(out, name + ".bin")
    c0 = (W - 1) / 2
    values = [z((c - c0) * PX, (c0 - r) * PX) for r in range(W) for c in range(W)]
    with open(raw, "wb") as f:
        f.write(struct.pack("<%df" % (W * W), *values))
    with open(raw[:-4] + ".hdr", "w") as f:
        f.write("ENVI\nsamples = %d\nlines = %d\nbands = 1\nheader offset = 0\nfile type = ENVI Standard\n"
                "data type = 4\ninterleave = bsq\nbyte order = 0\n" % (W, W))
    tif = os.path.join(out, name + ".tif")
    subprocess.run(["gdal_translate", "-q", "-a_srs", "EPSG:32631", "-a_ullr", str(X0), str(Y0), str(X0 + W * PX),
                    str(Y0 - W * PX), raw, tif], check=True)
    return tif


def centre(path):
    """The centre pixel of band 1, through GDAL."""
    r = subprocess.run(["gdallocationinfo", "-valonly", path, str(W // 2), str(W // 2)], capture_output=True,
                       text=True, check=True)
    return float(r.stdout.split()[0])


def utc_stamp(t):
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def write_series(path, stamp=utc_stamp, periods=49, freq="30min", ghi=None):
    """The constant series from the day's midnight UTC (a day every 30 minutes by default), its
    times written by stamp(t); dni and dhi, and a ghi column when given."""
    with open(path, "w") as f:
        f.write("time,dni,dhi\n" if ghi is None else "time,ghi,dni,dhi\n")
        for t in pd.date_range(DATE + " 00:00", periods=periods, freq=freq, tz="UTC"):
            f.write(f"{stamp(t)},{DNI},{DHI}\n" if ghi is None else f"{stamp(t)},{ghi},{DNI},{DHI}\n")
    return path


utc_csv = write_series(os.path.join(out, "utc.csv"))


def series(dem, model, prefix, extra=(), csv=utc_csv):
    window = () if "--from" in extra else ("--from", FROM, "--to", TO)
    r = run("series", dem, "--date", DATE, "--step", f"{STEP_MIN}m", *window, "--flat-earth",
            "--products", "beam,diffuse,reflected,global", "--diffuse-model", model, "--irradiance", csv,
            "--delta-t", str(DELTA_T), "-o", os.path.join(out, prefix), "-v", "-q", *extra)
    return {p: centre(os.path.join(out, f"{prefix}_{p}.tif")) for p in ("beam", "diffuse", "reflected", "global")}, r


def place(stderr):
    """The place and ground pixel size hillshadow's -v reports."""
    m = re.search(r"series at lat (\S+) lon (\S+), convergence (\S+) deg, pixel size (\S+) x (\S+)", stderr)
    if not m:
        sys.exit("FAIL: no place in -v's report: " + stderr)
    return [float(v) for v in m.groups()]


def samples():
    """The sample instants and their weights in hours (series.hpp: the first half a step)."""
    times = pd.date_range(f"{DATE} {FROM}", f"{DATE} {TO}", freq=f"{STEP_MIN}min", tz="UTC")
    weights = np.full(len(times), STEP_MIN / 60.0)
    weights[0] = weights[-1] = STEP_MIN / 120.0
    return times, weights


def pvlib_sums(tilt, azimuth, model, lat, lon, albedo=0.2, instants=None):
    """pvlib's sums over the samples; over `instants` (each weighing one hour), their W/m2."""
    times, weights = samples() if instants is None else (instants, np.ones(len(instants)))
    sp = pvlib.solarposition.get_solarposition(times, lat, lon, altitude=0.0, pressure=PRESSURE * 100.0,
                                               temperature=TEMPERATURE, delta_t=DELTA_T, method="nrel_numpy")
    zen, az = sp["apparent_zenith"].to_numpy(), sp["azimuth"].to_numpy()
    up = zen < 90.0
    elevation = 90.0 - zen
    doy = times.day_of_year.to_numpy()
    dni_extra = 1367.0 * (1.0 + 0.03344 * np.cos(2 * np.pi * doy / 365.25 - 0.048869))  # ESRA's, as hillshadow
    with np.errstate(invalid="ignore"):  # NaN below the horizon, where no sample counts
        airmass = 1.0 / (np.sin(np.radians(elevation)) + 0.50572 * (elevation + 6.07995) ** -1.6364)  # Kasten-Young
    dni = np.full(len(times), DNI)
    dhi = np.full(len(times), DHI)
    ghi = dni * np.cos(np.radians(zen)) + dhi  # the closure hillshadow completes the series with
    total = pvlib.irradiance.get_total_irradiance(tilt, azimuth, zen, az, dni, ghi, dhi, dni_extra=dni_extra,
                                                  airmass=airmass, albedo=albedo, model=model)
    s = lambda v: float(np.sum(np.where(up, np.nan_to_num(np.asarray(v, dtype=float)), 0.0) * weights))
    return {"beam": s(total["poa_direct"]), "diffuse": s(total["poa_sky_diffuse"]),
            "reflected": s(total["poa_ground_diffuse"]), "global": s(total["poa_global"]), "ghi": s(ghi)}


def compare(name, got, want, tolerance):
    for p in ("beam", "diffuse", "reflected", "global"):
        g, w = got[p], want[p]
        scale = max(abs(w), 1.0)
        if not abs(g - w) <= tolerance * scale:
            fail(f"{name}: {p} {g:.6g} Wh/m2 against pvlib's {w:.6g} (relative {abs(g - w) / scale:.2e} > {tolerance})")
        else:
            print(f"ok: {name}: {p} {g:.6g} against {w:.6g} (relative {abs(g - w) / scale:.1e})")


# 1. Tilted planes: slope S toward aspect A (the downslope azimuth, pvlib's surface azimuth).
TOLERANCE = {"isotropic": 1e-3, "haydavies": 1e-3, "perez": 2e-3}
for slope, aspect in ((20.0, 180.0), (35.0, 120.0), (10.0, 270.0)):
    t = math.tan(math.radians(slope))
    dem = make_dem(f"plane_{int(slope)}_{int(aspect)}",
                   lambda e, n: -t * (e * math.sin(math.radians(aspect)) + n * math.cos(math.radians(aspect))))
    for model, tolerance in TOLERANCE.items():
        got, r = series(dem, model, f"plane_{int(slope)}_{int(aspect)}_{model}")
        lat, lon, convergence, gx, gy = place(r.stderr)
        # The slope in ground lengths: the heights' metres over the ground pixel size hillshadow uses.
        tilt = math.degrees(math.atan(t * PX / gx)) if abs(gx - gy) < 1e-9 else None
        if tilt is None or abs(convergence) > 1e-6:
            sys.exit(f"FAIL: the test DEM should have square ground pixels and no convergence ({gx} x {gy}, {convergence})")
        compare(f"slope {slope} aspect {aspect} {model}", got, pvlib_sums(tilt, aspect, model, lat, lon), tolerance)

# 2. A flat plain: global is GHI's sum; nothing reflected.
plain = make_dem("plain", lambda e, n: 0.0)
got, r = series(plain, "perez", "plain")
lat, lon = place(r.stderr)[:2]
want = pvlib_sums(0.0, 180.0, "perez", lat, lon)
if not abs(got["global"] - want["ghi"]) <= 1e-3 * want["ghi"]:
    fail(f"plain: global {got['global']:.6g} against GHI's sum {want['ghi']:.6g}")
if got["reflected"] != 0.0:
    fail(f"plain: reflected {got['reflected']} (nothing is seen below the horizon)")
print(f"plain: global {got['global']:.6g} against GHI's sum {want['ghi']:.6g}")

# 3. A V-valley with 30-degree walls along north-south: its floor's sky view factor is
# (1/2pi) integral of cos^2 H(phi), H = atan(tan 30 |sin phi|), i.e. 1 / sqrt(1 + tan^2 30)
# = cos 30 for the horizontal floor (the walls run past the DEM's edge far enough: the
# horizon across the valley is reached within the DEM for the directions that count).
tan30 = math.tan(math.radians(30.0))
valley = make_dem("valley", lambda e, n: tan30 * abs(e))
directions = 64
got, r = series(valley, "isotropic", "valley", extra=("--directions", str(directions)))
lat, lon = place(r.stderr)[:2]
dhi_sum = pvlib_sums(0.0, 180.0, "isotropic", lat, lon)["diffuse"]  # a level open surface sees DHI
H = [math.atan(tan30 * abs(math.sin(2 * math.pi * i / directions))) for i in range(directions)]
sky_view = sum(math.cos(h) ** 2 for h in H) / directions  # the discrete form hillshadow sums
if not abs(got["diffuse"] - dhi_sum * sky_view) <= 1e-3 * dhi_sum:
    fail(f"valley floor: diffuse {got['diffuse']:.6g} against DHI's sum x sky view {dhi_sum * sky_view:.6g} "
         f"(sky view {sky_view:.6f})")
if not got["reflected"] > 0:
    fail(f"valley floor: reflected {got['reflected']} (the walls fill part of its view)")
print(f"valley floor: diffuse {got['diffuse']:.6g} against {dhi_sum * sky_view:.6g} (sky view {sky_view:.6f}), "
      f"reflected {got['reflected']:.6g}")

# 4. The same series stamped with an offset (another zone's than --tz) and in local time
# without offset give the same rasters; --tz only names the day and the clock (Europe/Paris is
# UTC+2 that day, so 05:00..23:00 there is the UTC run's window).
offset_csv = write_series(os.path.join(out, "offset.csv"),
                          lambda t: t.tz_convert("America/Los_Angeles").strftime("%Y-%m-%dT%H:%M:%S%z"))
local_csv = write_series(os.path.join(out, "local.csv"),
                         lambda t: t.tz_convert("Europe/Paris").strftime("%Y-%m-%dT%H:%M:%S"))
dem = os.path.join(out, "plane_35_120.tif")
base, _ = series(dem, "perez", "stamp_utc", csv=utc_csv)
paris = ("--tz", "Europe/Paris", "--from", "05:00", "--to", "23:00")
for name, csv, extra in (("offset", offset_csv, ()), ("local", local_csv, paris), ("utc_in_paris", utc_csv, paris)):
    got, _ = series(dem, "perez", "stamp_" + name, extra=extra, csv=csv)
    if got != base:
        fail(f"{name}-stamped series: {got} against the UTC-stamped {base}")
# The case: rows stamped Z read with --tz America/Los_Angeles (the window 20:00..24:00
# there on June 20 is 03:00..07:00 UTC on the 21st, inside the series).
r = run("series", dem, "--date", "2026-06-20", "--tz", "America/Los_Angeles", "--from", "20:00", "--to", "24:00",
        "--step", "10m", "--flat-earth", "--products", "global", "--irradiance", utc_csv, "-o",
        os.path.join(out, "los_angeles"), check=False)
if r.returncode != 0:
    fail(f"a UTC-stamped series with --tz America/Los_Angeles: {r.stderr.strip()}")

# 5. A bad row and a gap name their lines.
bad = os.path.join(out, "bad.csv")
with open(bad, "w") as f:
    f.write("time,ghi,dhi\n2026-06-21T00:00:00Z,0,0\n2026-06-21T00:30:00Z,-5,0\n")
r = run("series", dem, "--date", DATE, "--step", "10m", "--products", "global", "--irradiance", bad, "-o",
        os.path.join(out, "bad"), check=False)
if r.returncode == 0 or not re.search(r"bad\.csv:3: bad ghi '-5'", r.stderr):
    fail(f"a bad row: exit {r.returncode}, {r.stderr.strip()!r}")
gap = os.path.join(out, "gap.csv")
with open(gap, "w") as f:
    f.write("time,dni,dhi\n2026-06-21T00:00:00Z,0,0\n2026-06-21T23:00:00Z,0,0\n")
r = run("series", dem, "--date", DATE, "--step", "10m", "--from", FROM, "--to", TO, "--products", "global",
        "--irradiance", gap, "-o", os.path.join(out, "gap"), check=False)
if r.returncode == 0 or not re.search(r"gap in the irradiance series .*\(line 2\).*\(line 3\)", r.stderr):
    fail(f"a gap: exit {r.returncode}, {r.stderr.strip()!r}")
for name in ("bad", "gap"):
    if os.path.exists(os.path.join(out, name + "_global.tif")):
        fail(f"the failed run '{name}' left an output")

# 6. --albedo FILE: a raster on the DEM's grid scales the reflected light pixel by pixel; one
# of another size is refused; all three columns that break the closure are reported.
albedo = make_dem("albedo_half", lambda e, n: 0.5)
half, _ = series(dem, "perez", "albedo_file", extra=("--albedo", albedo))
fifth, _ = series(dem, "perez", "albedo_fifth", extra=("--albedo", "0.2"))
if not abs(half["reflected"] - 2.5 * fifth["reflected"]) <= 1e-5 * half["reflected"] or half["diffuse"] != fifth["diffuse"]:
    fail(f"--albedo raster of 0.5: reflected {half['reflected']} against 2.5 x {fifth['reflected']}")
small = os.path.join(out, "albedo_small.tif")
subprocess.run(["gdal_translate", "-q", "-srcwin", "0", "0", "10", "10", albedo, small], check=True)
r = run("series", dem, "--date", DATE, "--step", "1h", "--products", "reflected", "--albedo", small, "-o",
        os.path.join(out, "albedo_small"), check=False)
if r.returncode != 2 or "10 x 10 pixels; the DEM's grid is 41 x 41" not in r.stderr:
    fail(f"an albedo raster of another size: exit {r.returncode}, {r.stderr.strip()!r}")
three = write_series(os.path.join(out, "three.csv"), periods=25, freq="1h", ghi=500)
r = run("series", dem, "--date", DATE, "--step", "1h", "--from", FROM, "--to", TO, "--flat-earth", "--products",
        "global", "--irradiance", three, "-o", os.path.join(out, "three"), check=False)
if r.returncode != 0 or not re.search(r"three\.csv: \d+ rows break ghi = dni cos Z \+ dhi .*first line \d+", r.stderr):
    fail(f"an inconsistent third column: exit {r.returncode}, {r.stderr.strip()!r}")

# 7. --date-range: each day's products and their totals (the sums of the days' sums).
two_days = write_series(os.path.join(out, "two_days.csv"), periods=97)
run("series", dem, "--date-range", "2026-06-21..2026-06-22", "--step", "10m", "--from", FROM, "--to", TO, "--flat-earth",
    "--products", "diffuse,reflected,global", "--irradiance", two_days, "-o", os.path.join(out, "range"), "-q")
for p in ("diffuse", "reflected", "global"):
    days = [centre(os.path.join(out, f"range_{d}_{p}.tif")) for d in ("20260621", "20260622")]
    total = centre(os.path.join(out, f"range_{p}.tif"))
    if not (abs(total - sum(days)) <= 1e-6 * total and min(days) > 0):
        fail(f"--date-range {p}: total {total} against the days' {days}")

# 8. One instant (series --time): the irradiances themselves, W/m2, against pvlib's at that
# instant, a morning and an afternoon one, on a plane facing south-east.
t35 = math.tan(math.radians(35.0))
facing = make_dem("instant_plane", lambda e, n: -t35 * (e * math.sin(math.radians(120.0)) + n * math.cos(math.radians(120.0))))
for stamp in ("2026-06-21T07:40:00Z", "2026-06-21T14:30:00Z"):
    for model, tolerance in TOLERANCE.items():
        prefix = os.path.join(out, f"instant_{stamp[11:13]}_{model}")
        r = run("series", facing, "--time", stamp, "--flat-earth", "--products", "beam,diffuse,reflected,global",
                "--diffuse-model", model, "--irradiance", utc_csv, "--delta-t", str(DELTA_T), "-o", prefix, "-v", "-q")
        got = {p: centre(f"{prefix}_{p}.tif") for p in ("beam", "diffuse", "reflected", "global")}
        lat, lon, _, gx, _ = place(r.stderr)
        tilt = math.degrees(math.atan(t35 * PX / gx))
        want = pvlib_sums(tilt, 120.0, model, lat, lon, instants=pd.DatetimeIndex([stamp]))
        compare(f"instant {stamp} slope 35 aspect 120 {model} (W/m2)", got, want, tolerance)

sys.exit(1 if failures else 0)
