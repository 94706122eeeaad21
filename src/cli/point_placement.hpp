// Where the points of a points file lie on a DEM: their pixel positions (pixel centres at
// integers, as include/hillshadow/points.hpp), and both their CRS and geographic coordinates
// for the output.
#pragma once

#include <vector>

#include "hillshadow/points.hpp"
#include "hillshadow/points_io.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow::cli {

struct PlacedPoint {
    GroundPoint ground;  ///< col, row (NaN when it cannot be placed), above_ground
    double x = 0, y = 0;  ///< in the DEM's CRS (NaN when unknown)
    double lon = 0, lat = 0;  ///< geodetic degrees (NaN when the CRS cannot be located)
};

/// Pixel position of a point of the DEM's CRS: the inverse geotransform, minus half a pixel.
void crs_to_pixel(const Georef& georef, double x, double y, double& col, double& row);

/// Pixel position of a geographic point: on a geographic DEM the inverse geotransform, on a
/// projected one Newton's method on pixel_to_geographic (a finite-difference Jacobian, from the
/// DEM's centre, to 1e-9 pixel). false when it does not converge (outside the projection).
bool geographic_to_pixel(const Dem& dem, double lon, double lat, double& col, double& row);

/// Places every record (within 1e-6 pixel of a pixel centre: on it). @exception UsageError  a DEM without geotransform, lon,lat on a DEM whose
/// CRS cannot be located.
std::vector<PlacedPoint> place_points(const Dem& dem, const PointFile& file, double default_height);

}  // namespace hillshadow::cli
