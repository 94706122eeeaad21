// GeoTIFF output through libtiff, with libgeotiff's tags registered (XTIFFOpen).
#pragma once

#include <string>

#include "hillshadow/io.hpp"
#include "io/creation_options.hpp"

namespace hillshadow::io {

/// Rejects option combinations that depend on the data (PREDICTOR=3 needs Float32).
/// @exception UsageError
void check_gtiff_options_for(const OutputRaster& raster, const GTiffOptions& gtiff);

/// Writes raster to file_path (a temporary; messages name target). @exception Error
void write_geotiff(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                   const Georef& georef, const WriteOptions& options, const GTiffOptions& gtiff);

}  // namespace hillshadow::io
