#!/usr/bin/env python3
"""Diagnostic for a curved-Earth engine design (uses earth_oracle.py's functions, no hillshadow code).

Claim tested: with ONE ECEF sun vector (the physical sun at an instant, given as az/alt at the centre
pixel), the real-Earth mask is ~ the engine's unchanged FLAT model (one grid light vector) run on the
heights expressed relative to the centre pixel's tangent plane: z' = z - D^2/(2R), D = the flat grid
distance from the centre pixel (W//2, H//2), R = the Gaussian mean radius at the centre's latitude.
Both sides use the grid-crossing sampler and refraction K = 0.  Prints the disagreement counts of the
real-Earth oracle against the plain flat model and against the flat model on z'.

Usage: tangent_plane_check.py --hillshadow build/hillshadow --dem DEM --azimuth A --altitude ALT
       [--samples N]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import earth_oracle as eo  # noqa: E402  (re-runs under /usr/bin/python3 when numpy is missing)
import numpy as np  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    for a in ("--hillshadow", "--dem"):
        p.add_argument(a, required=True)
    p.add_argument("--azimuth", type=float, required=True)
    p.add_argument("--altitude", type=float, required=True)
    p.add_argument("--samples", type=int, default=20000)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as t:
        dem = eo.Dem(a.dem, t)
    hs = json.loads(subprocess.check_output([a.hillshadow, "info", a.dem, "--json"]))
    px, py = hs["pixel_size_m"]
    grid_az = a.azimuth - hs["convergence"]
    cols, rows = eo.sample_pixels(dem, a.samples, 1)
    lon0, lat0, *_ = dem.centre()
    S = eo.sun_ecef(lon0, lat0, a.azimuth, a.altitude)
    cc, rc = dem.W // 2, dem.H // 2
    c1, r1, _ = eo.EarthRay(dem, np.array([cc]), np.array([rc]), S, 0.0).at(1000.0, np.array([0]))
    earth = eo.march(eo.EarthRay(dem, cols, rows, S, 0.0), dem, cols, rows, 0.25 * min(px, py),
                     "grid", eo.major_axis(c1[0] - cc, r1[0] - rc)) < 0
    flat = eo.march_flat_grid(dem, cols, rows, px, py, grid_az, a.altitude)[0] < 0
    ea, eb = dem.crs.ellipsoid.semi_major_metre, dem.crs.ellipsoid.semi_minor_metre
    e2, s2 = 1 - (eb / ea) ** 2, math.sin(math.radians(lat0)) ** 2
    R = ea * math.sqrt(1 - e2) / (1 - e2 * s2)  # sqrt(M N)
    C, Rw = np.meshgrid(np.arange(dem.W), np.arange(dem.H))
    dem.z = dem.z - (((C - cc) * px) ** 2 + ((Rw - rc) * py) ** 2) / (2 * R)
    dem.zmax = float(np.nanmax(dem.z))
    tang = eo.march_flat_grid(dem, cols, rows, px, py, grid_az, a.altitude)[0] < 0
    print(json.dumps(dict(dem=os.path.basename(a.dem), azimuth=a.azimuth, altitude=a.altitude,
                          sampled=len(cols), earth_vs_flat=int((earth != flat).sum()),
                          earth_vs_flat_tangent_plane=int((earth != tang).sum()))))


if __name__ == "__main__":
    main()
