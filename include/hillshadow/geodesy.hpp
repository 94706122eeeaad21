// hillshadow — ground sizes of pixels (GeographicLib).
//
// Conventions: lengths in metres for geographic CRSs (geodesics on the CRS's ellipsoid,
// WGS84 when the file does not name one), otherwise in the CRS's own horizontal units (the
// geotransform's). Errors: hillshadow::Error.
#pragma once

#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow {

struct GroundPixelSize {
    double x = 1.0;      ///< ground length of one pixel along a row
    double y = 1.0;      ///< ground length of one pixel along a column
    std::string source;  ///< how it was obtained, for messages: "geotransform", "geodesic (WGS84)"
};

/// Ground pixel size of a georeferenced DEM. Geographic CRS: geodesic distance (GeographicLib)
/// from the centre pixel to its right-hand neighbour (x) and between the centre pixel's top and
/// bottom edges (y). Projected CRS or a bare geotransform: |dx| and |dy| of the geotransform.
/// @exception Error when the DEM has no geotransform.
GroundPixelSize ground_pixel_size(const Dem& dem);

}  // namespace hillshadow
