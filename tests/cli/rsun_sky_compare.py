#!/usr/bin/env python3
"""Per-pixel comparison of hillshadow's day diffuse, reflected and global with GRASS r.sun's
(run by rsun_compare.sh, on the same crop, day and Linke turbidity as the beam's comparison).

usage: rsun_sky_compare.py OUT_DIR
Reads OUT_DIR/*.f32, prints "rsun-sky: ..." lines, exits 1 when a bound below is broken.

The differences that come from the models (r.sun 8.2's drad, Hofierka and Suri 2002):
 1. The sky's diffuse on a tilted surface. r.sun: Muneer's model, D = DHI fx with
    fx = r_sky + 0.252271 fg in shadow, else (N fg + r_sky)(1 - kb) + kb cos(theta) / sin h,
    r_sky = (1 + cos S)/2, fg a function of the slope, kb = B_h / (G0 sin h), N from kb;
    hillshadow: isotropic, Hay-Davies or Perez (--diffuse-model). On level ground all of them
    are DHI: there only the terrain's horizon differs.
 2. The terrain's horizon. r.sun takes no sky view: its diffuse sees the whole sky above the
    surface's own horizon, r_sky; hillshadow's sees V (skyview's skyfactor), which the terrain
    lowers in valleys. Hence isotropic / r.sun on open sunlit ground ~ V / r_sky.
 3. Ground-reflected. r.sun: albedo GHI (1 - cos S) / 2, the ground below the surface's own
    horizon; hillshadow: albedo GHI (1 - V), that and the terrain that hides the sky. So
    hillshadow / r.sun ~ (1 - V) / ((1 - cos S) / 2), larger in valleys; on level open ground
    both are about 0.
 4. ESRA's DHI is the same formula in both (r.sun's drad); the day's sum differs through the
    sun's path (refraction, time steps: rsun_compare.py's terms 3 and 5).
"""
import math
import sys

from rsun_grid import Grid

out = sys.argv[1]
grid = Grid(out)
W, H, raster = grid.W, grid.H, grid.raster
failures = []


rs = {p: raster("rs_" + p) for p in ("diff", "refl", "glob", "beam", "beam_open", "slope")}
hs = {m: {p: raster("hs_%s_%s" % (m, p)) for p in ("diffuse", "reflected", "global")} for m in ("isotropic", "perez")}
V = raster("hs_skyview")
hb, ho = raster("hs_beam"), raster("hs_open_beam")


def stats(values):
    v = sorted(x for x in values if math.isfinite(x))
    if not v:
        return dict(n=0, median=math.nan, p5=math.nan, p95=math.nan)
    at = lambda p: v[min(len(v) - 1, int(p * len(v)))]
    return dict(n=len(v), median=at(0.5), p5=at(0.05), p95=at(0.95))


def line(label, s):
    print("rsun-sky: %s: %d px, median %+.2f%%, 5th..95th percentile %+.2f%% .. %+.2f%%"
          % (label, s["n"], 100 * s["median"], 100 * s["p5"], 100 * s["p95"]))
    return s


def ratio(a, b, k):
    return a[k] / b[k] - 1 if b[k] > 0 else math.nan


# The pixels compared: 2 pixels inside the edge, every value defined; "open": sunlit all day in
# both tools (rsun_compare.py's test, beam with and without terrain shadow).
pixels = [r * W + c for r in range(2, H - 2) for c in range(2, W - 2)]
pixels = [k for k in pixels if all(math.isfinite(x[k]) for x in (rs["diff"], rs["glob"], V, hb, ho, rs["slope"]))
          and all(math.isfinite(hs[m][p][k]) for m in hs for p in hs[m])]
open_both = [k for k in pixels if abs(hb[k] - ho[k]) <= 1e-6 * ho[k] and abs(rs["beam"][k] - rs["beam_open"][k])
             <= 1e-6 * rs["beam_open"][k]]
r_sky = lambda k: (1 + math.cos(math.radians(rs["slope"][k]))) / 2
level_open = [k for k in open_both if rs["slope"][k] < 5]
print("rsun-sky: %d pixels compared, %d sunlit all day in both, %d of them below 5 deg of slope"
      % (len(pixels), len(open_both), len(level_open)))

# 1 and 4: gentle open ground, where Muneer's and the isotropic sky are nearly DHI r_sky: the
# day's DHI sums, once the terrain's view is taken out.
level = line("diffuse, slopes < 5 deg sunlit all day, isotropic / r.sun over V / r_sky - 1 (ESRA's DHI in both)",
             stats([(hs["isotropic"]["diffuse"][k] / rs["diff"][k]) / (V[k] / r_sky(k)) - 1
                    for k in level_open if rs["diff"][k] > 0]))
if level["n"] < 50 or not abs(level["median"]) < 0.01:
    failures.append("gentle open ground's diffuse differs from r.sun's by %+.2f%% over %d px (bound 1%%)"
                    % (100 * level["median"], level["n"]))
# 2: the terrain's horizon: isotropic / r.sun against V / r_sky on open ground.
obstruction = [V[k] / r_sky(k) - 1 for k in open_both]
line("sky view / r_sky - 1 on ground sunlit all day (what r.sun's sky leaves out)", stats(obstruction))
line("diffuse, sunlit all day, isotropic / r.sun - 1", stats([ratio(hs["isotropic"]["diffuse"], rs["diff"], k) for k in open_both]))
residual = line("diffuse, sunlit all day, isotropic / r.sun over V / r_sky - 1 (Muneer against isotropic)",
                stats([(hs["isotropic"]["diffuse"][k] / rs["diff"][k]) / (V[k] / r_sky(k)) - 1
                       for k in open_both if rs["diff"][k] > 0]))
line("diffuse, sunlit all day, perez / r.sun - 1", stats([ratio(hs["perez"]["diffuse"], rs["diff"], k) for k in open_both]))
line("diffuse, all pixels, perez / r.sun - 1", stats([ratio(hs["perez"]["diffuse"], rs["diff"], k) for k in pixels]))
# 3: reflected, against the predicted (1 - V) / ((1 - cos S) / 2), on slopes (level ground gets ~0).
sloped = [k for k in open_both if rs["slope"][k] >= 10 and rs["refl"][k] > 0]
line("reflected, slopes >= 10 deg sunlit all day, hillshadow / r.sun - 1",
     stats([ratio(hs["isotropic"]["reflected"], rs["refl"], k) for k in sloped]))
line("  predicted from the views, (1 - V) / ((1 - cos S) / 2) - 1",
     stats([(1 - V[k]) / (1 - r_sky(k)) - 1 for k in sloped]))
# Global: what a user compares.
for m in ("isotropic", "perez"):
    line("global, sunlit all day, %s / r.sun - 1" % m, stats([ratio(hs[m]["global"], rs["glob"], k) for k in open_both]))
    g = line("global, all pixels, %s / r.sun - 1" % m, stats([ratio(hs[m]["global"], rs["glob"], k) for k in pixels]))
    if not abs(g["median"]) < 0.03:
        failures.append("the median global (%s) differs from r.sun's by %+.2f%% (bound 3%%)" % (m, 100 * g["median"]))
if not abs(residual["median"]) < 0.05:
    failures.append("Muneer against isotropic, the terrain's view removed: %+.2f%% (bound 5%%)" % (100 * residual["median"]))
for f in failures:
    print("FAIL: rsun-sky:", f)
sys.exit(1 if failures else 0)
