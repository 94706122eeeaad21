// hillshadow — where a DEM lies on the Earth: geographic position, meridian convergence and
// ground pixel size, from the file's GeoTIFF CRS (GeographicLib).
//
// Conventions:
//  * Angles in degrees, lengths in metres. Latitudes and longitudes are geodetic, on the
//    CRS's own datum (NAD83 and ETRS89 positions are not shifted to WGS 84: the metre-level
//    difference does not matter for the sun).
//  * Pixel coordinates are continuous and GDAL's: (0, 0) is the top-left corner of the top-left
//    pixel, so (col + 0.5, row + 0.5) is the centre of pixel (col, row).
//  * The centre pixel is (floor(width / 2), floor(height / 2)); DemGeodesy::center is its centre.
//  * Meridian convergence gamma is GeographicLib's (and `GeoConvert -c`'s): the bearing of grid
//    north measured clockwise from true north. A direction with true azimuth A (clockwise from
//    true north) has grid azimuth A - gamma (clockwise from grid north, i.e. from "up" in a
//    north-up raster). Geographic and Web Mercator CRSs have gamma = 0.
//  * CRSs located: geographic (any GeoKeys; WGS 84 is assumed when the ellipsoid is not given);
//    the EPSG UTM zones of WGS 84 (32601-32660, 32701-32760), ETRS89 (25828-25838), NAD83
//    (26901-26923) and SIRGAS 2000 (31965-31985), UPS (32661, 32761), Web Mercator (3857);
//    user-defined projections given by GeoKeys (Transverse Mercator, Lambert Conformal Conic 1SP
//    and 2SP, Polar Stereographic, and the UTM ProjectionGeoKey codes 16001-16160), also when
//    they accompany an EPSG code not listed here. UTM on GRS 80 is computed on GRS 80 (the
//    WGS 84 formulas would differ by 1e-9 degrees).
//  * Errors: hillshadow::Error. A CRS that cannot be located gives
//    "<reason>: cannot locate CRS '<EPSG:n or citation>' on the ellipsoid: give --lat/--lon
//    (and --convergence)"; callers prepend the file name.
#pragma once

#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow {

struct GroundPixelSize {
    double x = 1.0;      ///< ground length of one pixel along a row
    double y = 1.0;      ///< ground length of one pixel along a column
    std::string source;  ///< how it was obtained, for messages
};

struct GeoPoint {
    double lat_deg = 0;
    double lon_deg = 0;
};

struct DemGeodesy {
    GeoPoint center;             ///< the centre pixel's centre
    double convergence_deg = 0;  ///< meridian convergence gamma at `center`
    GroundPixelSize pixel;       ///< as ground_pixel_size
    std::string crs_description; ///< e.g. "EPSG:32611 (UTM zone 11N on WGS 84)"
};

/// Ground pixel size of a DEM with a geotransform.
///  * CRS located on the ellipsoid: geodesic distances (GeographicLib::Geodesic on the CRS's
///    ellipsoid) from the centre pixel's centre to the centres of its right-hand neighbour (x)
///    and of its lower neighbour (y), after inverse projection. Projected DEMs therefore include
///    the projection's scale (UTM: 0.9996 ... 1.001; Web Mercator: cos(latitude)).
///  * No CRS at all: |dx|, |dy| of the geotransform, source "geotransform (no CRS)".
///  * CRS that cannot be located: |dx|, |dy| in the CRS's units, and `source` says so.
/// @exception Error when the DEM has no geotransform (and only then).
GroundPixelSize ground_pixel_size(const Dem& dem);

/// Centre position, convergence, ground pixel size and CRS description of a DEM.
/// @exception Error  no geotransform; no CRS or a CRS that cannot be located (see above).
DemGeodesy dem_geodesy(const Dem& dem);

/// Geodetic latitude/longitude of a point given in pixel coordinates (see the conventions).
/// @exception Error  as dem_geodesy, or a point outside the projection's domain.
GeoPoint pixel_to_geographic(const Dem& dem, double col, double row);

/// Grid azimuth (clockwise from grid north, degrees in [0, 360)) of a direction whose true
/// azimuth is `true_azimuth_deg`, where `convergence_deg` is gamma: grid = true - gamma.
double grid_azimuth_from_true(double true_azimuth_deg, double convergence_deg);

}  // namespace hillshadow
