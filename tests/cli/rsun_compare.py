#!/usr/bin/env python3
"""Per-pixel comparison of hillshadow's day beam with GRASS r.sun's (run by rsun_compare.sh).

usage: rsun_compare.py OUT_DIR DAY_OF_YEAR LINKE
Reads OUT_DIR/*.f32 (raw native Float32 on the grid of OUT_DIR/dem.tif), prints "rsun: ..."
lines and exits 1 when a bound below is broken. Plain Python, no numpy.

The differences that come from the models, largest first (figures: the June solstice run):
 1. Air-mass height. ESRA's m carries exp(-z / 8434.5): r.sun takes each pixel's height, and
    so does hillshadow on the real Earth (its default; linear between whole metres). Under
    --flat-earth hillshadow takes the DEM centre pixel's for the whole DEM, up to about +-4% over
    240..1900 m, which e_at below predicts from ESRA itself: this run is the real Earth's, so
    the term is 0 and the lines "term 1 removed" show the raw figures.
 2. Terrain shadows. r.sun marches each ray in one-cell steps and takes the height of the
    nearest cell (no interpolation), with the Earth's curvature; hillshadow's test is exact on
    linearly interpolated cross-sections (on the real Earth's frames). At grazing sun r.sun shadows more: a
    pixel in a small gully is shadowed by its raised east neighbour while the sun is between
    north-east and east, the ray being rounded onto that cell.
 3. Refraction. hillshadow uses the refracted elevation for everything (window from the
    refracted sunrise, incidence, shadows); r.sun the geometric one, refraction only inside the
    air mass. +0.07% on level ground in June (+0.4% at the December solstice, lower sun).
 4. Meridian convergence (1.59 degrees here). r.sun takes r.slope.aspect's grid aspect for a
    true azimuth; hillshadow turns the sun into the grid. East faces gain, west faces lose, a
    few tenths of a percent on steep slopes in June.
 5. Sun position and time steps. r.sun: one declination for the whole day (its formula),
    local solar time, each pixel's own latitude, a sample at the middle of every 3-minute bin
    of the solar clock from its sunrise to its sunset. hillshadow: the solar position algorithm
    at every sample at each frame's anchor (blocks of 46 km), samples on the step grid from a
    step before sunrise. At a
    solstice with 3-minute steps, well under 0.1%: refraction alone predicts the +0.07% that
    level ground shows.
 6. The same in both: the solar constant 1367 W/m2, ESRA's eccentricity correction (r.sun's
    history prints 1322.51 W/m2 for day 172), the Linke turbidity, Horn's slope and aspect.
"""
import math
import sys

from rsun_grid import Grid

out, doy, linke = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
grid = Grid(out)
info, W, H, raster = grid.info, grid.W, grid.H, grid.raster
nodata = info["bands"][0].get("noDataValue")
lat = sum(p[1] for p in info["wgs84Extent"]["coordinates"][0][:4]) / 4


