#!/usr/bin/env python3
"""`horizon` and `skyview` end to end, read back through GDAL (gdal_translate, gdallocationinfo,
gdalinfo), a real client:
 * horizon > altitude exactly where `mask` says shadow, 0 pixels differing, for 8 directions and
   6 altitudes (float32 numbers) with --flat-earth, on the sample DEM and a shared UTM DEM;
 * a V-valley with 30 degree walls: its floor's horizon is atan(tan 30 |sin phi|) and its sky-view
   factor the mean of that; a plain is level (0 with --flat-earth, just below on the real Earth),
   its sky-view factor 1; a tilted plane's skyfactor is (1 + cos slope) / 2;
 * band descriptions and georeferencing as gdalinfo reads them;
 * --points: a point at a pixel centre equals the raster's pixel; pvsyst writes one point's
   profile; bad point files fail with the file and line.
usage: horizon.py HILLSHADOW OUT_DIR SAMPLE_DEM SHARED_DEM_DIR"""
import json, math, os, struct, subprocess, sys

hs, out, sample, shared = sys.argv[1], os.path.join(sys.argv[2], "horizon"), sys.argv[3], sys.argv[4]
os.makedirs(out, exist_ok=True)
failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL:", msg)


def run(*args, check=True):
    r = subprocess.run([hs, *args, "-q"], capture_output=True, text=True)
    if check and r.returncode != 0:
        sys.exit(f"FAIL: hillshadow {' '.join(args)}: {r.stderr.strip()}")
    return r


