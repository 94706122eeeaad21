#include <GeographicLib/Geodesic.hpp>

#include <cmath>

#include "hillshadow/error.hpp"
#include "hillshadow/geodesy.hpp"

namespace hillshadow {

GroundPixelSize ground_pixel_size(const Dem& dem) {
    if (!dem.georef.geotransform) throw Error("the DEM has no geotransform");
    const auto& gt = *dem.georef.geotransform;
    if (!dem.georef.geographic) return {std::abs(gt[1]), std::abs(gt[5]), "geotransform"};

    const Ellipsoid e = dem.georef.ellipsoid.value_or(Ellipsoid{});
    const GeographicLib::Geodesic geodesic(e.a, e.f);
    // Centre of the middle pixel, in degrees.
    const double col = std::floor(dem.width / 2.0) + 0.5, row = std::floor(dem.height / 2.0) + 0.5;
    const double lon = gt[0] + col * gt[1], lat = gt[3] + row * gt[5];
    double sx = 0, sy = 0;
    geodesic.Inverse(lat, lon, lat, lon + gt[1], sx);
    geodesic.Inverse(lat - gt[5] / 2.0, lon, lat + gt[5] / 2.0, lon, sy);
    return {std::abs(sx), std::abs(sy), dem.georef.ellipsoid ? "geodesic on the CRS's ellipsoid" : "geodesic (WGS84 assumed)"};
}

}  // namespace hillshadow
