#!/usr/bin/env python3
"""Independent cast-shadow oracle for hillshadow masks: real Earth, or the engine's flat model.

Shares no code with the engine: pure Python + numpy + pyproj, rasters read through gdal_translate.

Real Earth (default).  P (pixel centre at its DEM height; heights are taken as heights above the
CRS's ellipsoid) is in shadow when the ray from P toward the sun passes below the terrain.  The sun is
at infinity, so the ray has ONE Earth-centred (ECEF) direction S for every pixel: S comes from the
true azimuth/altitude as seen at the DEM's centre pixel (W//2, H//2), through that point's local
East-North-Up frame.  The ray at distance t is  X(t) = X_P + t*S - K*t^2/(2R)*up_P  (R = 6371 km,
up_P = ellipsoid normal at P): terrestrial refraction with coefficient K bends the ray toward the
ground with curvature K/R, modelled as that downward offset; K = 0 is a straight line.  Each sample
is converted ECEF -> geodetic (lon, lat, h) on the CRS's ellipsoid -> CRS x, y -> centre-based pixel
coordinates through the inverse geotransform, and its clearance is h minus the terrain there.
P is SHADOW iff the minimum clearance over the samples is < 0.

Samplers.  "step" (default for the real Earth): samples every --step-px times the smaller ground
pixel size along t, terrain by bilinear interpolation of the 4 surrounding pixel centres.  "grid"
(default for --flat): samples where the ray crosses the grid lines of the major axis (the engine's
definition, see `man hillshadow`, EXACTNESS), terrain linear along that line; on the real Earth the
crossing is interpolated linearly between two steps (error ~ step^2/(8R), micrometres).
A cell with a non-zero weight that is nodata makes the sample "no terrain" (it never occludes, as in
the engine); a cell with a non-zero weight outside the raster ends the ray (lit), as does a ray
higher than the DEM's maximum + 1 m.

--flat reproduces hillshadow's CURRENT model independently, to validate this oracle: the grid is a
flat plane with the ground pixel sizes that `hillshadow info --json` reports, the sun's grid azimuth
is the true azimuth minus the convergence there, the ray rises tan(alt) per metre, no curvature.
With the grid sampler it must agree with the mask pixel for pixel (ties within --tie aside).
--local-sun (diagnostic) gives every pixel the sun at (az, alt) in its OWN East-North-Up frame: what
is left against the flat mask is then the Earth's curvature (and the projection), not the change of
the sun's local direction across the DEM that one ECEF vector implies (~ distance/R).
--time takes az/alt from `hillshadow sun` (the only piece not independent of the engine).

Usage: earth_oracle.py --hillshadow build/hillshadow --dem DEM --azimuth 100 --altitude 5 [--json]
(python3 without numpy/pyproj, e.g. a pyenv shim, re-runs itself under /usr/bin/python3).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import pyproj
except ImportError:  # a pyenv python without the Debian packages: retry with the system one
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

R_EARTH = 6371000.0


def sh(args):
    """Run a command, fail loudly with its stderr."""
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"earth_oracle: {' '.join(args)} failed ({r.returncode}): {r.stderr.strip()}")
    return r.stdout


def read_raster(path, ot, tmp):
    """Band 1 as a numpy array, via gdal_translate to raw ENVI (no GDAL Python bindings needed)."""
    out = os.path.join(tmp, os.path.basename(path) + f".{ot}.bin")
    sh(["gdal_translate", "-q", "-of", "ENVI", "-ot", ot, "-b", "1", path, out])
    info = json.loads(sh(["gdalinfo", "-json", path]))
    w, h = info["size"]
    return np.fromfile(out, dtype={"Float32": np.float32, "Byte": np.uint8}[ot]).reshape(h, w)


class Dem:
    """Heights (NaN = nodata), geotransform, CRS and the transforms the real-Earth ray needs."""

    def __init__(self, path, tmp):
        info = json.loads(sh(["gdalinfo", "-json", path]))
        self.W, self.H = info["size"]
        self.gt = [float(v) for v in info["geoTransform"]]
        z = read_raster(path, "Float32", tmp)
        nd = info["bands"][0].get("noDataValue")
        bad = ~np.isfinite(z)
        if nd is not None and nd == nd:
            bad |= z == np.float32(nd)
        self.z = np.where(bad, np.nan, z.astype(np.float64))
        self.zmax = float(np.nanmax(self.z))
        a = np.array([[self.gt[1], self.gt[2]], [self.gt[4], self.gt[5]]])
        self.ginv = np.linalg.inv(a)
        wkt = (info.get("coordinateSystem") or {}).get("wkt")
        if not wkt:
            sys.exit(f"earth_oracle: {path} has no CRS (both models need one)")
        self.crs = pyproj.CRS.from_wkt(wkt)
        e = self.crs.ellipsoid
        ell = f"+a={e.semi_major_metre!r} +b={e.semi_minor_metre!r}"
        self.to_geo = pyproj.Transformer.from_crs(self.crs, self.crs.geodetic_crs, always_xy=True)
        self.from_geo = pyproj.Transformer.from_crs(self.crs.geodetic_crs, self.crs, always_xy=True)
        self.geo_to_ecef = pyproj.Transformer.from_pipeline(
            f"+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=cart {ell}")
        self.ecef_to_geo = pyproj.Transformer.from_pipeline(
            f"+proj=pipeline +step +inv +proj=cart {ell} +step +proj=unitconvert +xy_in=rad +xy_out=deg")
        self.geod = pyproj.Geod(a=e.semi_major_metre, b=e.semi_minor_metre)

    def xy(self, col, row):
        """CRS coordinates of centre-based pixel coordinates (GDAL: centres at integer + 0.5)."""
        g = self.gt
        c, r = np.asarray(col) + 0.5, np.asarray(row) + 0.5
        return g[0] + c * g[1] + r * g[2], g[3] + c * g[4] + r * g[5]

    def pixel(self, x, y):
        """Centre-based pixel coordinates (col, row) of CRS coordinates."""
        dx, dy = np.asarray(x) - self.gt[0], np.asarray(y) - self.gt[3]
        return (self.ginv[0, 0] * dx + self.ginv[0, 1] * dy - 0.5,
                self.ginv[1, 0] * dx + self.ginv[1, 1] * dy - 0.5)

    def centre(self):
        """lon, lat of the centre pixel (W//2, H//2, as hillshadow takes it), own ground pixel sizes
        (geodesics to the next pixel centres) and convergence there."""
        cc, rc = self.W // 2, self.H // 2
        lon, lat = self.to_geo.transform(*self.xy([cc, cc + 1, cc], [rc, rc, rc + 1]))
        px = self.geod.inv(lon[0], lat[0], lon[1], lat[1])[2]
        py = self.geod.inv(lon[0], lat[0], lon[2], lat[2])[2]
        # convergence = grid azimuth of true north (the sign hillshadow subtracts), numerically
        x0, y0 = self.from_geo.transform(lon[0], lat[0])
        x1, y1 = self.from_geo.transform(lon[0], lat[0] + 1e-4)
        c0, r0 = self.pixel(x0, y0)
        c1, r1 = self.pixel(x1, y1)
        conv = -math.degrees(math.atan2((c1 - c0) * px, -(r1 - r0) * py))
        return lon[0], lat[0], px, py, conv


def sincosd(deg):
    """sin, cos of degrees, exact at multiples of 90 (a due-south sun must give Lu = 0 exactly, as in
    the engine: sin(pi) = 1.2e-16 would touch the neighbouring column with a tiny weight)."""
    r = math.fmod(deg, 360.0) % 360.0
    if r % 90.0 == 0:
        return [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][int(r // 90)]
    return math.sin(math.radians(r)), math.cos(math.radians(r))


def sun_ecef(lon, lat, az, alt):
    """ECEF unit vector(s) toward the sun from true azimuth/altitude in the ENU frame at lon, lat
    (scalars, or arrays for --local-sun: one row per pixel)."""
    lo, la = np.radians(lon), np.radians(lat)
    a, h = math.radians(az), math.radians(alt)
    e = np.stack([-np.sin(lo), np.cos(lo), np.zeros_like(lo)], axis=-1)
    n = np.stack([-np.sin(la) * np.cos(lo), -np.sin(la) * np.sin(lo), np.cos(la)], axis=-1)
    u = np.stack([np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)], axis=-1)
    return math.cos(h) * (math.sin(a) * e + math.cos(a) * n) + math.sin(h) * u


class EarthRay:
    """Positions along the real-Earth rays of the sampled pixels: at(t, i) -> (col, row, h)."""

    def __init__(self, dem, cols, rows, s_ecef, k_refr, local_sun=None):
        self.dem, self.S, self.k = dem, s_ecef, k_refr
        lon, lat = dem.to_geo.transform(*dem.xy(cols, rows))
        if local_sun:  # diagnostic: each pixel sees the sun at (az, alt) in its own ENU frame
            self.S = sun_ecef(lon, lat, *local_sun)
        z = dem.z[rows, cols]
        self.P = np.stack(dem.geo_to_ecef.transform(lon, lat, z), axis=1)
        lo, la = np.radians(lon), np.radians(lat)
        self.up = np.stack([np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)], axis=1)

    def at(self, t, i):
        S = self.S[i] if self.S.ndim == 2 else self.S
        X = self.P[i] + t * S - (self.k * t * t / (2 * R_EARTH)) * self.up[i]
        lon, lat, h = self.dem.ecef_to_geo.transform(X[:, 0], X[:, 1], X[:, 2])
        col, row = self.dem.pixel(*self.dem.from_geo.transform(lon, lat))
        return np.asarray(col), np.asarray(row), np.asarray(h)


class FlatRay:
    """hillshadow's flat model: straight line in pixel space, rising tan(alt) per ground metre."""

    def __init__(self, cols, rows, z, px, py, grid_az, alt):
        sa, ca = sincosd(grid_az)
        self.dc, self.dr = sa / px, -ca / py  # pixels per ground metre
        self.c, self.r, self.z, self.rise = cols, rows, z, math.tan(math.radians(alt))

    def at(self, t, i):
        return self.c[i] + t * self.dc, self.r[i] + t * self.dr, self.z[i] + t * self.rise


def cells(z, rows, cols, w):
    """Sum of w*z over cells; (value, valid, out): zero-weight cells are not touched."""
    H, W = z.shape
    touched = w > 0
    inside = (rows >= 0) & (rows < H) & (cols >= 0) & (cols < W)
    out = (touched & ~inside).any(axis=0)
    v = z[np.clip(rows, 0, H - 1), np.clip(cols, 0, W - 1)]
    valid = ~(touched & inside & np.isnan(v)).any(axis=0) & ~out
    return np.where(touched & inside, w * np.nan_to_num(v), 0.0).sum(axis=0), valid, out


def bilinear(z, col, row):
    """Terrain at centre-based (col, row) from the 4 surrounding pixel centres."""
    c0, r0 = np.floor(col).astype(np.int64), np.floor(row).astype(np.int64)
    fc, fr = col - c0, row - r0
    rows = np.stack([r0, r0, r0 + 1, r0 + 1])
    cols = np.stack([c0, c0 + 1, c0, c0 + 1])
    w = np.stack([(1 - fc) * (1 - fr), fc * (1 - fr), (1 - fc) * fr, fc * fr])
    return cells(z, rows, cols, w)


def on_line(z, major_is_col, m, n):
    """Terrain on grid line m of the major axis, linear along the minor coordinate n."""
    n0 = np.floor(n).astype(np.int64)
    f = n - n0
    m2, n2, w = np.stack([m, m]), np.stack([n0, n0 + 1]), np.stack([1 - f, f])
    return cells(z, n2, m2, w) if major_is_col else cells(z, m2, n2, w)


def major_axis(dc, dr):
    """Major axis of a pixel-space direction: (major_is_col, sign major, sign minor, Lu)."""
    if abs(dc) >= abs(dr):
        return True, math.copysign(1, dc), math.copysign(1, dr), abs(dr) / abs(dc)
    return False, math.copysign(1, dr), math.copysign(1, dc), abs(dc) / abs(dr)


def march(ray, dem, cols, rows, step, sampler, major):
    """March all rays together, step by step; returns each pixel's minimum clearance (m)."""
    n = len(cols)
    minclr = np.full(n, np.inf)
    act = np.arange(n)
    prev = (cols.astype(float), rows.astype(float), dem.z[rows, cols])  # exact P, not round-tripped
    is_col, sm = major[0], major[1]
    i = 0
    while act.size:
        i += 1
        cur = ray.at(i * step, act)
        if sampler == "step":
            ht, valid, out = bilinear(dem.z, cur[0], cur[1])
            clr, hit = cur[2] - ht, valid
        else:
            mp, mc = (prev[0], cur[0]) if is_col else (prev[1], cur[1])
            np_, nc = (prev[1], cur[1]) if is_col else (prev[0], cur[0])
            c = np.floor(mp) + 1 if sm > 0 else np.ceil(mp) - 1
            hit = (mc >= c) if sm > 0 else (mc <= c)
            a = np.where(hit, (c - mp) / np.where(mc != mp, mc - mp, 1), 0.0)
            ht, valid, out = on_line(dem.z, is_col, c.astype(np.int64), np_ + a * (nc - np_))
            clr = prev[2] + a * (cur[2] - prev[2]) - ht
            out &= hit
            hit &= valid
            out |= (cur[0] < -1) | (cur[0] > dem.W) | (cur[1] < -1) | (cur[1] > dem.H)
        minclr[act[hit]] = np.minimum(minclr[act[hit]], clr[hit])
        keep = ~(out | (cur[2] > dem.zmax + 1))
        act, prev = act[keep], tuple(p[keep] for p in cur)
    return minclr


def march_flat_grid(dem, cols, rows, px, py, grid_az, alt):
    """The engine's own sampling (EXACTNESS): rows k = 1, 2, ... of the major axis, cell offset
    ceil(Lu*k) and weight ceil(Lu*k) - Lu*k, ray height P.h + s*k; min clearance per pixel."""
    sa, ca = sincosd(grid_az)
    is_col, sm, sn, lu = major_axis(sa / px, -ca / py)
    pmaj, pmin = (px, py) if is_col else (py, px)
    s = math.tan(math.radians(alt)) * math.hypot(pmaj, lu * pmin)
    pm, pn = (cols, rows) if is_col else (rows, cols)
    z0 = dem.z[rows, cols]
    minclr = np.full(len(cols), np.inf)
    act = np.arange(len(cols))
    k = 0
    while act.size:
        k += 1
        e = lu * k
        ce = math.ceil(e)
        f = ce - e
        far = pn[act] + int(sn) * ce
        m = pm[act] + int(sm) * k
        lo, wlo = (far, 1 - f) if sn < 0 else (far - 1, f)  # weight f on the near cell
        w = np.array([wlo, 1 - wlo])[:, None] * np.ones(act.size)
        ns, ms = np.stack([lo, lo + 1]), np.stack([m, m])
        ht, valid, out = cells(dem.z, ns, ms, w) if is_col else cells(dem.z, ms, ns, w)
        wr = z0[act] + s * k
        clr = wr - ht
        minclr[act[valid]] = np.minimum(minclr[act[valid]], clr[valid])
        act = act[~(out | (wr > dem.zmax + 1))]
    return minclr, dict(major="col" if is_col else "row", Lu=lu, s=s)


def stats(minclr, mask_vals, tie):
    """Agreement figures between oracle (min clearance < 0 = shadow) and the mask (1 = shadow)."""
    ok = mask_vals != 255
    o, h = minclr[ok] < 0, mask_vals[ok] == 1
    dis = o != h
    ac = np.abs(minclr[ok][dis])
    q = (lambda f: float(f(ac)) if ac.size else None)
    return dict(sampled=int(ok.sum()), mask_nodata_at_samples=int((~ok).sum()),
                oracle_shadow_frac=float(o.mean()), hillshadow_shadow_frac=float(h.mean()),
                disagree=int(dis.sum()), disagree_pct=100.0 * float(dis.mean()),
                oracle_shadow_hs_lit=int((o & ~h).sum()), oracle_lit_hs_shadow=int((~o & h).sum()),
                abs_clearance_min=q(np.min), abs_clearance_median=q(np.median),
                abs_clearance_max=q(np.max), tie_m=tie, disagree_beyond_tie=int((ac > tie).sum()))


def sample_pixels(dem, n, seed):
    """Random pixels with a valid height, not on the 1-pixel border."""
    ok = np.isfinite(dem.z)
    ok[0, :] = ok[-1, :] = ok[:, 0] = ok[:, -1] = False
    idx = np.flatnonzero(ok)
    idx = np.random.default_rng(seed).choice(idx, size=min(n, idx.size), replace=False)
    return (idx % dem.W).astype(np.int64), (idx // dem.W).astype(np.int64)


def markdown_row(r):
    """DEM | sun | hillshadow shadow % | differing pixels | beyond the tie | |clearance| median / max."""
    med, top = r["abs_clearance_median"], r["abs_clearance_max"]
    clearance = f"{med:.1f} / {top:.1f}" if med is not None else "-"
    return (f"| {r['dem']} | {r['azimuth']:g} / {r['altitude']:g} | {100 * r['hillshadow_shadow_frac']:.2f} | "
            f"{r['disagree']} ({r['disagree_pct']:.2f} %) | {r['disagree_beyond_tie']} | {clearance} |")


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hillshadow", required=True)
    p.add_argument("--dem", required=True)
    p.add_argument("--azimuth", type=float, help="true azimuth, deg clockwise from true north")
    p.add_argument("--altitude", type=float, help="deg above the horizon (> 0)")
    p.add_argument("--time", help="ISO 8601 instant; az/alt from `hillshadow sun` (NOT independent)")
    p.add_argument("--samples", type=int, default=20000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--refraction", type=float, default=0.0, help="coefficient K (0.13 typical)")
    p.add_argument("--flat", action="store_true", help="hillshadow's flat model (validation)")
    p.add_argument("--engine-flat", action="store_true",
                   help="the real-Earth oracle against hillshadow --flat-earth (the old model: must disagree)")
    p.add_argument("--local-sun", action="store_true",
                   help="diagnostic: the sun at (az, alt) in EVERY pixel's own frame (curvature only)")
    p.add_argument("--sampler", choices=["auto", "step", "grid"], default="auto",
                   help="auto: grid with --flat, step otherwise")
    p.add_argument("--step-px", type=float, default=0.25, help="step, in smaller ground pixels")
    p.add_argument("--tie", type=float, default=0.5, help="tie tolerance on |clearance|, m")
    p.add_argument("--max-disagree-beyond-tie", type=int, help="exit 1 above this many")
    p.add_argument("--min-disagree-beyond-tie", type=int,
                   help="exit 1 below this many (a model the oracle must refute, e.g. --engine-flat)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--row", action="store_true", help="one Markdown table row (scripts/earth-gap.sh)")
    p.add_argument("--dump", help="write cols, rows, min clearance, mask values to this .npz")
    a = p.parse_args()
    if a.time is None and (a.azimuth is None or a.altitude is None):
        p.error("give --azimuth and --altitude, or --time")
    if not 0 < a.step_px <= 1:
        p.error("--step-px must be in (0, 1]")
    return a


def sun_from_time(args):
    """--time: the sun from hillshadow's own SPA (the one shared piece; the geometry stays ours)."""
    j = json.loads(sh([args.hillshadow, "sun", "--dem", args.dem, "--time", args.time, "--json"]))
    return j["azimuth"], j["elevation"]


def main():
    args = parse()
    if not os.path.exists(args.dem):
        print(f"skipped: {args.dem} not found (the shared DEMs are absent)")
        sys.exit(77)
    t_start = time.time()
    if args.time:
        args.azimuth, args.altitude = sun_from_time(args)
    if args.altitude <= 0:
        sys.exit("earth_oracle: the sun must be above the horizon")
    sampler = args.sampler if args.sampler != "auto" else ("grid" if args.flat else "step")
    with tempfile.TemporaryDirectory(prefix="earth_oracle_") as tmp:
        mask_path = os.path.join(tmp, "mask.tif")
        t0 = time.time()
        engine = [args.hillshadow, "mask", args.dem, mask_path, "--azimuth", repr(args.azimuth),
                  "--altitude", repr(args.altitude), "-q"]
        if args.flat or args.engine_flat:
            engine.append("--flat-earth")
        elif args.refraction:
            engine += ["--refraction-coefficient", repr(args.refraction)]
        sh(engine)
        t_hs = time.time() - t0
        mask = read_raster(mask_path, "Byte", tmp)
        dem = Dem(args.dem, tmp)
    hs = json.loads(sh([args.hillshadow, "info", args.dem, "--json"]))
    lon0, lat0, px, py, conv = dem.centre()
    cols, rows = sample_pixels(dem, args.samples, args.seed)
    hpx, hpy = hs["pixel_size_m"]
    if abs(hpx - hpy) <= 1e-7 * max(hpx, hpy):  # the engine merges near-equal sizes
        hpx = hpy = (hpx + hpy) / 2
    grid_az = args.azimuth - hs["convergence"]
    step = args.step_px * min(px, py)
    extra = {}
    t0 = time.time()
    if args.flat and sampler == "grid":
        minclr, extra = march_flat_grid(dem, cols, rows, hpx, hpy, grid_az, args.altitude)
    elif args.flat:
        ray = FlatRay(cols, rows, dem.z[rows, cols], hpx, hpy, grid_az, args.altitude)
        minclr = march(ray, dem, cols, rows, step, sampler, major_axis(ray.dc, ray.dr))
    else:
        S = sun_ecef(lon0, lat0, args.azimuth, args.altitude)
        ray = EarthRay(dem, cols, rows, S, args.refraction,
                       (args.azimuth, args.altitude) if args.local_sun else None)
        cc, rc = np.array([dem.W // 2]), np.array([dem.H // 2])
        c1, r1, _ = EarthRay(dem, cc, rc, S, 0.0).at(1000.0, np.array([0]))
        minclr = march(ray, dem, cols, rows, step, sampler,
                       major_axis(c1[0] - cc[0], r1[0] - rc[0]))
    t_march = time.time() - t0
    res = stats(minclr, mask[rows, cols], args.tie)
    if args.dump:
        np.savez(args.dump, cols=cols, rows=rows, minclr=minclr, mask=mask[rows, cols])
    model = "flat" if args.flat else ("earth-localsun" if args.local_sun else "earth")
    res.update(dem=os.path.basename(args.dem), model=model,
               sampler=sampler, azimuth=args.azimuth, altitude=args.altitude,
               refraction=0.0 if args.flat else args.refraction, step_m=step, seed=args.seed,
               centre_lon=lon0, centre_lat=lat0, hs_center_lon=hs["center_lon"],
               hs_center_lat=hs["center_lat"], own_pixel_size_m=[px, py],
               hs_pixel_size_m=hs["pixel_size_m"], own_convergence=conv,
               hs_convergence=hs["convergence"], hillshadow_s=round(t_hs, 3),
               march_s=round(t_march, 3), total_s=round(time.time() - t_start, 3), **extra)
    if args.row:
        print(markdown_row(res))
    elif args.json:
        print(json.dumps(res))
    else:
        for k, v in res.items():
            print(f"{k:24s} {v}")
    lim, least = args.max_disagree_beyond_tie, args.min_disagree_beyond_tie
    beyond = res["disagree_beyond_tie"]
    sys.exit(1 if (lim is not None and beyond > lim) or (least is not None and beyond < least) else 0)


if __name__ == "__main__":
    main()
