// Part of the OpenImageIO module: reading rasters that are not TIFFs (OpenEXR above all).
#pragma once

#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

/// read_dem through OpenImageIO: no georeferencing and no declared nodata (only NaN cells
/// are nodata). @exception Error
Dem read_with_oiio(const std::string& path, const std::string& band);

}  // namespace hillshadow::io
