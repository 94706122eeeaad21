// The public geodesy of a DEM: positions, convergence and ground pixel sizes, on top of the
// CRS room (sun/crs.hpp: PROJ), with GeographicLib's geodesics.
#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"
#include "sun/crs.hpp"

namespace hillshadow {
namespace {

/// gdaldem's metres per degree (the -s of its documentation's geographic example).
constexpr double kMetresPerDegree = 111120.0;

const std::array<double, 6>& geotransform(const Dem& dem) {
    if (!dem.georef.geotransform) throw Error("the DEM has no geotransform");
    return *dem.georef.geotransform;
}

std::string cannot_locate(const sun::LocatedCrs& located) {
    return located.why_not + ": cannot locate CRS '" + located.name +
           "' on the ellipsoid: give --lat/--lon (and --convergence)";
}

std::shared_ptr<const sun::Crs> required_crs(const Dem& dem) {
    geotransform(dem);  // a missing geotransform is the more basic error: report it first
    sun::LocatedCrs located = sun::locate_crs(dem.georef);
    if (!located.crs) throw Error(cannot_locate(located));
    return std::move(located.crs);
}

/// Inverse projection of pixel coordinates (col, row): corner-based, as GDAL's.
sun::CrsPoint at_pixel(const sun::Crs& crs, const std::array<double, 6>& gt, double col, double row) {
    return crs.to_geographic(gt[0] + col * gt[1] + row * gt[2], gt[3] + col * gt[4] + row * gt[5]);
}

sun::CrsPoint required_point(const sun::Crs& crs, const std::array<double, 6>& gt, double col, double row) {
    const sun::CrsPoint p = at_pixel(crs, gt, col, row);
    if (!p.valid)
        throw Error("pixel (" + std::to_string(col) + ", " + std::to_string(row) +
                    ") lies outside the domain of " + crs.description());
    return p;
}

struct PixelCentre {
    double col, row;
};

PixelCentre centre_pixel(const Dem& dem) {
    return {std::floor(dem.width / 2.0) + 0.5, std::floor(dem.height / 2.0) + 0.5};
}

/// Geodesic from the centre to the neighbour one pixel away along (dc, dr); the opposite
/// neighbour stands in when that one falls off the projection's domain (a pole, say).
double neighbour_distance(const sun::Crs& crs, const GeographicLib::Geodesic& geodesic,
                          const std::array<double, 6>& gt, PixelCentre c, double dc, double dr) {
    const sun::CrsPoint p = required_point(crs, gt, c.col, c.row);
    sun::CrsPoint q = at_pixel(crs, gt, c.col + dc, c.row + dr);
    if (!q.valid) q = required_point(crs, gt, c.col - dc, c.row - dr);
    double s12 = 0;
    geodesic.Inverse(p.lat_deg, p.lon_deg, q.lat_deg, q.lon_deg, s12);
    return std::abs(s12);
}

/// Sizes closer than this, relative, are one square pixel's (see geodesic_pixel_size).
constexpr double kSquarePixel = 1e-7;

GroundPixelSize geodesic_pixel_size(const Dem& dem, const sun::Crs& crs) {
    const auto& gt = geotransform(dem);
    const GeographicLib::Geodesic geodesic(crs.ellipsoid().a, crs.ellipsoid().f);
    const PixelCentre c = centre_pixel(dem);
    GroundPixelSize size{neighbour_distance(crs, geodesic, gt, c, 1, 0), neighbour_distance(crs, geodesic, gt, c, 0, 1),
                         "geodesic on " + crs.ellipsoid_name() + " between neighbouring pixel centres (" +
                             crs.description() + ")"};
    // A conformal projection's pixels are square: its scale is the same in every direction.
    // The two sizes, from the centre to the next pixel along x and along y, differ by the
    // scale's change over that step only: 1.4e-9 for a 10 m UTM pixel 10 km from the central
    // meridian, 4e-8 at a zone's edge. Below kSquarePixel their mean is as good a size as
    // either, and a diagonal sun is then exactly diagonal in the grid (Lu = 1), which the
    // engine computes without a transposed copy and with fewer cuts per SMap element. A ray's
    // direction moves by at most 1e-7 pixel per pixel travelled.
    if (std::abs(size.x - size.y) <= kSquarePixel * std::max(size.x, size.y)) size.x = size.y = 0.5 * (size.x + size.y);
    return size;
}

}  // namespace

GroundPixelSize ground_pixel_size(const Dem& dem) {
    const auto& gt = geotransform(dem);
    const sun::LocatedCrs located = sun::locate_crs(dem.georef);
    if (located.crs) return geodesic_pixel_size(dem, *located.crs);
    if (!located.has_crs) return {std::abs(gt[1]), std::abs(gt[5]), "geotransform (no CRS)"};
    return {std::abs(gt[1]), std::abs(gt[5]),
            "geotransform, in the units of CRS '" + located.name + "' (" + located.why_not + ")"};
}

DemGeodesy dem_geodesy(const Dem& dem) {
    const auto crs = required_crs(dem);
    const PixelCentre c = centre_pixel(dem);
    const sun::CrsPoint centre = required_point(*crs, geotransform(dem), c.col, c.row);
    return {{centre.lat_deg, centre.lon_deg}, centre.convergence_deg, geodesic_pixel_size(dem, *crs),
            crs->description()};
}

void check_on_earth(const Dem& dem, const std::string& path) {
    if (!dem.georef.geotransform) return;
    const sun::LocatedCrs located = sun::locate_crs(dem.georef);
    if (!located.crs) return;
    const auto& gt = *dem.georef.geotransform;
    const double tolerance = 1e-3 * std::min(std::abs(gt[1]), std::abs(gt[5]));
    for (double fc : {0.0, 0.5, 1.0})
        for (double fr : {0.0, 0.5, 1.0}) {
            const double col = 0.5 + std::floor(fc * (dem.width - 1)), row = 0.5 + std::floor(fr * (dem.height - 1));
            const double x = gt[0] + col * gt[1], y = gt[3] + row * gt[5];
            if (located.crs->round_trips(x, y, tolerance)) continue;
            char where[160];
            std::snprintf(where, sizeof where, "pixel (%.1f, %.1f) at (%.10g, %.10g)", col, row, x, y);
            throw Error(path + ": " + where + " cannot be on the Earth in " + located.crs->description() +
                        " (it does not survive PROJ's round trip to latitude and longitude and back)");
        }
}

GeoPoint pixel_to_geographic(const Dem& dem, double col, double row) {
    const auto crs = required_crs(dem);
    const sun::CrsPoint p = required_point(*crs, geotransform(dem), col, row);
    return {p.lat_deg, p.lon_deg};
}

CrsInfo crs_info(const Georef& georef) {
    const sun::LocatedCrs located = sun::locate_crs(georef);
    CrsInfo info;
    info.declared = located.has_crs;
    info.located = located.crs != nullptr;
    info.name = located.name;
    info.description = located.crs ? located.crs->description() : located.name;
    info.why_not = located.why_not;
    if (located.horizontal)
        info.horizontal = CrsUnit{located.horizontal->name, located.horizontal->si, located.horizontal->angular};
    if (located.vertical) {
        info.vertical = CrsUnit{located.vertical->name, located.vertical->si, false};
        info.vertical_declared = true;
    }
    return info;
}

double height_units_per_metre(const Georef& georef) {
    const sun::LocatedCrs located = sun::locate_crs(georef);
    return located.vertical ? 1.0 / located.vertical->si : 1.0;
}

namespace {

std::optional<double> implied_scale_of(const CrsInfo& info) {
    if (!info.horizontal) return std::nullopt;
    const double metres_per_unit = info.horizontal->angular ? kMetresPerDegree : info.horizontal->si;
    return metres_per_unit / info.vertical.si;
}

}  // namespace

std::optional<double> implied_scale(const Georef& georef) { return implied_scale_of(crs_info(georef)); }

std::optional<std::string> scale_contradiction(const Georef& georef, double scale) {
    const CrsInfo info = crs_info(georef);
    const std::optional<double> implied = implied_scale_of(info);
    if (!implied || !(scale > 0)) return std::nullopt;
    // A degree is 111120 m: the two kinds of grid differ by that factor, so a scale more than
    // its square root (~333x) away from the implied one belongs to the other kind.
    const double off = std::abs(std::log(scale / *implied));
    if (off <= 0.5 * std::log(kMetresPerDegree)) return std::nullopt;
    char implied_text[32];
    std::snprintf(implied_text, sizeof implied_text, "%.6g", *implied);
    return "its horizontal unit is the " + info.horizontal->name + " and its vertical unit the " +
           info.vertical.name + ", for which the scale is " + implied_text +
           (scale > *implied ? " (this one gives flat shading and almost no cast shadows)"
                             : " (this one gives saturated shading and cast shadows that reach far)");
}

double height_units_per_pixel_unit(const Dem& dem) {
    const sun::LocatedCrs located = sun::locate_crs(dem.georef);
    if (!located.vertical) return 1.0;
    if (located.crs) return 1.0 / located.vertical->si;  // ground metres
    if (located.horizontal && !located.horizontal->angular) return located.horizontal->si / located.vertical->si;
    return 1.0;
}

std::optional<bool> equivalent_crs(const Georef& a, const Georef& b) {
    const sun::LocatedCrs la = sun::locate_crs(a), lb = sun::locate_crs(b);
    if (!la.crs || !lb.crs) return std::nullopt;
    const auto vertical_m = [](const sun::LocatedCrs& l) { return l.vertical ? l.vertical->si : 1.0; };
    return vertical_m(la) == vertical_m(lb) && la.crs->equivalent_to(*lb.crs);
}

double grid_azimuth_from_true(double true_azimuth_deg, double convergence_deg) {
    double grid = std::fmod(true_azimuth_deg - convergence_deg, 360.0);
    if (grid < 0) grid += 360.0;
    return grid >= 360.0 ? 0.0 : grid;  // -1e-17 + 360 rounds to 360
}

}  // namespace hillshadow