def pixels(path, band=1, fmt="f"):
    """Every pixel of a band, row-major, through GDAL."""
    raw = os.path.join(out, "read.bin")
    subprocess.run(["gdal_translate", "-q", "-of", "ENVI", "-b", str(band), path, raw], check=True)
    data = open(raw, "rb").read()
    return list(struct.unpack("<%d%s" % (len(data) // struct.calcsize(fmt), fmt), data))


def info(path):
    return json.loads(subprocess.run(["gdalinfo", "-json", path], capture_output=True, text=True, check=True).stdout)


def make_dem(name, width, height, z, px=10.0, srs="EPSG:32631"):
    """A Float32 GeoTIFF of z(col, row) metres, via an ENVI raw file."""
    raw = os.path.join(out, name + ".bin")
    with open(raw, "wb") as f:
        f.write(struct.pack("<%df" % (width * height), *[z(c, r) for r in range(height) for c in range(width)]))
    with open(raw[:-4] + ".hdr", "w") as f:
        f.write("ENVI\nsamples = %d\nlines = %d\nbands = 1\nheader offset = 0\nfile type = ENVI Standard\n"
                "data type = 4\ninterleave = bsq\nbyte order = 0\n" % (width, height))
    tif = os.path.join(out, name + ".tif")
    x0, y0 = 667000.0, 4890000.0
    subprocess.run(["gdal_translate", "-q", "-a_srs", srs, "-a_ullr", str(x0), str(y0), str(x0 + width * px),
                    str(y0 - height * px), raw, tif], check=True)
    return tif


# 1. Consistency with the mask.
DIRECTIONS = [0, 45, 63.4, 90, 137, 225, 251.3, 315]
ALTITUDES = [0.5, 2, 5.25, 10, 20.5, 45]
dems = [sample]
if os.path.exists(os.path.join(shared, "ventoux_srtm3_utm31n_90m.tif")):
    dems.append(os.path.join(shared, "ventoux_srtm3_utm31n_90m.tif"))
else:
    print("note: the shared DEMs are absent: the consistency check runs on the sample DEM only")
for dem in dems:
    name = os.path.basename(dem)
    hz = os.path.join(out, "consistency.tif")
    run("horizon", dem, hz, "--flat-earth", *sum((["--grid-azimuth", str(a)] for a in DIRECTIONS), []))
    bands = info(hz)["bands"]
    if len(bands) != len(DIRECTIONS):
        fail(f"{name}: {len(bands)} bands, not {len(DIRECTIONS)}")
    for b, a in enumerate(DIRECTIONS, start=1):
        if bands[b - 1].get("description") != "horizon grid azimuth %g deg" % a:
            fail(f"{name}: band {b} description {bands[b - 1].get('description')!r}")
        h = pixels(hz, b)
        for alt in ALTITUDES:
            mask = os.path.join(out, "mask.tif")
            run("mask", dem, mask, "--flat-earth", "--grid-azimuth", str(a), "--altitude", str(alt))
            m = pixels(mask, 1, "B")
            wrong = sum(1 for hv, mv in zip(h, m)
                        if (mv == 255) != math.isnan(hv) or (mv != 255 and (hv > alt) != (mv == 1)))
            if wrong:
                fail(f"{name}: azimuth {a} altitude {alt}: {wrong} pixels where horizon > altitude is not the mask")
    print(f"ok: {name}: horizon > altitude == mask for {len(DIRECTIONS)} directions x {len(ALTITUDES)} altitudes")
    g_in, g_out = info(dem), info(hz)
    if g_in["geoTransform"] != g_out["geoTransform"] or g_in["coordinateSystem"]["wkt"] != g_out["coordinateSystem"]["wkt"]:
        fail(f"{name}: the horizon raster's georeferencing differs from the input's")

# 2. Analytic terrains (10 m pixels, UTM).
N = 101
TAN30 = math.tan(math.radians(30))
valley = make_dem("valley", N, N, lambda c, r: TAN30 * abs(c - N // 2) * 10.0)
centre = (N // 2) * N + N // 2
phis = [0, 30, 45, 80, 90, 135, 200, 290]
hz = os.path.join(out, "valley_h.tif")
# Grid azimuths and the nominal 10 m pixels: the valley runs along the grid's columns (true north
# is 1.4 degrees off there, and the UTM scale makes a pixel 10.0005 m of ground).
nominal = ["--pixel-size", "10", "--force-pixel-size"]
run("horizon", valley, hz, *nominal, *sum((["--grid-azimuth", str(p)] for p in phis), []))
for b, phi in enumerate(phis, start=1):
    got, want = pixels(hz, b)[centre], math.degrees(math.atan(TAN30 * abs(math.sin(math.radians(phi)))))
    if abs(got - want) > 1e-3:
        fail(f"valley floor, azimuth {phi}: horizon {got}, expected {want}")
sv = os.path.join(out, "valley_sv.tif")
run("skyview", valley, sv, *nominal, "--directions", "16", "--products", "svf", "--convergence", "0")
want = 1 - sum(math.sin(math.atan(TAN30 * abs(math.sin(math.radians(22.5 * i))))) for i in range(16)) / 16
if abs(pixels(sv)[centre] - want) > 1e-4:
    fail(f"valley floor svf {pixels(sv)[centre]}, expected {want}")
print("ok: V-valley floor: horizon atan(tan 30 |sin phi|), sky-view factor to match")

plain = make_dem("plain", 60, 60, lambda c, r: 250.0)
mid = 30 * 60 + 30
run("horizon", plain, hz, "--flat-earth", "--directions", "4")
if any(pixels(hz, b)[mid] != 0.0 for b in range(1, 5)):
    fail("a plain under --flat-earth is not level")
run("horizon", plain, hz, "--directions", "4")
curved = [pixels(hz, b)[mid] for b in range(1, 5)]
if not all(-0.01 < v < 0 for v in curved):
    fail(f"a plain on the curved Earth: horizons {curved}, expected just below 0")
run("skyview", plain, sv, "--flat-earth", "--products", "svf,skyfactor")
if abs(pixels(sv, 1)[mid] - 1) > 1e-6 or abs(pixels(sv, 2)[mid] - 1) > 1e-6:
    fail("a plain's sky-view factor is not 1")
print("ok: a plain is level (0 flat, just below on the curved Earth), its sky view 1")

slope = 25.0
plane = make_dem("plane", 80, 80, lambda c, r: math.tan(math.radians(slope)) * 10.0 * (0.6 * c + 0.8 * r))
run("skyview", plane, sv, "--pixel-size", "10", "--force-pixel-size", "--products", "skyfactor", "--directions", "16")
got, want = pixels(sv)[40 * 80 + 40], (1 + math.cos(math.radians(slope))) / 2
if abs(got - want) > 1e-5:
    fail(f"tilted plane skyfactor {got}, expected (1 + cos {slope}) / 2 = {want}")
print(f"ok: a {slope} degree plane's skyfactor is (1 + cos slope) / 2")

# 3. Points at pixel centres equal the raster; pvsyst; bad files.
gt = info(valley)["geoTransform"]
csv = os.path.join(out, "points.csv")
cells = [(50, 50), (10, 70), (77, 3)]
with open(csv, "w") as f:
    f.write("id,x,y\n")
    for i, (c, r) in enumerate(cells):
        f.write("p%d,%r,%r\n" % (i, gt[0] + (c + 0.5) * gt[1], gt[3] + (r + 0.5) * gt[5]))
for model in (["--flat-earth"], []):
    run("horizon", valley, hz, "--directions", "8", *model)
    table = run("horizon", valley, "--points", csv, "--directions", "8", *model).stdout.splitlines()
    if table[0] != "id,azimuth,elevation" or len(table) != 1 + 8 * len(cells):
        fail(f"points table: header {table[0]!r}, {len(table)} lines")
    for line in table[1:]:
        pid, az, el = line.split(",")
        c, r = cells[int(pid[1:])]
        raster = pixels(hz, int(round(float(az) / 45)) + 1)[r * N + c]
        if struct.pack("<f", float(el)) != struct.pack("<f", raster):
            fail(f"point {pid} azimuth {az} {model}: {el} but the raster's pixel is {raster!r}")
print("ok: --points at pixel centres equal the raster (flat and real Earth)")
one = os.path.join(out, "one.csv")
with open(one, "w") as f:
    f.write("id,x,y\nsite,%r,%r\n" % (gt[0] + 50.5 * gt[1], gt[3] + 50.5 * gt[5]))
pv = run("horizon", valley, "--points", one, "--format", "pvsyst").stdout.splitlines()
if not (pv[0].startswith("# hillshadow horizon profile of point site at latitude 44.") and "Azimuth,Height" in pv
        and len(pv) == 3 + 48):
    fail("pvsyst profile: " + "\n".join(pv[:4]))
r = run("horizon", valley, "--points", csv, "--format", "pvsyst", check=False)
if r.returncode != 2 or "one point" not in r.stderr:
    fail(f"pvsyst with 3 points: status {r.returncode}, {r.stderr.strip()}")
bad = os.path.join(out, "bad.csv")
with open(bad, "w") as f:
    f.write("id,x,y\na,1,2\nb,,5\n")
r = run("horizon", valley, "--points", bad, check=False)
if r.returncode != 1 or "bad.csv:3:" not in r.stderr:
    fail(f"a bad point row: status {r.returncode}, {r.stderr.strip()}")
r = run("horizon", valley, os.path.join(out, "x.tif"), check=False)
if r.returncode != 2 or "--directions" not in r.stderr:
    fail(f"no direction: status {r.returncode}, {r.stderr.strip()}")
print("ok: pvsyst profile, and the errors")
sys.exit(1 if failures else 0)
