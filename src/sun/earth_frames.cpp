// The frames of the real Earth (include/hillshadow/earth.hpp): for each lattice block, the
// anchor's place (PROJ), its ground pixel vectors and radii of curvature, the sun there (SPA for
// an instant, the one Earth-centred direction for a fixed light), the drop and the region.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/earth_frame.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/error.hpp"
#include "hillshadow/tiles.hpp"
#include "sun/crs.hpp"

namespace hillshadow {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Vec3 {
    double x = 0, y = 0, z = 0;
};
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// East, north and up at a geodetic latitude and longitude, Earth-centred axes.
struct Enu {
    Vec3 e, n, u;
};
Enu enu_at(double lat_deg, double lon_deg) {
    const double sf = std::sin(lat_deg * kDeg), cf = std::cos(lat_deg * kDeg);
    const double sl = std::sin(lon_deg * kDeg), cl = std::cos(lon_deg * kDeg);
    return {{-sl, cl, 0}, {-sf * cl, -sf * sl, cf}, {cf * cl, cf * sl, sf}};
}

/// The Earth-centred unit vector toward a sun at true azimuth and altitude seen from a place.
Vec3 sun_vector(double azimuth_deg, double altitude_deg, const GeoPoint& place) {
    const Enu f = enu_at(place.lat_deg, place.lon_deg);
    const double ca = std::cos(altitude_deg * kDeg), sa = std::sin(altitude_deg * kDeg);
    const double e = std::sin(azimuth_deg * kDeg) * ca, n = std::cos(azimuth_deg * kDeg) * ca;
    return {e * f.e.x + n * f.n.x + sa * f.u.x, e * f.e.y + n * f.n.y + sa * f.u.y, e * f.e.z + n * f.n.z + sa * f.u.z};
}

/// What a frame needs of its anchor's place: position, the ground vectors (east, north, metres)
/// of one column and one row step, and the radii of curvature.
struct AnchorPlace {
    GeoPoint at;
    double gx_e = 0, gx_n = 0, gy_e = 0, gy_n = 0;
    double M = 0, N = 0;  ///< meridian and prime-vertical radii, metres
};

/// The CRS coordinate rounded to 2^-20 pixel: a tile and its mosaic compute the anchor's
/// coordinates from different origins, and must locate the same point to the last bit.
double quantized(double v, double pixel) {
    const double q = std::ldexp(std::abs(pixel), -20);
    return std::round(v / q) * q;
}

sun::CrsPoint located(const sun::Crs& crs, double x, double y) {
    const sun::CrsPoint p = crs.to_geographic(x, y);
    if (!p.valid)
        throw Error("a frame anchor at (" + std::to_string(x) + ", " + std::to_string(y) + ") lies outside the domain of " +
                    crs.description() + " (use --flat-earth)");
    return p;
}

AnchorPlace anchor_place(const sun::Crs& crs, const std::array<double, 6>& gt, std::int64_t col, std::int64_t row) {
    const double c = double(col) + 0.5, r = double(row) + 0.5;
    const double x = quantized(gt[0] + c * gt[1] + r * gt[2], gt[1]);
    const double y = quantized(gt[3] + c * gt[4] + r * gt[5], gt[5]);
    const sun::CrsPoint p = located(crs, x, y);
    // Central differences over one pixel: the ground vectors of a column and a row step.
    const sun::CrsPoint xp = located(crs, x + 0.5 * gt[1], y + 0.5 * gt[4]), xm = located(crs, x - 0.5 * gt[1], y - 0.5 * gt[4]);
    const sun::CrsPoint yp = located(crs, x + 0.5 * gt[2], y + 0.5 * gt[5]), ym = located(crs, x - 0.5 * gt[2], y - 0.5 * gt[5]);
    const Ellipsoid& el = crs.ellipsoid();
    const double e2 = el.f * (2.0 - el.f), sf = std::sin(p.lat_deg * kDeg);
    const double w = std::sqrt(1.0 - e2 * sf * sf);
    AnchorPlace a;
    a.at = {p.lat_deg, p.lon_deg};
    a.N = el.a / w;
    a.M = el.a * (1.0 - e2) / (w * w * w);
    const double east = a.N * std::cos(p.lat_deg * kDeg) * kDeg, north = a.M * kDeg;
    const auto dlon = [](double a2, double a1) { return std::remainder(a2 - a1, 360.0); };
    a.gx_e = dlon(xp.lon_deg, xm.lon_deg) * east;
    a.gx_n = (xp.lat_deg - xm.lat_deg) * north;
    a.gy_e = dlon(yp.lon_deg, ym.lon_deg) * east;
    a.gy_n = (yp.lat_deg - ym.lat_deg) * north;
    return a;
}

/// The sun's local true azimuth and (apparent) elevation at a place.
struct LocalSun {
    double azimuth_deg = 0, elevation_deg = 0;
};

LocalSun local_sun(const EarthSun& sun, const GeoPoint& at) {
    if (sun.unix_seconds) {
        const SolarPosition p = solar_position_at(*sun.unix_seconds, at.lat_deg, at.lon_deg, 0.0, sun.atmosphere);
        return {p.azimuth_deg, p.elevation_deg};
    }
    if (sun.local_direction) return {sun.true_azimuth_deg, sun.altitude_deg};
    const Vec3 s = sun_vector(sun.true_azimuth_deg, sun.altitude_deg, sun.place);
    const Enu f = enu_at(at.lat_deg, at.lon_deg);
    const double e = dot(s, f.e), n = dot(s, f.n), u = std::clamp(dot(s, f.u), -1.0, 1.0);
    return {std::atan2(e, n) / kDeg, std::asin(u) / kDeg};
}

/// The sun's direction in pixel steps (columns, rows) per metre of ground toward it.
struct PixelDirection {
    double cols = 0, rows = 0;
};
PixelDirection pixel_direction(const AnchorPlace& a, double azimuth_deg) {
    const double se = std::sin(azimuth_deg * kDeg), sn = std::cos(azimuth_deg * kDeg);
    const double det = a.gx_e * a.gy_n - a.gy_e * a.gx_n;
    return {(se * a.gy_n - a.gy_e * sn) / det, (a.gx_e * sn - a.gx_n * se) / det};
}

struct Block {
    PixelWindow part;          ///< the block's pixels of the target
    std::int64_t c0, r0;       ///< the whole block's first pixel, input grid
    int size;
};

/// The anchor: the block's centre, or, when the sun stands within the block's own curvature
/// of the horizon there, the block's pixel toward the sun (whose sun is the block's highest),
/// so that a block where the sun rises is not all below the horizon.
struct Anchor {
    std::int64_t col, row;
    AnchorPlace place;
    LocalSun sun;
    double centre_px = 1, centre_py = 1;  ///< ground pixel sizes at the block's centre
};
Anchor choose_anchor(const sun::Crs& crs, const std::array<double, 6>& gt, const Block& b, const EarthSun& sun) {
    Anchor a{b.c0 + b.size / 2, b.r0 + b.size / 2, {}, {}};
    a.place = anchor_place(crs, gt, a.col, a.row);
    a.sun = local_sun(sun, a.place.at);
    a.centre_px = std::hypot(a.place.gx_e, a.place.gx_n);
    a.centre_py = std::hypot(a.place.gy_e, a.place.gy_n);
    const double half = 0.5 * b.size * std::hypot(std::hypot(a.place.gx_e, a.place.gx_n), std::hypot(a.place.gy_e, a.place.gy_n));
    if (a.sun.elevation_deg * kDeg > 2.0 * half / std::min(a.place.M, a.place.N)) return a;
    const PixelDirection d = pixel_direction(a.place, a.sun.azimuth_deg);
    const double reach = 0.5 * b.size / std::max(std::abs(d.cols), std::abs(d.rows));
    const auto clamp_to = [&](double v, std::int64_t lo) {
        return std::clamp(std::int64_t(std::llround(v)), lo, lo + b.size - 1);
    };
    a.col = clamp_to(double(a.col) + reach * d.cols, b.c0);
    a.row = clamp_to(double(a.row) + reach * d.rows, b.r0);
    a.place = anchor_place(crs, gt, a.col, a.row);
    a.sun = local_sun(sun, a.place.at);
    return a;
}

/// The farthest ground distance from the anchor to a pixel of the part.
double farthest_m(const AnchorPlace& p, const PixelWindow& part, std::int64_t col, std::int64_t row) {
    double far = 0;
    for (std::int64_t c : {std::int64_t(part.x0), std::int64_t(part.x0) + part.width - 1})
        for (std::int64_t r : {std::int64_t(part.y0), std::int64_t(part.y0) + part.height - 1}) {
            const double dc = double(c - col), dr = double(r - row);
            far = std::max(far, std::hypot(dc * p.gx_e + dr * p.gy_e, dc * p.gx_n + dr * p.gy_n));
        }
    return far;
}

EarthFrame frame_of(const sun::Crs& crs, const std::array<double, 6>& gt, const Block& b, const EarthSun& sun,
                    const EarthModel& model, const LightParams& base, double units_per_m, double lowest, double highest,
                    double max_distance_m) {
    const Anchor a = choose_anchor(crs, gt, b, sun);
    const AnchorPlace& p = a.place;
    EarthFrame f;
    f.block = b.part;
    f.anchor_col = int(a.col);
    f.anchor_row = int(a.row);
    f.block_pixel_x = a.centre_px;
    f.block_pixel_y = a.centre_py;
    const PixelDirection d = pixel_direction(p, a.sun.azimuth_deg);
    f.light = base;
    f.light.pixel_size_x = std::hypot(p.gx_e, p.gx_n);
    f.light.pixel_size_y = std::hypot(p.gy_e, p.gy_n);
    f.light.scale = units_per_m;
    f.light.azimuth_deg = std::fmod(std::atan2(d.cols * f.light.pixel_size_x, -d.rows * f.light.pixel_size_y) / kDeg + 360.0, 360.0);
    f.light.altitude_deg = std::clamp(a.sun.elevation_deg, -90.0, 90.0);
    f.canonical = canonical_light(f.light);
    // The drop, in raw height units: (1 - K) / 2 (E^2 / N + Nn^2 / M) per metre^2, over -z.
    const double k = 0.5 * (1.0 - model.refraction_coefficient) * units_per_m / base.z_factor;
    f.drop_cc = k * (p.gx_e * p.gx_e / p.N + p.gx_n * p.gx_n / p.M);
    f.drop_cr = k * (p.gx_e * p.gy_e / p.N + p.gx_n * p.gy_n / p.M);
    f.drop_rr = k * (p.gy_e * p.gy_e / p.N + p.gy_n * p.gy_n / p.M);
    f.region = f.block;
    if (f.canonical.below_horizon) return f;
    const double slope = std::tan(f.light.altitude_deg * kDeg) * units_per_m / base.z_factor;
    const double rho = farthest_m(p, b.part, a.col, a.row), lambda_max = k / std::min(p.M, p.N);
    double reach = core::curved_reach_m(highest - lowest, slope, k / std::max(p.M, p.N), lambda_max, rho);
    // The flat bound in the lowered frame, from the pixel itself: no lowered cell is above the
    // highest terrain, no pixel of the part is lowered by more than lambda_max rho^2. Tighter
    // than the curved one for a high sun over a block much larger than the part.
    if (slope > 0) reach = std::min(reach, (std::max(0.0, highest - lowest) + lambda_max * rho * rho) / slope);
    if (max_distance_m > 0) reach = std::min(reach, max_distance_m + rho);
    // One step more than the distance: a sample at the bound itself is a tie the ray cast may round either way.
    f.region = shadow_context_window(b.part, f.canonical, steps_for_distance(f.light, f.canonical, reach) + 1);
    return f;
}

}  // namespace

