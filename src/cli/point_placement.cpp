#include "cli/point_placement.hpp"

#include <cmath>
#include <limits>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"

namespace hillshadow::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNewtonTolerancePx = 1e-9;
constexpr double kJacobianStepPx = 1e-3;
constexpr int kNewtonIterations = 60;
/// Positions this close to a pixel centre are that centre (the rounding of x = x0 + (c + 0.5) dx
/// and of its inversion must not move a point off the centre it names).
constexpr double kCentreSnapPx = 1e-6;

double snapped(double v) {
    const double r = std::round(v);
    return std::abs(v - r) < kCentreSnapPx ? r : v;
}

/// GDAL pixel coordinates (corner at 0) of a CRS point: the 2x2 inverse of the geotransform.
bool invert_geotransform(const std::array<double, 6>& gt, double x, double y, double& p, double& l) {
    const double det = gt[1] * gt[5] - gt[2] * gt[4];
    if (det == 0 || !std::isfinite(det)) return false;
    const double dx = x - gt[0], dy = y - gt[3];
    p = (gt[5] * dx - gt[2] * dy) / det;
    l = (gt[1] * dy - gt[4] * dx) / det;
    return true;
}

double wrapped_degrees(double d) { return std::remainder(d, 360.0); }

/// lon, lat minus the target at GDAL pixel coordinates (p, l), longitude wrapped.
bool residual(const Dem& dem, double p, double l, double lon, double lat, double& f0, double& f1) {
    try {
        const GeoPoint g = pixel_to_geographic(dem, p, l);
        f0 = wrapped_degrees(g.lon_deg - lon);
        f1 = g.lat_deg - lat;
        return std::isfinite(f0) && std::isfinite(f1);
    } catch (const Error&) {
        return false;
    }
}

/// The point's CRS and geographic coordinates (GDAL pixel coordinates p, l).
void fill_coordinates(const Dem& dem, double p, double l, PlacedPoint& out) {
    const auto& gt = *dem.georef.geotransform;
    out.x = gt[0] + p * gt[1] + l * gt[2];
    out.y = gt[3] + p * gt[4] + l * gt[5];
    try {
        const GeoPoint g = pixel_to_geographic(dem, p, l);
        out.lon = g.lon_deg;
        out.lat = g.lat_deg;
    } catch (const Error&) {
        out.lon = out.lat = kNaN;
    }
}

}  // namespace

void crs_to_pixel(const Georef& georef, double x, double y, double& col, double& row) {
    double p = kNaN, l = kNaN;
    if (!georef.geotransform || !invert_geotransform(*georef.geotransform, x, y, p, l)) p = l = kNaN;
    col = p - 0.5;
    row = l - 0.5;
}

bool geographic_to_pixel(const Dem& dem, double lon, double lat, double& col, double& row) {
    if (dem.georef.geographic) {
        crs_to_pixel(dem.georef, lon, lat, col, row);
        return std::isfinite(col) && std::isfinite(row);
    }
    double p = dem.width / 2.0, l = dem.height / 2.0;
    for (int k = 0; k < kNewtonIterations; ++k) {
        double f0, f1, a0, a1, b0, b1;
        const double h = kJacobianStepPx;
        if (!residual(dem, p, l, lon, lat, f0, f1) || !residual(dem, p + h, l, lon, lat, a0, a1) ||
            !residual(dem, p, l + h, lon, lat, b0, b1))
            return false;
        const double j00 = (a0 - f0) / h, j10 = (a1 - f1) / h, j01 = (b0 - f0) / h, j11 = (b1 - f1) / h;
        const double det = j00 * j11 - j01 * j10;
        if (det == 0 || !std::isfinite(det)) return false;
        const double dp = (j11 * f0 - j01 * f1) / det, dl = (j00 * f1 - j10 * f0) / det;
        p -= dp;
        l -= dl;
        if (!std::isfinite(p) || !std::isfinite(l)) return false;
        if (std::abs(dp) < kNewtonTolerancePx && std::abs(dl) < kNewtonTolerancePx) {
            col = p - 0.5;
            row = l - 0.5;
            return true;
        }
    }
    return false;
}

std::vector<PlacedPoint> place_points(const Dem& dem, const PointFile& file, double default_height) {
    if (!dem.georef.geotransform)
        throw UsageError("the DEM has no geotransform: points cannot be placed on it");
    const bool lonlat = file.coordinates == PointCoordinates::LonLat;
    if (lonlat && !dem.georef.geographic) {
        try {
            dem_geodesy(dem);
        } catch (const Error& e) {
            throw UsageError(std::string("lon,lat points need a DEM whose CRS can be located (") + e.what() +
                             "); give x,y in the DEM's CRS instead");
        }
    }
    std::vector<PlacedPoint> out;
    out.reserve(file.points.size());
    for (const PointRecord& r : file.points) {
        PlacedPoint pt;
        pt.ground.above_ground = r.height_above_ground.value_or(default_height);
        double col = kNaN, row = kNaN;
        if (lonlat) {
            if (!geographic_to_pixel(dem, r.a, r.b, col, row)) col = row = kNaN;
        } else {
            crs_to_pixel(dem.georef, r.a, r.b, col, row);
        }
        pt.ground.col = snapped(col);
        pt.ground.row = snapped(row);
        if (std::isfinite(col) && std::isfinite(row)) fill_coordinates(dem, pt.ground.col + 0.5, pt.ground.row + 0.5, pt);
        else pt.x = pt.y = pt.lon = pt.lat = kNaN;
        // The given coordinates exactly, not their round trip through the pixel grid.
        if (lonlat || dem.georef.geographic) pt.lon = r.a, pt.lat = r.b;
        if (!lonlat || dem.georef.geographic) pt.x = r.a, pt.y = r.b;
        out.push_back(pt);
    }
    return out;
}

}  // namespace hillshadow::cli
