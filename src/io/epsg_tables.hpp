// The few EPSG facts hillshadow needs without a CRS database: which ellipsoid a common
// geographic or UTM CRS uses, and how long a projected linear unit is.
#pragma once

#include <optional>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

/// Ellipsoid of an EPSG ellipsoid code (7030 WGS 84, 7019 GRS 1980, ...).
std::optional<Ellipsoid> ellipsoid_of_ellipsoid_code(int code);

/// Ellipsoid of an EPSG geographic CRS code (4326, 4269, 4258, 4267, ...).
std::optional<Ellipsoid> ellipsoid_of_geographic_crs(int code);

/// Ellipsoid of an EPSG projected CRS code, for the UTM families (326zz, 258zz, 269zz, ...).
std::optional<Ellipsoid> ellipsoid_of_projected_crs(int code);

/// Metres per unit of an EPSG linear unit code (9001 metre, 9002 foot, 9003 US survey foot).
std::optional<double> metres_per_linear_unit(int code);

}  // namespace hillshadow::io
