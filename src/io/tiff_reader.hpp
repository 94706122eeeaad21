// read_dem for TIFF files: pixels, georeferencing and nodata, all through libtiff/libgeotiff.
#pragma once

#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::io {

/// Whether the file starts like a TIFF or BigTIFF (either byte order).
bool has_tiff_signature(const std::string& path);

/// read_dem's work for a TIFF (see raster.hpp); Dem::format is "tiff". @exception Error
Dem read_tiff_dem(const std::string& path, const std::string& band);

}  // namespace hillshadow::io