hb, hh, ho = raster("hs_beam"), raster("hs_sunhours"), raster("hs_open_beam")
rb, ri, ro = raster("rs_beam"), raster("rs_insol"), raster("rs_beam_open")
slope, aspect, z = raster("rs_slope"), raster("rs_aspect"), raster("dem")
z_centre = z[(H // 2) * W + W // 2]  # hillshadow's air-mass height: the centre pixel's


def no_height(v):
    return math.isnan(v) or (nodata is not None and v == nodata)


# r.sun 8.2's incidence on an inclined plane (Jenco's "equivalent latitude" form) takes the
# plane's longitude shift with atan instead of atan2: wrong by half a day where the plane is
# tilted toward the pole by more than the colatitude, tan(slope) cos(aspect from north) >
# cot(latitude) (north faces steeper than about 46 degrees here). Its beam there is off by up to
# tens of percent (one such pixel integrated directly: hillshadow within 0.4%, r.sun +11%);
# corrected upstream after 8.2 (GRASS pull request 2534, 2023). Those pixels are reported apart.
def pole_steep(k):
    if aspect[k] == 0:  # r.slope.aspect's 0: flat, no orientation
        return False
    from_north = math.radians(90.0 - aspect[k])
    return math.tan(math.radians(slope[k])) * math.cos(from_north) > 1 / math.tan(math.radians(lat))


# Pixels compared: 2 pixels inside the edge (there hillshadow completes the 3x3 window by
# 2a - b across the edge while r.slope.aspect had the real neighbours), whose 3x3 window has no
# nodata (r.slope.aspect gives null there, hillshadow replaces the neighbour by the centre) and
# where every output is defined.
valid, steep = [], []
for r in range(2, H - 2):
    for c in range(2, W - 2):
        k = r * W + c
        if any(no_height(z[k + dr * W + dc]) for dr in (-1, 0, 1) for dc in (-1, 0, 1)):
            continue
        if any(math.isnan(v[k]) for v in (hb, hh, ho, rb, ri, ro, slope, aspect)) or ro[k] <= 0 or ho[k] <= 0:
            continue
        (steep if pole_steep(k) else valid).append(k)
if len(valid) < 0.9 * (W - 4) * (H - 4):
    sys.exit("FAIL: only %d comparable pixels of %d" % (len(valid), W * H))

# "Sunlit all day" = never shadowed by terrain while the sun faces the surface: the same beam
# with and without terrain shadow (hillshadow --above-ground 100000, r.sun -p). Sun hours
# cannot tell it: r.sun counts only the samples that face the surface, hillshadow every
# unblocked one, and a slope facing away from a low sun is blocked by its own upper part.
open_hs = {k for k in valid if abs(hb[k] - ho[k]) <= 1e-6 * ho[k]}
open_rs = {k for k in valid if abs(rb[k] - ro[k]) <= 1e-6 * ro[k]}


# Term 1, predicted: the day's ESRA beam on level ground at the centre's latitude (Cooper's
# declination, 1-minute steps) at height z, E(z); hillshadow / r.sun should be E(z_centre) / E(z).
# The slope spreads the day's energy over other hours (air masses): most of the term, not all.
def esra_day(height):
    decl = math.radians(23.45 * math.sin(2 * math.pi * (284 + doy) / 365))
    phi = math.radians(lat)
    total = 0.0
    for minute in range(24 * 60):
        omega = math.radians((minute + 0.5) / 4.0 - 180.0)
        sin_h = math.sin(phi) * math.sin(decl) + math.cos(phi) * math.cos(decl) * math.cos(omega)
        if sin_h <= 0:
            continue
        h_deg = math.degrees(math.asin(sin_h))
        m = math.exp(-height / 8434.5) / (sin_h + 0.50572 * (h_deg + 6.07995) ** -1.6364)
        rayleigh = (1 / (6.6296 + m * (1.7513 + m * (-0.1202 + m * (0.0065 - m * 0.00013)))) if m <= 20
                    else 1 / (10.4 + 0.718 * m))
        total += math.exp(-0.8662 * linke * m * rayleigh) * sin_h
    return total


e_table = {}


def e_at(height):  # E(z), linear between heights 50 m apart
    lo = 50 * math.floor(height / 50)
    for h in (lo, lo + 50):
        if h not in e_table:
            e_table[h] = esra_day(h)
    f = (height - lo) / 50
    return e_table[lo] * (1 - f) + e_table[lo + 50] * f


e_centre = e_at(z_centre)
# The real Earth: each pixel's own air mass in both tools, so there is no term 1 to remove.
PER_PIXEL_HEIGHT = True
if PER_PIXEL_HEIGHT:
    e_at = lambda height: 1.0  # noqa: E731
    e_centre = 1.0


def rel(k, hs=hb, rs=rb):  # hillshadow / r.sun - 1
    return hs[k] / rs[k] - 1 if rs[k] > 0 else (0.0 if hs[k] == 0 else math.inf)


def rel_fixed(k, hs=hb, rs=rb):  # the same, term 1 removed
    return (hs[k] / rs[k]) * e_at(z[k]) / e_centre - 1 if rs[k] > 0 else rel(k, hs, rs)


def stats(values):
    v = sorted(values)
    if not v:
        return dict(n=0, median=0.0, p5=0.0, p95=0.0, absmax=0.0, over3=0)
    at = lambda p: v[min(len(v) - 1, int(p * len(v)))]
    return dict(n=len(v), median=at(0.5), p5=at(0.05), p95=at(0.95), absmax=max(abs(v[0]), abs(v[-1])),
                over3=sum(1 for x in v if abs(x) > 0.03))


def line(label, s):
    print("rsun: %s: %d px, hs/rsun - 1 median %+.2f%%, 5th..95th percentile %+.2f%% .. %+.2f%%, "
          "largest |d| %.2f%%" % (label, s["n"], 100 * s["median"], 100 * s["p5"], 100 * s["p95"], 100 * s["absmax"]))


n = len(valid)
both = [k for k in valid if k in open_hs and k in open_rs]
only_hs = [k for k in valid if k not in open_hs and k in open_rs]  # shadowed by hillshadow only
only_rs = [k for k in valid if k in open_hs and k not in open_rs]
neither = [k for k in valid if k not in open_hs and k not in open_rs]
one_air_mass = [k for k in both if abs(z[k] - z_centre) <= 100]
heights = [z[k] for k in valid]
print("rsun: %d pixels compared (%dx%d grid less a 2-pixel edge); air-mass height: each pixel's in both "
      "(%.0f .. %.0f m)" % (n, W, H, min(heights), max(heights)))
print("rsun: longest sunlit time: hillshadow %.3f h (refracted sun), r.sun %.3f h (geometric sun)"
      % (max(hh[k] for k in valid), max(ri[k] for k in valid)))
line("left out, slopes tilted poleward beyond the colatitude (r.sun 8.2 defect), term 1 removed",
     stats([rel_fixed(k) for k in steep]))
model = stats([rel_fixed(k, ho, ro) for k in valid])
line("no terrain shadow in either (models only), term 1 removed", model)
sectors = []
for name, centre in (("N", 0), ("NE", 45), ("E", 90), ("SE", 135), ("S", 180), ("SW", 225), ("W", 270), ("NW", 315)):
    sel = [k for k in valid if slope[k] >= 20 and aspect[k] != 0
           and ((90.0 - aspect[k]) % 360.0 - centre + 22.5) % 360.0 < 45.0]
    if sel:
        sectors.append("%s %+.2f%%" % (name, 100 * stats([rel_fixed(k, ho, ro) for k in sel])["median"]))
print("rsun:   the same on slopes >= 20 deg by aspect (term 4, convergence): " + ", ".join(sectors))
a, a_fixed, a_one = (stats([rel(k) for k in both]), stats([rel_fixed(k) for k in both]),
                     stats([rel(k) for k in one_air_mass]))
line("(a) both sunlit all day", a)
line("(a) the same, term 1 (air-mass height) removed", a_fixed)
line("(a) the same, within 100 m of the centre height (one air mass, nothing removed)", a_one)
band_worst = 0.0
for lo in range(int(min(z[k] for k in both)) // 300 * 300, int(max(z[k] for k in both)) + 1, 300):
    band = [k for k in both if lo <= z[k] < lo + 300]
    if len(band) >= 20:
        fixed = stats([rel_fixed(k) for k in band])["median"]
        band_worst = max(band_worst, abs(fixed))
        print("rsun:   heights %4d..%4d m: %5d px, median %+.2f%%, predicted term 1 %+.2f%%, median with it removed "
              "%+.2f%%" % (lo, lo + 300, len(band), 100 * stats([rel(k) for k in band])["median"],
                           100 * stats([e_centre / e_at(z[k]) - 1 for k in band])["median"], 100 * fixed))
b = only_hs + only_rs
b_all = stats([rel_fixed(k) for k in b])
print("rsun: (b) shadows differ: %d px (%.1f%%): %d shadowed a part of the day by hillshadow only, %d by r.sun only"
      % (len(b), 100 * len(b) / n, len(only_hs), len(only_rs)))
line("(b) shadowed by hillshadow only, term 1 removed", stats([rel_fixed(k) for k in only_hs]))
line("(b) shadowed by r.sun only, term 1 removed", stats([rel_fixed(k) for k in only_rs]))
c = stats([rel_fixed(k) for k in neither])
line("(c) both shadowed a part of the day, term 1 removed", c)
print("rsun: (c) %d px differ by more than 3%%: the shadows of term 2 on grazing sun" % c["over3"])
lost_hs = 1 - sum(hb[k] for k in valid) / sum(ho[k] for k in valid)
lost_rs = 1 - sum(rb[k] for k in valid) / sum(ro[k] for k in valid)
print("rsun: beam lost to terrain shadows: hillshadow %.2f%%, r.sun %.2f%% of their unshadowed beam"
      % (100 * lost_hs, 100 * lost_rs))
sum_hs, sum_rs = sum(hb[k] for k in valid), sum(rb[k] for k in valid)
sum_fixed = sum(rb[k] * e_centre / e_at(z[k]) for k in valid)
total, total_fixed = sum_hs / sum_rs - 1, sum_hs / sum_fixed - 1
print("rsun: whole window: beam energy hs/rsun - 1 = %+.2f%% (term 1 removed %+.2f%%)" % (100 * total, 100 * total_fixed))

# Bounds: a few times the measured figures (printed above), far below what a wrong term would
# give (a solar constant, eccentricity or Linke slip is percents on every pixel; a sign or
# unit slip in the incidence is tens of percent on slopes).
checks = [
    (len(both) >= 1000, "(a) has %d pixels (at least 1000)" % len(both)),
    (len(one_air_mass) >= 100, "(a) has %d pixels within 100 m of the centre height (at least 100)" % len(one_air_mass)),
    (abs(a_one["median"]) < 0.005 and a_one["absmax"] < 0.015,
     "(a) at one air mass: median %+.2f%%, largest %.2f%% (bounds 0.5%%, 1.5%%)" % (100 * a_one["median"], 100 * a_one["absmax"])),
    (abs(a_fixed["median"]) < 0.005 and a_fixed["absmax"] < 0.015,
     "(a) term 1 removed: median %+.2f%%, largest %.2f%% (bounds 0.5%%, 1.5%%)" % (100 * a_fixed["median"], 100 * a_fixed["absmax"])),
    (band_worst < 0.005, "(a) a height band's median, term 1 removed, is %.2f%% (bound 0.5%%)" % (100 * band_worst)),
    (abs(model["median"]) < 0.005 and max(abs(model["p5"]), abs(model["p95"])) < 0.01,
     "models only: median %+.2f%%, 5th/95th percentile %+.2f%%/%+.2f%% (bounds 0.5%%, 1%%)"
     % (100 * model["median"], 100 * model["p5"], 100 * model["p95"])),
    (len(b) < 0.15 * n, "(b) %.1f%% of the pixels (bound 15%%)" % (100 * len(b) / n)),
    (abs(b_all["median"]) < 0.005 and b_all["absmax"] < 0.05,
     "(b) median %+.2f%%, largest %.2f%% (bounds 0.5%%, 5%%)" % (100 * b_all["median"], 100 * b_all["absmax"])),
    (abs(c["median"]) < 0.005 and c["over3"] < 0.01 * max(1, c["n"]),
     "(c) median %+.2f%%, %d px beyond 3%% (bounds 0.5%%, 1%% of them)" % (100 * c["median"], c["over3"])),
    (len(steep) < 0.01 * n, "%d pixels on poleward slopes beyond the colatitude (bound 1%%)" % len(steep)),
    (abs(total_fixed) < 0.005, "whole window, term 1 removed: %+.2f%% (bound 0.5%%)" % (100 * total_fixed)),
]
failed = [what for ok, what in checks if not ok]
for what in failed:
    print("FAIL: " + what)
sys.exit(1 if failed else 0)