EarthLattice earth_lattice(const Georef& georef) {
    if (!georef.geotransform) throw Error("the DEM has no geotransform");
    const auto& gt = *georef.geotransform;
    const CrsInfo info = crs_info(georef);
    const double unit = info.horizontal ? info.horizontal->si : 1.0;
    const double metres = info.horizontal && info.horizontal->angular ? std::abs(gt[1]) * unit * 6371000.0
                                                                      : std::abs(gt[1]) * unit;
    EarthLattice l;
    l.block = core::frame_block_pixels(metres);
    // The lattice index of pixel (0, 0): its centre's coordinate in pixels from the CRS's origin,
    // rounded after a quarter-pixel shift, so that grids whose pixel corners (or centres) sit
    // on multiples of the pixel size get one index whatever origin a tile's file records.
    l.col0 = std::llround(gt[0] / gt[1] + 0.25);
    l.row0 = std::llround(gt[3] / gt[5] + 0.25);
    return l;
}

std::vector<EarthFrame> earth_frames(const Georef& georef, const PixelWindow& target, const EarthSun& sun,
                                     const EarthModel& model, const LightParams& base, double lowest, double highest,
                                     double max_distance_m) {
    const sun::LocatedCrs located = sun::locate_crs(georef);
    if (!located.crs) throw Error(located.why_not + ": cannot locate CRS '" + located.name + "' for the real Earth (use --flat-earth)");
    const EarthLattice l = earth_lattice(georef);
    const auto& gt = *georef.geotransform;
    const double units_per_m = height_units_per_metre(georef);
    std::vector<EarthFrame> frames;
    const std::int64_t B = l.block;
    const std::int64_t bx0 = core::floor_div(l.col0 + target.x0, B), bx1 = core::floor_div(l.col0 + target.x0 + target.width - 1, B);
    const std::int64_t by0 = core::floor_div(l.row0 + target.y0, B), by1 = core::floor_div(l.row0 + target.y0 + target.height - 1, B);
    for (std::int64_t by = by0; by <= by1; ++by)
        for (std::int64_t bx = bx0; bx <= bx1; ++bx) {
            Block b{{}, bx * B - l.col0, by * B - l.row0, l.block};
            b.part = window_intersection(target, {int(b.c0), int(b.r0), l.block, l.block});
            if (b.part.empty()) continue;
            frames.push_back(frame_of(*located.crs, gt, b, sun, model, base, units_per_m, lowest, highest, max_distance_m));
        }
    return frames;
}

PixelWindow earth_frames_region(const std::vector<EarthFrame>& frames) {
    PixelWindow w;
    for (const EarthFrame& f : frames) w = window_union(w, f.region);
    return w;
}

}  // namespace hillshadow
