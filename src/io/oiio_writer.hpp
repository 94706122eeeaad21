// Part of the OpenImageIO module: EXR and PNG output (no georeferencing in either).
#pragma once

#include <string>

#include "hillshadow/io.hpp"

namespace hillshadow::io {

/// Writes raster to file_path (a temporary; messages name target). write_raster has already
/// rejected what the format cannot hold. @exception Error
void write_with_oiio(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                     OutputFormat format, const WriteOptions& options);

}  // namespace hillshadow::io
